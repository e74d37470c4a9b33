// Path smoother: densification, J and its analytic gradient, guarded gradient descent with
// backtracking, and the clearance/curvature verification of the result.

#include "offroad/smoothing/smoother.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace offroad::smoothing {

using geo::XY;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<XY> densify(const std::vector<XY>& in, double spacing_m) {
    std::vector<XY> out;
    out.reserve(in.size() * 2);
    out.push_back(in.front());
    for (std::size_t k = 1; k < in.size(); ++k) {
        const XY a = out.back();
        const XY b = in[k];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (len <= 1e-9) continue;  // duplicate vertex
        const int pieces = std::max(1, static_cast<int>(std::lround(len / spacing_m)));
        for (int s = 1; s < pieces; ++s) {
            const double t = static_cast<double>(s) / pieces;
            out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
        }
        out.push_back(b);
    }
    if (out.size() == 1 && in.size() > 1) out.push_back(in.back());  // all vertices coincide
    return out;
}

/// Exact traversal of the cells met by segment a-b (cell coordinates = metres / cell_m). Calls
/// visit(i, j) for every cell; stops and returns false as soon as visit returns false.
template <class Visit>
bool traverse(double cell_m, const XY& a, const XY& b, Visit&& visit) {
    const double ux = a.x / cell_m, uy = a.y / cell_m;
    const double vx = b.x / cell_m, vy = b.y / cell_m;
    int i = static_cast<int>(std::floor(ux));
    int j = static_cast<int>(std::floor(uy));
    const int ie = static_cast<int>(std::floor(vx));
    const int je = static_cast<int>(std::floor(vy));
    if (!visit(i, j)) return false;
    const double dx = vx - ux, dy = vy - uy;
    const int sx = dx > 0 ? 1 : -1;
    const int sy = dy > 0 ? 1 : -1;
    double tmx = dx != 0 ? (sx > 0 ? (i + 1 - ux) : (ux - i)) / std::fabs(dx) : kInf;
    double tmy = dy != 0 ? (sy > 0 ? (j + 1 - uy) : (uy - j)) / std::fabs(dy) : kInf;
    const double tdx = dx != 0 ? 1.0 / std::fabs(dx) : kInf;
    const double tdy = dy != 0 ? 1.0 / std::fabs(dy) : kInf;
    const int steps = std::abs(ie - i) + std::abs(je - j);
    for (int s = 0; s < steps; ++s) {
        // Step along the axis whose next cell boundary comes first; never overshoot the end cell.
        const bool step_x = (j == je) || (i != ie && tmx < tmy);
        if (step_x) {
            i += sx;
            tmx += tdx;
        } else {
            j += sy;
            tmy += tdy;
        }
        if (!visit(i, j)) return false;
    }
    return true;
}

bool segment_clear(const local::LocalGrid& g, const XY& a, const XY& b, double clearance_m) {
    return traverse(g.cell_m, a, b, [&](int i, int j) {
        if (i < 0 || j < 0 || i >= g.width || j >= g.height) return false;
        return local::clears(g.distance_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.width) +
                                          static_cast<std::size_t>(i)],
                             clearance_m);
    });
}

bool same(const XY& a, const XY& b) { return a.x == b.x && a.y == b.y; }

/// Puts back (to `old`) both endpoints of every segment of `cand` that is not clear, until all
/// changed segments are clear. Terminates: every pass reverts at least one point or stops.
void guard(const local::LocalGrid& g, double clearance_m, const std::vector<XY>& old, std::vector<XY>& cand) {
    const std::size_t n = cand.size();
    bool changed = true;
    while (changed) {
        changed = false;
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const bool m0 = !same(cand[k], old[k]);
            const bool m1 = !same(cand[k + 1], old[k + 1]);
            if (!m0 && !m1) continue;
            if (segment_clear(g, cand[k], cand[k + 1], clearance_m)) continue;
            cand[k] = old[k];
            cand[k + 1] = old[k + 1];
            changed = true;
        }
    }
}

/// J and (when grad != nullptr) its gradient, with the curvature penalty aimed at kappa_target.
double cost_and_gradient(const VoronoiField& field, const std::vector<XY>& p, double kappa_target,
                         const SmootherParams& prm, std::vector<XY>* grad) {
    const std::size_t n = p.size();
    if (grad != nullptr) grad->assign(n, XY{});
    double jo = 0.0, jk = 0.0, js = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        XY gv;
        jo += field.value_and_gradient(p[i].x, p[i].y, gv);
        if (grad != nullptr) {
            (*grad)[i].x += prm.w_obstacle * gv.x;
            (*grad)[i].y += prm.w_obstacle * gv.y;
        }
    }
    const bool use_k = std::isfinite(kappa_target) && prm.w_curvature != 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const XY a{p[i].x - p[i - 1].x, p[i].y - p[i - 1].y};
        const XY b{p[i + 1].x - p[i].x, p[i + 1].y - p[i].y};
        // Smoothness: |p_{i+1} - 2 p_i + p_{i-1}|^2 = |b - a|^2.
        const XY r{b.x - a.x, b.y - a.y};
        js += r.x * r.x + r.y * r.y;
        if (grad != nullptr) {
            const double w2 = 2.0 * prm.w_smooth;
            (*grad)[i - 1].x += w2 * r.x;
            (*grad)[i - 1].y += w2 * r.y;
            (*grad)[i].x -= 2.0 * w2 * r.x;
            (*grad)[i].y -= 2.0 * w2 * r.y;
            (*grad)[i + 1].x += w2 * r.x;
            (*grad)[i + 1].y += w2 * r.y;
        }
        if (!use_k) continue;
        const double la2 = a.x * a.x + a.y * a.y;
        const double lb2 = b.x * b.x + b.y * b.y;
        if (la2 < 1e-18 || lb2 < 1e-18) continue;
        const double la = std::sqrt(la2), lb = std::sqrt(lb2);
        const double c = a.x * b.y - a.y * b.x;
        const double d = a.x * b.x + a.y * b.y;
        const double phi = std::atan2(c, d);
        const double len = 0.5 * (la + lb);
        const double kappa = phi / len;
        const double e = std::fabs(kappa) - kappa_target;
        if (e <= 0.0) continue;
        jk += e * e;
        if (grad == nullptr) continue;
        // dκ/da = (dφ/da) / L − φ / L^2 · a / (2|a|), likewise for b (exact, not Dolgov's approximation).
        const double g = prm.w_curvature * 2.0 * e * (kappa > 0 ? 1.0 : -1.0);
        const double inv = 1.0 / (la2 * lb2);
        const XY dphi_da{(d * b.y - c * b.x) * inv, (-d * b.x - c * b.y) * inv};
        const XY dphi_db{(-d * a.y - c * a.x) * inv, (d * a.x - c * a.y) * inv};
        const double q = phi / (len * len);
        const XY dk_da{dphi_da.x / len - q * a.x / (2 * la), dphi_da.y / len - q * a.y / (2 * la)};
        const XY dk_db{dphi_db.x / len - q * b.x / (2 * lb), dphi_db.y / len - q * b.y / (2 * lb)};
        (*grad)[i - 1].x -= g * dk_da.x;
        (*grad)[i - 1].y -= g * dk_da.y;
        (*grad)[i].x += g * (dk_da.x - dk_db.x);
        (*grad)[i].y += g * (dk_da.y - dk_db.y);
        (*grad)[i + 1].x += g * dk_db.x;
        (*grad)[i + 1].y += g * dk_db.y;
    }
    return prm.w_obstacle * jo + prm.w_curvature * jk + prm.w_smooth * js;
}

}  // namespace

double discrete_curvature(const std::vector<XY>& p, std::size_t i) {
    if (i == 0 || i + 1 >= p.size()) return 0.0;
    const XY a{p[i].x - p[i - 1].x, p[i].y - p[i - 1].y};
    const XY b{p[i + 1].x - p[i].x, p[i + 1].y - p[i].y};
    const double la = std::hypot(a.x, a.y), lb = std::hypot(b.x, b.y);
    if (la < 1e-9 || lb < 1e-9) return 0.0;
    return std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y) / (0.5 * (la + lb));
}

double smoothing_cost(const VoronoiField& field, const std::vector<XY>& points_m, double kappa_max,
                      const SmootherParams& params) {
    return cost_and_gradient(field, points_m, kappa_max, params, nullptr);
}

double smoothing_cost_and_gradient(const VoronoiField& field, const std::vector<XY>& points_m, double kappa_max,
                                   const SmootherParams& params, std::vector<XY>& grad) {
    return cost_and_gradient(field, points_m, kappa_max, params, &grad);
}

bool path_clear(const local::LocalGrid& grid, const std::vector<XY>& points_m, double clearance_m,
                double* min_distance_m) {
    bool ok = true;
    double mind = kInf;
    auto visit = [&](int i, int j) {
        if (i < 0 || j < 0 || i >= grid.width || j >= grid.height) {
            ok = false;
            mind = std::min(mind, 0.0);
            return true;
        }
        const float df = grid.distance_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.width) +
                                         static_cast<std::size_t>(i)];
        const double d = df;
        mind = std::min(mind, d);
        if (!local::clears(df, clearance_m)) ok = false;
        return true;
    };
    if (points_m.size() == 1) traverse(grid.cell_m, points_m[0], points_m[0], visit);
    for (std::size_t k = 0; k + 1 < points_m.size(); ++k) traverse(grid.cell_m, points_m[k], points_m[k + 1], visit);
    if (min_distance_m != nullptr) *min_distance_m = mind;
    return ok && !points_m.empty();
}

SmoothResult smooth_path(const VoronoiField& field, const local::LocalGrid& grid, const SmoothInput& in,
                         const SmootherParams& prm) {
    if (in.points_m.empty()) throw std::invalid_argument("smooth_path: empty path");
    if (!(prm.spacing_m > 0.0)) throw std::invalid_argument("smooth_path: spacing_m must be > 0");
    if (field.width() != grid.width || field.height() != grid.height)
        throw std::invalid_argument("smooth_path: the Voronoi field was not built on this grid");

    SmoothResult res;
    std::vector<XY> pts = densify(in.points_m, prm.spacing_m);
    const std::size_t n = pts.size();
    const double kappa_target = in.kappa_max * (1.0 - prm.kappa_margin);
    res.cost_before = smoothing_cost(field, pts, in.kappa_max, prm);

    // Fixed points: the endpoints, and points 1 / n-2 for fixed end headings (n >= 1 here).
    std::vector<std::uint8_t> fixed(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool end = i == 0 || i + 1 == n;
        const bool head = n > 2 && ((i == 1 && in.fix_start_heading) || (i + 2 == n && in.fix_end_heading));
        fixed[i] = (end || head) ? 1 : 0;
    }

    const double lo = 1e-6;
    const double hi_x = grid.width * grid.cell_m - 1e-6;
    const double hi_y = grid.height * grid.cell_m - 1e-6;

    // L-BFGS on the free coordinates (fixed points have zero gradient and direction), with a
    // backtracking Armijo search on the guarded step and the displacement capped at max_move_m.
    std::vector<XY> grad, cand, cand_grad, dir, s_new, y_new;
    const auto zero_fixed = [&](std::vector<XY>& v) {
        for (std::size_t i = 0; i < n; ++i)
            if (fixed[i] != 0) v[i] = XY{};
    };
    const auto dot = [n](const std::vector<XY>& u, const std::vector<XY>& v) {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) sum += u[i].x * v[i].x + u[i].y * v[i].y;
        return sum;
    };
    const int m = std::max(1, prm.lbfgs_memory);
    std::vector<std::vector<XY>> S, Y;  // ring buffers of steps and gradient changes
    std::vector<double> rho, alpha_buf(static_cast<std::size_t>(m));
    std::size_t head = 0;  // index of the oldest pair when the buffer is full

    double J = cost_and_gradient(field, pts, kappa_target, prm, &grad);
    zero_fixed(grad);
    int stall = 0;
    int it = 0;
    const bool any_free = std::find(fixed.begin(), fixed.end(), 0) != fixed.end();
    for (; any_free && it < prm.max_iterations; ++it) {
        // Two-loop recursion: dir = -H grad.
        dir = grad;
        const std::size_t k = S.size();
        for (std::size_t q = 0; q < k; ++q) {
            const std::size_t c = (head + k - 1 - q) % k;
            alpha_buf[q] = rho[c] * dot(S[c], dir);
            for (std::size_t i = 0; i < n; ++i) {
                dir[i].x -= alpha_buf[q] * Y[c][i].x;
                dir[i].y -= alpha_buf[q] * Y[c][i].y;
            }
        }
        if (k > 0) {
            const std::size_t c = (head + k - 1) % k;
            const double gamma = dot(S[c], Y[c]) / dot(Y[c], Y[c]);
            for (auto& d : dir) d = {d.x * gamma, d.y * gamma};
        } else {
            for (auto& d : dir) d = {d.x * prm.step, d.y * prm.step};
        }
        for (std::size_t q = k; q-- > 0;) {
            const std::size_t c = (head + k - 1 - q) % k;
            const double beta = rho[c] * dot(Y[c], dir);
            for (std::size_t i = 0; i < n; ++i) {
                dir[i].x += (alpha_buf[q] - beta) * S[c][i].x;
                dir[i].y += (alpha_buf[q] - beta) * S[c][i].y;
            }
        }
        for (auto& d : dir) d = {-d.x, -d.y};
        zero_fixed(dir);
        if (dot(dir, grad) >= 0.0) {  // not a descent direction: restart from steepest descent
            S.clear();
            Y.clear();
            rho.clear();
            head = 0;
            for (std::size_t i = 0; i < n; ++i) dir[i] = {-prm.step * grad[i].x, -prm.step * grad[i].y};
        }
        double dmax = 0.0;
        for (const auto& d : dir) dmax = std::max(dmax, d.x * d.x + d.y * d.y);
        dmax = std::sqrt(dmax);
        if (dmax <= 1e-12) break;
        double t = std::min(1.0, prm.max_move_m / dmax);
        bool accepted = false;
        double J_new = J;
        for (int tries = 0; tries < 20; ++tries, t *= 0.5) {
            cand = pts;
            for (std::size_t i = 0; i < n; ++i) {
                if (fixed[i] != 0) continue;
                cand[i].x = std::clamp(pts[i].x + t * dir[i].x, lo, hi_x);
                cand[i].y = std::clamp(pts[i].y + t * dir[i].y, lo, hi_y);
            }
            guard(grid, in.clearance_m, pts, cand);
            double predicted = 0.0;  // first-order decrease of the (guarded) step
            for (std::size_t i = 0; i < n; ++i)
                predicted += grad[i].x * (pts[i].x - cand[i].x) + grad[i].y * (pts[i].y - cand[i].y);
            if (!(predicted > 0.0)) continue;
            J_new = cost_and_gradient(field, cand, kappa_target, prm, &cand_grad);
            if (J_new <= J - 1e-4 * predicted) {
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            if (S.empty()) break;  // even steepest descent fails: converged or blocked by the guard
            S.clear();
            Y.clear();
            rho.clear();
            head = 0;
            continue;
        }
        zero_fixed(cand_grad);
        s_new.resize(n);
        y_new.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            s_new[i] = {cand[i].x - pts[i].x, cand[i].y - pts[i].y};
            y_new[i] = {cand_grad[i].x - grad[i].x, cand_grad[i].y - grad[i].y};
        }
        const double sy = dot(s_new, y_new);
        if (sy > 1e-12 * std::sqrt(dot(s_new, s_new) * dot(y_new, y_new))) {
            if (static_cast<int>(S.size()) < m) {
                S.push_back(s_new);
                Y.push_back(y_new);
                rho.push_back(1.0 / sy);
            } else {
                S[head].swap(s_new);
                Y[head].swap(y_new);
                rho[head] = 1.0 / sy;
                head = (head + 1) % S.size();
            }
        }
        const double abs_decrease = J - J_new;
        const double rel = abs_decrease / std::max(std::fabs(J), 1e-12);
        pts.swap(cand);
        grad.swap(cand_grad);
        J = J_new;
        if (rel < prm.tolerance || abs_decrease < prm.abs_tolerance_per_point * static_cast<double>(n)) {
            if (++stall >= prm.patience) {
                ++it;
                break;
            }
        } else {
            stall = 0;
        }
    }

    res.iterations = it;
    res.cost_after = smoothing_cost(field, pts, in.kappa_max, prm);
    double maxk = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) maxk = std::max(maxk, std::fabs(discrete_curvature(pts, i)));
    res.max_abs_curvature = maxk;
    double mind = 0.0;
    const bool clear = path_clear(grid, pts, in.clearance_m, &mind);
    res.min_clearance_m = mind;
    res.feasible = clear && (!(maxk > in.kappa_max + 1e-6));
    res.points_m = std::move(pts);
    return res;
}

}  // namespace offroad::smoothing
