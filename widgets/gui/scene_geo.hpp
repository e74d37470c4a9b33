#pragma once
// Scene geometry helpers: planning metres <-> canvas scene (raster pixel) coordinates, compass
// bearings <-> scene directions, and the lon/lat text shown to the user.

#include <optional>

#include <QPointF>
#include <QPolygonF>
#include <QString>

#include "offroad/geo/frame.hpp"
#include "offroad/geo/vector_io.hpp"

namespace offroad::gui {

std::optional<QPointF> toScene(const geo::PlanningFrame& frame, geo::XY planning_m);
std::optional<geo::XY> toPlanning(const geo::PlanningFrame& frame, QPointF scene);
/// Ring in planning metres -> scene polygon (points that fail to transform are skipped).
QPolygonF toScene(const geo::PlanningFrame& frame, const geo::Ring& ring_m);
/// Scene polygon -> ring in planning metres; nullopt if any point fails.
std::optional<geo::Ring> toPlanning(const geo::PlanningFrame& frame, const QPolygonF& scene);

/// Compass bearing (degrees clockwise from north, [0, 360)) of the direction from scene point a
/// to b, measured on the ground; nullopt when they coincide or a transform fails.
std::optional<double> bearingBetween(const geo::PlanningFrame& frame, QPointF a, QPointF b);
/// Angle in degrees of a compass bearing at a scene point, as a QGraphicsItem rotation (0 = +x,
/// clockwise, since scene y points down).
std::optional<double> sceneAngleOfBearing(const geo::PlanningFrame& frame, QPointF at, double bearing_deg);

/// Bearing normalised to [0, 360).
double normaliseBearing(double deg);
/// "34°00'03.2\"S 20°30'01.5\"E".
QString formatDms(double lon_deg, double lat_deg);
/// "-34.0000889, 20.5004167" style decimal text (lat, lon order as people read it).
QString formatDecimal(double lon_deg, double lat_deg);

}  // namespace offroad::gui
