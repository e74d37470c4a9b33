// ClassOverlayItem implementation.

#include "map/class_overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include <QElapsedTimer>
#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>
#include <QThreadPool>

#include "offroad/map/map_builder.hpp"

namespace offroad::mapview {

namespace {

constexpr int kOverlayTile = 256;       // output pixels per tile side
constexpr double kBuildBudgetMs = 8.0;  // tile building per paint

/// Which class wins when several cells share one output pixel (higher rank wins): the blocking
/// classes first (restricted, obstacle, barrier, water, tree, steep), then the thin network lines
/// (ford, trail, road), the map's edge (outside), then the ground classes from the slowest to the
/// fastest (wetland, rock, loose, forest, scrub, built, grass) and open ground last.
constexpr std::array<int, map::kCellClassCount> kRank = [] {
    using map::CellClass;
    constexpr std::array<CellClass, map::kCellClassCount> order{
        CellClass::free,     CellClass::grass,     CellClass::built, CellClass::scrub,
        CellClass::forest,   CellClass::loose,     CellClass::rock,  CellClass::wetland,
        CellClass::outside,  CellClass::road,      CellClass::trail, CellClass::ford,
        CellClass::steep,    CellClass::tree,      CellClass::water, CellClass::barrier,
        CellClass::obstacle, CellClass::restricted};
    std::array<int, map::kCellClassCount> rank{};
    for (int i = 0; i < map::kCellClassCount; ++i)
        rank[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    return rank;
}();

std::array<QRgb, map::kCellClassCount> colour_table() {
    std::array<QRgb, map::kCellClassCount> t{};
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const map::Rgba c = map::cell_colour(static_cast<map::CellClass>(i));
        t[std::size_t(i)] = qPremultiply(qRgba(c.r, c.g, c.b, c.a));
    }
    return t;
}

bool solve3(std::array<std::array<double, 4>, 3> m, std::array<double, 3>& out) {
    for (int col = 0; col < 3; ++col) {
        int piv = col;
        for (int r = col + 1; r < 3; ++r)
            if (std::abs(m[std::size_t(r)][std::size_t(col)]) >
                std::abs(m[std::size_t(piv)][std::size_t(col)]))
                piv = r;
        if (std::abs(m[std::size_t(piv)][std::size_t(col)]) < 1e-12) return false;
        std::swap(m[std::size_t(col)], m[std::size_t(piv)]);
        for (int r = 0; r < 3; ++r) {
            if (r == col) continue;
            const double f =
                m[std::size_t(r)][std::size_t(col)] / m[std::size_t(col)][std::size_t(col)];
            for (int c = col; c < 4; ++c)
                m[std::size_t(r)][std::size_t(c)] -= f * m[std::size_t(col)][std::size_t(c)];
        }
    }
    for (int i = 0; i < 3; ++i)
        out[std::size_t(i)] = m[std::size_t(i)][3] / m[std::size_t(i)][std::size_t(i)];
    return true;
}

/// Old cell arrays waiting to be freed on a pool thread. They are handed over under the mutex
/// (not in the pool task's captures): ThreadSanitizer does not see QThreadPool's own lock.
struct CellGraveyard {
    std::mutex mutex;
    std::vector<std::vector<std::uint8_t>> cells;
};

CellGraveyard& graveyard() {
    static auto* const g = new CellGraveyard;  // never destroyed: a late task still finds it
    return *g;
}

/// Frees cells on a pool thread (freeing ~100 MB takes milliseconds).
void free_in_background(std::vector<std::uint8_t>&& cells) {
    {
        const std::lock_guard lock(graveyard().mutex);
        graveyard().cells.push_back(std::move(cells));
    }
    QThreadPool::globalInstance()->start([] {
        std::vector<std::vector<std::uint8_t>> old;
        const std::lock_guard lock(graveyard().mutex);
        old.swap(graveyard().cells);
    });  // the lock is released before old (declared first) frees the cells
}

}  // namespace

QTransform fitGridToScene(const map::MapBuilder& builder) {
    const auto& grid = builder.frame().grid();
    return fitAffineToScene(builder.frame(), grid.width, grid.height,
                            [&grid](double u, double v) { return grid.grid_to_planning(u, v); });
}

QTransform fitAffineToScene(const geo::PlanningFrame& frame, double width, double height,
                            const std::function<geo::XY(double u, double v)>& item_to_planning) {
    // Normal equations of x = a u + b v + c and y = d u + e v + f over a 9x9 lattice.
    std::array<std::array<double, 4>, 3> mx{}, my{};
    int n = 0;
    for (int i = 0; i <= 8; ++i) {
        for (int j = 0; j <= 8; ++j) {
            const double u = width * i / 8.0;
            const double v = height * j / 8.0;
            const geo::XY pl = item_to_planning(u, v);
            const auto px = frame.planning_to_pixel(pl.x, pl.y);
            if (!px) continue;
            const std::array<double, 3> row{u, v, 1.0};
            for (std::size_t a = 0; a < 3; ++a) {
                for (std::size_t b = 0; b < 3; ++b) {
                    mx[a][b] += row[a] * row[b];
                    my[a][b] += row[a] * row[b];
                }
                mx[a][3] += row[a] * px->x;
                my[a][3] += row[a] * px->y;
            }
            ++n;
        }
    }
    std::array<double, 3> cx{}, cy{};
    if (n < 3 || !solve3(mx, cx) || !solve3(my, cy)) return {};
    return QTransform(cx[0], cy[0], cx[1], cy[1], cx[2], cy[2]);
}

ClassOverlayItem::ClassOverlayItem(QGraphicsItem* parent)
    : QGraphicsItem(parent), tiles_(std::size_t{96} * 1024 * 1024) {
    setFlag(QGraphicsItem::ItemUsesExtendedStyleOption, true);
    setAcceptedMouseButtons(Qt::NoButton);
}

void ClassOverlayItem::setMap(const map::MapBuilder& builder) {
    setMap(builder, {});
}

void ClassOverlayItem::setMap(const map::MapBuilder& builder, std::vector<std::uint8_t>&& cells) {
    prepareGeometryChange();
    const auto& m = builder.map();
    width_ = m.width();
    height_ = m.height();
    const std::size_t expected =
        std::size_t(std::max(width_, 0)) * std::size_t(std::max(height_, 0));
    // Freeing ~100 MB takes milliseconds: hand the old cells to a pool thread.
    if (cells_.capacity() >= std::size_t{1} << 20) free_in_background(std::move(cells_));
    cells_ = {};
    const auto src = m.cells();
    if (cells.size() == src.size())
        cells_ = std::move(cells);
    else
        cells_.assign(src.begin(), src.end());
    if (cells_.size() != expected) {
        width_ = height_ = 0;
        cells_.clear();
    }
    tiles_.clear();
    setTransform(fitGridToScene(builder));
    setStructures(builder);
    update();
}

void ClassOverlayItem::setStructures(const map::MapBuilder& builder) {
    std::array<QPainterPath, map::kStructureKindCount> paths;
    const double cell = builder.map().cell_size_m();
    for (const auto& s : map::map_structures(builder)) {
        const double w = std::max(1.0, s.width_m / cell);  // grid units, at least a cell
        QPainterPath& out = paths[static_cast<std::size_t>(s.kind)];
        QPainterPathStroker stroker;
        stroker.setWidth(w);
        stroker.setCapStyle(Qt::FlatCap);
        stroker.setJoinStyle(Qt::RoundJoin);
        for (const auto& line : s.lines) {
            if (line.size() < 2) continue;
            QPainterPath p(QPointF(line[0].x, line[0].y));
            for (std::size_t i = 1; i < line.size(); ++i) p.lineTo(line[i].x, line[i].y);
            out.addPath(stroker.createStroke(p));
        }
        for (const auto& q : s.points) out.addEllipse(QPointF(q.x, q.y), w / 2.0, w / 2.0);
    }
    for (int k = 1; k < map::kStructureKindCount; ++k) {
        auto& item = structures_[std::size_t(k)];
        if (item == nullptr) {
            item = new QGraphicsPathItem(this);  // owned by this item
            const map::Rgba c = map::structure_colour(static_cast<map::StructureKind>(k));
            item->setBrush(QColor(c.r, c.g, c.b, c.a));
            item->setPen(Qt::NoPen);
            item->setZValue(k);
        }
        paths[std::size_t(k)].setFillRule(Qt::WindingFill);
        item->setPath(paths[std::size_t(k)]);
    }
}

const QGraphicsPathItem* ClassOverlayItem::structureItem(map::StructureKind kind) const {
    const auto k = static_cast<std::size_t>(kind);
    return k > 0 && k < structures_.size() ? structures_[k] : nullptr;
}

void ClassOverlayItem::updateWindow(const map::MapBuilder& builder, const map::CellWindow& window) {
    const auto& m = builder.map();
    if (m.width() != width_ || m.height() != height_) {
        setMap(builder);
        return;
    }
    const map::CellWindow w = window.intersect(m.full_window());
    if (w.empty()) return;
    const auto cells = m.cells();
    for (int r = w.r0; r < w.r1; ++r) {
        const std::size_t i = m.index(w.c0, r);
        std::copy(cells.begin() + std::ptrdiff_t(i),
                  cells.begin() + std::ptrdiff_t(i + std::size_t(w.c1 - w.c0)),
                  cells_.begin() + std::ptrdiff_t(i));
    }
    for (int level = 0; level < levelCount(); ++level) {
        const int span = kOverlayTile << level;
        for (int ty = w.r0 / span; ty <= (w.r1 - 1) / span; ++ty)
            for (int tx = w.c0 / span; tx <= (w.c1 - 1) / span; ++tx)
                tiles_.remove({level, tx, ty});
    }
    update(QRectF(w.c0, w.r0, w.c1 - w.c0, w.r1 - w.r0));
}

int ClassOverlayItem::levelCount() const {
    int levels = 1;
    while ((std::max(width_, height_) >> (levels - 1)) > kOverlayTile) ++levels;
    return levels;
}

QRectF ClassOverlayItem::boundingRect() const {
    return QRectF(0, 0, width_, height_);
}

QImage ClassOverlayItem::buildTile(const TileKey& key) const {
    static const std::array<QRgb, map::kCellClassCount> colours = colour_table();
    const int f = 1 << key.level;
    const int c0 = key.tx * kOverlayTile * f;
    const int r0 = key.ty * kOverlayTile * f;
    const int c1 = std::min(width_, c0 + kOverlayTile * f);
    const int r1 = std::min(height_, r0 + kOverlayTile * f);
    const int w = (c1 - c0 + f - 1) / f;
    const int h = (r1 - r0 + f - 1) / f;
    if (w <= 0 || h <= 0) return {};
    QImage img(w, h, QImage::Format_ARGB32_Premultiplied);
    // Up to 4x4 samples per output pixel: thin obstacles survive moderate zoom-out.
    const int samples = std::min(f, 4);
    const int step = f / samples;
    for (int y = 0; y < h; ++y) {
        auto* out = reinterpret_cast<QRgb*>(img.scanLine(y));
        for (int x = 0; x < w; ++x) {
            int best = 0, best_rank = -1;
            for (int sy = 0; sy < samples; ++sy) {
                const int r = std::min(r1 - 1, r0 + y * f + sy * step + step / 2);
                const std::uint8_t* row = cells_.data() + std::size_t(r) * std::size_t(width_);
                for (int sx = 0; sx < samples; ++sx) {
                    const int c = std::min(c1 - 1, c0 + x * f + sx * step + step / 2);
                    const int cls = std::min<int>(row[c], map::kCellClassCount - 1);
                    if (kRank[std::size_t(cls)] > best_rank) {
                        best_rank = kRank[std::size_t(cls)];
                        best = cls;
                    }
                }
            }
            out[x] = colours[std::size_t(best)];
        }
    }
    return img;
}

void ClassOverlayItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
                             QWidget* /*widget*/) {
    incomplete_ = false;
    if (width_ <= 0 || height_ <= 0) return;
    const double lod =
        option->levelOfDetailFromTransform(painter->worldTransform());  // px per cell
    const int levels = levelCount();
    int level = lod > 0 ? int(std::floor(std::log2(1.0 / lod))) : levels - 1;
    level = std::clamp(level, 0, levels - 1);
    const QRectF exposed = option->exposedRect.intersected(boundingRect());
    if (exposed.isEmpty()) return;
    const int span = kOverlayTile << level;
    const int tx0 = std::max(0, int(exposed.left()) / span);
    const int ty0 = std::max(0, int(exposed.top()) / span);
    const int tx1 = std::min((width_ - 1) / span, int(exposed.right()) / span);
    const int ty1 = std::min((height_ - 1) / span, int(exposed.bottom()) / span);
    QElapsedTimer timer;
    timer.start();
    painter->setRenderHint(QPainter::SmoothPixmapTransform, false);
    for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
            const TileKey key{level, tx, ty};
            const QRectF target(tx * span, ty * span, std::min(span, width_ - tx * span),
                                std::min(span, height_ - ty * span));
            const QImage* img = tiles_.find(key);
            if (!img && timer.nsecsElapsed() < kBuildBudgetMs * 1e6) {
                tiles_.insert(key, buildTile(key));
                img = tiles_.find(key);
            }
            if (img && !img->isNull()) {
                painter->drawImage(target, *img);
                continue;
            }
            incomplete_ = true;
            // A coarser tile already built stands in.
            for (int l = level + 1; l < levels; ++l) {
                const int pspan = kOverlayTile << l;
                const TileKey pk{l, int(target.left()) / pspan, int(target.top()) / pspan};
                const QImage* parent = tiles_.peek(pk);
                if (!parent || parent->isNull()) continue;
                const double s = 1.0 / double(1 << l);
                const QRectF src((target.left() - pk.tx * pspan) * s,
                                 (target.top() - pk.ty * pspan) * s, target.width() * s,
                                 target.height() * s);
                painter->drawImage(target, *parent, src);
                break;
            }
        }
    }
    if (incomplete_ && repaint_request_) repaint_request_();
}

}  // namespace offroad::mapview
