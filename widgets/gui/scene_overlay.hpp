#pragma once
// SceneOverlay: the GUI's items in the canvas scene — user areas (with the selected one's vertex
// and mid-edge handles), the polygon being drawn, start/goal arrows and the route by segment
// kind — kept in step with the Session.

#include <map>
#include <optional>
#include <vector>

#include <QColor>
#include <QObject>
#include <QPolygonF>

#include "gui/session.hpp"
#include "offroad/route/route.hpp"

class QGraphicsItem;
class QGraphicsPathItem;
class QGraphicsRectItem;
class QGraphicsScene;

namespace offroad::mapview {
class MapCanvas;
}

namespace offroad::gui {

class SceneOverlay : public QObject {
    Q_OBJECT
  public:
    SceneOverlay(mapview::MapCanvas& canvas, Session& session, QObject* parent = nullptr);
    ~SceneOverlay() override;

    /// Scene polygon of each user area (what is drawn; tools hit-test against it).
    const std::map<AreaId, QPolygonF>& areaPolygons() const { return scene_rings_; }
    /// The topmost area containing a scene point.
    std::optional<AreaId> areaAt(QPointF scene) const;

    std::optional<AreaId> selectedArea() const { return selected_; }
    std::optional<int> selectedVertex() const { return selected_vertex_; }
    void select(std::optional<AreaId> id, std::optional<int> vertex = std::nullopt);
    /// Shows a ring other than the session's for an area while it is being dragged.
    void setAreaPreview(AreaId id, const QPolygonF& scene_ring);
    void clearAreaPreview();

    /// The polygon being drawn (open polyline plus the rubber band to the cursor).
    void setDrawing(const QPolygonF& vertices, std::optional<QPointF> cursor,
                    map::FeatureClass kind);
    void clearDrawing();
    /// A pose being placed (drawn instead of the session's until cleared).
    void setPosePreview(PoseRole role, QPointF scene, std::optional<double> bearing_deg);
    void clearPosePreview();

    static QColor segmentColour(route::SegmentKind kind);
    static QColor areaColour(map::FeatureClass kind);
    static QColor poseColour(PoseRole role);

    /// The route item of a kind (tests: what is drawn); nullptr when that kind is absent.
    const QGraphicsPathItem* routeItem(route::SegmentKind kind) const;
    const QGraphicsItem* poseItem(PoseRole role) const;
    /// The elevation profile's hover marker (nullptr until first shown; hidden when not hovering).
    const QGraphicsItem* profileMarker() const;

  public slots:
    void rebuildAreas();
    void rebuildPoses();
    void rebuildRoute();
    void clearAll();
    /// Shows the profile's hover marker at a route point (planning metres), or hides it.
    void setProfileMarker(std::optional<offroad::geo::XY> position_m);

  private:
    void rebuildHandles();
    void updateAreaItem(AreaId id, const QPolygonF& ring);
    QGraphicsScene* scene() const;

    mapview::MapCanvas& canvas_;
    Session& session_;
    std::map<AreaId, QPolygonF> scene_rings_;
    std::map<AreaId, QGraphicsPathItem*> area_items_;
    std::vector<QGraphicsItem*> handles_;
    std::optional<AreaId> selected_;
    std::optional<int> selected_vertex_;
    QGraphicsPathItem* drawing_ = nullptr;
    QGraphicsPathItem* route_items_[route::kSegmentKindCount] = {};
    QGraphicsPathItem* casing_ = nullptr;
    QGraphicsPathItem* start_item_ = nullptr;
    QGraphicsPathItem* goal_item_ = nullptr;
    std::optional<PoseRole> pose_preview_;
    QGraphicsPathItem* profile_marker_ = nullptr;
};

}  // namespace offroad::gui
