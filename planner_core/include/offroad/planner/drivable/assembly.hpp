#pragma once
// Route assembly of the drivable stage: the stretches of the tagged path with their fillets and
// the solved pieces' paths as one list of points (FlatPoint), points closer than 2 cm dropped,
// then segments by kind and direction.

#include <vector>

#include "offroad/planner/drivable/fillets.hpp"
#include "offroad/planner/drivable/pieces.hpp"
#include "offroad/planner/drivable/tagged.hpp"
#include "offroad/route/route.hpp"

namespace offroad::planner::drivable {

class ChunkSmoother;

/// A point of the assembled route with the kind and direction of the segment leaving it.
struct FlatPoint {
    geo::XY p;
    route::SegmentKind kind;
    bool reverse;  ///< driven backwards (Reeds-Shepp pieces)
};

/// The path t from its start to its end: the stretches between the pieces (their vertices
/// replaced by their fillets' arcs, the arc's points with the incoming segment's kind), and the
/// pieces' Hybrid A* paths (kind hybrid_astar, their directions; the point ending a piece is
/// driven forwards). `pieces` must be sorted, disjoint and solved; `fillets` in vertex order. A
/// point within 1e-9 m of the previous one is not repeated.
std::vector<FlatPoint> flatten(const Tagged& t, const std::vector<Fillet>& fillets,
                               const std::vector<Piece>& pieces);

/// Drops the points (not the ends) closer than 2 cm to the previous kept one, unless their
/// direction differs from it, and the last kept point before the end when it is within 2 cm of
/// the end: a Dubins word's vanishing arc or a fillet's end on a vertex carry no shape, and their
/// direction is noise once the route is written with ~1 cm precision. The ends stay exact.
/// Lists of up to two points are kept as they are.
void drop_close_points(std::vector<FlatPoint>& flat);

/// The route of consecutive segments by kind and direction (a point's kind and direction are
/// those of the segment leaving it; the last point's are not used).
route::Route to_segments(const std::vector<FlatPoint>& flat);

/// The route of the solved pieces: flatten, then (when post_smoother is given)
/// smooth_between_pieces with chunks of chunk_m, then drop_close_points and to_segments.
route::Route assemble_route(const Tagged& t, const std::vector<Fillet>& fillets,
                            const std::vector<Piece>& pieces, ChunkSmoother* post_smoother,
                            double chunk_m);

/// Whether the route keeps its curvature bound as the route is judged: every curvature of
/// route::route_curvatures at 1 m steps is at most 1.15 / rho_m.
bool curvature_within_bound(const route::Route& r, double rho_m);

/// The drivable route of the solved pieces (`smoothed` says which one): assemble_route with the
/// post-smoothing when post_smoother is given and the result keeps its curvature bound (a
/// curvature over it means a smoothed chunk spoilt a join), else assemble_route without it.
route::Route assemble_checked(const Tagged& t, const std::vector<Fillet>& fillets,
                              const std::vector<Piece>& pieces, ChunkSmoother* post_smoother,
                              double chunk_m, double rho_m, bool& smoothed);

}  // namespace offroad::planner::drivable
