#include "offroad/terrain/terrain.hpp"

#include "offroad/common/error.hpp"

namespace offroad::terrain {

struct Terrain::Data {
    int width = 0, height = 0;
    double west_m = 0, north_m = 0, pixel_m = 1;
    double coverage = 0;
    std::string source;
    std::vector<float> elevation, slope;
};

Terrain::Terrain(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

Terrain Terrain::load(const std::string& path, const geo::PlanningFrame&, const DemOptions&,
                      common::Diagnostics&) {
    throw common::InputError(path + ": DEMs are not implemented yet");
}

Terrain Terrain::from_elevation(std::vector<float> elevation_m, int width, int height,
                                double west_m, double north_m, double pixel_m) {
    auto d = std::make_shared<Data>();
    d->width = width;
    d->height = height;
    d->west_m = west_m;
    d->north_m = north_m;
    d->pixel_m = pixel_m;
    d->elevation = std::move(elevation_m);
    d->slope.assign(d->elevation.size(), 0.0F);
    return Terrain(std::move(d));
}

std::optional<double> Terrain::elevation_m(geo::XY) const { return std::nullopt; }
std::optional<double> Terrain::slope_deg(geo::XY) const { return std::nullopt; }
int Terrain::width() const { return data_->width; }
int Terrain::height() const { return data_->height; }
double Terrain::pixel_m() const { return data_->pixel_m; }
double Terrain::west_m() const { return data_->west_m; }
double Terrain::north_m() const { return data_->north_m; }
double Terrain::coverage() const { return data_->coverage; }
const std::string& Terrain::source() const { return data_->source; }
std::size_t Terrain::memory_bytes() const {
    return (data_->elevation.size() + data_->slope.size()) * sizeof(float);
}
const std::vector<float>& Terrain::elevation_raster() const { return data_->elevation; }
const std::vector<float>& Terrain::slope_raster() const { return data_->slope; }

}  // namespace offroad::terrain
