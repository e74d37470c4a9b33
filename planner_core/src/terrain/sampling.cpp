#include "offroad/terrain/sampling.hpp"

#include <cmath>
#include <limits>

namespace offroad::terrain {

SlopeSampler::SlopeSampler(const Terrain& terrain, const geo::GridSpec& grid)
    : slope_(terrain.slope_raster()),
      grid_(grid),
      width_(terrain.width()),
      height_(terrain.height()),
      west_m_(terrain.west_m()),
      north_m_(terrain.north_m()),
      pixel_m_(terrain.pixel_m()) {}

void SlopeSampler::set_row(int r) {
    upper_ = lower_ = nullptr;
    if (width_ < 1 || height_ < 1 ||
        slope_.size() < static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_))
        return;
    const double y = grid_.origin_y - (r + 0.5) * grid_.cell_size_m;
    const double py = (north_m_ - y) / pixel_m_;
    if (!(py >= 0.0 && py <= height_)) return;
    const double fy = py - 0.5;
    const int r0 = std::clamp(static_cast<int>(std::floor(fy)), 0, std::max(0, height_ - 2));
    const int r1 = std::min(r0 + 1, height_ - 1);
    ty_ = r1 == r0 ? 0.0 : fy - r0;
    const auto w = static_cast<std::size_t>(width_);
    upper_ = slope_.data() + static_cast<std::size_t>(r0) * w;
    lower_ = slope_.data() + static_cast<std::size_t>(r1) * w;
}

SlopeSampler::Stretch SlopeSampler::stretch_of(double fx) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Stretch s;
    const int cell = static_cast<int>(std::floor(fx));
    s.c0 = std::clamp(cell, 0, std::max(0, width_ - 2));
    s.c1 = std::min(s.c0 + 1, width_ - 1);
    if (s.c1 == s.c0) {  // a one-column DEM
        s.lo = -kInf;
        s.hi = kInf;
    } else if (cell < s.c0) {  // the extrapolated half pixel at the west edge
        s.lo = -kInf;
        s.hi = 0.0;
    } else if (cell > s.c0) {  // and at the east edge
        s.lo = s.c0 + 1.0;
        s.hi = kInf;
    } else {
        s.lo = s.c0;
        s.hi = s.c0 + 1.0;
    }
    return s;
}

SlopeSampler::Span SlopeSampler::span_of(const Stretch& s, double limit_deg) const {
    // Extrapolated edges and one-column DEMs: cell by cell.
    if (s.c1 == s.c0 || !std::isfinite(s.lo) || !std::isfinite(s.hi)) return Span::mixed;
    // Between two pixel centres the bilinear value is linear in fx: it lies between its values
    // at both ends (up to rounding, hence the margin). NaN at an end: every cell is unknown.
    const double a = value(s, s.lo);
    const double b = value(s, s.hi);
    constexpr double kMargin = 1e-9;
    if (std::isnan(a) || std::isnan(b) || std::max(a, b) < limit_deg - kMargin) return Span::under;
    if (std::min(a, b) > limit_deg + kMargin) return Span::over;
    return Span::mixed;
}

std::optional<map::CellClass> LandCoverSampler::at(int c, int r) const {
    return landcover_.class_at(grid_.grid_to_planning(c + 0.5, r + 0.5));
}

}  // namespace offroad::terrain
