// MapCanvas implementation: tile pyramid scheduling and drawing, navigation, layers.

#include "map/map_canvas.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <unordered_set>

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QImage>
#include <QKeyEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QThread>
#include <QTimer>
#include <QUrl>
#include <QWheelEvent>

#include "map/background_jobs.hpp"
#include "map/canvas_tool.hpp"
#include "map/class_overlay.hpp"
#include "map/feature_layer.hpp"
#include "map/raster_source.hpp"
#include "map/scale_bar.hpp"
#include "map/terrain_layers.hpp"
#include "map/tile_cache.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"

namespace offroad::mapview {

namespace {
constexpr int kFeatureClassCount = map::kFeatureClassCount;
constexpr double kMaxZoom = 32.0;                        // screen pixels per raster pixel
constexpr double kMinZoomOfFit = 0.25;                   // smallest zoom, relative to fitToMap
constexpr double kMaxDecimatedWindow = 4096.0 * 4096.0;  // raster pixels per tile read
const QColor kBackground(205, 205, 200);
const QColor kLoading(222, 222, 216);

double view_scale(const QTransform& t) {
    return std::sqrt(std::abs(t.determinant()));
}

/// Device rectangle of a scene rectangle with edges rounded, so that neighbouring tiles abut.
QRect snapped(const QTransform& t, const QRectF& scene_rect) {
    const QRectF r = t.mapRect(scene_rect);
    const int x0 = int(std::lround(r.left()));
    const int y0 = int(std::lround(r.top()));
    const int x1 = int(std::lround(r.right()));
    const int y1 = int(std::lround(r.bottom()));
    return QRect(QPoint(x0, y0), QPoint(x1 - 1, y1 - 1));
}

/// Tile decoding threads: the cores, at least 2 and at most 4.
int tile_threads() {
    return std::clamp(QThread::idealThreadCount(), 2, 4);
}

/// What an overview build job hands to its done call.
struct OverviewBuild {
    QString vrt;  ///< empty on failure
    QString error;
    double ms = 0.0;
};

}  // namespace

struct MapCanvas::Impl {
    explicit Impl(MapCanvas* canvas) : tiles(canvas, tile_threads()), builds(canvas, 1) {}

    std::shared_ptr<RasterSource> source;
    std::unique_ptr<geo::PlanningFrame> frame;
    QString path;
    int generation = 0;  ///< bumped per open/close: late tiles of an old raster are dropped

    TileCache cache{std::size_t{256} * 1024 * 1024};
    BackgroundJobs tiles;   ///< tile decoding
    BackgroundJobs builds;  ///< overview building (one thread)
    std::unordered_set<TileKey, TileKeyHash> in_flight;
    std::vector<TileKey> queue;  ///< wanted tiles, most important first
    int max_in_flight = 4;

    std::shared_ptr<std::atomic<bool>> build_cancel;
    bool building = false;  ///< overviews wanted or being built
    bool build_started = false;
    QString overview_path;

    CanvasTool* tool = nullptr;
    std::array<FeatureLayerItem*, kFeatureClassCount> feature_items{};
    std::array<bool, kFeatureClassCount> class_visible{true, true, true, true,
                                                       true, true, true, true};
    ClassOverlayItem* overlay = nullptr;
    bool overlay_visible = true;
    double overlay_opacity = 0.5;

    std::shared_ptr<const terrain::Terrain> terrain;
    TerrainImageItem* hillshade = nullptr;
    TerrainImageItem* slope = nullptr;
    bool hillshade_visible = true;
    double hillshade_opacity = 0.8;
    bool slope_visible = true;
    double slope_opacity = 0.6;
    double slope_limit_deg = 20.0;
    int slope_marked = 0;

    double last_paint_ms = 0.0;
    QElapsedTimer since_open;
    double first_complete_ms = -1.0;
    // State of the last paint: tilesPending() is true until a paint of the current view saw
    // every visible tile decoded.
    bool last_paint_complete = false;
    QTransform last_paint_transform;
    QSize last_paint_size;

    bool panning = false;
    QPoint pan_last;
    bool fitted = false;  ///< view still as fitToMap left it (refit on resize)
    bool repaint_scheduled = false;
};

MapCanvas::MapCanvas(QWidget* parent) : QGraphicsView(parent), d_(std::make_unique<Impl>(this)) {
    setScene(new QGraphicsScene(this));
    setMouseTracking(true);
    viewport()->setMouseTracking(true);
    setAcceptDrops(true);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setDragMode(QGraphicsView::NoDrag);
    setFrameShape(QFrame::NoFrame);
    setFocusPolicy(Qt::StrongFocus);
    setOptimizationFlag(QGraphicsView::DontAdjustForAntialiasing, true);
    setBackgroundBrush(kBackground);
    d_->max_in_flight = tile_threads() * 2;
    const auto moved = [this] {
        d_->fitted = false;
        emit viewChanged();
    };
    connect(horizontalScrollBar(), &QScrollBar::valueChanged, this, moved);
    connect(verticalScrollBar(), &QScrollBar::valueChanged, this, moved);
}

MapCanvas::~MapCanvas() {
    // Stop background work before anything it reports to goes away.
    if (d_->build_cancel) d_->build_cancel->store(true);
    d_->queue.clear();
    d_->tiles.clearAndWait();
    d_->builds.clearAndWait();
}

// ---------------------------------------------------------------------------------------------
// Raster

bool MapCanvas::openRaster(const QString& path, QString* error) {
    std::shared_ptr<RasterSource> source = RasterSource::open(path, error);
    if (!source) return false;
    std::unique_ptr<geo::PlanningFrame> frame;
    try {
        const geo::GeoRaster raster(path.toStdString());
        frame = std::make_unique<geo::PlanningFrame>(
            geo::PlanningFrame::for_raster(raster, std::nullopt));
    } catch (const std::exception& e) {
        QString msg = QString::fromUtf8(e.what()).replace('\n', ' ').trimmed();
        if (!msg.contains(path)) msg = QStringLiteral("%1: %2").arg(path, msg);
        if (error) *error = msg;
        return false;
    }
    closeRaster();
    d_->source = std::move(source);
    d_->frame = std::move(frame);
    d_->path = path;
    d_->since_open.start();
    d_->first_complete_ms = -1.0;

    const QSize s = rasterSize();
    const double m = 4.0 * std::max(s.width(), s.height());
    scene()->setSceneRect(-m, -m, s.width() + 2 * m, s.height() + 2 * m);

    // Overviews: the file's own, else a cached set, else build one in the background.
    if (!d_->source->hasOverviews() && d_->source->levelCount() > 1) {
        const QString cached = mapview::overviewCachePath(path);
        if (QFileInfo::exists(cached) && QFileInfo::exists(cached + QStringLiteral(".ovr"))) {
            d_->source->setReadPath(cached, true);
            d_->overview_path = cached;
        } else {
            // Built once the first frame is complete (the two would share the CPU and the
            // disk), or after a short delay if the canvas is not painted.
            d_->building = true;
            d_->build_started = false;
            const int gen = d_->generation;
            QTimer::singleShot(1500, this, [this, gen] {
                if (d_->generation == gen) startOverviewBuild();
            });
        }
    }
    fitToMap();
    viewport()->update();
    return true;
}

void MapCanvas::startOverviewBuild() {
    if (!d_->source || !d_->building || d_->build_started) return;
    d_->build_started = true;
    const QString path = d_->path;
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    d_->build_cancel = cancel;
    const int gen = d_->generation;
    const int levels = d_->source->levelCount();
    const QString name = QFileInfo(path).fileName();
    auto result = std::make_shared<OverviewBuild>();  // written by the job, read by done
    BackgroundJobs* const jobs = &d_->builds;
    d_->builds.run(
        [this, jobs, cancel, levels, path, name, result] {
            // Pool thread: the canvas (this) is not touched here, only passed to the progress
            // calls, which run on the GUI thread.
            QElapsedTimer t;
            t.start();
            int last_percent = -1;
            const std::function<bool(double)> progress = [&](double f) {
                const int percent = int(f * 100.0);
                if (percent != last_percent && !cancel->load()) {
                    last_percent = percent;
                    jobs->post([this, cancel, percent, name] {
                        if (!cancel->load())
                            emit backgroundProgress(percent,
                                                    tr("Building overviews of %1").arg(name));
                    });
                }
                return !cancel->load();
            };
            result->vrt = buildOverviewCache(path, levels, progress, &result->error);
            result->ms = double(t.nsecsElapsed()) / 1e6;
        },
        [this, cancel, gen, name, result] {
            if (cancel->load() || d_->generation != gen) return;
            d_->building = false;
            if (result->vrt.isEmpty()) {
                qWarning("%s", qPrintable(result->error));
                emit backgroundProgress(100, tr("No overviews for %1").arg(name));
                return;
            }
            qInfo("canvas: overviews of %s ready in %.0f ms (%s)", qPrintable(name), result->ms,
                  qPrintable(result->vrt));
            d_->overview_path = result->vrt;
            d_->source->setReadPath(result->vrt, true);
            emit backgroundProgress(100, tr("Overviews of %1 ready").arg(name));
            viewport()->update();
        });
}

void MapCanvas::closeRaster() {
    // Feature layers and the overlay belong to the raster's builder: they go with it.
    clearFeatures();
    clearTerrain();
    delete d_->overlay;
    d_->overlay = nullptr;
    if (d_->build_cancel) d_->build_cancel->store(true);
    d_->build_cancel.reset();
    d_->building = false;
    d_->overview_path.clear();
    ++d_->generation;
    d_->queue.clear();
    d_->in_flight.clear();
    d_->tiles.clear();  // queued jobs; running ones finish and are dropped by generation
    d_->cache.clear();
    d_->source.reset();
    d_->frame.reset();
    d_->path.clear();
    d_->first_complete_ms = -1.0;
    viewport()->update();
}

bool MapCanvas::hasRaster() const {
    return d_->source != nullptr;
}
QString MapCanvas::rasterPath() const {
    return d_->path;
}
QSize MapCanvas::rasterSize() const {
    return d_->source ? d_->source->size() : QSize();
}

std::optional<QPointF> MapCanvas::sceneToLonLat(QPointF scene_pos) const {
    if (!d_->frame) return std::nullopt;
    const auto p = d_->frame->pixel_to_wgs84(scene_pos.x(), scene_pos.y());
    if (!p) return std::nullopt;
    return QPointF(p->x, p->y);
}

std::optional<QPointF> MapCanvas::lonLatToScene(QPointF lonlat) const {
    if (!d_->frame) return std::nullopt;
    const auto p = d_->frame->wgs84_to_pixel(lonlat.x(), lonlat.y());
    if (!p) return std::nullopt;
    return QPointF(p->x, p->y);
}

// ---------------------------------------------------------------------------------------------
// Feature layers and class overlay

void MapCanvas::setFeatures(const map::MapBuilder& builder) {
    clearFeatures();
    const auto& frame = builder.frame();
    const auto& grid = frame.grid();
    const double px_m =
        std::max(1e-9, std::min(frame.raster_pixel_width_m(), frame.raster_pixel_height_m()));
    // Grid -> scene through the exact transforms; a fitted affine for speed would also do,
    // but thousands of features take only milliseconds this way.
    const auto to_scene = [&](const geo::XY& g, QPointF& out) {
        const geo::XY pl = grid.grid_to_planning(g.x, g.y);
        const auto px = frame.planning_to_pixel(pl.x, pl.y);
        if (!px) return false;
        out = QPointF(px->x, px->y);
        return true;
    };
    const auto to_polygon = [&](const std::vector<geo::XY>& pts) {
        QPolygonF poly;
        poly.reserve(qsizetype(pts.size()));
        QPointF p;
        for (const auto& g : pts)
            if (to_scene(g, p)) poly << p;
        return poly;
    };
    std::array<std::unique_ptr<FeatureLayerItem>, kFeatureClassCount> items;
    for (int i = 0; i < kFeatureClassCount; ++i) {
        const auto cls = static_cast<map::FeatureClass>(i);
        const double width =
            (cls == map::FeatureClass::road) ? 2.5 : (cls == map::FeatureClass::trail ? 2.0 : 1.5);
        items[std::size_t(i)] = std::make_unique<FeatureLayerItem>(classColour(cls), width);
    }
    for (const auto& f : builder.features()) {
        // Ways closed to the vehicle, level-crossing decks (on their ways' lines) and water or
        // rails off the ground are not on its map: not drawn.
        if (f.closed || f.level_crossing || !map::on_ground(f.cls, f.bridge, f.tunnel)) continue;
        FeatureLayerItem& item = *items[std::size_t(f.cls)];
        for (const auto& line : f.lines) item.addLine(to_polygon(line));
        for (const auto& poly : f.polygons) {
            std::vector<QPolygonF> rings;
            rings.reserve(poly.size());
            for (const auto& ring : poly) rings.push_back(to_polygon(ring));
            item.addPolygon(rings);
        }
        const double radius = std::max(0.5, f.width_m / 2.0 / px_m);
        QPointF p;
        for (const auto& pt : f.points)
            if (to_scene(pt, p)) item.addDisk(p, radius);
    }
    for (int i = 0; i < kFeatureClassCount; ++i) {
        auto& item = items[std::size_t(i)];
        if (item->featureCount() == 0) continue;
        item->finish();
        item->setZValue(z::features + 0.1 * i);
        item->setVisible(d_->class_visible[std::size_t(i)]);
        d_->feature_items[std::size_t(i)] = item.get();
        scene()->addItem(item.release());  // the scene owns it
    }
}

void MapCanvas::clearFeatures() {
    for (auto*& item : d_->feature_items) {
        delete item;  // removes it from the scene
        item = nullptr;
    }
}

void MapCanvas::setClassVisible(map::FeatureClass cls, bool visible) {
    const int i = static_cast<int>(cls);
    if (i < 0 || i >= kFeatureClassCount) return;
    d_->class_visible[std::size_t(i)] = visible;
    if (auto* item = d_->feature_items[std::size_t(i)]) item->setVisible(visible);
}

bool MapCanvas::classVisible(map::FeatureClass cls) const {
    const int i = static_cast<int>(cls);
    return i >= 0 && i < kFeatureClassCount && d_->class_visible[std::size_t(i)];
}

QGraphicsItem* MapCanvas::featureLayerItem(map::FeatureClass cls) const {
    const int i = static_cast<int>(cls);
    return (i >= 0 && i < kFeatureClassCount) ? d_->feature_items[std::size_t(i)] : nullptr;
}

QGraphicsItem* MapCanvas::classOverlayItem() const {
    return d_->overlay;
}

void MapCanvas::setClassOverlay(const map::MapBuilder& builder) {
    setClassOverlay(builder, {});
}

void MapCanvas::setClassOverlay(const map::MapBuilder& builder, std::vector<std::uint8_t>&& cells) {
    if (!d_->overlay) {
        auto overlay = std::make_unique<ClassOverlayItem>();
        overlay->setZValue(z::class_overlay);
        overlay->setRepaintRequest([this] {
            if (d_->repaint_scheduled) return;
            d_->repaint_scheduled = true;
            QTimer::singleShot(0, this, [this] {
                d_->repaint_scheduled = false;
                viewport()->update();
            });
        });
        d_->overlay = overlay.get();
        scene()->addItem(overlay.release());
    }
    d_->overlay->setMap(builder, std::move(cells));
    d_->overlay->setOpacity(d_->overlay_opacity);
    d_->overlay->setVisible(d_->overlay_visible);
}

void MapCanvas::updateClassOverlay(const map::MapBuilder& builder, const map::CellWindow& window) {
    if (!d_->overlay) {
        setClassOverlay(builder);
        return;
    }
    d_->overlay->updateWindow(builder, window);
}

void MapCanvas::setClassOverlayVisible(bool visible) {
    d_->overlay_visible = visible;
    if (d_->overlay) d_->overlay->setVisible(visible);
}

bool MapCanvas::classOverlayVisible() const {
    return d_->overlay_visible;
}

void MapCanvas::setClassOverlayOpacity(double opacity) {
    d_->overlay_opacity = std::clamp(opacity, 0.0, 1.0);
    if (d_->overlay) d_->overlay->setOpacity(d_->overlay_opacity);
}

// ---------------------------------------------------------------------------------------------
// Terrain layers

void MapCanvas::setTerrain(std::shared_ptr<const terrain::Terrain> terrain, QImage hillshade) {
    clearTerrain();
    if (!terrain || !d_->frame) return;
    d_->terrain = std::move(terrain);
    auto shade = std::make_unique<TerrainImageItem>(QPainter::CompositionMode_Overlay);
    shade->setZValue(z::hillshade);
    shade->setTransform(
        fitTerrainToScene(*d_->terrain, *d_->frame, hillshade.width(), hillshade.height()));
    shade->setImage(std::move(hillshade));
    shade->setOpacity(d_->hillshade_opacity);
    shade->setVisible(d_->hillshade_visible);
    d_->hillshade = shade.get();
    scene()->addItem(shade.release());
    auto slope = std::make_unique<TerrainImageItem>();
    slope->setZValue(z::slope);
    slope->setTransform(
        fitTerrainToScene(*d_->terrain, *d_->frame, d_->terrain->width(), d_->terrain->height()));
    slope->setOpacity(d_->slope_opacity);
    slope->setVisible(d_->slope_visible);
    d_->slope = slope.get();
    scene()->addItem(slope.release());
    setSlopeLimit(d_->slope_limit_deg);
}

void MapCanvas::clearTerrain() {
    delete d_->hillshade;  // removes it from the scene
    d_->hillshade = nullptr;
    delete d_->slope;
    d_->slope = nullptr;
    d_->terrain.reset();
    d_->slope_marked = 0;
}

bool MapCanvas::hasTerrain() const {
    return d_->terrain != nullptr;
}
const std::shared_ptr<const terrain::Terrain>& MapCanvas::terrain() const {
    return d_->terrain;
}

void MapCanvas::setSlopeLimit(double limit_deg) {
    d_->slope_limit_deg = limit_deg;
    if (!d_->slope || !d_->terrain) return;
    const map::Rgba c = map::cell_colour(map::CellClass::steep);
    d_->slope->setImage(
        slopeImage(*d_->terrain, limit_deg, QColor(c.r, c.g, c.b, 255), &d_->slope_marked));
}

double MapCanvas::slopeLimit() const {
    return d_->slope_limit_deg;
}
int MapCanvas::slopeMarkedPixels() const {
    return d_->slope_marked;
}

void MapCanvas::setHillshadeVisible(bool visible) {
    d_->hillshade_visible = visible;
    if (d_->hillshade) d_->hillshade->setVisible(visible);
}
bool MapCanvas::hillshadeVisible() const {
    return d_->hillshade_visible;
}
void MapCanvas::setHillshadeOpacity(double opacity) {
    d_->hillshade_opacity = std::clamp(opacity, 0.0, 1.0);
    if (d_->hillshade) d_->hillshade->setOpacity(d_->hillshade_opacity);
}
void MapCanvas::setSlopeOverlayVisible(bool visible) {
    d_->slope_visible = visible;
    if (d_->slope) d_->slope->setVisible(visible);
}
bool MapCanvas::slopeOverlayVisible() const {
    return d_->slope_visible;
}
void MapCanvas::setSlopeOverlayOpacity(double opacity) {
    d_->slope_opacity = std::clamp(opacity, 0.0, 1.0);
    if (d_->slope) d_->slope->setOpacity(d_->slope_opacity);
}
QGraphicsItem* MapCanvas::hillshadeItem() const {
    return d_->hillshade;
}
QGraphicsItem* MapCanvas::slopeItem() const {
    return d_->slope;
}

// ---------------------------------------------------------------------------------------------
// Navigation

void MapCanvas::setTool(CanvasTool* tool) {
    if (d_->tool == tool) return;
    if (d_->tool) d_->tool->deactivate(*this);
    d_->tool = tool;
    if (d_->tool) d_->tool->activate(*this);
}

CanvasTool* MapCanvas::tool() const {
    return d_->tool;
}

void MapCanvas::fitToMap() {
    if (!hasRaster()) return;
    const QSize s = rasterSize();
    const QSize v = viewport()->size();
    const double k = std::min(v.width() / double(s.width()), v.height() / double(s.height()));
    if (!(k > 0)) return;
    setTransform(QTransform::fromScale(k, k));
    centerOn(s.width() / 2.0, s.height() / 2.0);
    d_->fitted = true;
    emit viewChanged();
}

void MapCanvas::zoomBy(double factor, QPointF view_anchor) {
    if (!(factor > 0) || !std::isfinite(factor)) return;
    const double cur = view_scale(transform());
    double min_k = 1e-6;
    if (hasRaster()) {
        const QSize s = rasterSize();
        const QSize v = viewport()->size();
        min_k = std::max(min_k, kMinZoomOfFit * std::min(v.width() / double(s.width()),
                                                         v.height() / double(s.height())));
    }
    const double target = std::clamp(cur * factor, std::min(min_k, cur), std::max(kMaxZoom, cur));
    if (target == cur) return;
    const QPointF scene_anchor =
        mapToScene(view_anchor.toPoint()) + (view_anchor - QPointF(view_anchor.toPoint())) / cur;
    setTransform(QTransform::fromScale(target, target));
    // Put scene_anchor back under view_anchor: the viewport centre must show this point.
    const QPointF centre_view = QPointF(viewport()->width(), viewport()->height()) / 2.0;
    centerOn(scene_anchor + (centre_view - view_anchor) / target);
    d_->fitted = false;
    emit viewChanged();
}

void MapCanvas::centreOn(QPointF scene_pos) {
    centerOn(scene_pos);
    d_->fitted = false;
    emit viewChanged();
}

double MapCanvas::metresPerScreenPixel() const {
    if (!d_->frame) return 0.0;
    const double k = view_scale(transform());
    if (!(k > 0)) return 0.0;
    // Ground length of 100 screen pixels across the view centre, exact through the frame.
    const QPointF c = mapToScene(viewport()->rect().center());
    const double half = 50.0 / k;
    const auto a = d_->frame->pixel_to_planning(c.x() - half, c.y());
    const auto b = d_->frame->pixel_to_planning(c.x() + half, c.y());
    if (a && b) {
        const double d = std::hypot(b->x - a->x, b->y - a->y);
        if (d > 0) return d / 100.0;
    }
    return d_->frame->raster_pixel_width_m() / k;
}

double MapCanvas::scaleDenominator() const {
    return metresPerScreenPixel() * 96.0 / 0.0254;
}

double MapCanvas::lastPaintMs() const {
    return d_->last_paint_ms;
}

bool MapCanvas::tilesPending() const {
    if (!d_->source) return false;
    if (!d_->in_flight.empty()) return true;
    if (d_->overlay && d_->overlay->isVisible() && d_->overlay->incomplete()) return true;
    return !d_->last_paint_complete || d_->last_paint_transform != viewportTransform() ||
           d_->last_paint_size != viewport()->size();
}

double MapCanvas::firstCompleteFrameMs() const {
    return d_->first_complete_ms;
}
QString MapCanvas::overviewCachePath() const {
    return d_->overview_path;
}
bool MapCanvas::overviewsBuilding() const {
    return d_->building;
}
void MapCanvas::setTileCacheBytes(std::size_t bytes) {
    d_->cache.setMaxBytes(bytes);
}

QColor MapCanvas::classColour(map::FeatureClass cls) {
    const auto from = [](map::CellClass c) {
        const map::Rgba rgba = map::cell_colour(c);
        return QColor(rgba.r, rgba.g, rgba.b);
    };
    switch (cls) {
        case map::FeatureClass::trail:
            return from(map::CellClass::trail);
        case map::FeatureClass::road:
            return from(map::CellClass::road);
        case map::FeatureClass::obstacle:
            return from(map::CellClass::obstacle);
        case map::FeatureClass::water:
            return from(map::CellClass::water);
        case map::FeatureClass::tree:
            return from(map::CellClass::tree);
        case map::FeatureClass::restricted:
            return from(map::CellClass::restricted);
        case map::FeatureClass::passable:
            return QColor(40, 200, 200);
        case map::FeatureClass::ground:
            return from(map::CellClass::grass);
        case map::FeatureClass::rail_motorway:
            return from(map::CellClass::barrier);  // railways and motorways: purple lines
    }
    return QColor(0, 0, 0);
}

// ---------------------------------------------------------------------------------------------
// Painting

void MapCanvas::drawBackground(QPainter* painter, const QRectF& rect) {
    painter->fillRect(rect, kBackground);
    if (!d_->source) return;
    const RasterSource& src = *d_->source;
    const QTransform wt = painter->worldTransform();
    const double k = view_scale(wt);
    if (!(k > 0)) return;
    const int levels = src.levelCount();
    // Device pixels per raster pixel decide the level (HiDPI screens get finer tiles).
    const double kd = k * std::max(1.0, painter->device()->devicePixelRatioF());
    const int level = std::clamp(int(std::floor(std::log2(1.0 / kd) + 1e-9)), 0, levels - 1);
    const QRectF raster_rect(QPointF(0, 0), QSizeF(src.size()));
    const QRectF visible = rect.intersected(raster_rect);

    std::vector<TileKey> missing;
    if (!visible.isEmpty()) {
        const int span = kTileSize << level;
        const int tx0 = std::max(0, int(std::floor(visible.left() / span)));
        const int ty0 = std::max(0, int(std::floor(visible.top() / span)));
        const int tx1 = std::min(src.tilesX(level) - 1, int(std::floor(visible.right() / span)));
        const int ty1 = std::min(src.tilesY(level) - 1, int(std::floor(visible.bottom() / span)));
        painter->save();
        painter->resetTransform();
        // Downscaled tiles (zoomed out between two levels) are filtered; magnified pixels stay
        // sharp.
        painter->setRenderHint(QPainter::SmoothPixmapTransform, kd * double(1 << level) < 0.999);
        for (int ty = ty0; ty <= ty1; ++ty) {
            for (int tx = tx0; tx <= tx1; ++tx) {
                const TileKey key{level, tx, ty};
                const QRect tile_rect = src.tileRect(key);
                const QRect target = snapped(wt, tile_rect);
                if (const QImage* img = d_->cache.find(key)) {
                    painter->drawImage(target, *img);
                    continue;
                }
                missing.push_back(key);
                // Stand-in: the best coarser tile already decoded, else a neutral colour.
                bool drawn = false;
                for (int l = level + 1; l < levels && !drawn; ++l) {
                    const TileKey pk{l, tx >> (l - level), ty >> (l - level)};
                    const QImage* parent = d_->cache.peek(pk);
                    if (!parent) continue;
                    const QRect pr = src.tileRect(pk);
                    const double s = 1.0 / double(1 << l);
                    const QRectF source((tile_rect.x() - pr.x()) * s, (tile_rect.y() - pr.y()) * s,
                                        tile_rect.width() * s, tile_rect.height() * s);
                    painter->drawImage(QRectF(target), *parent, source);
                    drawn = true;
                }
                if (!drawn && level > 0) {
                    // Finer tiles from before a zoom-out, if all four are there.
                    std::array<const QImage*, 4> kids{};
                    bool all = true;
                    for (int i = 0; i < 4 && all; ++i) {
                        const TileKey ck{level - 1, 2 * tx + (i & 1), 2 * ty + (i >> 1)};
                        if (ck.tx >= src.tilesX(level - 1) || ck.ty >= src.tilesY(level - 1))
                            continue;
                        kids[std::size_t(i)] = d_->cache.peek(ck);
                        all = kids[std::size_t(i)] != nullptr;
                    }
                    if (all) {
                        for (int i = 0; i < 4; ++i) {
                            if (!kids[std::size_t(i)]) continue;
                            const TileKey ck{level - 1, 2 * tx + (i & 1), 2 * ty + (i >> 1)};
                            painter->drawImage(snapped(wt, src.tileRect(ck)),
                                               *kids[std::size_t(i)]);
                        }
                        drawn = true;
                    }
                }
                if (!drawn) painter->fillRect(target, kLoading);
            }
        }
        painter->restore();
    }

    // Decode the missing tiles nearest the view centre first.
    const QPointF centre = mapToScene(viewport()->rect().center());
    std::sort(missing.begin(), missing.end(), [&](const TileKey& a, const TileKey& b) {
        const QPointF ca = QRectF(src.tileRect(a)).center() - centre;
        const QPointF cb = QRectF(src.tileRect(b)).center() - centre;
        return QPointF::dotProduct(ca, ca) < QPointF::dotProduct(cb, cb);
    });
    d_->queue = std::move(missing);
    const bool complete = d_->queue.empty();
    d_->last_paint_complete = complete;
    d_->last_paint_transform = viewportTransform();
    d_->last_paint_size = viewport()->size();
    if (complete && d_->first_complete_ms < 0 && d_->in_flight.empty())
        d_->first_complete_ms = double(d_->since_open.nsecsElapsed()) / 1e6;
    if (complete && d_->in_flight.empty() && d_->building && !d_->build_started)
        QTimer::singleShot(0, this, [this] { startOverviewBuild(); });
    launchTileJobs();
}

void MapCanvas::launchTileJobs() {
    if (!d_->source) return;
    const std::shared_ptr<RasterSource> source = d_->source;
    const int gen = d_->generation;
    std::size_t next = 0;
    bool defer_checked = false;
    bool defer_huge = false;
    while (int(d_->in_flight.size()) < d_->max_in_flight && next < d_->queue.size()) {
        const TileKey key = d_->queue[next++];
        if (d_->in_flight.count(key) || d_->cache.contains(key)) continue;
        // Without overviews a coarse tile decimates a huge window of the full-resolution
        // raster; while the overviews are being built, such tiles wait for them.
        if (d_->building && key.level > 0 && !defer_checked) {
            defer_huge = !source->hasOverviews();
            defer_checked = true;
        }
        if (defer_huge) {
            const QRect r = source->tileRect(key);
            if (double(r.width()) * double(r.height()) > kMaxDecimatedWindow) {
                if (!d_->build_started)
                    QTimer::singleShot(0, this, [this] { startOverviewBuild(); });
                continue;
            }
        }
        d_->in_flight.insert(key);
        // The job writes the image, its done call (GUI thread) reads it: BackgroundJobs
        // orders the two.
        auto image = std::make_shared<QImage>();
        d_->tiles.run([source, key, image] { *image = source->readTile(key); },
                      [this, gen, key, image] { tileLoaded(gen, key, std::move(*image)); });
    }
    d_->queue.erase(d_->queue.begin(), d_->queue.begin() + std::ptrdiff_t(next));
}

void MapCanvas::tileLoaded(int generation, const TileKey& key, QImage image) {
    if (generation != d_->generation) return;
    d_->in_flight.erase(key);
    if (image.isNull()) {
        // Unreadable tile (corrupt block): cache a neutral one so it is not retried forever.
        const QRect r = d_->source->tileRect(key);
        const int f = 1 << key.level;
        image = QImage(std::max(1, r.width() / f), std::max(1, r.height() / f),
                       QImage::Format_ARGB32_Premultiplied);
        image.fill(kLoading);
    }
    d_->cache.insert(key, std::move(image));
    launchTileJobs();
    viewport()->update();
}

void MapCanvas::drawForeground(QPainter* painter, const QRectF& /*rect*/) {
    if (!d_->source) return;
    painter->save();
    painter->resetTransform();
    drawScaleBar(*painter, viewport()->rect(), metresPerScreenPixel());
    painter->restore();
}

void MapCanvas::paintEvent(QPaintEvent* event) {
    QElapsedTimer timer;
    timer.start();
    QGraphicsView::paintEvent(event);
    d_->last_paint_ms = double(timer.nsecsElapsed()) / 1e6;
}

// ---------------------------------------------------------------------------------------------
// Events

void MapCanvas::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0) {
        event->ignore();
        return;
    }
    zoomBy(std::pow(1.25, steps), event->position());
    event->accept();
}

void MapCanvas::mousePressEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    if (d_->tool && d_->tool->mousePress(*this, event, sp)) return;
    if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
        d_->panning = true;
        d_->pan_last = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void MapCanvas::mouseMoveEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    emit cursorMoved(sp);
    if (d_->tool && d_->tool->mouseMove(*this, event, sp)) return;
    if (d_->panning) {
        const QPoint p = event->position().toPoint();
        const QPoint delta = p - d_->pan_last;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        d_->pan_last = p;
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    if (d_->tool && d_->tool->mouseRelease(*this, event, sp)) return;
    if (d_->panning && (event->buttons() & (Qt::LeftButton | Qt::MiddleButton)) == 0) {
        d_->panning = false;
        viewport()->unsetCursor();
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void MapCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    if (d_->tool && d_->tool->mouseDoubleClick(*this, event, sp)) return;
    if (event->button() == Qt::LeftButton) {
        zoomBy(2.0, event->position());
        event->accept();
        return;
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void MapCanvas::keyPressEvent(QKeyEvent* event) {
    if (d_->tool && d_->tool->keyPress(*this, event)) return;
    const QPointF centre = QPointF(viewport()->width(), viewport()->height()) / 2.0;
    const int step = std::max(16, std::min(viewport()->width(), viewport()->height()) / 8);
    const auto pan = [&](int dx, int dy) {
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() + dx);
        verticalScrollBar()->setValue(verticalScrollBar()->value() + dy);
    };
    switch (event->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomBy(1.25, centre);
            break;
        case Qt::Key_Minus:
            zoomBy(1 / 1.25, centre);
            break;
        case Qt::Key_Left:
            pan(-step, 0);
            break;
        case Qt::Key_Right:
            pan(step, 0);
            break;
        case Qt::Key_Up:
            pan(0, -step);
            break;
        case Qt::Key_Down:
            pan(0, step);
            break;
        case Qt::Key_Home:
            fitToMap();
            break;
        default:
            QGraphicsView::keyPressEvent(event);
            return;
    }
    event->accept();
}

void MapCanvas::resizeEvent(QResizeEvent* event) {
    const bool refit = d_->fitted;
    QGraphicsView::resizeEvent(event);
    if (refit) fitToMap();
}

void MapCanvas::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
    else
        event->ignore();
}

void MapCanvas::dragMoveEvent(QDragMoveEvent* event) {
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
    else
        event->ignore();
}

void MapCanvas::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    if (paths.isEmpty()) {
        event->ignore();
        return;
    }
    event->acceptProposedAction();
    emit filesDropped(paths);
}

}  // namespace offroad::mapview
