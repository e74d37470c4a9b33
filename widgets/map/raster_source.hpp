#pragma once
// RasterSource: a raster opened for display — its band layout, tile pyramid, a pool of GDAL
// dataset handles (one per decoding thread at a time) and thread-safe tile decoding.

#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include <QImage>
#include <QRgb>
#include <QSize>
#include <QString>

#include "map/tile_cache.hpp"

class GDALDataset;

namespace offroad::mapview {

inline constexpr int kTileSize = 256;

/// How the bands of a raster become colours.
struct BandLayout {
    enum class Kind { grey, palette, rgb };
    Kind kind = Kind::grey;
    std::array<int, 3> colour_bands{1, 1, 1};  ///< r, g, b (grey/palette: one band thrice)
    int alpha_band = 0;                        ///< 0 = none
    /// No alpha band, but the colour bands have nodata values / masks: a pixel is drawn where
    /// any of mask_bands has data (one band when its mask is per-dataset).
    bool use_mask = false;
    std::vector<int> mask_bands;
    bool byte_data = true;   ///< colour bands are 8-bit: no value scaling
    std::array<double, 3> min{0, 0, 0};  ///< value scaling of non-byte bands
    std::array<double, 3> max{255, 255, 255};
    std::array<QRgb, 256> palette{};  ///< grey ramp or the colour table
};

class RasterSource {
public:
    /// Opens path read-only and probes its layout; nullptr with a one-line *error on failure.
    static std::shared_ptr<RasterSource> open(const QString& path, QString* error);
    ~RasterSource();
    RasterSource(const RasterSource&) = delete;
    RasterSource& operator=(const RasterSource&) = delete;

    const QString& path() const { return path_; }
    QSize size() const { return {width_, height_}; }
    const BandLayout& layout() const { return layout_; }
    /// Levels 0 (full resolution) .. levelCount()-1 (the whole raster in about one tile).
    int levelCount() const { return levels_; }
    QSize levelSize(int level) const;
    int tilesX(int level) const;
    int tilesY(int level) const;
    /// Raster-pixel rectangle covered by a tile.
    QRect tileRect(const TileKey& key) const;

    /// Whether the dataset tiles are read from has overviews (own or the cached ones).
    bool hasOverviews() const;
    /// Reads tiles from another dataset describing the same pixels (the cached overview VRT).
    void setReadPath(const QString& path, bool has_overviews);

    /// Decodes one tile (thread-safe; borrows one dataset handle per call). Null image on error.
    QImage readTile(const TileKey& key) const;

private:
    RasterSource() = default;
    struct HandleCloser {
        void operator()(GDALDataset* ds) const;
    };
    using Handle = std::unique_ptr<GDALDataset, HandleCloser>;
    Handle acquire(QString* read_path) const;
    void release(Handle handle, const QString& read_path) const;

    QString path_;
    int width_ = 0;
    int height_ = 0;
    int levels_ = 1;
    BandLayout layout_;

    mutable std::mutex mutex_;
    QString read_path_;
    bool has_overviews_ = false;
    mutable std::vector<Handle> free_handles_;
};

/// Directory for overview caches: $OFFROAD_CACHE_DIR, else the app's cache location, + "/overviews".
QString overviewCacheRoot();
/// The cached overview VRT for a source file (keyed by absolute path, size and mtime); the file
/// may not exist yet.
QString overviewCachePath(const QString& source_path);
/// Builds (or finds) the overview VRT of source_path without touching the source: a VRT of the
/// file plus an external .ovr, written to a temporary directory and renamed into place.
/// progress(0..1) returning false cancels. Returns the VRT path or an empty string (*error set).
QString buildOverviewCache(const QString& source_path, int levels,
                           const std::function<bool(double)>& progress, QString* error);

}  // namespace offroad::mapview
