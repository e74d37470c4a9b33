#include "gui/scene_geo.hpp"

#include <cmath>
#include <numbers>

namespace offroad::gui {

std::optional<QPointF> toScene(const geo::PlanningFrame& frame, geo::XY p) {
    const auto px = frame.planning_to_pixel(p.x, p.y);
    if (!px) return std::nullopt;
    return QPointF(px->x, px->y);
}

std::optional<geo::XY> toPlanning(const geo::PlanningFrame& frame, QPointF s) {
    return frame.pixel_to_planning(s.x(), s.y());
}

QPolygonF toScene(const geo::PlanningFrame& frame, const geo::Ring& ring_m) {
    QPolygonF poly;
    poly.reserve(static_cast<qsizetype>(ring_m.size()));
    for (const auto& p : ring_m)
        if (const auto s = toScene(frame, p)) poly << *s;
    return poly;
}

std::optional<geo::Ring> toPlanning(const geo::PlanningFrame& frame, const QPolygonF& scene) {
    geo::Ring ring;
    ring.reserve(static_cast<std::size_t>(scene.size()));
    for (const QPointF& s : scene) {
        const auto p = toPlanning(frame, s);
        if (!p) return std::nullopt;
        ring.push_back(*p);
    }
    return ring;
}

double normaliseBearing(double deg) {
    double b = std::fmod(deg, 360.0);
    if (b < 0) b += 360.0;
    if (b >= 360.0) b = 0.0;
    return b;
}

std::optional<double> bearingBetween(const geo::PlanningFrame& frame, QPointF a, QPointF b) {
    const auto pa = toPlanning(frame, a);
    const auto pb = toPlanning(frame, b);
    if (!pa || !pb) return std::nullopt;
    const double dx = pb->x - pa->x;
    const double dy = pb->y - pa->y;
    if (std::hypot(dx, dy) < 1e-9) return std::nullopt;
    const auto bearing = frame.heading_to_bearing(pa->x, pa->y, std::atan2(dy, dx));
    if (!bearing) return std::nullopt;
    return normaliseBearing(*bearing);
}

std::optional<double> sceneAngleOfBearing(const geo::PlanningFrame& frame, QPointF at, double bearing_deg) {
    const auto p = toPlanning(frame, at);
    if (!p) return std::nullopt;
    const auto h = frame.bearing_to_heading(p->x, p->y, bearing_deg);
    if (!h) return std::nullopt;
    const double d = 10.0 * frame.grid().cell_size_m;
    const auto s2 = toScene(frame, {p->x + d * std::cos(*h), p->y + d * std::sin(*h)});
    if (!s2) return std::nullopt;
    return std::atan2(s2->y() - at.y(), s2->x() - at.x()) * 180.0 / std::numbers::pi;
}

namespace {
QString dms(double v, QChar pos, QChar neg) {
    const QChar hemi = v < 0 ? neg : pos;
    double a = std::abs(v);
    int d = static_cast<int>(a);
    a = (a - d) * 60.0;
    int m = static_cast<int>(a);
    double s = (a - m) * 60.0;
    if (s >= 59.95) {  // keep the rounded text canonical (no 60.0")
        s = 0.0;
        if (++m == 60) {
            m = 0;
            ++d;
        }
    }
    return QStringLiteral("%1°%2′%3″%4")
        .arg(d)
        .arg(m, 2, 10, QLatin1Char('0'))
        .arg(s, 4, 'f', 1, QLatin1Char('0'))
        .arg(hemi);
}
}  // namespace

QString formatDms(double lon_deg, double lat_deg) {
    return dms(lat_deg, 'N', 'S') + ' ' + dms(lon_deg, 'E', 'W');
}

QString formatDecimal(double lon_deg, double lat_deg) {
    return QStringLiteral("%1, %2").arg(lat_deg, 0, 'f', 7).arg(lon_deg, 0, 'f', 7);
}

}  // namespace offroad::gui
