#pragma once
// CanvasTool: an editing mode of the map canvas (draw polygon, place pose, select/edit). The
// canvas offers every mouse and key event to the active tool first; what the tool does not
// accept falls through to the canvas's own pan (drag) and zoom (wheel).

#include <QPointF>

class QKeyEvent;
class QMouseEvent;

namespace offroad::mapview {

class MapCanvas;

class CanvasTool {
public:
    virtual ~CanvasTool() = default;
    /// Called when the tool becomes active / inactive on a canvas.
    virtual void activate(MapCanvas& /*canvas*/) {}
    virtual void deactivate(MapCanvas& /*canvas*/) {}
    // Each returns true when the tool consumed the event. scene_pos: scene coordinates
    // (= raster pixel coordinates of the displayed raster).
    virtual bool mousePress(MapCanvas&, QMouseEvent*, QPointF /*scene_pos*/) { return false; }
    virtual bool mouseMove(MapCanvas&, QMouseEvent*, QPointF /*scene_pos*/) { return false; }
    virtual bool mouseRelease(MapCanvas&, QMouseEvent*, QPointF /*scene_pos*/) { return false; }
    virtual bool mouseDoubleClick(MapCanvas&, QMouseEvent*, QPointF /*scene_pos*/) { return false; }
    virtual bool keyPress(MapCanvas&, QKeyEvent*) { return false; }
};

}  // namespace offroad::mapview
