#pragma once
// The piece set of the drivable stage: the stretches of the tagged path that Hybrid A* re-plans
// (corners the turning circle does not fit, end bearings that differ from the path), and how they
// are merged, cut when long and sized to their turn.

#include <optional>
#include <utility>
#include <vector>

#include "offroad/kinematics/curves.hpp"
#include "offroad/kinematics/vehicle.hpp"
#include "offroad/planner/drivable/tagged.hpp"

namespace offroad::planner::drivable {

/// A stretch of the tagged path to re-plan, and its Hybrid A* path once solved.
struct Piece {
    Range r{0.0, 0.0};
    int level = 0;       ///< how often it was extended along the path after a failure
    int infeasible = 0;  ///< of those failures, how many found no path (not a refused detour)
    bool solved = false;
    bool sized = false;               ///< its ends were fitted to its turn (see size_pieces)
    std::vector<geo::XY> pts;         ///< the Hybrid A* path, planning metres, when solved
    std::vector<bool> rev;            ///< rev[i]: the path leaving pts[i] is driven backwards
    std::pair<int, int> slice{0, 0};  ///< width x height (cells) of the slice that solved it
    double length_m = 0.0;            ///< length of the Hybrid A* path
};

/// A piece over [a, b], nothing else set.
Piece piece_of(double a, double b);

/// The poses at the pieces' ends: the path's tangent, or the user's bearing at the route's ends.
struct EndPoses {
    const Tagged& path;
    std::optional<double> start_heading_rad;
    std::optional<double> goal_heading_rad;

    /// The pose at arc length a as the start (is_end false) or the end (true) of a piece: at the
    /// route's start / goal the given heading when there is one, else the path's heading (for an
    /// end, that of the segment arriving at a).
    kinematics::Pose2 pose_at(double a, bool is_end) const;
};

/// The shortest curvature-bounded curve between two poses for the vehicle (Reeds-Shepp when it
/// may reverse, else Dubins), obstacles ignored (metres).
double shortest_curve_m(const kinematics::Vehicle& vehicle, double rho_m,
                        const kinematics::Pose2& a, const kinematics::Pose2& b);

/// The pieces of the path for turning radius rho_m: the corners the circle does not fit
/// (kinematics::corner_pieces), then a piece at the start / end when the given heading differs
/// from the path's by more than heading_tolerance_rad (rho min(3, 1 + tan(dh / 2)) long, within
/// the path). Not merged.
std::vector<Piece> detect_pieces(const Tagged& t, double rho_m,
                                 std::optional<double> start_heading_rad,
                                 std::optional<double> goal_heading_rad,
                                 double heading_tolerance_rad);

/// Takes the fixed ranges (sorted, disjoint: the stretches of the path through narrow passages,
/// drivable only as they are) out of every piece: a piece over one is cut to the part before it
/// and the part after it, a piece inside one is dropped (as are parts shorter than 1 mm). The
/// parts keep the piece's level and counts, unsolved; the pieces end up sorted. Returns whether
/// any piece changed.
bool clamp_to_fixed(std::vector<Piece>& pieces, const std::vector<Range>& fixed);

/// Sorts the pieces by start and merges overlapping or touching ones (within 1e-9 m); a merged
/// piece keeps the larger level and infeasible counts and is unsolved and unsized (a piece is
/// solved after merging only if it is one solved piece unchanged).
void merge_pieces(std::vector<Piece>& pieces);

/// Cuts every unsolved piece of level 0 longer than max_piece_m into ceil(length / max_piece_m)
/// pieces of about equal length, joined in the middle of a path segment (a cut within 0.5 m of a
/// vertex moves to its segment's middle; a cut leaving less than 1 m on either side is skipped),
/// 1 um apart so that they are not merged again. The pieces of a cut piece count as sized. A
/// max_piece_m that is not > 0 cuts nothing.
void split_long(std::vector<Piece>& pieces, const Tagged& t, double max_piece_m);

/// A piece too short for the turn it makes (a sharp corner between close vertices, a bearing
/// against the path) would be solved by a loop: the shortest curve between its end poses is far
/// longer than the stretch. For every unsolved, unsized piece of level 0, its ends move along the
/// path in steps of rho / 4 up to 4 rho to the first place where the curve's excess over the
/// stretch is within 0.5 m of the least excess found (or below 0.5 m). Obstacles are not looked
/// at. Such pieces become sized. Returns whether a piece grew.
bool size_pieces(std::vector<Piece>& pieces, const EndPoses& ends,
                 const kinematics::Vehicle& vehicle, double rho_m);

}  // namespace offroad::planner::drivable
