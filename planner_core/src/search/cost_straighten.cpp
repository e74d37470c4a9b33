// The cost searches' path pricing and straightening (cost_pricing.hpp).

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "cost_pricing.hpp"

namespace offroad::search::detail {

double octile_length(const std::vector<Cell>& path) {
    double len = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
        len +=
            (path[i].x != path[i - 1].x && path[i].y != path[i - 1].y) ? std::numbers::sqrt2 : 1.0;
    return len;
}

double priced(const Pricing& pr, const std::vector<Cell>& path) {
    double sum = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) sum += pr.cell_step(path[i - 1], path[i]);
    return sum;
}

namespace {

/// Appends to `out` the cells after a of the canonical octile path a -> b (the diagonal run,
/// then the straight one); false (out unchanged) when a step is not legal on the grid.
bool append_canonical(const OccupancyGrid& grid, Cell a, Cell b, std::vector<Cell>& out) {
    const std::size_t mark = out.size();
    const int sx = (b.x > a.x) - (b.x < a.x);
    const int sy = (b.y > a.y) - (b.y < a.y);
    for (Cell c = a; c != b;) {
        const bool dx = c.x != b.x && (std::abs(b.x - c.x) >= std::abs(b.y - c.y) || c.y != b.y);
        const bool diag = c.x != b.x && c.y != b.y;
        const Cell n{c.x + (diag || dx ? sx : 0), c.y + (diag || !dx ? sy : 0)};
        const bool ok =
            grid.free(n.x, n.y) && (!diag || (grid.free(n.x, c.y) && grid.free(c.x, n.y)));
        if (!ok) {
            out.resize(mark);
            return false;
        }
        out.push_back(n);
        c = n;
    }
    return true;
}

}  // namespace

double straighten(const OccupancyGrid& grid, const Pricing& pr, std::vector<Cell>& path,
                  std::size_t window_steps) {
    std::vector<double> prefix(path.size(), 0.0);
    for (std::size_t k = 1; k < path.size(); ++k)
        prefix[k] = prefix[k - 1] + pr.cell_step(path[k - 1], path[k]);
    std::vector<Cell> out{path.front()};
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < path.size();) {
        std::size_t next = i + 1;
        double piece = prefix[i + 1] - prefix[i];
        for (std::size_t win = window_steps; win >= 4; win /= 2) {
            const std::size_t j = std::min(path.size() - 1, i + win);
            if (j <= i + 2) continue;
            const std::size_t mark = out.size();
            if (!append_canonical(grid, path[i], path[j], out)) continue;
            double c = pr.cell_step(path[i], out[mark]);
            for (std::size_t k = mark + 1; k < out.size(); ++k)
                c += pr.cell_step(out[k - 1], out[k]);
            if (c <= (prefix[j] - prefix[i]) * (1.0 + 1e-12)) {
                next = j;
                piece = c;
                break;
            }
            out.resize(mark);
        }
        if (next == i + 1) out.push_back(path[i + 1]);
        total += piece;
        i = next;
    }
    path = std::move(out);
    return total;
}

}  // namespace offroad::search::detail
