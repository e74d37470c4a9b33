// Path smoother: densification, J and its analytic gradient, L-BFGS iterations with a guarded
// backtracking line search, and the clearance/curvature verification of the result.

#include "offroad/smoothing/smoother.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "offroad/collision/checker.hpp"

namespace offroad::smoothing {

using geo::XY;

namespace {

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

bool same(const XY& a, const XY& b) {
    return a.x == b.x && a.y == b.y;
}

/// The step guard: puts back (to `old`) both endpoints of every segment of `cand` that is not
/// clear (collision::LocalChecker::segment_free: every cell the segment passes through is inside
/// the grid and clears the clearance), until all changed segments are clear. Terminates: every
/// pass reverts at least one point or stops.
void guard(const collision::LocalChecker& checker, const std::vector<XY>& old,
           std::vector<XY>& cand) {
    const std::size_t n = cand.size();
    bool changed = true;
    while (changed) {
        changed = false;
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const bool m0 = !same(cand[k], old[k]);
            const bool m1 = !same(cand[k + 1], old[k + 1]);
            if (!m0 && !m1) continue;
            if (checker.segment_free(cand[k], cand[k + 1])) continue;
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
        // dκ/da = (dφ/da) / L − φ / L^2 · a / (2|a|), likewise for b (exact, not Dolgov's
        // approximation).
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

double smoothing_cost_and_gradient(const VoronoiField& field, const std::vector<XY>& points_m,
                                   double kappa_max, const SmootherParams& params,
                                   std::vector<XY>& grad) {
    return cost_and_gradient(field, points_m, kappa_max, params, &grad);
}

bool path_clear(const local::LocalGrid& grid, const std::vector<XY>& points_m, double clearance_m,
                double* min_distance_m) {
    return collision::LocalChecker(grid, clearance_m).polyline_free(points_m, min_distance_m);
}

namespace {

double dot(const std::vector<XY>& u, const std::vector<XY>& v) {
    double sum = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) sum += u[i].x * v[i].x + u[i].y * v[i].y;
    return sum;
}

/// Fixed points: the endpoints, and points 1 / n-2 for fixed end headings (n >= 1).
std::vector<std::uint8_t> fixed_points(std::size_t n, const SmoothInput& in) {
    std::vector<std::uint8_t> fixed(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool end = i == 0 || i + 1 == n;
        const bool head =
            n > 2 && ((i == 1 && in.fix_start_heading) || (i + 2 == n && in.fix_end_heading));
        fixed[i] = (end || head) ? 1 : 0;
    }
    return fixed;
}

/// The L-BFGS memory: the last m (step, gradient change) pairs in a ring buffer, and the
/// two-loop recursion that turns a gradient into a search direction.
class LbfgsMemory {
  public:
    explicit LbfgsMemory(int m) : m_(std::max(1, m)), alpha_(static_cast<std::size_t>(m_)) {}

    bool empty() const { return S_.empty(); }
    void clear() {
        S_.clear();
        Y_.clear();
        rho_.clear();
        head_ = 0;
    }
    /// dir = -H grad, H the inverse-Hessian estimate of the pairs (scaled by the newest pair's
    /// s.y / y.y; with no pairs H = step I).
    void direction(const std::vector<XY>& grad, double step, std::vector<XY>& dir) {
        dir = grad;
        const std::size_t k = S_.size();
        const std::size_t n = dir.size();
        for (std::size_t q = 0; q < k; ++q) {
            const std::size_t c = (head_ + k - 1 - q) % k;
            alpha_[q] = rho_[c] * dot(S_[c], dir);
            for (std::size_t i = 0; i < n; ++i) {
                dir[i].x -= alpha_[q] * Y_[c][i].x;
                dir[i].y -= alpha_[q] * Y_[c][i].y;
            }
        }
        if (k > 0) {
            const std::size_t c = (head_ + k - 1) % k;
            const double gamma = dot(S_[c], Y_[c]) / dot(Y_[c], Y_[c]);
            for (auto& d : dir) d = {d.x * gamma, d.y * gamma};
        } else {
            for (auto& d : dir) d = {d.x * step, d.y * step};
        }
        for (std::size_t q = k; q-- > 0;) {
            const std::size_t c = (head_ + k - 1 - q) % k;
            const double beta = rho_[c] * dot(Y_[c], dir);
            for (std::size_t i = 0; i < n; ++i) {
                dir[i].x += (alpha_[q] - beta) * S_[c][i].x;
                dir[i].y += (alpha_[q] - beta) * S_[c][i].y;
            }
        }
        for (auto& d : dir) d = {-d.x, -d.y};
    }
    /// Keeps the pair (s, y) when s.y > 1e-12 |s| |y| (the curvature condition), replacing the
    /// oldest one when the memory is full. s and y may be swapped out (their contents are spent).
    void add(std::vector<XY>& s, std::vector<XY>& y) {
        const double sy = dot(s, y);
        if (!(sy > 1e-12 * std::sqrt(dot(s, s) * dot(y, y)))) return;
        if (static_cast<int>(S_.size()) < m_) {
            S_.push_back(s);
            Y_.push_back(y);
            rho_.push_back(1.0 / sy);
        } else {
            S_[head_].swap(s);
            Y_[head_].swap(y);
            rho_[head_] = 1.0 / sy;
            head_ = (head_ + 1) % S_.size();
        }
    }

  private:
    int m_;
    std::vector<std::vector<XY>> S_, Y_;  // steps and gradient changes
    std::vector<double> rho_, alpha_;
    std::size_t head_ = 0;  // index of the oldest pair when the buffer is full
};

/// What one smoothing run minimises over, and where its points may go.
struct Problem {
    const VoronoiField& field;
    const collision::LocalChecker& checker;  ///< the step guard's clearance test
    const SmootherParams& prm;
    const std::vector<std::uint8_t>& fixed;
    double kappa_target;    ///< the curvature penalty's aim, kappa_max (1 - kappa_margin)
    double lo, hi_x, hi_y;  ///< candidate coordinates are clamped into [lo, hi] (local metres)

    void zero_fixed(std::vector<XY>& v) const {
        for (std::size_t i = 0; i < v.size(); ++i)
            if (fixed[i] != 0) v[i] = XY{};
    }
};

/// Backtracking (Armijo) line search along dir from pts, starting at t0 and halving up to 20
/// times: each candidate is clamped into the grid and guarded (guard()), and is accepted when
/// its guarded step decreases J by at least 1e-4 of the first-order prediction. On success
/// `cand`, `cand_grad` and `J_new` hold the accepted point, its gradient and cost.
bool line_search(const Problem& pb, const std::vector<XY>& pts, const std::vector<XY>& grad,
                 const std::vector<XY>& dir, double J, double t0, std::vector<XY>& cand,
                 std::vector<XY>& cand_grad, double& J_new) {
    const std::size_t n = pts.size();
    double t = t0;
    for (int tries = 0; tries < 20; ++tries, t *= 0.5) {
        cand = pts;
        for (std::size_t i = 0; i < n; ++i) {
            if (pb.fixed[i] != 0) continue;
            cand[i].x = std::clamp(pts[i].x + t * dir[i].x, pb.lo, pb.hi_x);
            cand[i].y = std::clamp(pts[i].y + t * dir[i].y, pb.lo, pb.hi_y);
        }
        guard(pb.checker, pts, cand);
        double predicted = 0.0;  // first-order decrease of the (guarded) step
        for (std::size_t i = 0; i < n; ++i)
            predicted += grad[i].x * (pts[i].x - cand[i].x) + grad[i].y * (pts[i].y - cand[i].y);
        if (!(predicted > 0.0)) continue;
        J_new = cost_and_gradient(pb.field, cand, pb.kappa_target, pb.prm, &cand_grad);
        if (J_new <= J - 1e-4 * predicted) return true;
    }
    return false;
}

/// L-BFGS iterations on the free coordinates of pts (fixed points have zero gradient and
/// direction), each a guarded line search with the displacement capped at max_move_m. Stops
/// after max_iterations, when no step decreases J, or after `patience` iterations that decrease
/// J by less than the tolerances. Returns the number of iterations.
int minimise(const Problem& pb, std::vector<XY>& pts) {
    const SmootherParams& prm = pb.prm;
    const std::size_t n = pts.size();
    std::vector<XY> grad, cand, cand_grad, dir, s_new, y_new;
    LbfgsMemory memory(prm.lbfgs_memory);
    double J = cost_and_gradient(pb.field, pts, pb.kappa_target, prm, &grad);
    pb.zero_fixed(grad);
    int stall = 0;
    int it = 0;
    const bool any_free = std::find(pb.fixed.begin(), pb.fixed.end(), 0) != pb.fixed.end();
    for (; any_free && it < prm.max_iterations; ++it) {
        memory.direction(grad, prm.step, dir);
        pb.zero_fixed(dir);
        if (dot(dir, grad) >= 0.0) {  // not a descent direction: restart from steepest descent
            memory.clear();
            for (std::size_t i = 0; i < n; ++i)
                dir[i] = {-prm.step * grad[i].x, -prm.step * grad[i].y};
        }
        double dmax = 0.0;
        for (const auto& d : dir) dmax = std::max(dmax, d.x * d.x + d.y * d.y);
        dmax = std::sqrt(dmax);
        if (dmax <= 1e-12) break;
        double J_new = J;
        if (!line_search(pb, pts, grad, dir, J, std::min(1.0, prm.max_move_m / dmax), cand,
                         cand_grad, J_new)) {
            if (memory.empty())
                break;  // even steepest descent fails: converged or blocked by the guard
            memory.clear();
            continue;
        }
        pb.zero_fixed(cand_grad);
        s_new.resize(n);
        y_new.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            s_new[i] = {cand[i].x - pts[i].x, cand[i].y - pts[i].y};
            y_new[i] = {cand_grad[i].x - grad[i].x, cand_grad[i].y - grad[i].y};
        }
        memory.add(s_new, y_new);
        const double abs_decrease = J - J_new;
        const double rel = abs_decrease / std::max(std::fabs(J), 1e-12);
        pts.swap(cand);
        grad.swap(cand_grad);
        J = J_new;
        if (rel < prm.tolerance ||
            abs_decrease < prm.abs_tolerance_per_point * static_cast<double>(n)) {
            if (++stall >= prm.patience) {
                ++it;
                break;
            }
        } else {
            stall = 0;
        }
    }
    return it;
}

/// The verification of a smoothed path: costs, curvature and clearance (path_clear), into res.
void verify(const VoronoiField& field, const local::LocalGrid& grid, const SmoothInput& in,
            const SmootherParams& prm, std::vector<XY> pts, SmoothResult& res) {
    res.cost_after = smoothing_cost(field, pts, in.kappa_max, prm);
    double maxk = 0.0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
        maxk = std::max(maxk, std::fabs(discrete_curvature(pts, i)));
    res.max_abs_curvature = maxk;
    double mind = 0.0;
    const bool clear = path_clear(grid, pts, in.clearance_m, &mind);
    res.min_clearance_m = mind;
    res.feasible = clear && (!(maxk > in.kappa_max + 1e-6));
    res.points_m = std::move(pts);
}

}  // namespace

SmoothResult smooth_path(const VoronoiField& field, const local::LocalGrid& grid,
                         const SmoothInput& in, const SmootherParams& prm) {
    if (in.points_m.empty()) throw std::invalid_argument("smooth_path: empty path");
    if (!(prm.spacing_m > 0.0)) throw std::invalid_argument("smooth_path: spacing_m must be > 0");
    if (field.width() != grid.width || field.height() != grid.height)
        throw std::invalid_argument("smooth_path: the Voronoi field was not built on this grid");

    SmoothResult res;
    std::vector<XY> pts = densify(in.points_m, prm.spacing_m);
    res.cost_before = smoothing_cost(field, pts, in.kappa_max, prm);
    const std::vector<std::uint8_t> fixed = fixed_points(pts.size(), in);
    const collision::LocalChecker checker(grid, in.clearance_m);
    const Problem problem{field,
                          checker,
                          prm,
                          fixed,
                          in.kappa_max * (1.0 - prm.kappa_margin),
                          1e-6,
                          grid.width * grid.cell_m - 1e-6,
                          grid.height * grid.cell_m - 1e-6};
    res.iterations = minimise(problem, pts);
    verify(field, grid, in, prm, std::move(pts), res);
    return res;
}

}  // namespace offroad::smoothing
