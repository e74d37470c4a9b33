// The cost searches' block graphs: the coarse bound's and the guide's costs, seeds and paths.

#include "block_graphs.hpp"

namespace offroad::search::detail {

Coarse::Coarse(const CostField& field, const PerM& per, CostSpace& s)
    : BlockIndex{field},
      per_(per),
      s_(s),
      side_m_(field.block_cells() * field.map().cell_size_m()),
      dijkstra_(*this, s.coarse) {
    if (s_.m_field == f.serial() && s_.m_per_m == per_ && s_.block_m.size() == count()) return;
    s_.m_field = f.serial();
    s_.m_per_m = per_;
    s_.block_m.resize(count());
    s_.block_big_m.resize(count());
    for (int y = 0; y < f.blocks_y(); ++y)
        for (int x = 0; x < f.blocks_x(); ++x)
            s_.block_m[index(x, y)] = mask_min(f.classes(x, y), per_);
    for (int y = 0; y < f.blocks_y(); ++y) {
        for (int x = 0; x < f.blocks_x(); ++x) {
            double best = kInf;
            for (int v = std::max(0, y - 1); v <= std::min(f.blocks_y() - 1, y + 1); ++v)
                for (int u = std::max(0, x - 1); u <= std::min(f.blocks_x() - 1, x + 1); ++u)
                    best = std::min(best, s_.block_m[index(u, v)]);
            s_.block_big_m[index(x, y)] = best;
        }
    }
}

void Coarse::begin(Cell goal) {
    const int b = f.block_cells();
    const std::uint32_t gb = index(goal.x / b, goal.y / b);
    if (s_.field == f.serial() && s_.goal_block == gb && s_.per_m == per_ &&
        s_.coarse.h.size() == count())
        return;
    s_.field = f.serial();
    s_.goal_block = gb;
    s_.per_m = per_;
    dijkstra_.reset(count());
    const int gx = goal.x / b;
    const int gy = goal.y / b;
    for (int y = std::max(0, gy - 1); y <= std::min(f.blocks_y() - 1, gy + 1); ++y)
        for (int x = std::max(0, gx - 1); x <= std::min(f.blocks_x() - 1, gx + 1); ++x)
            if (node(index(x, y))) dijkstra_.push(index(x, y), 0.0);
}

std::vector<std::uint32_t> Coarse::path(Cell start) const {
    std::vector<std::uint32_t> out{block_of(start)};
    for (;;) {
        const std::uint32_t k = out.back();
        if (dijkstra_.h(k) <= 0.0) break;
        const int x0 = bx(k);
        const int y0 = by(k);
        // Among the settled neighbours of lower H, the least H + step length x M: the coarse
        // steps all cost one block side, so without the length the path would wander
        // diagonally within the many equal-H ones.
        std::uint32_t best = k;
        double best_key = kInf;
        for (int y = std::max(0, y0 - 1); y <= std::min(f.blocks_y() - 1, y0 + 1); ++y) {
            for (int x = std::max(0, x0 - 1); x <= std::min(f.blocks_x() - 1, x0 + 1); ++x) {
                const std::uint32_t n = index(x, y);
                if (!dijkstra_.settled(n) || !(dijkstra_.h(n) < dijkstra_.h(k))) continue;
                const double len = (x != x0 && y != y0) ? std::numbers::sqrt2 : 1.0;
                const double key = dijkstra_.h(n) + len * side_m_ * s_.block_big_m[k];
                if (key < best_key) {
                    best_key = key;
                    best = n;
                }
            }
        }
        if (best == k) break;  // not reached: a settled block has a lower settled neighbour
        out.push_back(best);
    }
    return out;
}

Guide::Guide(const OccupancyGrid& grid, const CostField& field, const PerM& per, double blend,
             GuideSpace& s, const terrain::TravelCost* grade)
    : BlockIndex{field},
      per_(per),
      grid_(grid),
      s_(s),
      side_m_(field.block_cells() * field.map().cell_size_m()),
      grade_(grade != nullptr && grade->objective() == terrain::Objective::time &&
                     grade->terrain() != nullptr
                 ? grade
                 : nullptr),
      dijkstra_(*this, s.dijkstra) {
    const terrain::Terrain* t = grade_ != nullptr ? grade_->terrain() : nullptr;
    if (t != nullptr && (s_.z_field != f.serial() || s_.z_terrain != t || s_.z.size() != count())) {
        s_.z_field = f.serial();
        s_.z_terrain = t;
        s_.z.resize(count());
        const int b = f.block_cells();
        for (int y = 0; y < f.blocks_y(); ++y) {
            for (int x = 0; x < f.blocks_x(); ++x) {
                const int cx = std::min(f.map().width() - 1, x * b + b / 2);
                const int cy = std::min(f.map().height() - 1, y * b + b / 2);
                s_.z[index(x, y)] = cell_elevation(t, f.map().grid(), cx, cy);
            }
        }
    }
    if (s_.rep_field == f.serial() && s_.rep_grid == &grid && s_.rep_per_m == per &&
        s_.rep_blend == blend && s_.rep.size() == count())
        return;
    s_.rep_field = f.serial();
    s_.rep_grid = &grid;
    s_.rep_per_m = per;
    s_.rep_blend = blend;
    s_.rep.assign(count(), std::numeric_limits<float>::infinity());
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    s_.rates.assign(count(), {kNaN, kNaN});
    std::array<double, CostField::kLegSlots> slot_m{};
    slot_m[0] = per[0];
    for (int k = 1; k < CostField::kLegSlots; ++k)
        slot_m[static_cast<std::size_t>(k)] = per[static_cast<std::size_t>(k + 7)];
    double lo = kInf;
    for (int y = 0; y < f.blocks_y(); ++y) {
        for (int x = 0; x < f.blocks_x(); ++x) {
            s_.rep[index(x, y)] = static_cast<float>(rep_of(x, y, slot_m, blend));
            lo = std::min(lo, mask_min(f.classes(x, y), per));
        }
    }
    s_.rep_min = std::isfinite(lo) ? lo : 0.0;
}

namespace {

/// The cheapest crossing of a w x h window of per-metre costs `c` (row-major) from its first
/// column to its last, by steps to the next column (straight or diagonal, a cell's cost times
/// the step's length in cells), divided by that crossing's length in cells: the per-metre rate
/// along it (infinity: no crossing).
double crossing_rate(const std::vector<double>& c, int w, int h, bool by_rows,
                     std::vector<double>& prev, std::vector<double>& cur,
                     std::vector<double>& prev_len, std::vector<double>& cur_len) {
    // by_rows: cross from the first row to the last instead (the window read transposed).
    const int along = by_rows ? h : w;
    const int across = by_rows ? w : h;
    const auto at = [&](int i, int j) {
        return by_rows ? c[static_cast<std::size_t>(i) * static_cast<std::size_t>(w) +
                           static_cast<std::size_t>(j)]
                       : c[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                           static_cast<std::size_t>(i)];
    };
    const auto n = static_cast<std::size_t>(across);
    prev.resize(n);
    cur.resize(n);  // every entry written before it is read
    prev_len.assign(n, 1.0);
    cur_len.resize(n);
    for (int j = 0; j < across; ++j) prev[static_cast<std::size_t>(j)] = at(0, j);
    for (int i = 1; i < along; ++i) {
        for (int j = 0; j < across; ++j) {
            const double cell = at(i, j);
            const auto u = static_cast<std::size_t>(j);
            double best = prev[u] + cell;
            double len = prev_len[u] + 1.0;
            for (const std::size_t v : {u - 1, u + 1}) {
                if (v >= n) continue;  // u - 1 wraps round at j = 0
                const double d = prev[v] + std::numbers::sqrt2 * cell;
                if (d < best) {
                    best = d;
                    len = prev_len[v] + std::numbers::sqrt2;
                }
            }
            cur[u] = best;
            cur_len[u] = len;
        }
        std::swap(prev, cur);
        std::swap(prev_len, cur_len);
    }
    const auto it = std::min_element(prev.begin(), prev.end());
    return *it / prev_len[static_cast<std::size_t>(it - prev.begin())];
}

}  // namespace

const std::array<float, 2>& Guide::rates(std::uint32_t k) const {
    auto& r = s_.rates[k];
    if (!std::isnan(r[0])) return r;
    const int b = f.block_cells();
    const int x0 = bx(k) * b;
    const int y0 = by(k) * b;
    const int w = std::min(b, f.map().width() - x0);
    const int h = std::min(b, f.map().height() - y0);
    const auto& cells = f.map().cells();
    cost_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            cost_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                  static_cast<std::size_t>(x)] =
                grid_.blocked(x0 + x, y0 + y) ? kInf : per_[cells[f.map().index(x0 + x, y0 + y)]];
    const double mean = s_.rep[k];
    double ew = crossing_rate(cost_, w, h, false, prev_, cur_, prev_len_, cur_len_);
    double ns = crossing_rate(cost_, w, h, true, prev_, cur_, prev_len_, cur_len_);
    if (!std::isfinite(ew)) ew = mean;
    if (!std::isfinite(ns)) ns = mean;
    r = {static_cast<float>(ew), static_cast<float>(ns)};
    return r;
}

double Guide::rep_of(int x, int y, const std::array<double, CostField::kLegSlots>& slot_m,
                     double blend) const {
    double lo = kInf;
    double sum = 0.0;
    double weight = 0.0;
    for (int k = 0; k < CostField::kLegSlots; ++k) {
        const double share = f.share(x, y, k);
        const double m = slot_m[static_cast<std::size_t>(k)];
        if (share <= 0.0 || !std::isfinite(m)) continue;
        lo = std::min(lo, m);
        sum += share * m;
        weight += share;
    }
    return weight > 0.0 ? lo + blend * (sum / weight - lo) : kInf;
}

void Guide::begin(Cell goal, Cell start) {
    const auto gx = static_cast<std::uint32_t>(goal.x);
    const auto gy = static_cast<std::uint32_t>(goal.y);
    const int b = f.block_cells();
    const std::size_t regions = f.region_count();
    if (s_.field == f.serial() && s_.goal_cell_x == gx && s_.goal_cell_y == gy &&
        s_.start_bx == start.x / b && s_.start_by == start.y / b && s_.per_m == s_.rep_per_m &&
        s_.blend == s_.rep_blend && s_.grade == grade_ && s_.dijkstra.h.size() == regions)
        return;
    s_.grade = grade_;
    s_.field = f.serial();
    s_.goal_cell_x = gx;
    s_.goal_cell_y = gy;
    s_.start_bx = start.x / b;
    s_.start_by = start.y / b;
    s_.per_m = s_.rep_per_m;
    s_.blend = s_.rep_blend;
    dijkstra_.reset(regions);
    const std::uint32_t k = index(goal.x / b, goal.y / b);
    const double cx = (goal.x / b + 0.5) * b;
    const double cy = (goal.y / b + 0.5) * b;
    const double d_m = std::hypot(goal.x + 0.5 - cx, goal.y + 0.5 - cy) * f.map().cell_size_m();
    const std::uint32_t r = f.region_of(goal.x, goal.y);
    if (block_node(k) && r != CostField::kNoRegion) dijkstra_.push(r, d_m * s_.rep[k]);
}

std::vector<std::uint32_t> Guide::path(Cell start, Cell goal) const {
    const std::uint32_t gr = f.region_of(goal.x, goal.y);
    std::uint32_t r = f.region_of(start.x, start.y);
    std::vector<std::uint32_t> out{f.region_block(r)};
    while (r != gr) {
        std::uint32_t best = r;
        double best_key = kInf;
        const std::uint8_t* dir = f.adjacent_dirs(r);
        for (const std::uint32_t* it = f.adjacent_begin(r); it != f.adjacent_end(r); ++it, ++dir) {
            const std::uint32_t n = *it;
            if (!dijkstra_.settled(n) || !(dijkstra_.h(n) < dijkstra_.h(r))) continue;
            const double key = dijkstra_.h(n) + step(r, n, *dir);
            if (key < best_key) {
                best_key = key;
                best = n;
            }
        }
        if (best == r) break;  // not reached: every settled region but the goal's has a parent
        r = best;
        out.push_back(f.region_block(r));
    }
    return out;
}

const std::array<double, 9>& Guide::around(std::uint32_t r) const {
    if (around_region_ == r) return around_;
    around_region_ = r;
    around_.fill(kInf);
    const std::uint8_t* dir = f.adjacent_dirs(r);
    for (const std::uint32_t* it = f.adjacent_begin(r); it != f.adjacent_end(r); ++it, ++dir)
        around_[*dir] = std::min(around_[*dir], dijkstra_.estimate(*it));
    return around_;
}

double Guide::h(int x, int y) const {
    const int b = f.block_cells();
    const int ox = x / b;
    const int oy = y / b;
    const std::uint32_t own_region = f.region_of(x, y);
    if (own_region == CostField::kNoRegion) return kInf;
    const double own = dijkstra_.estimate(own_region);
    if (!std::isfinite(own)) return kInf;
    // Position in block-centre coordinates: block (i, j)'s centre is at (i, j).
    const double px = (x + 0.5) / b - 0.5;
    const double py = (y + 0.5) / b - 0.5;
    const int i0 = static_cast<int>(std::floor(px));
    const int j0 = static_cast<int>(std::floor(py));
    const double tx = px - i0;
    const double ty = py - j0;
    double sum = 0.0;
    double wsum = 0.0;
    for (int dj = 0; dj <= 1; ++dj) {
        for (int di = 0; di <= 1; ++di) {
            const int i = i0 + di;
            const int j = j0 + dj;
            const double w = (di != 0 ? tx : 1.0 - tx) * (dj != 0 ? ty : 1.0 - ty);
            double v = own;
            if (i != ox || j != oy) {
                v = around(own_region)[static_cast<std::size_t>((j - oy + 1) * 3 + i - ox + 1)];
                if (!std::isfinite(v)) continue;
            }
            sum += w * v;
            wsum += w;
        }
    }
    return wsum > 0.0 ? sum / wsum : own;
}

}  // namespace offroad::search::detail
