#pragma once
// Test helpers: temporary directories, synthetic GeoTIFFs and GeoJSON files, paths to data.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "offroad/geo/frame.hpp"

namespace offroad::test {

/// A fresh, empty directory under the system temp dir, removed when the object dies.
class TempDir {
  public:
    explicit TempDir(const std::string& name);
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

/// Parameters of a synthetic single-band (optionally + alpha) byte GeoTIFF.
struct RasterSpec {
    int width = 200;
    int height = 200;
    std::optional<int> epsg = 32734;  ///< nullopt: no CRS written
    std::optional<std::array<double, 6>> geotransform =
        std::array<double, 6>{455000.0, 1.0, 0.0, 6234000.0, 0.0, -1.0};  ///< nullopt: none
    /// When set, an alpha band is written that is 0 (no data) for pixel columns < this value.
    std::optional<int> alpha_zero_columns;
};

/// Writes the GeoTIFF; throws std::runtime_error on failure.
void write_geotiff(const std::string& path, const RasterSpec& spec);

/// Writes text to a file.
void write_text(const std::string& path, const std::string& text);
/// The whole file as text; throws std::runtime_error when it cannot be read.
std::string read_file(const std::string& path);

/// A GeoJSON FeatureCollection in the given EPSG CRS (old-style "crs" member, which OGR reads;
/// EPSG:4326 writes none). Each feature: properties JSON object text and geometry JSON text.
std::string feature_collection(const std::vector<std::pair<std::string, std::string>>& features,
                               int epsg = 32734);

/// "[[x,y],[x,y],...]" from points.
std::string coords(const std::vector<std::array<double, 2>>& points);

/// Output and exit code of a shell command.
/// Directions (radians, counter-clockwise from +x) of a polyline at its two ends: from the first
/// point to the first vertex at least min_m away, and from the last vertex at least min_m before
/// the end to the end (a centimetre-long end segment has no meaningful direction).
std::pair<double, double> end_headings_rad(const std::vector<geo::XY>& pts, double min_m = 0.2);

struct CommandResult {
    int exit_code = -1;  ///< -1 when it did not exit normally
    std::string out;     ///< stdout (and stderr when err_file is empty)
    std::string err;     ///< stderr, when err_file was given
};

/// Runs `command` through the shell. With an err_file, stderr goes there and is read back into
/// `err`; without, it is merged into `out`.
CommandResult run_command(const std::string& command, const std::string& err_file = "");

/// ../shared/data/<relative> if present, else "".
std::string shared_data(const std::string& relative);

/// A UTM 34S (EPSG:32734) point as lon/lat degrees; throws std::runtime_error when PROJ fails.
std::array<double, 2> utm34s_to_lonlat(const std::array<double, 2>& utm);

/// offroad-plan's map options for the demo map in `demo_dir` (offroad-mapgen's output): its raster,
/// the trails, roads, rivers, water, buildings and trees layers and the restricted areas.
std::string demo_map_args(const std::string& demo_dir);

}  // namespace offroad::test

/// Skips the current test with a message when ../shared/data/<rel> is missing.
#define OFFROAD_REQUIRE_SHARED(var, rel)                       \
    const std::string var = ::offroad::test::shared_data(rel); \
    if (var.empty()) GTEST_SKIP() << "../shared/data/" << (rel) << " is absent; skipped"
