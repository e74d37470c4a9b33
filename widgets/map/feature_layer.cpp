// FeatureLayerItem implementation.

#include "map/feature_layer.hpp"

#include <cmath>
#include <map>
#include <utility>

#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace offroad::mapview {

namespace {
constexpr double kChunkSide = 512.0;  // scene units (raster pixels)
}

FeatureLayerItem::FeatureLayerItem(QColor colour, double line_width, QGraphicsItem* parent)
    : QGraphicsItem(parent), colour_(colour), line_width_(line_width) {
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
    setAcceptedMouseButtons(Qt::NoButton);
}

void FeatureLayerItem::addLine(const QPolygonF& line) {
    if (line.size() < 2) return;
    QPainterPath p;
    p.addPolygon(line);
    pieces_.push_back({std::move(p), false});
    ++features_;
}

void FeatureLayerItem::addPolygon(const std::vector<QPolygonF>& rings) {
    QPainterPath p;
    p.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF& ring : rings) {
        if (ring.size() < 3) continue;
        p.addPolygon(ring);
        p.closeSubpath();
    }
    if (p.isEmpty()) return;
    pieces_.push_back({std::move(p), true});
    ++features_;
}

void FeatureLayerItem::addDisk(QPointF centre, double radius) {
    QPainterPath p;
    p.addEllipse(centre, radius, radius);
    pieces_.push_back({std::move(p), true});
    ++features_;
}

void FeatureLayerItem::finish() {
    prepareGeometryChange();
    std::map<std::pair<int, int>, Chunk> grid;
    bounds_ = QRectF();
    for (const Piece& piece : pieces_) {
        const QRectF b = piece.path.controlPointRect();
        const QPointF c = b.center();
        const std::pair<int, int> cell{int(std::floor(c.x() / kChunkSide)),
                                       int(std::floor(c.y() / kChunkSide))};
        Chunk& chunk = grid[cell];
        chunk.bounds = chunk.bounds.isNull() ? b : chunk.bounds.united(b);
        if (piece.filled) {
            chunk.areas.setFillRule(Qt::OddEvenFill);
            chunk.areas.addPath(piece.path);
        } else {
            chunk.lines.addPath(piece.path);
        }
        bounds_ = bounds_.isNull() ? b : bounds_.united(b);
    }
    pieces_.clear();
    chunks_.clear();
    chunks_.reserve(grid.size());
    for (auto& [cell, chunk] : grid) chunks_.push_back(std::move(chunk));
    update();
}

QRectF FeatureLayerItem::boundingRect() const {
    // Cosmetic pens reach beyond the geometry by a few screen pixels; a small scene margin
    // covers it at the zooms where it matters.
    return bounds_.adjusted(-4, -4, 4, 4);
}

void FeatureLayerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
                             QWidget* /*widget*/) {
    const QRectF exposed = option->exposedRect;
    const double lod = option->levelOfDetailFromTransform(painter->worldTransform());
    // Margin of the exposed test: the cosmetic line width in scene units.
    const double margin = lod > 0 ? (line_width_ + 1.0) / lod : 0.0;
    // Zoomed out, many lines are visible: 1-pixel cosmetic pens take Qt's fast stroker (wider
    // ones go through QStroker at several times the cost). Zoomed in, the class width.
    QPen line_pen(colour_, lod < 2.0 ? 1.0 : line_width_);
    line_pen.setCosmetic(true);
    line_pen.setCapStyle(Qt::FlatCap);
    line_pen.setJoinStyle(Qt::BevelJoin);
    QPen area_pen(colour_, 1.0);
    area_pen.setCosmetic(true);
    QColor fill = colour_;
    fill.setAlpha(90);
    painter->setRenderHint(QPainter::Antialiasing, lod > 0.5);
    for (const Chunk& chunk : chunks_) {
        if (!chunk.bounds.adjusted(-margin, -margin, margin, margin).intersects(exposed)) continue;
        if (!chunk.areas.isEmpty()) {
            painter->setPen(area_pen);
            painter->setBrush(fill);
            painter->drawPath(chunk.areas);
        }
        if (!chunk.lines.isEmpty()) {
            painter->setPen(line_pen);
            painter->setBrush(Qt::NoBrush);
            painter->drawPath(chunk.lines);
        }
    }
}

}  // namespace offroad::mapview
