// RasterSource implementation: GDAL probing, per-tile RasterIO, overview cache building.

#include "map/raster_source.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal_priv.h>

#include "offroad/geo/gdal_env.hpp"

namespace offroad::mapview {

namespace {

QString one_line(QString s) {
    s.replace('\n', ' ').replace('\r', ' ');
    return s.trimmed();
}

QString gdal_message() {
    const char* msg = CPLGetLastErrorMsg();
    return msg && *msg ? one_line(QString::fromUtf8(msg)) : QStringLiteral("unknown GDAL error");
}

GDALDataset* open_dataset(const QString& path) {
    const QByteArray p = path.toUtf8();
    return GDALDataset::Open(p.constData(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR);
}

/// Whether every band has an overview (then tiles are read from them, else the cache builds some).
bool band_has_overviews(GDALDataset* ds) {
    if (!ds || ds->GetRasterCount() < 1) return false;
    for (int b = 1; b <= ds->GetRasterCount(); ++b)
        if (ds->GetRasterBand(b)->GetOverviewCount() < 1) return false;
    return true;
}

std::uint8_t scale_value(double v, double lo, double hi) {
    if (!std::isfinite(v)) return 0;
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    return static_cast<std::uint8_t>(std::clamp(t * 255.0 + 0.5, 0.0, 255.0));
}

}  // namespace

void RasterSource::HandleCloser::operator()(GDALDataset* ds) const { GDALClose(ds); }

std::shared_ptr<RasterSource> RasterSource::open(const QString& path, QString* error) {
    geo::ensure_gdal();
    const auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, one_line(why));
        return nullptr;
    };
    if (!QFileInfo(path).isFile()) return fail(QStringLiteral("raster file does not exist"));
    CPLErrorReset();
    Handle ds(open_dataset(path));
    if (!ds) return fail(QStringLiteral("cannot open as a raster (%1)").arg(gdal_message()));
    const int w = ds->GetRasterXSize();
    const int h = ds->GetRasterYSize();
    const int n = ds->GetRasterCount();
    if (w <= 0 || h <= 0 || n <= 0) return fail(QStringLiteral("raster has no pixels or no bands"));
    // GDAL reads whole blocks: a header claiming gigabyte blocks is refused before any tile.
    if (const std::string why = geo::raster_block_problem(GDALDataset::ToHandle(ds.get()));
        !why.empty())
        return fail(QString::fromStdString(why));

    std::shared_ptr<RasterSource> src(new RasterSource());
    src->path_ = path;
    src->width_ = w;
    src->height_ = h;
    int levels = 1;
    while ((std::max(w, h) >> (levels - 1)) > kTileSize) ++levels;
    src->levels_ = levels;

    BandLayout& lay = src->layout_;
    int r = 0, g = 0, b = 0, a = 0, grey = 0, pal = 0;
    for (int i = 1; i <= n; ++i) {
        switch (ds->GetRasterBand(i)->GetColorInterpretation()) {
            case GCI_RedBand: if (!r) r = i; break;
            case GCI_GreenBand: if (!g) g = i; break;
            case GCI_BlueBand: if (!b) b = i; break;
            case GCI_AlphaBand: if (!a) a = i; break;
            case GCI_GrayIndex: if (!grey) grey = i; break;
            case GCI_PaletteIndex: if (!pal) pal = i; break;
            default: break;
        }
    }
    std::vector<int> value_bands;  // the bands that are not alpha, in order
    for (int i = 1; i <= n; ++i)
        if (i != a && ds->GetRasterBand(i)->GetColorInterpretation() != GCI_AlphaBand)
            value_bands.push_back(i);
    if (value_bands.empty()) value_bands.push_back(1);  // only alpha bands: show band 1 as grey
    if (r && g && b) {
        lay.kind = BandLayout::Kind::rgb;
        lay.colour_bands = {r, g, b};
    } else if (value_bands.size() >= 3 && !pal && !grey) {
        lay.kind = BandLayout::Kind::rgb;
        lay.colour_bands = {value_bands[0], value_bands[1], value_bands[2]};
        // Four bands of no stated meaning: the fourth is taken as alpha (RGBA without the tag).
        if (value_bands.size() >= 4 && !a) a = value_bands[3];
    } else {
        const int band = pal ? pal : (grey ? grey : value_bands[0]);
        lay.colour_bands = {band, band, band};
        const GDALColorTable* table = ds->GetRasterBand(band)->GetColorTable();
        if (pal && table && table->GetPaletteInterpretation() == GPI_RGB) {
            lay.kind = BandLayout::Kind::palette;
            for (int i = 0; i < 256; ++i) {
                const GDALColorEntry* e = i < table->GetColorEntryCount() ? table->GetColorEntry(i) : nullptr;
                lay.palette[std::size_t(i)] =
                    e ? qRgba(e->c1, e->c2, e->c3, e->c4) : qRgba(0, 0, 0, 0);
            }
        } else {
            lay.kind = BandLayout::Kind::grey;
            for (int i = 0; i < 256; ++i) lay.palette[std::size_t(i)] = qRgb(i, i, i);
        }
    }
    lay.alpha_band = a;
    if (!a) {
        // A pixel has data where any colour band has (per-band nodata values differ by band).
        for (const int band : lay.colour_bands)
            if (std::find(lay.mask_bands.begin(), lay.mask_bands.end(), band) == lay.mask_bands.end())
                lay.mask_bands.push_back(band);
        const int first_flags = ds->GetRasterBand(lay.mask_bands[0])->GetMaskFlags();
        if ((first_flags & GMF_PER_DATASET) != 0) lay.mask_bands.resize(1);
        lay.use_mask = std::none_of(lay.mask_bands.begin(), lay.mask_bands.end(), [&](int band) {
            return (ds->GetRasterBand(band)->GetMaskFlags() & GMF_ALL_VALID) != 0;
        });
        if (!lay.use_mask) lay.mask_bands.clear();
    }
    lay.byte_data = true;
    for (int i = 0; i < 3; ++i) {
        GDALRasterBand* band = ds->GetRasterBand(lay.colour_bands[std::size_t(i)]);
        if (band->GetRasterDataType() == GDT_Byte) continue;
        lay.byte_data = false;
        double mm[2] = {0, 255};
        CPLErrorReset();
        if (band->ComputeRasterMinMax(TRUE, mm) != CE_None) mm[0] = 0, mm[1] = 255;
        lay.min[std::size_t(i)] = mm[0];
        lay.max[std::size_t(i)] = mm[1];
    }
    if (!lay.byte_data && lay.kind == BandLayout::Kind::palette) lay.kind = BandLayout::Kind::grey;

    src->read_path_ = path;
    src->has_overviews_ = band_has_overviews(ds.get());
    src->free_handles_.push_back(std::move(ds));
    return src;
}

RasterSource::~RasterSource() = default;

QSize RasterSource::levelSize(int level) const {
    const int f = 1 << std::clamp(level, 0, 30);
    return {(width_ + f - 1) / f, (height_ + f - 1) / f};
}

int RasterSource::tilesX(int level) const { return (levelSize(level).width() + kTileSize - 1) / kTileSize; }
int RasterSource::tilesY(int level) const { return (levelSize(level).height() + kTileSize - 1) / kTileSize; }

QRect RasterSource::tileRect(const TileKey& key) const {
    const int f = 1 << key.level;
    const int x0 = key.tx * kTileSize * f;
    const int y0 = key.ty * kTileSize * f;
    const int x1 = std::min(width_, x0 + kTileSize * f);
    const int y1 = std::min(height_, y0 + kTileSize * f);
    return QRect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

bool RasterSource::hasOverviews() const {
    const std::lock_guard lock(mutex_);
    return has_overviews_;
}

void RasterSource::setReadPath(const QString& path, bool has_overviews) {
    const std::lock_guard lock(mutex_);
    read_path_ = path;
    has_overviews_ = has_overviews;
    free_handles_.clear();
}

RasterSource::Handle RasterSource::acquire(QString* read_path) const {
    {
        const std::lock_guard lock(mutex_);
        *read_path = read_path_;
        if (!free_handles_.empty()) {
            Handle h = std::move(free_handles_.back());
            free_handles_.pop_back();
            return h;
        }
    }
    return Handle(open_dataset(*read_path));
}

void RasterSource::release(Handle handle, const QString& read_path) const {
    const std::lock_guard lock(mutex_);
    if (read_path == read_path_ && free_handles_.size() < 8) free_handles_.push_back(std::move(handle));
}

namespace {

/// Sets the alpha of a decoded tile (bw x bh pixels of window win): the alpha band's values, else
/// the mask bands' (a pixel is drawn where any has data; grey and palette keep their palette's
/// alpha there), else opaque for RGB. False when a read fails.
bool apply_alpha(GDALDataset& ds, const BandLayout& lay, const QRect& win,
                 GDALRasterIOExtraArg& extra, QImage& img) {
    const int bw = img.width();
    const int bh = img.height();
    const std::size_t npx = std::size_t(bw) * std::size_t(bh);
    if (lay.alpha_band) {
        return ds.GetRasterBand(lay.alpha_band)
                   ->RasterIO(GF_Read, win.x(), win.y(), win.width(), win.height(), img.bits() + 3,
                              bw, bh, GDT_Byte, 4, int(img.bytesPerLine()), &extra) == CE_None;
    }
    const bool rgb = lay.kind == BandLayout::Kind::rgb;
    if (lay.use_mask) {
        std::vector<std::uint8_t> m(npx, 0);
        std::vector<std::uint8_t> one(npx);
        for (const int band : lay.mask_bands) {
            GDALRasterBand* mask = ds.GetRasterBand(band)->GetMaskBand();
            if (!mask || mask->RasterIO(GF_Read, win.x(), win.y(), win.width(), win.height(),
                                        one.data(), bw, bh, GDT_Byte, 0, 0, &extra) != CE_None)
                return false;
            for (std::size_t i = 0; i < npx; ++i) m[i] = std::max(m[i], one[i]);
        }
        // RGB leaves alpha at 0 (the fill): the mask is its alpha.
        for (int y = 0; y < bh; ++y) {
            uchar* row = img.scanLine(y);
            for (int x = 0; x < bw; ++x) {
                const std::uint8_t mv = m[std::size_t(y) * bw + x];
                row[4 * x + 3] = rgb ? mv : std::min(row[4 * x + 3], mv);
            }
        }
    } else if (rgb) {
        for (int y = 0; y < bh; ++y) {
            uchar* row = img.scanLine(y);
            for (int x = 0; x < bw; ++x) row[4 * x + 3] = 255;
        }
    }
    return true;
}

}  // namespace

QImage RasterSource::readTile(const TileKey& key) const {
    const QRect win = tileRect(key);
    if (win.isEmpty()) return {};
    const int f = 1 << key.level;
    const int bw = std::max(1, (win.width() + f - 1) / f);
    const int bh = std::max(1, (win.height() + f - 1) / f);
    QString read_path;
    Handle ds = acquire(&read_path);
    if (!ds) return {};
    const bool overviews = band_has_overviews(ds.get());

    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    // With overviews the ratio to the chosen overview is about 1: averaging is cheap and smooth.
    // Without, decimate by nearest neighbour (an average would touch every source pixel twice).
    extra.eResampleAlg = (key.level > 0 && overviews) ? GRIORA_Average : GRIORA_NearestNeighbour;

    QImage img(bw, bh, QImage::Format_RGBA8888);
    img.fill(Qt::transparent);
    const BandLayout& lay = layout_;
    const std::size_t npx = std::size_t(bw) * std::size_t(bh);
    bool ok = true;
    const auto read_byte_band = [&](int band, std::uint8_t* dst, int pixel_space, int line_space) {
        GDALRasterBand* b = ds->GetRasterBand(band);
        return b->RasterIO(GF_Read, win.x(), win.y(), win.width(), win.height(), dst, bw, bh,
                           GDT_Byte, pixel_space, line_space, &extra) == CE_None;
    };
    const auto read_scaled_band = [&](int idx, std::vector<std::uint8_t>& out) {
        std::vector<float> buf(npx);
        GDALRasterBand* b = ds->GetRasterBand(lay.colour_bands[std::size_t(idx)]);
        if (b->RasterIO(GF_Read, win.x(), win.y(), win.width(), win.height(), buf.data(), bw, bh,
                        GDT_Float32, 0, 0, &extra) != CE_None)
            return false;
        out.resize(npx);
        for (std::size_t i = 0; i < npx; ++i)
            out[i] = scale_value(buf[i], lay.min[std::size_t(idx)], lay.max[std::size_t(idx)]);
        return true;
    };

    uchar* bits = img.bits();
    const int bpl = int(img.bytesPerLine());
    if (lay.kind == BandLayout::Kind::rgb) {
        if (lay.byte_data) {
            for (int c = 0; c < 3 && ok; ++c)
                ok = read_byte_band(lay.colour_bands[std::size_t(c)], bits + c, 4, bpl);
        } else {
            for (int c = 0; c < 3 && ok; ++c) {
                std::vector<std::uint8_t> v;
                ok = read_scaled_band(c, v);
                for (int y = 0; ok && y < bh; ++y) {
                    uchar* row = img.scanLine(y);
                    for (int x = 0; x < bw; ++x) row[4 * x + c] = v[std::size_t(y) * bw + x];
                }
            }
        }
    } else {
        std::vector<std::uint8_t> v(npx);
        if (lay.byte_data) ok = read_byte_band(lay.colour_bands[0], v.data(), 1, bw);
        else ok = read_scaled_band(0, v);
        for (int y = 0; ok && y < bh; ++y) {
            auto* row = reinterpret_cast<std::uint8_t*>(img.scanLine(y));
            for (int x = 0; x < bw; ++x) {
                const QRgb c = lay.palette[v[std::size_t(y) * bw + x]];
                row[4 * x] = std::uint8_t(qRed(c));
                row[4 * x + 1] = std::uint8_t(qGreen(c));
                row[4 * x + 2] = std::uint8_t(qBlue(c));
                row[4 * x + 3] = std::uint8_t(qAlpha(c));
            }
        }
    }
    // Alpha: the alpha band, else the mask (nodata), else opaque (palette alpha kept).
    if (ok) ok = apply_alpha(*ds, lay, win, extra, img);
    release(std::move(ds), read_path);
    if (!ok) return {};
    return img.convertToFormat(QImage::Format_ARGB32_Premultiplied);
}

QString overviewCacheRoot() {
    QString root = qEnvironmentVariable("OFFROAD_CACHE_DIR");
    if (root.isEmpty()) root = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
    if (root.isEmpty()) root = QDir::tempPath() + QStringLiteral("/offroad-planner");
    return root + QStringLiteral("/overviews");
}

QString overviewCachePath(const QString& source_path) {
    const QFileInfo fi(source_path);
    const QString id = fi.absoluteFilePath() + '|' + QString::number(fi.size()) + '|' +
                       QString::number(fi.lastModified().toMSecsSinceEpoch());
    const QString key = QString::fromLatin1(
        QCryptographicHash::hash(id.toUtf8(), QCryptographicHash::Sha1).toHex().left(20));
    return overviewCacheRoot() + '/' + key + QStringLiteral("/raster.vrt");
}

namespace {
struct ProgressData {
    const std::function<bool(double)>* fn;
};
int CPL_STDCALL progress_thunk(double complete, const char* /*msg*/, void* data) {
    const auto* p = static_cast<ProgressData*>(data);
    return (*p->fn)(complete) ? TRUE : FALSE;
}
}  // namespace

QString buildOverviewCache(const QString& source_path, int levels,
                           const std::function<bool(double)>& progress, QString* error) {
    geo::ensure_gdal();
    const auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1: overviews not built: %2").arg(source_path, one_line(why));
        return QString();
    };
    const QString final_vrt = overviewCachePath(source_path);
    const QFileInfo final_info(final_vrt);
    const QString final_dir = final_info.absolutePath();
    if (QFileInfo::exists(final_vrt) && QFileInfo::exists(final_vrt + QStringLiteral(".ovr")))
        return final_vrt;
    const QString tmp_dir = final_dir + QStringLiteral(".tmp-%1-%2")
                                            .arg(QCoreApplication::applicationPid())
                                            .arg(quintptr(&progress), 0, 16);
    QDir().mkpath(tmp_dir);
    const QString tmp_vrt = tmp_dir + QStringLiteral("/raster.vrt");
    const auto cleanup = [&] { QDir(tmp_dir).removeRecursively(); };

    CPLErrorReset();
    GDALDriver* vrt_driver = GetGDALDriverManager()->GetDriverByName("VRT");
    if (!vrt_driver) return fail(QStringLiteral("GDAL has no VRT driver"));
    {
        std::unique_ptr<GDALDataset, void (*)(GDALDataset*)> src(
            open_dataset(QFileInfo(source_path).absoluteFilePath()),
            [](GDALDataset* ds) { GDALClose(ds); });
        if (!src) return fail(gdal_message());
        std::unique_ptr<GDALDataset, void (*)(GDALDataset*)> vrt(
            vrt_driver->CreateCopy(tmp_vrt.toUtf8().constData(), src.get(), FALSE, nullptr,
                                   nullptr, nullptr),
            [](GDALDataset* ds) { GDALClose(ds); });
        if (!vrt) {
            cleanup();
            return fail(gdal_message());
        }
    }
    {
        std::unique_ptr<GDALDataset, void (*)(GDALDataset*)> vrt(
            open_dataset(tmp_vrt), [](GDALDataset* ds) { GDALClose(ds); });
        if (!vrt) {
            cleanup();
            return fail(gdal_message());
        }
        std::vector<int> factors;
        for (int l = 1; l < levels; ++l) factors.push_back(1 << l);
        if (factors.empty()) factors.push_back(2);
        CPLSetThreadLocalConfigOption("COMPRESS_OVERVIEW", "DEFLATE");
        CPLSetThreadLocalConfigOption("INTERLEAVE_OVERVIEW", "PIXEL");
        ProgressData pd{&progress};
        const CPLErr err = vrt->BuildOverviews("AVERAGE", int(factors.size()), factors.data(), 0,
                                               nullptr, progress_thunk, &pd, nullptr);
        CPLSetThreadLocalConfigOption("COMPRESS_OVERVIEW", nullptr);
        CPLSetThreadLocalConfigOption("INTERLEAVE_OVERVIEW", nullptr);
        if (err != CE_None) {
            vrt.reset();
            cleanup();
            return fail(gdal_message());
        }
    }
    if (!QFileInfo::exists(tmp_vrt + QStringLiteral(".ovr"))) {
        cleanup();
        return fail(QStringLiteral("GDAL wrote no external overview file"));
    }
    QDir().mkpath(QFileInfo(final_dir).absolutePath());
    if (!QDir().rename(tmp_dir, final_dir)) {
        // Another process finished first, or the rename failed: use what is there, if anything.
        cleanup();
        if (QFileInfo::exists(final_vrt + QStringLiteral(".ovr"))) return final_vrt;
        return fail(QStringLiteral("cannot move the cache into %1").arg(final_dir));
    }
    return final_vrt;
}

}  // namespace offroad::mapview
