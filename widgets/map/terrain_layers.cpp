// Terrain layers: hillshade and slope images of a DEM, and the item that draws them.

#include "map/terrain_layers.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <QStyleOptionGraphicsItem>

#include <gdal_priv.h>
#include <gdal_utils.h>

#include "map/class_overlay.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::mapview {

namespace {

constexpr float kNoData = -32768.0F;
/// Flat ground (hillshade ~181 at 45° altitude) is drawn mid grey, neutral in the overlay blend:
/// slopes facing the light brighten the raster, the others darken it.
constexpr double kFlatGain = 128.0 / 181.0;

struct DatasetCloser {
    void operator()(GDALDataset* ds) const { GDALClose(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

/// A one-band Float32 MEM dataset of the values (NaN -> kNoData) with a north-up geotransform.
DatasetPtr memDem(const std::vector<float>& values, int w, int h, double west, double north,
                  double px_w, double px_h) {
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    if (!mem) return nullptr;
    DatasetPtr ds(mem->Create("", w, h, 1, GDT_Float32, nullptr));
    if (!ds) return nullptr;
    std::vector<float> buf(values);
    for (float& v : buf)
        if (!std::isfinite(v)) v = kNoData;
    GDALRasterBand* band = ds->GetRasterBand(1);
    band->SetNoDataValue(kNoData);
    if (band->RasterIO(GF_Write, 0, 0, w, h, buf.data(), w, h, GDT_Float32, 0, 0, nullptr) !=
        CE_None)
        return nullptr;
    double gt[6] = {west, px_w, 0.0, north, 0.0, -px_h};
    ds->SetGeoTransform(gt);
    return ds;
}

/// The DEM averaged down to out_w x out_h (no-data pixels left out of the averages).
std::vector<float> averaged(GDALDataset& src, int out_w, int out_h) {
    std::vector<float> out(std::size_t(out_w) * std::size_t(out_h), kNoData);
    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    extra.eResampleAlg = GRIORA_Average;
    GDALRasterBand* band = src.GetRasterBand(1);
    if (band->RasterIO(GF_Read, 0, 0, src.GetRasterXSize(), src.GetRasterYSize(), out.data(), out_w,
                       out_h, GDT_Float32, 0, 0, &extra) != CE_None)
        return {};
    for (float& v : out)
        if (v == kNoData) v = std::nanf("");
    return out;
}

void setError(QString* error, const QString& text) {
    if (error) *error = text;
}

}  // namespace

QImage hillshadeImage(const terrain::Terrain& t, QString* error, int max_side) {
    geo::ensure_gdal();
    const int w = t.width();
    const int h = t.height();
    if (w < 3 || h < 3 || t.elevation_raster().size() != std::size_t(w) * std::size_t(h)) {
        setError(error, QObject::tr("DEM too small for a hillshade (%1 x %2)").arg(w).arg(h));
        return {};
    }
    DatasetPtr src =
        memDem(t.elevation_raster(), w, h, t.west_m(), t.north_m(), t.pixel_m(), t.pixel_m());
    if (!src) {
        setError(error, QObject::tr("GDAL cannot hold the DEM in memory"));
        return {};
    }
    const double f = std::max(1.0, double(std::max(w, h)) / double(std::max(16, max_side)));
    if (f > 1.0) {  // a large DEM: averaged down first (the image only shades)
        const int ow = std::max(3, int(std::ceil(w / f)));
        const int oh = std::max(3, int(std::ceil(h / f)));
        const std::vector<float> small = averaged(*src, ow, oh);
        if (small.empty()) {
            setError(error, QObject::tr("GDAL cannot resample the DEM"));
            return {};
        }
        src = memDem(small, ow, oh, t.west_m(), t.north_m(), t.pixel_m() * w / ow,
                     t.pixel_m() * h / oh);
        if (!src) return {};
    }
    const char* argv[] = {"-of", "MEM", "-compute_edges", "-az", "315", "-alt", "45", nullptr};
    GDALDEMProcessingOptions* opts = GDALDEMProcessingOptionsNew(const_cast<char**>(argv), nullptr);
    int usage_error = 0;
    DatasetPtr out(GDALDataset::FromHandle(GDALDEMProcessing(
        "", GDALDataset::ToHandle(src.get()), "hillshade", nullptr, opts, &usage_error)));
    GDALDEMProcessingOptionsFree(opts);
    if (!out) {
        setError(
            error,
            QObject::tr("GDAL hillshade failed: %1").arg(QString::fromUtf8(CPLGetLastErrorMsg())));
        return {};
    }
    const int ow = out->GetRasterXSize();
    const int oh = out->GetRasterYSize();
    std::vector<std::uint8_t> shade(std::size_t(ow) * std::size_t(oh), 0);
    if (out->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, ow, oh, shade.data(), ow, oh, GDT_Byte, 0, 0,
                                        nullptr) != CE_None) {
        setError(error, QObject::tr("GDAL hillshade cannot be read"));
        return {};
    }
    QImage img(ow, oh, QImage::Format_ARGB32_Premultiplied);
    for (int y = 0; y < oh; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
        for (int x = 0; x < ow; ++x) {
            const int v = shade[std::size_t(y) * std::size_t(ow) + std::size_t(x)];
            const int g = std::min(255, int(std::lround(v * kFlatGain)));
            line[x] = v == 0 ? qRgba(0, 0, 0, 0) : qRgb(g, g, g);  // 0 = GDAL's no-data
        }
    }
    return img;
}

QImage slopeImage(const terrain::Terrain& t, double limit_deg, QColor colour, int* marked) {
    const int w = t.width();
    const int h = t.height();
    const auto& slope = t.slope_raster();
    int count = 0;
    if (w <= 0 || h <= 0 || slope.size() != std::size_t(w) * std::size_t(h)) {
        if (marked) *marked = 0;
        return {};
    }
    QImage img(w, h, QImage::Format_ARGB32_Premultiplied);
    const QRgb on = qPremultiply(colour.rgba());
    for (int y = 0; y < h; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
        const float* row = slope.data() + std::size_t(y) * std::size_t(w);
        for (int x = 0; x < w; ++x) {
            const bool over = std::isfinite(row[x]) && row[x] > limit_deg;  // NaN: unknown
            line[x] = over ? on : qRgba(0, 0, 0, 0);
            count += over ? 1 : 0;
        }
    }
    if (marked) *marked = count;
    return img;
}

QTransform fitTerrainToScene(const terrain::Terrain& t, const geo::PlanningFrame& frame,
                             int image_width, int image_height) {
    if (image_width <= 0 || image_height <= 0) return {};
    const double sx = t.pixel_m() * t.width() / image_width;
    const double sy = t.pixel_m() * t.height() / image_height;
    const double west = t.west_m();
    const double north = t.north_m();
    return fitAffineToScene(frame, image_width, image_height, [=](double u, double v) {
        return geo::XY{west + u * sx, north - v * sy};
    });
}

TerrainImageItem::TerrainImageItem(QPainter::CompositionMode mode, QGraphicsItem* parent)
    : QGraphicsItem(parent), mode_(mode) {
    setAcceptedMouseButtons(Qt::NoButton);
}

void TerrainImageItem::setImage(QImage image) {
    prepareGeometryChange();
    image_ = std::move(image);
    update();
}

QRectF TerrainImageItem::boundingRect() const {
    return QRectF(0, 0, image_.width(), image_.height());
}

void TerrainImageItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* /*option*/,
                             QWidget* /*widget*/) {
    if (image_.isNull()) return;
    painter->save();
    painter->setCompositionMode(mode_);
    painter->setRenderHint(QPainter::SmoothPixmapTransform, true);
    painter->drawImage(boundingRect(), image_);
    painter->restore();
}

}  // namespace offroad::mapview
