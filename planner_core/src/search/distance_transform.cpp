#include "offroad/search/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace offroad::search {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Lower envelope of the parabolas y = (q - p)^2 + f[p] (Felzenszwalb & Huttenlocher 2012,
/// "Distance Transforms of Sampled Functions", algorithm DT(f)); keeps its buffers between calls.
class Envelope {
  public:
    /// out[q] = min_p (q - p)^2 + f[p] over finite f[p]; +infinity when there is none.
    void transform(std::span<const double> f, std::span<double> out) {
        const std::size_t n = f.size();
        if (vertex_.size() < n) {
            vertex_.resize(n);
            bound_.resize(n + 1);
        }
        // k: index of the rightmost parabola of the envelope so far; -1 while empty.
        std::ptrdiff_t k = -1;
        for (std::size_t qi = 0; qi < n; ++qi) {
            const double fq = f[qi];
            if (!(fq < kInf)) continue;
            const double q = static_cast<double>(qi);
            double s = -kInf;
            while (k >= 0) {
                const double p = static_cast<double>(vertex_[static_cast<std::size_t>(k)]);
                const double fp = f[vertex_[static_cast<std::size_t>(k)]];
                // Abscissa where the parabola from q overtakes the one from p (q > p).
                s = ((fq + q * q) - (fp + p * p)) / (2.0 * (q - p));
                if (s > bound_[static_cast<std::size_t>(k)]) break;
                --k;  // parabola k is hidden under the new one everywhere it was lowest
            }
            ++k;
            vertex_[static_cast<std::size_t>(k)] = qi;
            bound_[static_cast<std::size_t>(k)] = k == 0 ? -kInf : s;
            bound_[static_cast<std::size_t>(k) + 1] = kInf;
        }
        if (k < 0) {
            std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), kInf);
            return;
        }
        std::size_t j = 0;
        for (std::size_t qi = 0; qi < n; ++qi) {
            const double q = static_cast<double>(qi);
            while (bound_[j + 1] < q) ++j;
            const double d = q - static_cast<double>(vertex_[j]);
            out[qi] = d * d + f[vertex_[j]];
        }
    }

  private:
    std::vector<std::size_t> vertex_;  // positions of the envelope's parabolas
    std::vector<double> bound_;        // bound_[k]..bound_[k+1]: where parabola k is lowest
};

}  // namespace

void squared_edt_1d(std::span<const double> f, std::span<double> out) {
    if (out.size() != f.size()) throw std::invalid_argument("squared_edt_1d: size mismatch");
    Envelope env;
    env.transform(f, out);
}

std::vector<float> squared_edt(const std::vector<std::uint8_t>& blocked, int width, int height) {
    if (width < 0 || height < 0 ||
        blocked.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw std::invalid_argument("squared_edt: blocked has the wrong size");
    const auto w = static_cast<std::size_t>(width);
    const auto h = static_cast<std::size_t>(height);
    std::vector<float> result(w * h, kNoObstacle);
    if (w == 0 || h == 0) return result;

    // Columns first (exact small integers or +inf), kept as doubles in a column-major scratch.
    std::vector<double> cols(w * h);
    Envelope env;
    std::vector<double> f(h);
    for (std::size_t x = 0; x < w; ++x) {
        for (std::size_t y = 0; y < h; ++y) f[y] = blocked[y * w + x] != 0 ? 0.0 : kInf;
        env.transform(f, std::span<double>(cols.data() + x * h, h));
    }
    std::vector<double> g(w);
    std::vector<double> out(w);
    for (std::size_t y = 0; y < h; ++y) {
        for (std::size_t x = 0; x < w; ++x) g[x] = cols[x * h + y];
        env.transform(g, out);
        for (std::size_t x = 0; x < w; ++x)
            result[y * w + x] = out[x] < kInf ? static_cast<float>(out[x]) : kNoObstacle;
    }
    return result;
}

long long max_inflated_squared_distance(double radius_cells) {
    if (!(radius_cells >= 0.0)) return -1;
    const double r = std::min(radius_cells, 3.0e9) * (1.0 + 1e-9);  // r * r < 2^63
    return static_cast<long long>(std::floor(r * r));
}

void inflate_obstacles(const InflateParams& params, const ObstacleRowReader& read_row,
                       const InflatedRowWriter& write_row) {
    if (params.width < 0 || params.height < 0)
        throw std::invalid_argument("inflate_obstacles: negative size");
    if (!(params.radius_cells >= 0.0) || !std::isfinite(params.radius_cells))
        throw std::invalid_argument("inflate_obstacles: radius must be finite and >= 0");
    if (params.stripe_rows < 1) throw std::invalid_argument("inflate_obstacles: stripe_rows < 1");
    const int width = params.width;
    const int height = params.height;
    if (width == 0 || height == 0) return;
    const auto w = static_cast<std::size_t>(width);
    const long long limit = max_inflated_squared_distance(params.radius_cells);

    std::vector<std::uint8_t> row(w);
    if (limit == 0) {  // nothing but the obstacles themselves (the border is >= 1 cell away)
        for (int y = 0; y < height; ++y) {
            read_row(y, row);
            for (auto& v : row) v = v != 0 ? 1 : 0;
            write_row(y, row);
        }
        return;
    }

    // Obstacles farther than `reach` rows away cannot be within the radius: (reach + 1)^2 > limit.
    // Vertical offsets past the height never matter either (the nearest outside row is row -1 or
    // row height), so the halo is also capped there.
    const double reach = std::floor(std::sqrt(static_cast<double>(limit)));
    const int halo = static_cast<int>(std::min(reach, static_cast<double>(height))) + 1;
    const auto cap = static_cast<std::uint32_t>(halo);  // means "no obstacle within reach"
    const int stripe = std::min(params.stripe_rows, height);
    const int buffer_rows = stripe + 2 * halo;

    // Per stripe: the obstacle rows of stripe + halo, the vertical distance (capped) of every
    // stripe cell, and one row of the horizontal pass (with the border columns at 0 and w + 1).
    std::vector<std::uint8_t> obstacles(static_cast<std::size_t>(buffer_rows) * w);
    std::vector<std::uint32_t> vertical(static_cast<std::size_t>(stripe) * w);
    std::vector<std::uint32_t> run(w);
    std::vector<double> f(w + 2);
    std::vector<double> d2(w + 2);
    Envelope env;
    const std::uint8_t outside = params.border_is_obstacle ? 1 : 0;

    for (int y0 = 0; y0 < height; y0 += stripe) {
        const int y1 = std::min(y0 + stripe, height);
        const int b0 = y0 - halo;
        const int b1 = y1 + halo;
        for (int y = b0; y < b1; ++y) {
            std::uint8_t* dst = obstacles.data() + static_cast<std::size_t>(y - b0) * w;
            if (y < 0 || y >= height) {
                std::fill(dst, dst + w, outside);
            } else {
                read_row(y, std::span<std::uint8_t>(dst, w));
            }
        }
        // Down pass: distance to the nearest obstacle at or above, capped.
        std::fill(run.begin(), run.end(), cap);
        for (int y = b0; y < b1 - halo; ++y) {
            const std::uint8_t* o = obstacles.data() + static_cast<std::size_t>(y - b0) * w;
            for (std::size_t x = 0; x < w; ++x)
                run[x] = o[x] != 0 ? std::uint32_t{0} : std::min(run[x] + 1, cap);
            if (y >= y0)
                std::copy(run.begin(), run.end(),
                          vertical.begin() + static_cast<std::ptrdiff_t>(y - y0) * width);
        }
        // Up pass: the nearest obstacle at or below; keep the smaller.
        std::fill(run.begin(), run.end(), cap);
        for (int y = b1 - 1; y >= y0; --y) {
            const std::uint8_t* o = obstacles.data() + static_cast<std::size_t>(y - b0) * w;
            for (std::size_t x = 0; x < w; ++x)
                run[x] = o[x] != 0 ? std::uint32_t{0} : std::min(run[x] + 1, cap);
            if (y < y1) {
                std::uint32_t* v = vertical.data() + static_cast<std::size_t>(y - y0) * w;
                for (std::size_t x = 0; x < w; ++x) v[x] = std::min(v[x], run[x]);
            }
        }
        // Horizontal pass per row: squared distance = min over x' of (x - x')^2 + vertical(x')^2.
        for (int y = y0; y < y1; ++y) {
            const std::uint32_t* v = vertical.data() + static_cast<std::size_t>(y - y0) * w;
            f[0] = outside != 0 ? 0.0 : kInf;
            f[w + 1] = f[0];
            bool any = f[0] == 0.0;
            for (std::size_t x = 0; x < w; ++x) {
                if (v[x] >= cap) {
                    f[x + 1] = kInf;
                } else {
                    f[x + 1] = static_cast<double>(v[x]) * static_cast<double>(v[x]);
                    any = true;
                }
            }
            if (any) {
                env.transform(f, d2);
                const auto lim = static_cast<double>(limit);
                for (std::size_t x = 0; x < w; ++x) row[x] = d2[x + 1] <= lim ? 1 : 0;
            } else {
                std::fill(row.begin(), row.end(), std::uint8_t{0});
            }
            write_row(y, row);
        }
    }
}

}  // namespace offroad::search
