#pragma once
// MapCanvas: the map view of the desktop app — a QGraphicsView whose scene coordinates are the
// displayed raster's pixel coordinates (x = column, y = row, (0,0) = the raster's top-left
// corner). The raster is drawn in tiles read by GDAL at the overview level that fits the zoom,
// decoded off the GUI thread and kept in an LRU cache; feature layers and the intermediate-map
// class overlay are scene items; the scale bar is drawn in view coordinates. Other overlays
// (user polygons, poses, the route) are ordinary QGraphicsItems the GUI adds to scene(), using
// the z values below.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QGraphicsView>
#include <QImage>
#include <QPointF>
#include <QString>

#include "offroad/map/classes.hpp"
#include "offroad/map/intermediate_map.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::map {
class MapBuilder;
}

namespace offroad::mapview {

class CanvasTool;
struct TileKey;

/// Stacking order of scene items (the raster itself is the background).
namespace z {
inline constexpr double hillshade = 2.0;
inline constexpr double slope = 4.0;
inline constexpr double class_overlay = 5.0;
inline constexpr double features = 10.0;
inline constexpr double user_areas = 20.0;
inline constexpr double route = 30.0;
inline constexpr double poses = 40.0;
inline constexpr double profile_marker = 45.0;
inline constexpr double handles = 50.0;
}  // namespace z

class MapCanvas : public QGraphicsView {
    Q_OBJECT
  public:
    explicit MapCanvas(QWidget* parent = nullptr);
    ~MapCanvas() override;

    /// Opens a raster for display. On failure returns false, sets *error to one line naming
    /// the file and the problem, and leaves the previous raster shown.
    bool openRaster(const QString& path, QString* error);
    void closeRaster();
    bool hasRaster() const;
    QString rasterPath() const;
    QSize rasterSize() const;  ///< pixels

    /// Raster pixel (scene) <-> WGS 84 (x = lon, y = lat, degrees). nullopt without a raster
    /// or when the transform fails.
    std::optional<QPointF> sceneToLonLat(QPointF scene) const;
    std::optional<QPointF> lonLatToScene(QPointF lonlat) const;

    /// Shows the builder's classified file features, one item group per class (the builder
    /// must describe the raster shown). Replaces any previous feature layers.
    void setFeatures(const map::MapBuilder& builder);
    void clearFeatures();
    void setClassVisible(map::FeatureClass cls, bool visible);
    bool classVisible(map::FeatureClass cls) const;

    /// The intermediate map as a semi-transparent class overlay. updateClassOverlay redraws
    /// only the given cell window (after a user area was added or removed).
    void setClassOverlay(const map::MapBuilder& builder);
    /// The same with a copy of builder.map()'s cells made elsewhere (no copy on the GUI thread).
    void setClassOverlay(const map::MapBuilder& builder, std::vector<std::uint8_t>&& cells);
    void updateClassOverlay(const map::MapBuilder& builder, const map::CellWindow& window);
    void setClassOverlayVisible(bool visible);
    bool classOverlayVisible() const;
    void setClassOverlayOpacity(double opacity);  ///< 0..1

    /// The DEM's layers, under the class overlay and the features: its hillshade (an image from
    /// hillshadeImage over the DEM's extent, overlay-blended with the raster) and the slope overlay
    /// (DEM pixels steeper than the slope limit). Null terrain: no terrain layers.
    void setTerrain(std::shared_ptr<const terrain::Terrain> terrain, QImage hillshade);
    void clearTerrain();
    bool hasTerrain() const;
    const std::shared_ptr<const terrain::Terrain>& terrain() const;
    /// Redraws the slope overlay for this limit (degrees).
    void setSlopeLimit(double limit_deg);
    double slopeLimit() const;
    /// DEM pixels the slope overlay marks (steeper than the limit).
    int slopeMarkedPixels() const;
    void setHillshadeVisible(bool visible);
    bool hillshadeVisible() const;
    void setHillshadeOpacity(double opacity);  ///< 0..1
    void setSlopeOverlayVisible(bool visible);
    bool slopeOverlayVisible() const;
    void setSlopeOverlayOpacity(double opacity);  ///< 0..1
    /// The hillshade and slope items (nullptr without a terrain).
    QGraphicsItem* hillshadeItem() const;
    QGraphicsItem* slopeItem() const;

    /// The active editing tool (not owned; nullptr = navigate only).
    void setTool(CanvasTool* tool);
    CanvasTool* tool() const;

    void fitToMap();
    /// Zooms by factor about a point in view (widget) coordinates.
    void zoomBy(double factor, QPointF view_anchor);
    void centreOn(QPointF scene);
    /// Ground metres per screen pixel at the view centre; 0 without a raster.
    double metresPerScreenPixel() const;
    /// Map scale 1:N for a nominal 96 dpi screen; 0 without a raster.
    double scaleDenominator() const;

    /// Duration of the last paintEvent in milliseconds (for the frame-time benchmark).
    double lastPaintMs() const;
    /// True while any tile of the current view is still being decoded.
    bool tilesPending() const;

    // --- additions (canvas branch) ---
    /// Milliseconds from openRaster to the first paint with every visible tile decoded; -1 until
    /// then.
    double firstCompleteFrameMs() const;
    /// The cached overview VRT tiles are read from ("" while reading the file itself).
    QString overviewCachePath() const;
    /// True while overviews are being built in the background.
    bool overviewsBuilding() const;
    /// The feature layer item of a class (nullptr when the class has no features).
    QGraphicsItem* featureLayerItem(map::FeatureClass cls) const;
    /// The class overlay item (nullptr before setClassOverlay).
    QGraphicsItem* classOverlayItem() const;
    /// Bound of the decoded-tile cache in bytes (default 256 MB).
    void setTileCacheBytes(std::size_t bytes);

    /// The canonical colour of a feature class (legend, feature layers, overlay, route dock).
    static QColor classColour(map::FeatureClass cls);

  signals:
    /// The cursor moved over the map: scene position (raster pixel).
    void cursorMoved(QPointF scene_pos);
    /// Zoom or pan changed (scale bar, status bar scale).
    void viewChanged();
    /// Overview building or tile loading progress (0..100) for the status bar.
    void backgroundProgress(int percent, const QString& what);
    /// Files dropped onto the canvas.
    void filesDropped(const QStringList& paths);

  protected:
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    void launchTileJobs();
    void startOverviewBuild();
    void tileLoaded(int generation, const TileKey& key, QImage image);

    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace offroad::mapview
