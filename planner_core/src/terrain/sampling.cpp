#include "offroad/terrain/sampling.hpp"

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

std::optional<map::CellClass> LandCoverSampler::at(int c, int r) const {
    return landcover_.class_at(grid_.grid_to_planning(c + 0.5, r + 0.5));
}

}  // namespace offroad::terrain
