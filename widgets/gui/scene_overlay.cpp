#include "gui/scene_overlay.hpp"

#include <QBrush>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QPainterPath>
#include <QPen>

#include "gui/scene_geo.hpp"
#include "map/map_canvas.hpp"

namespace offroad::gui {

namespace z = mapview::z;

namespace {

QPainterPath ringPath(const QPolygonF& ring) {
    QPainterPath path;
    path.addPolygon(ring);
    path.closeSubpath();
    path.setFillRule(Qt::WindingFill);
    return path;
}

/// An arrow pointing along +x with its tail at the origin (screen pixels), or a disc without a
/// bearing.
QPainterPath poseShape(bool with_bearing) {
    QPainterPath p;
    if (!with_bearing) {
        p.addEllipse(QPointF(0, 0), 7, 7);
        return p;
    }
    p.addEllipse(QPointF(0, 0), 5, 5);
    QPolygonF arrow;
    arrow << QPointF(0, -2.5) << QPointF(22, -2.5) << QPointF(22, -8) << QPointF(34, 0)
          << QPointF(22, 8) << QPointF(22, 2.5) << QPointF(0, 2.5);
    p.addPolygon(arrow);
    p.closeSubpath();
    p.setFillRule(Qt::WindingFill);
    return p;
}

QGraphicsRectItem* handle(QGraphicsScene* scene, QPointF at, bool mid, bool selected) {
    const double r = mid ? 3.5 : 5.0;
    auto* h = scene->addRect(QRectF(-r, -r, 2 * r, 2 * r), QPen(Qt::black, 1),
                             QBrush(selected ? QColor(255, 220, 0)
                                    : mid    ? QColor(200, 200, 200)
                                             : Qt::white));
    h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    h->setPos(at);
    h->setZValue(z::handles);
    return h;
}

}  // namespace

SceneOverlay::SceneOverlay(mapview::MapCanvas& canvas, Session& session, QObject* parent)
    : QObject(parent), canvas_(canvas), session_(session) {
    connect(&session_, &Session::areasChanged, this, &SceneOverlay::rebuildAreas);
    connect(&session_, &Session::posesChanged, this, &SceneOverlay::rebuildPoses);
    connect(&session_, &Session::planFinished, this, &SceneOverlay::rebuildRoute);
    // A route planned before the latest edits is drawn faded until it is re-planned.
    const auto fade = [this] {
        const double o = session_.resultStale() ? 0.35 : 1.0;
        for (auto* item : route_items_)
            if (item) item->setOpacity(o);
        if (casing_) casing_->setOpacity(o);
    };
    connect(&session_, &Session::areasChanged, this, fade);
    connect(&session_, &Session::posesChanged, this, fade);
    connect(&session_, &Session::mapLoaded, this, [this] {
        rebuildAreas();
        rebuildPoses();
        rebuildRoute();
    });
}

SceneOverlay::~SceneOverlay() = default;

QGraphicsScene* SceneOverlay::scene() const {
    return canvas_.scene();
}

QColor SceneOverlay::segmentColour(route::SegmentKind kind) {
    switch (kind) {
        case route::SegmentKind::trail:
            return {255, 235, 0};  // yellow (trail features are orange)
        case route::SegmentKind::offroad:
            return {0, 120, 255};  // blue
        case route::SegmentKind::hybrid_astar:
            return {230, 0, 200};  // magenta
        case route::SegmentKind::smoothed:
            return {0, 200, 60};  // green
    }
    return Qt::black;
}

QColor SceneOverlay::areaColour(map::FeatureClass kind) {
    // The legend's colours (purple keep-out, cyan passable): red read as a building.
    return mapview::MapCanvas::classColour(kind == map::FeatureClass::passable
                                               ? map::FeatureClass::passable
                                               : map::FeatureClass::restricted);
}

QColor SceneOverlay::poseColour(PoseRole role) {
    return role == PoseRole::start ? QColor(0, 170, 0) : QColor(200, 0, 0);
}

std::optional<AreaId> SceneOverlay::areaAt(QPointF s) const {
    std::optional<AreaId> hit;
    for (const auto& [id, ring] : scene_rings_)  // later ids are drawn on top
        if (ringPath(ring).contains(s)) hit = id;
    return hit;
}

void SceneOverlay::select(std::optional<AreaId> id, std::optional<int> vertex) {
    selected_ = id;
    selected_vertex_ = id ? vertex : std::nullopt;
    for (auto& [aid, item] : area_items_) {
        QPen pen = item->pen();
        pen.setWidthF(selected_ && *selected_ == aid ? 3.0 : 1.5);
        item->setPen(pen);
    }
    rebuildHandles();
}

void SceneOverlay::updateAreaItem(AreaId id, const QPolygonF& ring) {
    auto it = area_items_.find(id);
    if (it != area_items_.end()) it->second->setPath(ringPath(ring));
}

void SceneOverlay::setAreaPreview(AreaId id, const QPolygonF& ring) {
    scene_rings_[id] = ring;
    updateAreaItem(id, ring);
    rebuildHandles();
}

void SceneOverlay::clearAreaPreview() {
    rebuildAreas();
}

void SceneOverlay::rebuildAreas() {
    for (auto& [id, item] : area_items_) delete item;
    area_items_.clear();
    scene_rings_.clear();
    const auto* frame = session_.frame();
    if (frame) {
        for (const auto& [id, area] : session_.areas()) {
            const QPolygonF ring = toScene(*frame, area.ring_m);
            scene_rings_[id] = ring;
            const QColor c = areaColour(area.kind);
            QPen pen(c, selected_ && *selected_ == id ? 3.0 : 1.5);
            pen.setCosmetic(true);
            QColor fill = c;
            fill.setAlpha(70);
            auto* item = scene()->addPath(
                ringPath(ring), pen,
                QBrush(fill, area.kind == map::FeatureClass::passable ? Qt::BDiagPattern
                                                                      : Qt::SolidPattern));
            item->setZValue(z::user_areas);
            item->setData(0, id);
            area_items_[id] = item;
        }
    }
    if (selected_ && !scene_rings_.count(*selected_)) selected_.reset();
    if (selected_ && selected_vertex_ && *selected_vertex_ >= scene_rings_[*selected_].size())
        selected_vertex_.reset();
    rebuildHandles();
}

void SceneOverlay::rebuildHandles() {
    for (auto* h : handles_) delete h;
    handles_.clear();
    if (!selected_) return;
    auto it = scene_rings_.find(*selected_);
    if (it == scene_rings_.end()) return;
    const QPolygonF& ring = it->second;
    const int n = static_cast<int>(ring.size());
    for (int i = 0; i < n; ++i) {
        handles_.push_back(handle(scene(), (ring[i] + ring[(i + 1) % n]) / 2.0, true, false));
        handles_.push_back(
            handle(scene(), ring[i], false, selected_vertex_ && *selected_vertex_ == i));
    }
}

void SceneOverlay::setDrawing(const QPolygonF& vertices, std::optional<QPointF> cursor,
                              map::FeatureClass kind) {
    if (!drawing_) {
        drawing_ = scene()->addPath(QPainterPath());
        drawing_->setZValue(z::handles - 1);
    }
    QPen pen(areaColour(kind), 2.0, Qt::DashLine);
    pen.setCosmetic(true);
    drawing_->setPen(pen);
    QPainterPath path;
    if (!vertices.isEmpty()) {
        path.moveTo(vertices.front());
        for (int i = 1; i < vertices.size(); ++i) path.lineTo(vertices[i]);
        if (cursor) path.lineTo(*cursor);
        if (vertices.size() >= 2) path.lineTo(vertices.front());
        for (const QPointF& v : vertices) path.addEllipse(v, 0.5, 0.5);
    }
    drawing_->setPath(path);
}

void SceneOverlay::clearDrawing() {
    delete drawing_;
    drawing_ = nullptr;
}

void SceneOverlay::setPosePreview(PoseRole role, QPointF at, std::optional<double> bearing_deg) {
    pose_preview_ = role;
    QGraphicsPathItem*& item = role == PoseRole::start ? start_item_ : goal_item_;
    const auto* frame = session_.frame();
    if (!frame) return;
    if (!item) {
        item = scene()->addPath(QPainterPath());
        item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        item->setZValue(z::poses);
    }
    const QColor c = poseColour(role);
    item->setPen(QPen(Qt::white, 1.5));
    item->setBrush(c);
    const std::optional<double> angle =
        bearing_deg ? sceneAngleOfBearing(*frame, at, *bearing_deg) : std::nullopt;
    item->setPath(poseShape(angle.has_value()));
    item->setPos(at);
    item->setRotation(angle.value_or(0.0));
    item->setToolTip(role == PoseRole::start ? tr("Start") : tr("Goal"));
    item->setVisible(true);
}

void SceneOverlay::clearPosePreview() {
    pose_preview_.reset();
    rebuildPoses();
}

void SceneOverlay::rebuildPoses() {
    const auto* frame = session_.frame();
    for (const PoseRole role : {PoseRole::start, PoseRole::goal}) {
        if (pose_preview_ && *pose_preview_ == role) continue;
        QGraphicsPathItem*& item = role == PoseRole::start ? start_item_ : goal_item_;
        const auto& pose = session_.pose(role);
        const auto at = pose && frame ? toScene(*frame, pose->position_m) : std::nullopt;
        if (!at) {
            if (item) item->setVisible(false);
            continue;
        }
        setPosePreview(role, *at, pose->bearing_deg);
        pose_preview_.reset();
    }
}

void SceneOverlay::rebuildRoute() {
    for (auto*& item : route_items_) {
        delete item;
        item = nullptr;
    }
    delete casing_;
    casing_ = nullptr;
    const auto* frame = session_.frame();
    const auto& outcome = session_.lastOutcome();
    if (!frame || !outcome || !outcome->result.ok()) return;
    QPainterPath paths[route::kSegmentKindCount];
    for (const auto& seg : outcome->result.route.segments) {
        QPainterPath& path = paths[static_cast<int>(seg.kind)];
        bool first = true;
        for (const auto& p : seg.points_m) {
            const auto s = toScene(*frame, p);
            if (!s) continue;
            if (first)
                path.moveTo(*s);
            else
                path.lineTo(*s);
            first = false;
        }
    }
    QPainterPath all;
    for (const auto& p : paths) all.addPath(p);
    QPen casing(QColor(20, 20, 20, 200), 7.0);
    casing.setCosmetic(true);
    casing.setCapStyle(Qt::RoundCap);
    casing.setJoinStyle(Qt::RoundJoin);
    casing_ = scene()->addPath(all, casing);  // dark outline: the route stands out on any map
    casing_->setZValue(z::route - 0.05);
    for (int k = 0; k < route::kSegmentKindCount; ++k) {
        if (paths[k].isEmpty()) continue;
        QPen pen(segmentColour(static_cast<route::SegmentKind>(k)), 4.0);
        pen.setCosmetic(true);
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        auto* item = scene()->addPath(paths[k], pen);
        item->setZValue(z::route + k * 0.1);
        route_items_[k] = item;
    }
}

const QGraphicsItem* SceneOverlay::profileMarker() const {
    return profile_marker_;
}

void SceneOverlay::setProfileMarker(std::optional<geo::XY> position_m) {
    const auto* frame = session_.frame();
    const auto at = frame && position_m ? toScene(*frame, *position_m) : std::nullopt;
    if (!at) {
        if (profile_marker_) profile_marker_->hide();
        return;
    }
    if (!profile_marker_) {
        QPainterPath p;
        p.addEllipse(QPointF(0, 0), 7, 7);
        p.addEllipse(QPointF(0, 0), 2, 2);
        p.setFillRule(Qt::OddEvenFill);
        profile_marker_ = scene()->addPath(p, QPen(QColor(30, 30, 120), 2), QBrush(Qt::white));
        profile_marker_->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        profile_marker_->setZValue(z::profile_marker);
        profile_marker_->setToolTip(tr("Point of the elevation profile under the mouse"));
    }
    profile_marker_->setPos(*at);
    profile_marker_->show();
}

void SceneOverlay::clearAll() {
    if (profile_marker_) profile_marker_->hide();
    for (auto& [id, item] : area_items_) delete item;
    area_items_.clear();
    scene_rings_.clear();
    for (auto* h : handles_) delete h;
    handles_.clear();
    clearDrawing();
    for (auto*& item : route_items_) {
        delete item;
        item = nullptr;
    }
    delete casing_;
    casing_ = nullptr;
    delete start_item_;
    start_item_ = nullptr;
    delete goal_item_;
    goal_item_ = nullptr;
}

const QGraphicsPathItem* SceneOverlay::routeItem(route::SegmentKind kind) const {
    return route_items_[static_cast<int>(kind)];
}

const QGraphicsItem* SceneOverlay::poseItem(PoseRole role) const {
    const auto* item = role == PoseRole::start ? start_item_ : goal_item_;
    return item && item->isVisible() ? item : nullptr;
}

}  // namespace offroad::gui
