#include "offroad/geo/raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <gdal_priv.h>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::geo {

using common::InputError;

Affine::Affine(const std::array<double, 6>& gt) : gt_(gt) {
    const double det = gt[1] * gt[5] - gt[2] * gt[4];
    if (det == 0.0) throw InputError("geotransform is singular");
    inv_[1] = gt[5] / det;
    inv_[2] = -gt[2] / det;
    inv_[4] = -gt[4] / det;
    inv_[5] = gt[1] / det;
    inv_[0] = -(inv_[1] * gt[0] + inv_[2] * gt[3]);
    inv_[3] = -(inv_[4] * gt[0] + inv_[5] * gt[3]);
}

void Affine::forward(double px, double py, double& x, double& y) const {
    x = gt_[0] + px * gt_[1] + py * gt_[2];
    y = gt_[3] + px * gt_[4] + py * gt_[5];
}

void Affine::inverse(double x, double y, double& px, double& py) const {
    px = inv_[0] + x * inv_[1] + y * inv_[2];
    py = inv_[3] + x * inv_[4] + y * inv_[5];
}

bool ValidityMask::is_valid(double px, double py) const {
    if (valid.empty()) return true;
    const double mx = px / scale_x;
    const double my = py / scale_y;
    if (!(mx >= 0.0 && my >= 0.0)) return false;
    const int ix = static_cast<int>(mx);
    const int iy = static_cast<int>(my);
    if (ix >= width || iy >= height) return false;
    return valid[static_cast<std::size_t>(iy) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(ix)] != 0;
}

void GeoRaster::Closer::operator()(GDALDataset* ds) const {
    GDALClose(ds);
}

GeoRaster::GeoRaster(const std::string& path) : path_(path) {
    ensure_gdal();
    if (const auto problem = common::input_file_problem(path)) {
        if (*problem == "does not exist") throw InputError(path + ": raster file does not exist");
        throw InputError(path + ": " + *problem + ", not a raster file");
    }
    take_gdal_error();
    dataset_.reset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!dataset_) {
        const std::string why = take_gdal_error();
        throw InputError(path + ": cannot be read as a raster" +
                         (why.empty() ? "" : " (" + why + ")"));
    }
    width_ = dataset_->GetRasterXSize();
    height_ = dataset_->GetRasterYSize();
    bands_ = dataset_->GetRasterCount();
    if (width_ <= 0 || height_ <= 0 || bands_ <= 0)
        throw InputError(path + ": raster has no pixels or no bands");
    if (const std::string why = probe_raster_pixels(GDALDataset::ToHandle(dataset_.get()));
        !why.empty())
        throw InputError(path +
                         ": raster pixels cannot be read, the file is truncated or corrupt (" +
                         why + ")");

    std::array<double, 6> gt{};
    const bool has_gt = dataset_->GetGeoTransform(gt.data()) == CE_None;
    const OGRSpatialReference* srs = dataset_->GetSpatialRef();
    if (!has_gt || srs == nullptr || srs->IsEmpty()) {
        throw InputError(
            path + ": raster has no georeferencing (" +
            std::string(!has_gt ? "no geotransform" : "no coordinate reference system") +
            "); a GeoTIFF with a CRS is required");
    }
    if (!(std::isfinite(gt[1]) && std::isfinite(gt[5])) || gt[1] * gt[5] - gt[2] * gt[4] == 0.0)
        throw InputError(path + ": raster geotransform is degenerate");
    if (srs->IsGeographic() == 0 && srs->IsProjected() == 0)
        throw InputError(path + ": raster CRS is neither geographic nor projected (" +
                         describe_crs(*srs) + ")");
    affine_ = Affine(gt);
    crs_ = *srs;
    crs_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
}

GeoRaster::~GeoRaster() = default;
GeoRaster::GeoRaster(GeoRaster&&) noexcept = default;
GeoRaster& GeoRaster::operator=(GeoRaster&&) noexcept = default;

std::string GeoRaster::crs_name() const {
    return describe_crs(crs_);
}

ValidityMask GeoRaster::read_validity_mask(int max_side) const {
    ValidityMask mask;
    // An alpha band, wherever it is, is the coverage (GDAL's own masks see one only as the last
    // of 2 or 4 bands). Else the value bands: a pixel has data when any of them has data there,
    // by its mask (one per-dataset mask stands for all; a band without one makes all valid).
    std::vector<GDALRasterBand*> sources;
    for (int b = 1; b <= bands_ && sources.empty(); ++b)
        if (dataset_->GetRasterBand(b)->GetColorInterpretation() == GCI_AlphaBand)
            sources.push_back(dataset_->GetRasterBand(b));
    const bool alpha = !sources.empty();
    if (!alpha) {
        for (int b = 1; b <= bands_; ++b) sources.push_back(dataset_->GetRasterBand(b));
        if ((sources.front()->GetMaskFlags() & GMF_PER_DATASET) != 0) sources.resize(1);
        for (GDALRasterBand* band : sources)
            if ((band->GetMaskFlags() & GMF_ALL_VALID) != 0) return mask;
    }
    const int step = std::max(1, (std::max(width_, height_) + max_side - 1) / max_side);
    mask.width = (width_ + step - 1) / step;
    mask.height = (height_ + step - 1) / step;
    mask.scale_x = static_cast<double>(width_) / mask.width;
    mask.scale_y = static_cast<double>(height_) / mask.height;
    const std::size_t n =
        static_cast<std::size_t>(mask.width) * static_cast<std::size_t>(mask.height);
    mask.valid.assign(n, 0);
    // Read as 16 bits: a UInt16 alpha band's coverage runs to 65535, masks and Byte alpha to 255.
    std::vector<std::uint16_t> band_mask(n);
    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    extra.eResampleAlg = GRIORA_NearestNeighbour;
    for (GDALRasterBand* band : sources) {
        GDALRasterBand* read = alpha ? band : band->GetMaskBand();
        if (read->RasterIO(GF_Read, 0, 0, width_, height_, band_mask.data(), mask.width,
                           mask.height, GDT_UInt16, 0, 0, &extra) != CE_None)
            throw InputError(path_ + ": cannot read the raster's validity mask (band " +
                             std::to_string(band->GetBand()) + ": " + take_gdal_error() + ")");
        // Alpha is coverage: a pixel holds data when it is at least half covered (nodata masks
        // are 0/255 and behave the same).
        const unsigned half = alpha && read->GetRasterDataType() == GDT_UInt16 ? 32768U : 128U;
        for (std::size_t i = 0; i < n; ++i)
            if (band_mask[i] >= half) mask.valid[i] = 1;
    }
    if (std::all_of(mask.valid.begin(), mask.valid.end(), [](unsigned char v) { return v != 0; }))
        mask.valid.clear();
    return mask;
}

std::string describe_crs(const OGRSpatialReference& srs) {
    std::string name = srs.GetName() != nullptr ? srs.GetName() : "unnamed CRS";
    const char* auth = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    if (auth != nullptr && code != nullptr) name += std::string(" (") + auth + ":" + code + ")";
    return name;
}

}  // namespace offroad::geo
