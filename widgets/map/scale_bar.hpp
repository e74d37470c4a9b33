#pragma once
// Scale bar: picks a "nice" ground length (1, 2, 5 x 10^n metres) and draws the bar in view
// (widget) coordinates.

#include <QString>

class QPainter;
class QRect;

namespace offroad::mapview {

/// The largest 1/2/5 x 10^n metres not above max_metres (0 when max_metres <= 0).
double niceScaleLength(double max_metres);
/// "500 m", "2 km", "1.5 km", "20 cm".
QString formatDistance(double metres);
/// Draws a scale bar at the bottom-left of viewport for the given ground metres per pixel.
void drawScaleBar(QPainter& painter, const QRect& viewport, double metres_per_pixel);

}  // namespace offroad::mapview
