#pragma once
// Row-wise sampling of terrain slope and land cover at the cell centres of a planning grid (what
// MapBuilder needs for 85 M cells): the same values as Terrain::slope_deg / LandCover::class_at at
// each cell centre, without a call and a coordinate transform per cell.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::terrain {

/// Bilinear Horn slope at the cell centres of one grid row at a time, from the terrain's public
/// rasters (slope_raster, west_m, north_m, pixel_m). A value is NaN where Terrain::slope_deg is
/// nullopt: outside the lattice of DEM pixel centres or when one of the four pixels is no-data.
/// The terrain must outlive the sampler.
class SlopeSampler {
  public:
    SlopeSampler(const Terrain& terrain, const geo::GridSpec& grid);

    /// Prepares row r (cell centres at v = r + 0.5): which two DEM rows, and their weight.
    void set_row(int r);
    /// Slope in degrees at the centre of cell (c, current row); NaN when unknown.
    double at(int c) const {
        if (upper_ == nullptr) return kUnknown;
        const double x = grid_.origin_x + (c + 0.5) * grid_.cell_size_m;
        const double fx = (x - west_m_) / pixel_m_ - 0.5;
        if (!(fx >= 0.0) || fx > width_ - 1.0) return kUnknown;
        const int i = std::min(static_cast<int>(fx), width_ - 2);
        const double tx = fx - i;
        const auto k = static_cast<std::size_t>(i);
        return (1.0 - ty_) * ((1.0 - tx) * upper_[k] + tx * upper_[k + 1]) +
               ty_ * ((1.0 - tx) * lower_[k] + tx * lower_[k + 1]);
    }

  private:
    static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
    const std::vector<float>& slope_;
    geo::GridSpec grid_;
    int width_ = 0;
    int height_ = 0;
    double west_m_ = 0.0;
    double north_m_ = 0.0;
    double pixel_m_ = 1.0;
    const float* upper_ = nullptr;  ///< DEM row above the current grid row; null: row unknown
    const float* lower_ = nullptr;  ///< DEM row below
    double ty_ = 0.0;               ///< weight of the lower row
};

/// Land-cover classes at the cell centres of a grid row (LandCover::class_at at each centre).
/// The land cover must outlive the sampler.
class LandCoverSampler {
  public:
    LandCoverSampler(const LandCover& landcover, const geo::GridSpec& grid)
        : landcover_(landcover), grid_(grid) {}
    /// The mapped class at the centre of cell (c, r); nullopt where class_at is.
    std::optional<map::CellClass> at(int c, int r) const;

  private:
    const LandCover& landcover_;
    geo::GridSpec grid_;
};

}  // namespace offroad::terrain
