#pragma once
// Editing tools of the map canvas: draw a keep-out/passable polygon, place the start or goal
// pose with a press-drag for its bearing, and select/edit polygons (drag a vertex, insert one from
// a mid-edge handle, delete a vertex or the polygon). Each finished edit is one undo command.

#include <functional>
#include <optional>

#include <QPointF>
#include <QPolygonF>
#include <QString>

#include "gui/session.hpp"
#include "map/canvas_tool.hpp"

namespace offroad::gui {

class SceneOverlay;

/// Asks the user a yes/no question (a QMessageBox in the app; tests inject an answer).
using ConfirmFn = std::function<bool(const QString& question)>;
/// Shows a one-line message in the status bar.
using MessageFn = std::function<void(const QString& message)>;

class PolygonTool : public mapview::CanvasTool {
public:
    PolygonTool(Session& session, SceneOverlay& overlay, map::FeatureClass kind, ConfirmFn confirm,
                MessageFn message);
    void activate(mapview::MapCanvas& canvas) override;
    void deactivate(mapview::MapCanvas& canvas) override;
    bool mousePress(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseMove(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseRelease(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseDoubleClick(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool keyPress(mapview::MapCanvas& canvas, QKeyEvent* e) override;

    map::FeatureClass kind() const { return kind_; }
    int vertexCount() const { return static_cast<int>(vertices_.size()); }
    /// Closes the polygon (3+ vertices) into an undoable area; false with a message otherwise.
    bool finish();
    /// Drops the unfinished polygon; asks first when it has 3+ vertices. True when dropped.
    bool cancel();

private:
    void addVertex(mapview::MapCanvas& canvas, QPointF scene_pos);
    void redraw();

    Session& session_;
    SceneOverlay& overlay_;
    map::FeatureClass kind_;
    ConfirmFn confirm_;
    MessageFn message_;
    QPolygonF vertices_;
    std::optional<QPointF> cursor_;
    bool active_ = false;
};

class PoseTool : public mapview::CanvasTool {
public:
    PoseTool(Session& session, SceneOverlay& overlay, PoseRole role, MessageFn message);
    bool mousePress(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseMove(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseRelease(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool keyPress(mapview::MapCanvas& canvas, QKeyEvent* e) override;
    void deactivate(mapview::MapCanvas& canvas) override;
    PoseRole role() const { return role_; }

private:
    Session& session_;
    SceneOverlay& overlay_;
    PoseRole role_;
    MessageFn message_;
    std::optional<QPointF> anchor_;
    std::optional<double> bearing_;
    bool dragged_ = false;
};

class SelectTool : public mapview::CanvasTool {
public:
    SelectTool(Session& session, SceneOverlay& overlay, MessageFn message);
    void deactivate(mapview::MapCanvas& canvas) override;
    bool mousePress(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseMove(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool mouseRelease(mapview::MapCanvas& canvas, QMouseEvent* e, QPointF scene_pos) override;
    bool keyPress(mapview::MapCanvas& canvas, QKeyEvent* e) override;
    /// Deletes the selected vertex (when the polygon keeps 3+) or else the selected polygon.
    bool deleteSelection();

private:
    Session& session_;
    SceneOverlay& overlay_;
    MessageFn message_;
    struct Drag {
        AreaId id = 0;
        int vertex = 0;
        bool inserted = false;  ///< the vertex was inserted from a mid-edge handle
        bool moved = false;
        QPolygonF ring;         ///< scene ring being edited
        QPointF last;
    };
    std::optional<Drag> drag_;
};

}  // namespace offroad::gui
