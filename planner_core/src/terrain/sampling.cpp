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
    // A DEM of fewer than 2 x 2 pixels has no bilinear lattice.
    if (width_ < 2 || height_ < 2 || slope_.size() < static_cast<std::size_t>(width_) * height_)
        return;
    const double y = grid_.origin_y - (r + 0.5) * grid_.cell_size_m;
    const double fy = (north_m_ - y) / pixel_m_ - 0.5;
    if (!(fy >= 0.0) || fy > height_ - 1.0) return;
    const int j = std::min(static_cast<int>(fy), height_ - 2);
    ty_ = fy - j;
    upper_ = slope_.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(width_);
    lower_ = upper_ + width_;
}

std::optional<map::CellClass> LandCoverSampler::at(int c, int r) const {
    return landcover_.class_at(grid_.grid_to_planning(c + 0.5, r + 0.5));
}

}  // namespace offroad::terrain
