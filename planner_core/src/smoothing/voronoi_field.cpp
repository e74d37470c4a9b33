// Voronoi field construction: obstacle labelling, exact nearest-obstacle feature transform,
// Voronoi edge cells, second distance transform, and bilinear interpolation.

#include "offroad/smoothing/voronoi_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "offroad/search/distance_transform.hpp"

namespace offroad::smoothing {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// 8-connected components of blocked cells, labels 1..count (0 = free). Returns the count.
int label_components(const std::vector<std::uint8_t>& blocked, int w, int h, std::vector<std::int32_t>& comp) {
    comp.assign(blocked.size(), 0);
    std::vector<int> stack;
    int count = 0;
    for (int start = 0; start < w * h; ++start) {
        if (blocked[static_cast<std::size_t>(start)] == 0 || comp[static_cast<std::size_t>(start)] != 0) continue;
        ++count;
        comp[static_cast<std::size_t>(start)] = count;
        stack.push_back(start);
        while (!stack.empty()) {
            const int c = stack.back();
            stack.pop_back();
            const int ci = c % w;
            const int cj = c / w;
            for (int dj = -1; dj <= 1; ++dj) {
                const int nj = cj + dj;
                if (nj < 0 || nj >= h) continue;
                for (int di = -1; di <= 1; ++di) {
                    const int ni = ci + di;
                    if (ni < 0 || ni >= w) continue;
                    const auto n = static_cast<std::size_t>(nj) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ni);
                    if (blocked[n] == 0 || comp[n] != 0) continue;
                    comp[n] = count;
                    stack.push_back(static_cast<int>(n));
                }
            }
        }
    }
    return count;
}

/// Exact nearest blocked cell (feature transform) of every cell; writes the label of the
/// component of that cell (0 when there is no blocked cell at all).
void nearest_labels(const std::vector<std::uint8_t>& blocked, const std::vector<std::int32_t>& comp, int w, int h,
                    std::vector<std::int32_t>& label) {
    label.assign(blocked.size(), 0);
    // Column pass: nearest blocked row in the same column (-1: none).
    std::vector<int> nrow(blocked.size(), -1);
    for (int i = 0; i < w; ++i) {
        int last = -1;
        for (int j = 0; j < h; ++j) {
            const auto k = static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
            if (blocked[k] != 0) last = j;
            nrow[k] = last;
        }
        last = -1;
        for (int j = h - 1; j >= 0; --j) {
            const auto k = static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i);
            if (blocked[k] != 0) last = j;
            if (last >= 0 && (nrow[k] < 0 || last - j < j - nrow[k])) nrow[k] = last;
        }
    }
    // Row pass: lower envelope of parabolas (q - p)^2 + f(p) over the columns p with a site.
    std::vector<double> f(static_cast<std::size_t>(w));
    std::vector<int> v(static_cast<std::size_t>(w));
    std::vector<double> z(static_cast<std::size_t>(w) + 1);
    for (int j = 0; j < h; ++j) {
        const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(w);
        int k = -1;
        for (int p = 0; p < w; ++p) {
            const int r = nrow[row + static_cast<std::size_t>(p)];
            if (r < 0) continue;
            const double fp = static_cast<double>(r - j) * static_cast<double>(r - j);
            f[static_cast<std::size_t>(p)] = fp;
            if (k < 0) {
                k = 0;
                v[0] = p;
                z[0] = -kInf;
                z[1] = kInf;
                continue;
            }
            double s = 0.0;
            while (true) {
                const int q = v[static_cast<std::size_t>(k)];
                s = ((fp + static_cast<double>(p) * p) - (f[static_cast<std::size_t>(q)] + static_cast<double>(q) * q)) /
                    (2.0 * (p - q));
                if (s <= z[static_cast<std::size_t>(k)]) {  // never true for k = 0 (z[0] = -inf)
                    --k;
                    continue;
                }
                break;
            }
            ++k;
            v[static_cast<std::size_t>(k)] = p;
            z[static_cast<std::size_t>(k)] = s;
            z[static_cast<std::size_t>(k) + 1] = kInf;
        }
        if (k < 0) continue;  // no blocked cell in the whole grid (all rows are alike)
        int e = 0;
        for (int q = 0; q < w; ++q) {
            while (z[static_cast<std::size_t>(e) + 1] < q) ++e;
            const int p = v[static_cast<std::size_t>(e)];
            const int r = nrow[row + static_cast<std::size_t>(p)];
            label[row + static_cast<std::size_t>(q)] =
                comp[static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(p)];
        }
    }
}

}  // namespace

VoronoiField build_voronoi_field(const local::LocalGrid& grid, double alpha, double d_max_m) {
    if (!(alpha > 0.0)) throw std::invalid_argument("build_voronoi_field: alpha must be > 0");
    if (!(d_max_m > 0.0)) throw std::invalid_argument("build_voronoi_field: d_max_m must be > 0");
    const int w = grid.width;
    const int h = grid.height;
    const std::size_t n = static_cast<std::size_t>(std::max(w, 0)) * static_cast<std::size_t>(std::max(h, 0));
    if (w <= 0 || h <= 0 || grid.blocked.size() != n || grid.distance_m.size() != n)
        throw std::invalid_argument("build_voronoi_field: grid size and its vectors do not match");

    VoronoiField vf;
    vf.width_ = w;
    vf.height_ = h;
    vf.cell_m_ = grid.cell_m;

    std::vector<std::int32_t> comp;
    vf.obstacle_count_ = label_components(grid.blocked, w, h, comp);
    nearest_labels(grid.blocked, comp, w, h, vf.label_);

    vf.edge_.assign(n, 0);
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const std::size_t k = vf.index(i, j);
            if (grid.blocked[k] != 0) continue;
            const std::int32_t l = vf.label_[k];
            const bool edge = (i > 0 && vf.label_[k - 1] != l) || (i + 1 < w && vf.label_[k + 1] != l) ||
                              (j > 0 && vf.label_[k - static_cast<std::size_t>(w)] != l) ||
                              (j + 1 < h && vf.label_[k + static_cast<std::size_t>(w)] != l);
            vf.edge_[k] = edge ? 1 : 0;
        }
    }
    const std::vector<float> dv2 = search::squared_edt(vf.edge_, w, h);
    vf.dv_m_.resize(n);
    vf.vf_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double dv = std::isinf(dv2[k]) ? kInf : std::sqrt(static_cast<double>(dv2[k])) * grid.cell_m;
        vf.dv_m_[k] = static_cast<float>(dv);
        if (grid.blocked[k] != 0) {
            vf.vf_[k] = 1.0f;
            continue;
        }
        const double d_o = grid.distance_m[k];
        if (d_o >= d_max_m) {
            vf.vf_[k] = 0.0f;
            continue;
        }
        const double voronoi_factor = std::isinf(dv) ? 1.0 : (dv + d_o > 0.0 ? dv / (d_o + dv) : 1.0);
        const double r = (d_o - d_max_m) / d_max_m;
        vf.vf_[k] = static_cast<float>(alpha / (alpha + d_o) * voronoi_factor * r * r);
    }
    return vf;
}

double VoronoiField::value_and_gradient(double x_m, double y_m, geo::XY& grad) const {
    const double fx = std::clamp(x_m / cell_m_ - 0.5, 0.0, static_cast<double>(width_ - 1));
    const double fy = std::clamp(y_m / cell_m_ - 0.5, 0.0, static_cast<double>(height_ - 1));
    const int i0 = std::min(static_cast<int>(fx), std::max(0, width_ - 2));
    const int j0 = std::min(static_cast<int>(fy), std::max(0, height_ - 2));
    const int i1 = std::min(i0 + 1, width_ - 1);
    const int j1 = std::min(j0 + 1, height_ - 1);
    const double tx = fx - i0;
    const double ty = fy - j0;
    const double v00 = vf_[index(i0, j0)];
    const double v10 = vf_[index(i1, j0)];
    const double v01 = vf_[index(i0, j1)];
    const double v11 = vf_[index(i1, j1)];
    // Outside the clamped range the interpolant is constant along that axis.
    const bool in_x = x_m / cell_m_ - 0.5 > 0.0 && x_m / cell_m_ - 0.5 < width_ - 1;
    const bool in_y = y_m / cell_m_ - 0.5 > 0.0 && y_m / cell_m_ - 0.5 < height_ - 1;
    grad.x = in_x ? ((1 - ty) * (v10 - v00) + ty * (v11 - v01)) / cell_m_ : 0.0;
    grad.y = in_y ? ((1 - tx) * (v01 - v00) + tx * (v11 - v10)) / cell_m_ : 0.0;
    return (1 - ty) * ((1 - tx) * v00 + tx * v10) + ty * ((1 - tx) * v01 + tx * v11);
}

double VoronoiField::value(double x_m, double y_m) const {
    geo::XY g;
    return value_and_gradient(x_m, y_m, g);
}

geo::XY VoronoiField::gradient(double x_m, double y_m) const {
    geo::XY g;
    value_and_gradient(x_m, y_m, g);
    return g;
}

}  // namespace offroad::smoothing
