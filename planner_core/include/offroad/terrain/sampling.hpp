#pragma once
// Row-wise sampling of terrain slope and land cover at the cell centres of a planning grid (what
// MapBuilder needs for 85 M cells): the same values as Terrain::slope_deg / LandCover::class_at at
// each cell centre, without a call and a coordinate transform per cell.

#include <algorithm>
#include <cmath>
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
/// rasters (slope_raster, width, height, west_m, north_m, pixel_m), computed exactly as
/// Terrain::slope_deg does (same arithmetic, so the same doubles): NaN where slope_deg is
/// nullopt — outside the DEM's extent or when one of the four pixels is no-data; the value is
/// clamped to [0, 90] (the half pixel at the DEM's edge is extrapolated). The terrain must
/// outlive the sampler.
class SlopeSampler {
  public:
    SlopeSampler(const Terrain& terrain, const geo::GridSpec& grid);

    /// Prepares row r (cell centres at v = r + 0.5): which two DEM rows, and their weight.
    void set_row(int r);
    /// Slope in degrees at the centre of cell (c, current row); NaN when unknown.
    double at(int c) const {
        if (upper_ == nullptr) return kUnknown;
        const double x = grid_.origin_x + (c + 0.5) * grid_.cell_size_m;
        const double px = (x - west_m_) / pixel_m_;
        if (!(px >= 0.0 && px <= width_)) return kUnknown;
        const double fx = px - 0.5;
        const int c0 = std::clamp(static_cast<int>(std::floor(fx)), 0, std::max(0, width_ - 2));
        const int c1 = std::min(c0 + 1, width_ - 1);
        const double tx = c1 == c0 ? 0.0 : fx - c0;
        const double v00 = upper_[c0], v10 = upper_[c1], v01 = lower_[c0], v11 = lower_[c1];
        if (std::isnan(v00) || std::isnan(v10) || std::isnan(v01) || std::isnan(v11))
            return kUnknown;
        const double top = v00 + (v10 - v00) * tx;
        const double bottom = v01 + (v11 - v01) * tx;
        return std::clamp(top + (bottom - top) * ty_, 0.0, 90.0);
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
    const float* lower_ = nullptr;  ///< DEM row below (the same row for a one-row DEM)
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
