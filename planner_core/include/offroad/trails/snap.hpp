#pragma once
// Algorithm 1 of the paper: candidate points on the trail network near a start or target pose,
// found by growing an oriented polygon towards the other end of the route.

#include <cstdint>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/trails/network.hpp"

namespace offroad::trails {

/// Parameters of Algorithm 1 (metres). Defaults in brackets.
struct SnapParams {
    double initial_main_m = 20.0;  ///< [20] poly_md: initial length along the main direction
    double initial_side_m = 20.0;  ///< [20] poly_sd: initial width across it
    double max_main_m = 600.0;     ///< [600] maximum length (20..2000)
    double max_side_m = 400.0;     ///< [400] maximum width (20..2000)
    double step_main_m = 20.0;     ///< [20] md_i: growth per iteration
    double step_side_m = 15.0;     ///< [15] sd_i
    double behind_fraction = 0.25; ///< [0.25] share of the length behind the pose (0..0.5)
    double dbscan_eps_m = 5.0;     ///< [5] DBSCAN neighbourhood (>= 2 x network point spacing)
    int dbscan_min_points = 1;     ///< [1] DBSCAN core size; 1 keeps isolated points as clusters
};

/// Where the candidates came from.
enum class SnapSource {
    covered,      ///< network points covered by the polygon, one per DBSCAN cluster
    intersected,  ///< fallback: points where the network crosses the polygon boundary
    pose,         ///< nothing found: the pose itself
};

struct SnapResult {
    SnapSource source = SnapSource::pose;
    std::vector<geo::XY> points;        ///< candidate positions (grid coordinates)
    std::vector<std::uint32_t> nodes;   ///< network node of each candidate (UINT32_MAX: the pose)
    int clusters = 0;                   ///< DBSCAN clusters (covered case)
    double main_m = 0.0;                ///< polygon size at which the candidates were found
    double side_m = 0.0;
    std::vector<geo::XY> polygon;       ///< that polygon (grid coordinates), for display
};

/// The oriented rectangle of Algorithm 1: from `behind_fraction * main` behind the pose to the
/// rest of `main` ahead of it along the unit direction pose -> toward, `side` wide, centred.
std::vector<geo::XY> snap_polygon(const geo::XY& pose, const geo::XY& toward, double main_cells,
                                  double side_cells, double behind_fraction);

/// Algorithm 1. pose, toward: grid coordinates; toward is the other end of the route.
/// Grows the polygon from the initial to the maximum size; the first size that covers usable
/// network points ends the search: the points are clustered with DBSCAN and the point of each
/// cluster nearest the pose is a candidate. If no size covers any point, the growth is repeated
/// with the boundary-crossing (intersects) query, and every crossing is a candidate. Otherwise
/// the pose itself is returned.
SnapResult snap_to_network(const TrailNetwork& network, const geo::XY& pose, const geo::XY& toward,
                           const SnapParams& params = {});

/// DBSCAN over 2-D points: cluster label per point (0..k-1), -1 for noise.
std::vector<int> dbscan(const std::vector<geo::XY>& points, double eps, int min_points);

}  // namespace offroad::trails
