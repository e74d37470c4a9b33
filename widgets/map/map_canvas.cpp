// MapCanvas implementation (first, minimal version: synchronous decimated reads).

#include "map/map_canvas.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QImage>
#include <QKeyEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QUrl>
#include <QWheelEvent>

#include <gdal_priv.h>

#include "map/canvas_tool.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"

namespace offroad::mapview {

namespace {
constexpr int kFeatureClassCount = map::kFeatureClassCount;
}  // namespace

struct MapCanvas::Impl {
    std::unique_ptr<geo::GeoRaster> raster;
    std::unique_ptr<geo::PlanningFrame> frame;
    QString path;
    CanvasTool* tool = nullptr;
    std::array<QGraphicsPathItem*, kFeatureClassCount> feature_items{};
    std::array<bool, kFeatureClassCount> class_visible{true, true, true, true, true, true, true};
    bool overlay_visible = true;
    double overlay_opacity = 0.5;
    double last_paint_ms = 0.0;
    bool panning = false;
    QPoint pan_last;
};

MapCanvas::MapCanvas(QWidget* parent) : QGraphicsView(parent), d_(std::make_unique<Impl>()) {
    setScene(new QGraphicsScene(this));
    setMouseTracking(true);
    setAcceptDrops(true);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setDragMode(QGraphicsView::NoDrag);
    setBackgroundBrush(QColor(200, 200, 200));
}

MapCanvas::~MapCanvas() = default;

bool MapCanvas::openRaster(const QString& path, QString* error) {
    try {
        auto raster = std::make_unique<geo::GeoRaster>(path.toStdString());
        auto frame = std::make_unique<geo::PlanningFrame>(
            geo::PlanningFrame::for_raster(*raster, std::nullopt));
        d_->raster = std::move(raster);
        d_->frame = std::move(frame);
        d_->path = path;
    } catch (const std::exception& e) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, QString::fromUtf8(e.what()));
        return false;
    }
    const QSize s = rasterSize();
    // Generous margins so the user can pan the map's edge to the centre.
    const double m = 3.0 * std::max(s.width(), s.height());
    scene()->setSceneRect(-m, -m, s.width() + 2 * m, s.height() + 2 * m);
    fitToMap();
    viewport()->update();
    return true;
}

void MapCanvas::closeRaster() {
    clearFeatures();
    d_->raster.reset();
    d_->frame.reset();
    d_->path.clear();
    viewport()->update();
}

bool MapCanvas::hasRaster() const { return d_->raster != nullptr; }
QString MapCanvas::rasterPath() const { return d_->path; }
QSize MapCanvas::rasterSize() const {
    return d_->raster ? QSize(d_->raster->width(), d_->raster->height()) : QSize();
}

std::optional<QPointF> MapCanvas::sceneToLonLat(QPointF scene) const {
    if (!d_->frame) return std::nullopt;
    const auto p = d_->frame->pixel_to_wgs84(scene.x(), scene.y());
    if (!p) return std::nullopt;
    return QPointF(p->x, p->y);
}

std::optional<QPointF> MapCanvas::lonLatToScene(QPointF lonlat) const {
    if (!d_->frame) return std::nullopt;
    const auto p = d_->frame->wgs84_to_pixel(lonlat.x(), lonlat.y());
    if (!p) return std::nullopt;
    return QPointF(p->x, p->y);
}

void MapCanvas::setFeatures(const map::MapBuilder& builder) {
    clearFeatures();
    std::array<QPainterPath, kFeatureClassCount> paths;
    const auto& frame = builder.frame();
    const auto to_scene = [&](const geo::XY& g) -> std::optional<QPointF> {
        const geo::XY pl = frame.grid().grid_to_planning(g.x, g.y);
        const auto px = frame.planning_to_pixel(pl.x, pl.y);
        if (!px) return std::nullopt;
        return QPointF(px->x, px->y);
    };
    for (const auto& f : builder.features()) {
        auto& path = paths[static_cast<int>(f.cls)];
        for (const auto& line : f.lines) {
            bool first = true;
            for (const auto& p : line) {
                const auto s = to_scene(p);
                if (!s) continue;
                if (first) path.moveTo(*s); else path.lineTo(*s);
                first = false;
            }
        }
        for (const auto& poly : f.polygons) {
            for (const auto& ring : poly) {
                bool first = true;
                for (const auto& p : ring) {
                    const auto s = to_scene(p);
                    if (!s) continue;
                    if (first) path.moveTo(*s); else path.lineTo(*s);
                    first = false;
                }
                if (!first) path.closeSubpath();
            }
        }
        for (const auto& p : f.points) {
            const auto s = to_scene(p);
            if (s) path.addEllipse(*s, 1.5, 1.5);
        }
    }
    for (int i = 0; i < kFeatureClassCount; ++i) {
        if (paths[i].isEmpty()) continue;
        const auto cls = static_cast<map::FeatureClass>(i);
        QPen pen(classColour(cls), 2.0);
        pen.setCosmetic(true);
        auto* item = scene()->addPath(paths[i], pen);
        item->setZValue(z::features);
        item->setVisible(d_->class_visible[i]);
        d_->feature_items[i] = item;
    }
}

void MapCanvas::clearFeatures() {
    for (auto*& item : d_->feature_items) {
        delete item;
        item = nullptr;
    }
}

void MapCanvas::setClassVisible(map::FeatureClass cls, bool visible) {
    const int i = static_cast<int>(cls);
    if (i < 0 || i >= kFeatureClassCount) return;
    d_->class_visible[i] = visible;
    if (d_->feature_items[i]) d_->feature_items[i]->setVisible(visible);
}

bool MapCanvas::classVisible(map::FeatureClass cls) const {
    const int i = static_cast<int>(cls);
    return i >= 0 && i < kFeatureClassCount && d_->class_visible[i];
}

void MapCanvas::setClassOverlay(const map::MapBuilder& /*builder*/) {}
void MapCanvas::updateClassOverlay(const map::MapBuilder& /*builder*/,
                                   const map::CellWindow& /*window*/) {}
void MapCanvas::setClassOverlayVisible(bool visible) { d_->overlay_visible = visible; }
bool MapCanvas::classOverlayVisible() const { return d_->overlay_visible; }
void MapCanvas::setClassOverlayOpacity(double opacity) {
    d_->overlay_opacity = std::clamp(opacity, 0.0, 1.0);
}

void MapCanvas::setTool(CanvasTool* tool) {
    if (d_->tool == tool) return;
    if (d_->tool) d_->tool->deactivate(*this);
    d_->tool = tool;
    if (d_->tool) d_->tool->activate(*this);
}
CanvasTool* MapCanvas::tool() const { return d_->tool; }

void MapCanvas::fitToMap() {
    if (!hasRaster()) return;
    const QSize s = rasterSize();
    resetTransform();
    const double k = std::min(viewport()->width() / double(s.width()),
                              viewport()->height() / double(s.height()));
    if (k > 0) scale(k, k);
    centerOn(s.width() / 2.0, s.height() / 2.0);
    emit viewChanged();
}

void MapCanvas::zoomBy(double factor, QPointF view_anchor) {
    if (!(factor > 0)) return;
    const double cur = transform().m11();
    const double target = std::clamp(cur * factor, 1e-4, 64.0);
    factor = target / cur;
    const QPointF scene_anchor = mapToScene(view_anchor.toPoint());
    scale(factor, factor);
    const QPointF centre_offset = QPointF(viewport()->rect().center()) - view_anchor;
    centerOn(scene_anchor + centre_offset / target);
    emit viewChanged();
}

void MapCanvas::centreOn(QPointF scene_pos) {
    centerOn(scene_pos);
    emit viewChanged();
}

double MapCanvas::metresPerScreenPixel() const {
    if (!d_->frame) return 0.0;
    const double k = transform().m11();
    if (!(k > 0)) return 0.0;
    return d_->frame->raster_pixel_width_m() / k;
}

double MapCanvas::scaleDenominator() const {
    return metresPerScreenPixel() * 96.0 / 0.0254;
}

double MapCanvas::lastPaintMs() const { return d_->last_paint_ms; }
bool MapCanvas::tilesPending() const { return false; }

QColor MapCanvas::classColour(map::FeatureClass cls) {
    switch (cls) {
        case map::FeatureClass::trail: return {230, 150, 40};
        case map::FeatureClass::road: return {160, 160, 160};
        case map::FeatureClass::obstacle: return {220, 30, 30};
        case map::FeatureClass::water: return {30, 90, 230};
        case map::FeatureClass::tree: return {20, 130, 40};
        case map::FeatureClass::restricted: return {170, 40, 200};
        case map::FeatureClass::passable: return {40, 200, 200};
    }
    return {0, 0, 0};
}

void MapCanvas::drawBackground(QPainter* painter, const QRectF& rect) {
    painter->fillRect(rect, backgroundBrush());
    if (!d_->raster) return;
    const QRectF raster_rect(0, 0, d_->raster->width(), d_->raster->height());
    const QRectF src = rect.intersected(raster_rect).toAlignedRect().intersected(raster_rect.toRect());
    if (src.isEmpty()) return;
    const double k = std::max(transform().m11(), 1e-6);
    const int out_w = std::clamp(int(std::ceil(src.width() * std::min(k, 1.0))), 1, 4096);
    const int out_h = std::clamp(int(std::ceil(src.height() * std::min(k, 1.0))), 1, 4096);
    QImage img(out_w, out_h, QImage::Format_RGBA8888);
    img.fill(Qt::transparent);
    GDALDataset* ds = d_->raster->dataset();
    const int bands = ds->GetRasterCount();
    std::array<int, 4> band_map{1, 1, 1, 1};
    int nb = 3;
    if (bands >= 3) {
        band_map = {1, 2, 3, bands >= 4 ? 4 : 1};
        nb = bands >= 4 ? 4 : 3;
    }
    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    extra.eResampleAlg = GRIORA_NearestNeighbour;
    const CPLErr err = ds->RasterIO(GF_Read, int(src.x()), int(src.y()), int(src.width()),
                                    int(src.height()), img.bits(), out_w, out_h, GDT_Byte, nb,
                                    band_map.data(), 4, img.bytesPerLine(), 1, &extra);
    if (err != CE_None) return;
    if (nb == 3) {
        for (int y = 0; y < out_h; ++y) {
            uchar* row = img.scanLine(y);
            for (int x = 0; x < out_w; ++x) row[4 * x + 3] = 255;
        }
    }
    painter->drawImage(src, img);
}

void MapCanvas::drawForeground(QPainter* /*painter*/, const QRectF& /*rect*/) {}

void MapCanvas::paintEvent(QPaintEvent* event) {
    QElapsedTimer timer;
    timer.start();
    QGraphicsView::paintEvent(event);
    d_->last_paint_ms = timer.nsecsElapsed() / 1e6;
}

void MapCanvas::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0) return;
    zoomBy(std::pow(1.25, steps), event->position());
    event->accept();
}

void MapCanvas::mousePressEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    if (d_->tool && d_->tool->mousePress(*this, event, sp)) return;
    if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
        d_->panning = true;
        d_->pan_last = event->position().toPoint();
        setCursor(Qt::ClosedHandCursor);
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
        emit viewChanged();
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    if (d_->tool && d_->tool->mouseRelease(*this, event, sp)) return;
    if (d_->panning) {
        d_->panning = false;
        unsetCursor();
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void MapCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
    const QPointF sp = mapToScene(event->position().toPoint());
    if (d_->tool && d_->tool->mouseDoubleClick(*this, event, sp)) return;
    QGraphicsView::mouseDoubleClickEvent(event);
}

void MapCanvas::keyPressEvent(QKeyEvent* event) {
    if (d_->tool && d_->tool->keyPress(*this, event)) return;
    const QPointF centre = viewport()->rect().center();
    const int step = 64;
    switch (event->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal: zoomBy(1.25, centre); return;
        case Qt::Key_Minus: zoomBy(1 / 1.25, centre); return;
        case Qt::Key_Left: centreOn(mapToScene(viewport()->rect().center() - QPoint(step, 0))); return;
        case Qt::Key_Right: centreOn(mapToScene(viewport()->rect().center() + QPoint(step, 0))); return;
        case Qt::Key_Up: centreOn(mapToScene(viewport()->rect().center() - QPoint(0, step))); return;
        case Qt::Key_Down: centreOn(mapToScene(viewport()->rect().center() + QPoint(0, step))); return;
        default: break;
    }
    QGraphicsView::keyPressEvent(event);
}

void MapCanvas::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MapCanvas::dragMoveEvent(QDragMoveEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MapCanvas::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    if (!paths.isEmpty()) {
        event->acceptProposedAction();
        emit filesDropped(paths);
    }
}

}  // namespace offroad::mapview
