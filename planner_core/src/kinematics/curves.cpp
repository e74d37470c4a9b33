// Dubins and Reeds–Shepp shortest curves. Both work in normalised coordinates: the goal expressed
// in the start's frame and divided by rho, so the start is (0, 0, 0) and the turning radius is 1.
#include "offroad/kinematics/curves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace offroad::kinematics {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHalfPi = 0.5 * std::numbers::pi;
/// Tolerance (normalised units) for sign conditions and for snapping angles onto 0 / 2 pi.
constexpr double kZero = 1e-10;
/// A candidate whose integrated end misses the goal by more than this (normalised) is rejected.
constexpr double kVerifyTol = 1e-7;

/// Angle in [0, 2 pi), values within kZero of 0 or 2 pi snapped to 0.
double mod2pi(double a) {
    double r = std::fmod(a, kTwoPi);
    if (r < 0.0) r += kTwoPi;
    if (r < kZero || r > kTwoPi - kZero) r = 0.0;
    return r;
}

/// Normalised candidate: kinds and lengths in units of rho.
struct Word {
    std::array<SegmentKind, 5> kind{};
    std::array<double, 5> len{};
    int n = 0;

    void add(SegmentKind k, double l) {
        kind[static_cast<std::size_t>(n)] = k;
        len[static_cast<std::size_t>(n)] = l;
        ++n;
    }
    double total() const {
        double s = 0.0;
        for (int i = 0; i < n; ++i) s += std::abs(len[static_cast<std::size_t>(i)]);
        return s;
    }
};

double unit_curvature(SegmentKind k) {
    return k == SegmentKind::left ? 1.0 : (k == SegmentKind::right ? -1.0 : 0.0);
}

/// Integrates a normalised word from (0, 0, 0) and checks it reaches (x, y, phi).
bool reaches(const Word& w, double x, double y, double phi) {
    Pose2 p;
    for (int i = 0; i < w.n; ++i)
        p = advance(p, unit_curvature(w.kind[static_cast<std::size_t>(i)]), w.len[static_cast<std::size_t>(i)]);
    return std::abs(p.x_m - x) < kVerifyTol && std::abs(p.y_m - y) < kVerifyTol &&
           std::abs(wrap_angle(p.theta_rad - phi)) < kVerifyTol;
}

/// Goal of (a -> b) in a's frame, divided by rho.
struct Normalised {
    double x, y, phi;
};
Normalised normalise(const Pose2& a, const Pose2& b, double rho) {
    const double dx = (b.x_m - a.x_m) / rho;
    const double dy = (b.y_m - a.y_m) / rho;
    const double c = std::cos(a.theta_rad);
    const double s = std::sin(a.theta_rad);
    return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(b.theta_rad - a.theta_rad)};
}

bool finite_pose(const Pose2& p) {
    return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.theta_rad);
}

/// Keeps the shortest of the candidates offered (optionally only those that verify).
class Best {
public:
    Best(double x, double y, double phi, bool verify) : x_(x), y_(y), phi_(phi), verify_(verify) {}
    void offer(const Word& w) {
        const double t = w.total();
        if (!(t < best_len_)) return;
        if (verify_ && !reaches(w, x_, y_, phi_)) return;
        best_len_ = t;
        best_ = w;
    }
    bool found() const { return best_len_ < std::numeric_limits<double>::infinity(); }
    double length() const { return best_len_; }
    const Word& word() const { return best_; }

private:
    double x_, y_, phi_;
    bool verify_;
    double best_len_ = std::numeric_limits<double>::infinity();
    Word best_;
};

// ------------------------------------------------------------------------------------------------
// Dubins, by circle geometry. Start circles: left centre (0, 1), right centre (0, -1). Goal
// circles: left (x - sin phi, y + cos phi), right (x + sin phi, y - cos phi). On a left circle the
// heading at point p is angle(p - c) + pi/2, on a right circle angle(p - c) - pi/2.

void dubins_candidates(double x, double y, double phi, Best& best) {
    using K = SegmentKind;
    const double sp = std::sin(phi);
    const double cp = std::cos(phi);
    const double l0x = 0.0, l0y = 1.0, r0x = 0.0, r0y = -1.0;
    const double l1x = x - sp, l1y = y + cp, r1x = x + sp, r1y = y - cp;

    auto word3 = [&](K a, double la, K b, double lb, K c, double lc) {
        Word w;
        w.add(a, la);
        w.add(b, lb);
        w.add(c, lc);
        best.offer(w);
    };

    {  // LSL: the straight is parallel to the centre line.
        const double vx = l1x - l0x, vy = l1y - l0y;
        const double d = std::hypot(vx, vy);
        const double psi = d < kZero ? 0.0 : std::atan2(vy, vx);
        word3(K::left, mod2pi(psi), K::straight, d, K::left, mod2pi(phi - psi));
    }
    {  // RSR
        const double vx = r1x - r0x, vy = r1y - r0y;
        const double d = std::hypot(vx, vy);
        const double psi = d < kZero ? 0.0 : std::atan2(vy, vx);
        word3(K::right, mod2pi(-psi), K::straight, d, K::right, mod2pi(psi - phi));
    }
    {  // LSR: inner tangent, centre vector = rotate((s, -2), psi).
        const double vx = r1x - l0x, vy = r1y - l0y;
        const double d2 = vx * vx + vy * vy;
        if (d2 >= 4.0) {
            const double s = std::sqrt(d2 - 4.0);
            const double psi = std::atan2(vy, vx) + std::atan2(2.0, s);
            word3(K::left, mod2pi(psi), K::straight, s, K::right, mod2pi(psi - phi));
        }
    }
    {  // RSL: centre vector = rotate((s, 2), psi).
        const double vx = l1x - r0x, vy = l1y - r0y;
        const double d2 = vx * vx + vy * vy;
        if (d2 >= 4.0) {
            const double s = std::sqrt(d2 - 4.0);
            const double psi = std::atan2(vy, vx) - std::atan2(2.0, s);
            word3(K::right, mod2pi(-psi), K::straight, s, K::left, mod2pi(phi - psi));
        }
    }
    // CCC: a middle circle of the other direction touching both (centres 2 apart), two choices.
    auto ccc = [&](bool left_outer) {
        const double c0x = left_outer ? l0x : r0x, c0y = left_outer ? l0y : r0y;
        const double c1x = left_outer ? l1x : r1x, c1y = left_outer ? l1y : r1y;
        const double vx = c1x - c0x, vy = c1y - c0y;
        const double d = std::hypot(vx, vy);
        if (d > 4.0 || d < kZero) return;
        const double h = std::sqrt(std::max(0.0, 4.0 - 0.25 * d * d));
        const double nx = -vy / d, ny = vx / d;
        for (const double sign : {1.0, -1.0}) {
            const double mx = 0.5 * (c0x + c1x) + sign * h * nx;
            const double my = 0.5 * (c0y + c1y) + sign * h * ny;
            const double a1 = std::atan2(my - c0y, mx - c0x);
            const double a2 = std::atan2(my - c1y, mx - c1x);
            if (left_outer) {  // LRL
                const double h1 = a1 + kHalfPi, h2 = a2 + kHalfPi;
                word3(K::left, mod2pi(h1), K::right, mod2pi(h1 - h2), K::left, mod2pi(phi - h2));
            } else {  // RLR
                const double h1 = a1 - kHalfPi, h2 = a2 - kHalfPi;
                word3(K::right, mod2pi(-h1), K::left, mod2pi(h2 - h1), K::right, mod2pi(h2 - phi));
            }
        }
    };
    ccc(true);
    ccc(false);
}

// ------------------------------------------------------------------------------------------------
// Reeds–Shepp (formulas 8.1–8.11 of Reeds & Shepp 1990). Each base word is solved for a goal
// (x, y, phi) with the start at the origin; the other words come from the symmetries:
//   time-flip  (x, y, phi) -> (-x, y, -phi): all lengths negated;
//   reflection (x, y, phi) -> (x, -y, -phi): left and right swapped;
//   backwards  (x, y, phi) -> (x cos phi + y sin phi, x sin phi - y cos phi, phi): order reversed.
// Angles are wrapped to (-pi, pi] and each word has sign conditions on its lengths.

struct Base {  // a base word solution: up to 5 normalised lengths with kinds
    std::array<SegmentKind, 5> kind{};
    std::array<double, 5> len{};
    int n = 0;
};

void polar(double x, double y, double& r, double& theta) {
    r = std::hypot(x, y);
    theta = std::atan2(y, x);
}

void tau_omega(double u, double v, double xi, double eta, double phi, double& tau, double& omega) {
    const double delta = wrap_angle(u - v);
    const double a = std::sin(u) - std::sin(delta);
    const double b = std::cos(u) - std::cos(delta) - 1.0;
    const double t1 = std::atan2(eta * a - xi * b, xi * a + eta * b);
    const double t2 = 2.0 * (std::cos(delta) - std::cos(v) - std::cos(u)) + 3.0;
    tau = t2 < 0.0 ? wrap_angle(t1 + kPi) : wrap_angle(t1);
    omega = wrap_angle(tau - u + v - phi);
}

using K = SegmentKind;

// 8.1 L+ S+ L+
bool lp_sp_lp(double x, double y, double phi, Base& out) {
    double u, t;
    polar(x - std::sin(phi), y - 1.0 + std::cos(phi), u, t);
    if (t < -kZero) return false;
    const double v = wrap_angle(phi - t);
    if (v < -kZero) return false;
    out = {{K::left, K::straight, K::left}, {t, u, v}, 3};
    return true;
}

// 8.2 L+ S+ R+
bool lp_sp_rp(double x, double y, double phi, Base& out) {
    double u1, t1;
    polar(x + std::sin(phi), y - 1.0 - std::cos(phi), u1, t1);
    const double u1sq = u1 * u1;
    if (u1sq < 4.0) return false;
    const double u = std::sqrt(u1sq - 4.0);
    const double t = wrap_angle(t1 + std::atan2(2.0, u));
    const double v = wrap_angle(t - phi);
    if (t < -kZero || v < -kZero) return false;
    out = {{K::left, K::straight, K::right}, {t, u, v}, 3};
    return true;
}

// 8.3 L+ R- L (C|C|C, C|CC, CC|C by the sign of v)
bool lp_rm_l(double x, double y, double phi, Base& out) {
    const double xi = x - std::sin(phi);
    const double eta = y - 1.0 + std::cos(phi);
    double u1, theta;
    polar(xi, eta, u1, theta);
    if (u1 > 4.0) return false;
    const double u = -2.0 * std::asin(0.25 * u1);
    const double t = wrap_angle(theta + 0.5 * u + kPi);
    const double v = wrap_angle(phi - t + u);
    if (t < -kZero || u > kZero) return false;
    out = {{K::left, K::right, K::left}, {t, u, v}, 3};
    return true;
}

// 8.7 L+ R+u L-u R-
bool lp_rup_lum_rm(double x, double y, double phi, Base& out) {
    const double xi = x + std::sin(phi);
    const double eta = y - 1.0 - std::cos(phi);
    const double rho = 0.25 * (2.0 + std::hypot(xi, eta));
    if (rho > 1.0) return false;
    const double u = std::acos(rho);
    double t, v;
    tau_omega(u, -u, xi, eta, phi, t, v);
    if (t < -kZero || v > kZero) return false;
    out = {{K::left, K::right, K::left, K::right}, {t, u, -u, v}, 4};
    return true;
}

// 8.8 L+ R-u L-u R+
bool lp_rum_lum_rp(double x, double y, double phi, Base& out) {
    const double xi = x + std::sin(phi);
    const double eta = y - 1.0 - std::cos(phi);
    const double rho = (20.0 - xi * xi - eta * eta) / 16.0;
    if (rho < 0.0 || rho > 1.0) return false;
    const double u = -std::acos(rho);
    if (u < -kHalfPi) return false;
    double t, v;
    tau_omega(u, u, xi, eta, phi, t, v);
    if (t < -kZero || v < -kZero) return false;
    out = {{K::left, K::right, K::left, K::right}, {t, u, u, v}, 4};
    return true;
}

// 8.9 L+ R-(pi/2) S- L-
bool lp_rm_sm_lm(double x, double y, double phi, Base& out) {
    const double xi = x - std::sin(phi);
    const double eta = y - 1.0 + std::cos(phi);
    double rho, theta;
    polar(xi, eta, rho, theta);
    if (rho < 2.0) return false;
    const double r = std::sqrt(rho * rho - 4.0);
    const double u = 2.0 - r;
    const double t = wrap_angle(theta + std::atan2(r, -2.0));
    const double v = wrap_angle(phi - kHalfPi - t);
    if (t < -kZero || u > kZero || v > kZero) return false;
    out = {{K::left, K::right, K::straight, K::left}, {t, -kHalfPi, u, v}, 4};
    return true;
}

// 8.10 L+ R-(pi/2) S- R-
bool lp_rm_sm_rm(double x, double y, double phi, Base& out) {
    const double xi = x + std::sin(phi);
    const double eta = y - 1.0 - std::cos(phi);
    double rho, theta;
    polar(xi, eta, rho, theta);
    if (rho < 2.0) return false;
    const double t = wrap_angle(theta + kHalfPi);
    const double u = 2.0 - rho;
    const double v = wrap_angle(t + kHalfPi - phi);
    if (t < -kZero || u > kZero || v > kZero) return false;
    out = {{K::left, K::right, K::straight, K::right}, {t, -kHalfPi, u, v}, 4};
    return true;
}

// 8.11 L+ R-(pi/2) S- L-(pi/2) R+
bool lp_rm_slm_rp(double x, double y, double phi, Base& out) {
    const double xi = x + std::sin(phi);
    const double eta = y - 1.0 - std::cos(phi);
    double rho, theta;
    polar(xi, eta, rho, theta);
    if (rho < 2.0) return false;
    const double u = 4.0 - std::sqrt(rho * rho - 4.0);
    if (u > kZero) return false;
    const double t = wrap_angle(std::atan2((4.0 - u) * xi - 2.0 * eta, -2.0 * xi + (u - 4.0) * eta));
    const double v = wrap_angle(t - phi);
    if (t < -kZero || v < -kZero) return false;
    out = {{K::left, K::right, K::straight, K::left, K::right}, {t, -kHalfPi, u, -kHalfPi, v}, 5};
    return true;
}

using BaseFn = bool (*)(double, double, double, Base&);

SegmentKind swap_lr(SegmentKind k) {
    return k == K::left ? K::right : (k == K::right ? K::left : K::straight);
}

/// Offers the base word solved under the four time-flip / reflection symmetries (and, when
/// `backwards`, under the backwards transformation too).
void offer_symmetric(BaseFn fn, double x, double y, double phi, bool backwards, Best& best) {
    double bx = x, by = y;
    if (backwards) {
        const double c = std::cos(phi), s = std::sin(phi);
        bx = x * c + y * s;
        by = x * s - y * c;
    }
    for (int sym = 0; sym < 4; ++sym) {
        const bool flip = (sym & 1) != 0;
        const bool reflect = (sym & 2) != 0;
        const double sx = flip ? -bx : bx;
        const double sy = reflect ? -by : by;
        const double sphi = (flip != reflect) ? -phi : phi;
        Base b;
        if (!fn(sx, sy, sphi, b)) continue;
        Word w;
        for (int i = 0; i < b.n; ++i) {
            const int j = backwards ? b.n - 1 - i : i;
            const SegmentKind k = reflect ? swap_lr(b.kind[static_cast<std::size_t>(j)]) : b.kind[static_cast<std::size_t>(j)];
            const double l = flip ? -b.len[static_cast<std::size_t>(j)] : b.len[static_cast<std::size_t>(j)];
            w.add(k, l);
        }
        best.offer(w);
    }
}

void reeds_shepp_candidates(double x, double y, double phi, Best& best) {
    // CSC
    offer_symmetric(lp_sp_lp, x, y, phi, false, best);
    offer_symmetric(lp_sp_rp, x, y, phi, false, best);
    // CCC
    offer_symmetric(lp_rm_l, x, y, phi, false, best);
    offer_symmetric(lp_rm_l, x, y, phi, true, best);
    // CCCC
    offer_symmetric(lp_rup_lum_rm, x, y, phi, false, best);
    offer_symmetric(lp_rum_lum_rp, x, y, phi, false, best);
    // CCSC
    offer_symmetric(lp_rm_sm_lm, x, y, phi, false, best);
    offer_symmetric(lp_rm_sm_rm, x, y, phi, false, best);
    offer_symmetric(lp_rm_sm_lm, x, y, phi, true, best);
    offer_symmetric(lp_rm_sm_rm, x, y, phi, true, best);
    // CCSCC
    offer_symmetric(lp_rm_slm_rp, x, y, phi, false, best);
}

Curve build(CurveFamily family, const Pose2& a, const Pose2& b, double rho, bool reverse_ok) {
    Curve c;
    c.family = family;
    c.start = a;
    c.goal = b;
    c.rho_m = rho;
    if (!(rho > 0.0) || !std::isfinite(rho) || !finite_pose(a) || !finite_pose(b)) return c;
    const Normalised n = normalise(a, b, rho);
    Best best(n.x, n.y, n.phi, true);
    if (reverse_ok)
        reeds_shepp_candidates(n.x, n.y, n.phi, best);
    else
        dubins_candidates(n.x, n.y, n.phi, best);
    if (!best.found()) return c;  // cannot happen for finite input (LSL / RSR always exist)
    const Word& w = best.word();
    for (int i = 0; i < w.n; ++i) {
        const double l = w.len[static_cast<std::size_t>(i)];
        if (std::abs(l) < 1e-12) continue;  // rounding residue of a zero-length segment
        c.segments[static_cast<std::size_t>(c.segment_count++)] = {w.kind[static_cast<std::size_t>(i)], l * rho};
    }
    c.valid = true;
    return c;
}

}  // namespace

double wrap_angle(double a) {
    if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
    double r = std::fmod(a + std::numbers::pi, kTwoPi);
    if (r < 0.0) r += kTwoPi;
    r -= std::numbers::pi;
    return r <= -std::numbers::pi ? r + kTwoPi : r;
}

Pose2 advance(const Pose2& p, double curvature, double s) {
    const double th1 = p.theta_rad + curvature * s;
    if (std::abs(curvature * s) < 1e-9) {
        // Straight or nearly so: second-order expansion about the mid heading (exact for 0).
        const double mid = p.theta_rad + 0.5 * curvature * s;
        return {p.x_m + s * std::cos(mid), p.y_m + s * std::sin(mid), th1};
    }
    return {p.x_m + (std::sin(th1) - std::sin(p.theta_rad)) / curvature,
            p.y_m + (std::cos(p.theta_rad) - std::cos(th1)) / curvature, th1};
}

double Curve::length_m() const {
    double s = 0.0;
    for (int i = 0; i < segment_count; ++i) s += std::abs(segments[static_cast<std::size_t>(i)].length_m);
    return s;
}

double Curve::curvature_of(const CurveSegment& s) const {
    return unit_curvature(s.kind) / rho_m;
}

std::string Curve::word() const {
    std::string w;
    for (int i = 0; i < segment_count; ++i) {
        const CurveSegment& s = segments[static_cast<std::size_t>(i)];
        w += s.kind == K::left ? 'L' : (s.kind == K::right ? 'R' : 'S');
        w += s.length_m < 0.0 ? '-' : '+';
    }
    return w;
}

Pose2 Curve::end_pose() const {
    Pose2 p = start;
    for (int i = 0; i < segment_count; ++i) {
        const CurveSegment& s = segments[static_cast<std::size_t>(i)];
        p = advance(p, curvature_of(s), s.length_m);
    }
    return p;
}

std::vector<PathPoint> Curve::sample(double step_m) const {
    std::vector<PathPoint> out;
    if (!(step_m > 0.0)) throw std::invalid_argument("Curve::sample: step_m must be > 0");
    if (valid) out.reserve(static_cast<std::size_t>(length_m() / step_m) + segment_count + 2);
    visit(step_m, [&](const PathPoint& p) {
        out.push_back(p);
        return true;
    });
    return out;
}

Curve dubins_shortest(const Pose2& a, const Pose2& b, double rho_m) {
    return build(CurveFamily::dubins, a, b, rho_m, false);
}

Curve reeds_shepp_shortest(const Pose2& a, const Pose2& b, double rho_m) {
    return build(CurveFamily::reeds_shepp, a, b, rho_m, true);
}

double dubins_length(const Pose2& a, const Pose2& b, double rho_m) {
    if (!(rho_m > 0.0)) return std::numeric_limits<double>::infinity();
    const Normalised n = normalise(a, b, rho_m);
    Best best(n.x, n.y, n.phi, false);
    dubins_candidates(n.x, n.y, n.phi, best);
    return best.length() * rho_m;
}

double reeds_shepp_length(const Pose2& a, const Pose2& b, double rho_m) {
    if (!(rho_m > 0.0)) return std::numeric_limits<double>::infinity();
    const Normalised n = normalise(a, b, rho_m);
    Best best(n.x, n.y, n.phi, false);
    reeds_shepp_candidates(n.x, n.y, n.phi, best);
    return best.length() * rho_m;
}

}  // namespace offroad::kinematics
