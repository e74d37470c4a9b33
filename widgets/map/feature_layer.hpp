#pragma once
// FeatureLayerItem: all vector features of one class as one scene item — cached QPainterPaths
// split into spatial chunks so that only the chunks in the exposed area are painted.

#include <vector>

#include <QColor>
#include <QGraphicsItem>
#include <QPainterPath>
#include <QPolygonF>

namespace offroad::mapview {

class FeatureLayerItem : public QGraphicsItem {
public:
    /// line_width: cosmetic pen width in screen pixels.
    FeatureLayerItem(QColor colour, double line_width, QGraphicsItem* parent = nullptr);

    void addLine(const QPolygonF& line);
    /// Rings: outer first, then holes (odd-even fill).
    void addPolygon(const std::vector<QPolygonF>& rings);
    /// A disk of the given radius in scene units (e.g. a tree crown).
    void addDisk(QPointF centre, double radius);
    /// Groups what was added into chunks; call once after adding everything.
    void finish();

    int featureCount() const { return features_; }
    QColor colour() const { return colour_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    struct Piece {
        QPainterPath path;
        bool filled = false;
    };
    struct Chunk {
        QRectF bounds;
        QPainterPath lines;
        QPainterPath areas;
    };
    QColor colour_;
    double line_width_;
    std::vector<Piece> pieces_;
    std::vector<Chunk> chunks_;
    QRectF bounds_;
    int features_ = 0;
};

}  // namespace offroad::mapview
