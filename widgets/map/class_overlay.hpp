#pragma once
// ClassOverlayItem: the intermediate map (one class byte per grid cell) drawn as a semi-transparent
// overlay in lazily built, zoom-dependent tiles; item coordinates are grid (u = column, v = row).

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QTransform>

#include "map/tile_cache.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/map/intermediate_map.hpp"

namespace offroad::map {
class MapBuilder;
}

namespace offroad::mapview {

class ClassOverlayItem : public QGraphicsItem {
  public:
    explicit ClassOverlayItem(QGraphicsItem* parent = nullptr);

    /// Copies the builder's cells and fits the grid -> scene (raster pixel) transform; the map's
    /// structures (map::map_structures: bridges, tunnels, level crossings, fords, gates and
    /// closing barrier nodes) are drawn over the cells, one child path item per kind, in
    /// map::structure_colour, each as wide as its way.
    void setMap(const map::MapBuilder& builder);
    /// The same with cells already copied from builder.map() (e.g. on the thread that built it,
    /// so the GUI thread does not copy the whole map): taken over without a copy when their size
    /// matches the map, else the builder's cells are copied. The previous cells are freed on a
    /// pool thread.
    void setMap(const map::MapBuilder& builder, std::vector<std::uint8_t>&& cells);
    /// Re-copies the cells of window and drops the tiles touching it.
    void updateWindow(const map::MapBuilder& builder, const map::CellWindow& window);
    /// The child item drawing one kind of structure (nullptr for none); its path is empty when
    /// the map has no structure of that kind.
    const QGraphicsPathItem* structureItem(map::StructureKind kind) const;
    /// Called when a paint could not build every visible tile within its time budget.
    void setRepaintRequest(std::function<void()> request) { repaint_request_ = std::move(request); }
    /// True when the last paint left visible tiles unbuilt.
    bool incomplete() const { return incomplete_; }
    /// The overlay's copy of a cell's class byte (tests); 0 outside the grid.
    std::uint8_t cellAt(int col, int row) const {
        return col >= 0 && row >= 0 && col < width_ && row < height_
                   ? cells_[std::size_t(row) * std::size_t(width_) + std::size_t(col)]
                   : std::uint8_t{0};
    }
    int gridWidth() const { return width_; }
    int gridHeight() const { return height_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    QImage buildTile(const TileKey& key) const;
    void setStructures(const map::MapBuilder& builder);
    int levelCount() const;

    int width_ = 0;
    int height_ = 0;
    std::vector<std::uint8_t> cells_;
    std::array<QGraphicsPathItem*, map::kStructureKindCount> structures_{};  ///< children
    TileCache tiles_;
    bool incomplete_ = false;
    std::function<void()> repaint_request_;
};

/// Least-squares affine transform from grid (u, v) to raster pixel coordinates, fitted on a
/// lattice of exactly transformed points (identity if the frame cannot transform any).
QTransform fitGridToScene(const map::MapBuilder& builder);
/// The same for any item coordinates: item (u, v) in [0, width] x [0, height] -> planning metres
/// by item_to_planning, then to raster pixels by the frame's exact transform.
QTransform fitAffineToScene(const geo::PlanningFrame& frame, double width, double height,
                            const std::function<geo::XY(double u, double v)>& item_to_planning);

}  // namespace offroad::mapview
