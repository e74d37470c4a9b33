// Scale bar implementation.

#include "map/scale_bar.hpp"

#include <cmath>

#include <QFontMetrics>
#include <QPainter>
#include <QRect>

namespace offroad::mapview {

double niceScaleLength(double max_metres) {
    if (!(max_metres > 0) || !std::isfinite(max_metres)) return 0.0;
    const double p = std::pow(10.0, std::floor(std::log10(max_metres)));
    for (const double m : {5.0, 2.0, 1.0})
        if (m * p <= max_metres * (1 + 1e-9)) return m * p;
    return p;
}

QString formatDistance(double metres) {
    if (metres >= 1000.0) return QStringLiteral("%1 km").arg(metres / 1000.0, 0, 'g', 4);
    if (metres >= 1.0) return QStringLiteral("%1 m").arg(metres, 0, 'g', 4);
    return QStringLiteral("%1 cm").arg(metres * 100.0, 0, 'g', 3);
}

void drawScaleBar(QPainter& painter, const QRect& viewport, double metres_per_pixel) {
    if (!(metres_per_pixel > 0)) return;
    const int max_px = std::min(150, viewport.width() / 3);
    const double metres = niceScaleLength(max_px * metres_per_pixel);
    if (metres <= 0) return;
    const int len = int(std::lround(metres / metres_per_pixel));
    if (len < 4) return;
    const QString label = formatDistance(metres);
    const QFontMetrics fm(painter.font());
    const int margin = 10;
    const int bar_h = 6;
    const int x0 = viewport.left() + margin;
    const int y0 = viewport.bottom() - margin - bar_h;
    const QRect box(x0 - 4, y0 - fm.height() - 4, std::max(len, fm.horizontalAdvance(label)) + 8,
                    fm.height() + bar_h + 8);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.fillRect(box, QColor(255, 255, 255, 190));
    painter.fillRect(QRect(x0, y0, len / 2, bar_h), Qt::black);
    painter.fillRect(QRect(x0 + len / 2, y0, len - len / 2, bar_h), Qt::white);
    painter.setPen(Qt::black);
    painter.drawRect(QRect(x0, y0, len, bar_h));
    painter.drawText(QPoint(x0, y0 - 3 - fm.descent()), label);
    painter.restore();
}

}  // namespace offroad::mapview
