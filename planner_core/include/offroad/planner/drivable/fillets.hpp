#pragma once
// The fillet planner of the drivable stage: a circular arc of the turning radius at every vertex
// of the tagged path outside the pieces, where it fits its room and is clear; the vertices where
// it is not become pieces for Hybrid A*.

#include <cstddef>
#include <vector>

#include "offroad/collision/checker.hpp"
#include "offroad/kinematics/corners.hpp"
#include "offroad/planner/drivable/pieces.hpp"
#include "offroad/planner/drivable/tagged.hpp"

namespace offroad::planner::drivable {

/// The arc that replaces vertex `vertex` of the tagged path (planning metres, from the tangent
/// point on the incoming segment to the one on the outgoing segment).
struct Fillet {
    std::size_t vertex;
    std::vector<geo::XY> arc;
};

/// The arc of corner c of radius rho_m around c.centre, from c.q1 to c.q2 the short way, with
/// points at most 0.25 m apart (at least 3 points); its ends are exactly q1 and q2.
std::vector<geo::XY> fillet_arc(const kinematics::Corner& c, double rho_m);

/// The fillets of every vertex of t outside the pieces (a vertex within 1e-9 m of a piece counts
/// as inside; a straight-on vertex gets none). A fillet must fit its room — its tangent length
/// within half of each neighbouring segment (all of it for the first and last segment) and
/// within the stretch between the neighbouring pieces — and every cell its arc touches must be
/// free in `grid`. A vertex whose fillet does not fit or is not clear becomes a piece of
/// max(tangent, rho) either side of it (within the path), which the following vertices already
/// see; then the pieces are merged and the fillets planned again, up to 50 rounds. Returns the
/// fillets of the last round, in vertex order.
std::vector<Fillet> make_fillets(const Tagged& t, double rho_m, const collision::GridChecker& grid,
                                 std::vector<Piece>& pieces);

}  // namespace offroad::planner::drivable
