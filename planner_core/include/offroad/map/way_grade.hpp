#pragma once
// The grade of a mapped way along its line, from the DEM (issue 26 point 4): a road or track is
// engineered, so the hillside slope under it does not close it; only a sustained grade along the
// way steeper than the vehicle's limit does.

#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::map {

/// How the sustained grade is measured: elevations sampled along the line every half DEM pixel,
/// the grade at each sample the rise over a window of window_pixels DEM pixels centred on it
/// (the whole line when it is shorter), so single-pixel DEM noise and a line drawn a few metres
/// off the road on a hillside do not count.
struct WayGradeParams {
    double window_pixels = 2.0;  ///< [2] 1..10: the window, in DEM pixels
    double min_window_m = 20.0;  ///< [20] the window is at least this long
};

/// The sustained along-way grade |rise| / run at each sample of the line (grid coordinates),
/// with the arc length (metres) of the sample; samples where an elevation is unknown are left out.
struct GradeSample {
    double s_m;
    double grade;
};
std::vector<GradeSample> sustained_grades(const std::vector<geo::XY>& line,
                                          const geo::GridSpec& grid, const terrain::Terrain& dem,
                                          const WayGradeParams& params = {});

/// A way's line cut by its sustained grade: the steep pieces (where it exceeds tan(limit): the
/// window around every sample over the limit, merged where they overlap) and the gentle pieces
/// between them (the whole line when nothing is steep), in order along the line, grid
/// coordinates. A line shorter than min_window_m has no steep piece (too short to sustain a
/// grade: measured over so little, a junction's connector on a hillside gives the hillside's
/// slope).
struct GradeSplit {
    std::vector<std::vector<geo::XY>> steep;
    std::vector<std::vector<geo::XY>> gentle;
};
GradeSplit split_by_grade(const std::vector<geo::XY>& line, const geo::GridSpec& grid,
                          const terrain::Terrain& dem, double max_slope_deg,
                          const WayGradeParams& params = {});

/// split_by_grade's steep pieces. Empty when none is.
std::vector<std::vector<geo::XY>> steep_pieces(const std::vector<geo::XY>& line,
                                               const geo::GridSpec& grid,
                                               const terrain::Terrain& dem, double max_slope_deg,
                                               const WayGradeParams& params = {});

}  // namespace offroad::map
