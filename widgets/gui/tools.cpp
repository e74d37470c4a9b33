#include "gui/tools.hpp"

#include <cmath>

#include <QCoreApplication>
#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>
#include <QUndoStack>

#include "gui/commands.hpp"
#include "gui/scene_geo.hpp"
#include "gui/scene_overlay.hpp"
#include "map/map_canvas.hpp"

namespace offroad::gui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("Tools", text); }

/// Distance in screen pixels between two scene points on a canvas.
double screenDistance(const mapview::MapCanvas& canvas, QPointF a, QPointF b) {
    return QLineF(canvas.mapFromScene(a), canvas.mapFromScene(b)).length();
}

constexpr double kHandlePx = 8.0;    ///< grab radius of a handle, screen pixels
constexpr double kSamePointPx = 4.0; ///< clicks closer than this add no new vertex
constexpr double kDragPx = 5.0;      ///< a press-drag shorter than this is a click

}  // namespace

// --- PolygonTool -------------------------------------------------------------------------------

PolygonTool::PolygonTool(Session& session, SceneOverlay& overlay, map::FeatureClass kind, ConfirmFn confirm,
                         MessageFn message)
    : session_(session), overlay_(overlay), kind_(kind), confirm_(std::move(confirm)), message_(std::move(message)) {}

void PolygonTool::activate(mapview::MapCanvas& canvas) {
    active_ = true;
    canvas.setCursor(Qt::CrossCursor);
    redraw();  // an unfinished polygon is kept while another tool is used
    if (message_)
        message_(kind_ == map::FeatureClass::passable
                     ? tr("Passable area: click to add vertices, double-click or Enter to close, Backspace removes the last, Esc cancels")
                     : tr("Keep-out area: click to add vertices, double-click or Enter to close, Backspace removes the last, Esc cancels"));
}

void PolygonTool::deactivate(mapview::MapCanvas& canvas) {
    active_ = false;
    canvas.unsetCursor();
    overlay_.clearDrawing();
}

void PolygonTool::redraw() {
    if (!active_ || vertices_.isEmpty()) {
        overlay_.clearDrawing();
        return;
    }
    overlay_.setDrawing(vertices_, cursor_, kind_);
}

void PolygonTool::addVertex(mapview::MapCanvas& canvas, QPointF p) {
    if (!vertices_.isEmpty() && screenDistance(canvas, vertices_.back(), p) < kSamePointPx) return;
    vertices_ << p;
    redraw();
}

bool PolygonTool::mousePress(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF p) {
    if (e->button() != Qt::LeftButton) return false;
    if (!session_.frame()) return false;
    addVertex(canvas, p);
    e->accept();
    return true;
}

bool PolygonTool::mouseMove(mapview::MapCanvas&, QMouseEvent*, QPointF p) {
    cursor_ = p;
    if (!vertices_.isEmpty()) redraw();
    return false;  // let the canvas pan with other buttons
}

bool PolygonTool::mouseRelease(mapview::MapCanvas&, QMouseEvent* e, QPointF) {
    return e->button() == Qt::LeftButton && !vertices_.isEmpty();
}

bool PolygonTool::mouseDoubleClick(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF p) {
    if (e->button() != Qt::LeftButton) return false;
    addVertex(canvas, p);
    finish();
    e->accept();
    return true;
}

bool PolygonTool::keyPress(mapview::MapCanvas&, QKeyEvent* e) {
    switch (e->key()) {
        case Qt::Key_Return:
        case Qt::Key_Enter:
            if (vertices_.isEmpty()) return false;
            finish();
            return true;
        case Qt::Key_Backspace:
            if (vertices_.isEmpty()) return false;
            vertices_.removeLast();
            redraw();
            return true;
        case Qt::Key_Escape:
            if (vertices_.isEmpty()) return false;
            cancel();
            return true;
        default: return false;
    }
}

bool PolygonTool::finish() {
    if (vertices_.size() < 3) {
        if (message_) message_(tr("A polygon needs at least 3 vertices"));
        return false;
    }
    const auto* frame = session_.frame();
    const auto ring = frame ? toPlanning(*frame, vertices_) : std::nullopt;
    if (!ring) {
        if (message_) message_(tr("The polygon cannot be projected to the map's planning frame"));
        return false;
    }
    session_.undoStack()->push(new AddAreaCommand(session_, UserArea{kind_, *ring}));
    vertices_.clear();
    redraw();
    if (message_) message_(tr("Area added (Ctrl+Z to undo)"));
    return true;
}

bool PolygonTool::cancel() {
    if (vertices_.size() >= 3 && confirm_ &&
        !confirm_(tr("Discard the unfinished polygon with %1 vertices?").arg(vertices_.size())))
        return false;
    vertices_.clear();
    redraw();
    if (message_) message_(tr("Polygon cancelled"));
    return true;
}

// --- PoseTool ----------------------------------------------------------------------------------

PoseTool::PoseTool(Session& session, SceneOverlay& overlay, PoseRole role, MessageFn message)
    : session_(session), overlay_(overlay), role_(role), message_(std::move(message)) {}

bool PoseTool::mousePress(mapview::MapCanvas&, QMouseEvent* e, QPointF p) {
    if (e->button() != Qt::LeftButton || !session_.frame()) return false;
    anchor_ = p;
    dragged_ = false;
    const auto& old = session_.pose(role_);
    bearing_ = old ? old->bearing_deg : std::nullopt;  // a click moves the pose, keeping its bearing
    overlay_.setPosePreview(role_, p, bearing_);
    e->accept();
    return true;
}

bool PoseTool::mouseMove(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF p) {
    if (!anchor_ || !(e->buttons() & Qt::LeftButton)) return false;
    if (!dragged_ && screenDistance(canvas, *anchor_, p) < kDragPx) return true;
    dragged_ = true;
    if (const auto b = bearingBetween(*session_.frame(), *anchor_, p)) bearing_ = *b;
    overlay_.setPosePreview(role_, *anchor_, bearing_);
    if (message_ && bearing_) message_(tr("Bearing %1°").arg(*bearing_, 0, 'f', 1));
    return true;
}

bool PoseTool::mouseRelease(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF p) {
    if (!anchor_ || e->button() != Qt::LeftButton) return false;
    if (screenDistance(canvas, *anchor_, p) >= kDragPx) {
        dragged_ = true;
        if (const auto b = bearingBetween(*session_.frame(), *anchor_, p)) bearing_ = *b;
    }
    const auto pos = toPlanning(*session_.frame(), *anchor_);
    anchor_.reset();
    overlay_.clearPosePreview();
    if (!pos) {
        if (message_) message_(tr("That point cannot be projected to the planning frame"));
        return true;
    }
    session_.undoStack()->push(new SetPoseCommand(session_, role_, planner::Pose{*pos, bearing_}));
    return true;
}

bool PoseTool::keyPress(mapview::MapCanvas&, QKeyEvent* e) {
    if (e->key() == Qt::Key_Escape && anchor_) {
        anchor_.reset();
        overlay_.clearPosePreview();
        return true;
    }
    return false;
}

void PoseTool::deactivate(mapview::MapCanvas&) {
    if (anchor_) {
        anchor_.reset();
        overlay_.clearPosePreview();
    }
}

// --- SelectTool --------------------------------------------------------------------------------

SelectTool::SelectTool(Session& session, SceneOverlay& overlay, MessageFn message)
    : session_(session), overlay_(overlay), message_(std::move(message)) {}

void SelectTool::deactivate(mapview::MapCanvas&) {
    if (drag_) overlay_.clearAreaPreview();
    drag_.reset();
    overlay_.select(std::nullopt);
}

bool SelectTool::mousePress(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF p) {
    if (e->button() != Qt::LeftButton) return false;
    const auto& rings = overlay_.areaPolygons();
    if (const auto sel = overlay_.selectedArea(); sel && rings.count(*sel)) {
        const QPolygonF& ring = rings.at(*sel);
        const int n = static_cast<int>(ring.size());
        int best = -1;
        bool mid = false;
        double best_d = kHandlePx;
        for (int i = 0; i < n; ++i) {
            const double dv = screenDistance(canvas, ring[i], p);
            if (dv <= best_d) { best_d = dv; best = i; mid = false; }
            const double dm = screenDistance(canvas, (ring[i] + ring[(i + 1) % n]) / 2.0, p);
            if (dm < best_d) { best_d = dm; best = i; mid = true; }
        }
        if (best >= 0) {
            Drag d;
            d.id = *sel;
            d.ring = ring;
            if (mid) {
                d.vertex = best + 1;
                d.inserted = true;
                d.ring.insert(d.vertex, p);
            } else {
                d.vertex = best;
            }
            d.last = p;
            drag_ = d;
            overlay_.select(d.id, d.vertex);
            if (mid) overlay_.setAreaPreview(d.id, d.ring);
            e->accept();
            return true;
        }
    }
    if (const auto hit = overlay_.areaAt(p)) {
        overlay_.select(*hit);
        if (message_) message_(tr("Area selected: drag a vertex, drag a mid-edge handle to insert one, Delete removes"));
        e->accept();
        return true;
    }
    overlay_.select(std::nullopt);
    return false;  // pan
}

bool SelectTool::mouseMove(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF p) {
    if (!drag_ || !(e->buttons() & Qt::LeftButton)) return false;
    if (!drag_->moved && screenDistance(canvas, drag_->last, p) < 1.0) return true;
    drag_->moved = true;
    drag_->ring[drag_->vertex] = p;
    overlay_.setAreaPreview(drag_->id, drag_->ring);
    return true;
}

bool SelectTool::mouseRelease(mapview::MapCanvas&, QMouseEvent* e, QPointF p) {
    if (!drag_ || e->button() != Qt::LeftButton) return false;
    Drag d = *drag_;
    drag_.reset();
    if (d.moved) d.ring[d.vertex] = p;
    const auto it = session_.areas().find(d.id);
    const auto* frame = session_.frame();
    if ((!d.moved && !d.inserted) || it == session_.areas().end() || !frame) {
        overlay_.clearAreaPreview();
        return true;
    }
    const auto moved = toPlanning(*frame, d.ring[d.vertex]);
    if (!moved) {
        overlay_.clearAreaPreview();
        return true;
    }
    geo::Ring before = it->second.ring_m;
    geo::Ring after = before;
    if (d.inserted) after.insert(after.begin() + d.vertex, *moved);
    else after[static_cast<std::size_t>(d.vertex)] = *moved;
    session_.undoStack()->push(new EditAreaCommand(session_, d.id, std::move(before), std::move(after),
                                                   d.inserted ? tr("Insert vertex") : tr("Move vertex")));
    overlay_.select(d.id, d.vertex);
    return true;
}

bool SelectTool::deleteSelection() {
    const auto sel = overlay_.selectedArea();
    if (!sel) return false;
    const auto it = session_.areas().find(*sel);
    if (it == session_.areas().end()) return false;
    const auto v = overlay_.selectedVertex();
    if (v && it->second.ring_m.size() > 3) {
        geo::Ring before = it->second.ring_m;
        geo::Ring after = before;
        after.erase(after.begin() + *v);
        session_.undoStack()->push(new EditAreaCommand(session_, *sel, std::move(before), std::move(after),
                                                       tr("Delete vertex")));
        overlay_.select(*sel);
        return true;
    }
    session_.undoStack()->push(new RemoveAreaCommand(session_, *sel));
    overlay_.select(std::nullopt);
    return true;
}

bool SelectTool::keyPress(mapview::MapCanvas&, QKeyEvent* e) {
    if (e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) return deleteSelection();
    if (e->key() == Qt::Key_Escape && overlay_.selectedArea()) {
        overlay_.select(std::nullopt);
        return true;
    }
    return false;
}

}  // namespace offroad::gui
