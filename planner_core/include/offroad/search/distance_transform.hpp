#pragma once
// Exact squared Euclidean distance transforms (Felzenszwalb–Huttenlocher lower envelope of
// parabolas): a whole-region float transform for small regions, and a striped, radius-capped
// obstacle inflation for planning-size maps that never holds more than one stripe of distances.

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace offroad::search {

/// Value of squared_edt where the region has no blocked cell at all.
inline constexpr float kNoObstacle = std::numeric_limits<float>::infinity();

/// Squared distance, in cells, from each cell centre to the nearest blocked cell centre (0 on
/// blocked cells, kNoObstacle when no cell is blocked). `blocked` is row-major, index y * width +
/// x, nonzero = blocked. Exact for regions whose squared diagonal fits a float exactly (< 2^24,
/// i.e. up to ~2896 x 2896 cells); memory 4 bytes per cell for the result plus 8 while running,
/// time O(width x height).
std::vector<float> squared_edt(const std::vector<std::uint8_t>& blocked, int width, int height);

/// 1-D squared distance transform: out[q] = min_p ((q - p)^2 + f[p]) over p with finite f[p]
/// (+infinity when none). f and out have the same size; they may not alias.
void squared_edt_1d(std::span<const double> f, std::span<double> out);

/// Parameters of inflate_obstacles.
struct InflateParams {
    int width = 0;
    int height = 0;
    /// A cell is inflated when its centre is within this many cells (squared distance
    /// <= radius_cells^2, to 1e-9 relative) of an obstacle centre. 0: only the obstacles.
    double radius_cells = 0.0;
    /// Whether the cells just outside the region (rows -1 and height, columns -1 and width, and
    /// so every cell beyond) count as obstacles.
    bool border_is_obstacle = true;
    /// Rows per stripe (not counting the halo); tests use small values to exercise stripe edges.
    int stripe_rows = 256;
};

/// Fills `out` (width bytes) with row y of the obstacles: nonzero = obstacle. Called for every row
/// of every stripe and its halo, so some rows are read more than once; rows come in increasing
/// order within one stripe.
using ObstacleRowReader = std::function<void(int y, std::span<std::uint8_t> out)>;
/// Receives row y of the result (width bytes, 1 = obstacle or within the radius, else 0); called
/// exactly once per row, for y = 0, 1, ..., height - 1.
using InflatedRowWriter = std::function<void(int y, std::span<const std::uint8_t> inflated)>;

/// Obstacle inflation by an exact Euclidean radius, computed in horizontal stripes of
/// `stripe_rows` rows with a halo of floor(radius) + 1 rows above and below (the rows that can hold
/// an obstacle within the radius, capped at height + 1): a vertical 1-D pass
/// (distances capped just past the radius) then a Felzenszwalb–Huttenlocher pass per row.
/// Memory O(width x (stripe_rows + 2 x halo)), time O(width x height x (1 + 2 x halo /
/// stripe_rows)). Throws std::invalid_argument on a negative size or radius.
void inflate_obstacles(const InflateParams& params, const ObstacleRowReader& read_row,
                       const InflatedRowWriter& write_row);

/// Largest squared cell distance that counts as "within radius_cells" (the 1e-9 tolerance of
/// InflateParams::radius_cells applied); -1 when radius_cells < 0.
long long max_inflated_squared_distance(double radius_cells);

}  // namespace offroad::search
