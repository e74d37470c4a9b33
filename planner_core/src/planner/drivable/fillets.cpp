#include "offroad/planner/drivable/fillets.hpp"

#include <algorithm>
#include <cmath>

namespace offroad::planner::drivable {

using geo::XY;

std::vector<XY> fillet_arc(const kinematics::Corner& c, double rho) {
    std::vector<XY> arc;
    // Arc from q1 to q2 around the centre, the short way, every <= 0.25 m.
    const double a0 = std::atan2(c.q1.y - c.centre.y, c.q1.x - c.centre.x);
    const double a1 = std::atan2(c.q2.y - c.centre.y, c.q2.x - c.centre.x);
    const double sweep = wrap_angle(a1 - a0);
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * rho / 0.25)));
    for (int k = 0; k <= n; ++k) {
        const double a = a0 + sweep * k / n;
        arc.push_back({c.centre.x + rho * std::cos(a), c.centre.y + rho * std::sin(a)});
    }
    arc.front() = c.q1;
    arc.back() = c.q2;
    return arc;
}

namespace {

/// Where vertex i stands among the pieces: inside one, or the stretch [lo, hi] between its
/// neighbours.
struct Stretch {
    bool inside = false;
    double lo = 0.0;
    double hi = 0.0;
};

Stretch stretch_of(double si, double total, const std::vector<Piece>& pieces) {
    Stretch st{false, 0.0, total};
    for (const auto& pc : pieces) {
        const Range& r = pc.r;
        if (si >= r.a - 1e-9 && si <= r.b + 1e-9) st.inside = true;
        if (r.b <= si) st.lo = std::max(st.lo, r.b);
        if (r.a >= si) st.hi = std::min(st.hi, r.a);
    }
    return st;
}

/// One round over the vertices: the fillets that fit and are clear; the others are added to
/// `pieces` (see make_fillets). Returns whether a piece was added.
bool fillet_round(const Tagged& t, double rho, const collision::GridChecker& grid,
                  std::vector<Piece>& pieces, std::vector<Fillet>& fillets) {
    const double total = t.length();
    bool changed = false;
    for (std::size_t i = 1; i + 1 < t.pts.size(); ++i) {
        const double si = t.s[i];
        const Stretch st = stretch_of(si, total, pieces);
        if (st.inside) continue;
        const auto c = kinematics::corner_at(t.pts[i - 1], t.pts[i], t.pts[i + 1], rho);
        if (std::abs(c.alpha_rad - M_PI) < 1e-9) continue;
        // Room: within the neighbouring vertices' halves (as the detector) and the stretch.
        const double room_in = std::min(si - st.lo, (si - t.s[i - 1]) * (i - 1 == 0 ? 1.0 : 0.5));
        const double room_out =
            std::min(st.hi - si, (t.s[i + 1] - si) * (i + 1 == t.pts.size() - 1 ? 1.0 : 0.5));
        bool ok = c.tangent_m <= room_in + 1e-9 && c.tangent_m <= room_out + 1e-9;
        Fillet f{i, {}};
        if (ok) {
            f.arc = fillet_arc(c, rho);
            ok = grid.polyline_free(f.arc);
        }
        if (!ok) {
            pieces.push_back(piece_of(std::max(0.0, si - std::max(c.tangent_m, 1.0 * rho)),
                                      std::min(total, si + std::max(c.tangent_m, 1.0 * rho))));
            changed = true;
            continue;
        }
        fillets.push_back(std::move(f));
    }
    return changed;
}

}  // namespace

std::vector<Fillet> make_fillets(const Tagged& t, double rho, const collision::GridChecker& grid,
                                 std::vector<Piece>& pieces) {
    std::vector<Fillet> fillets;
    for (int round = 0; round < 50; ++round) {
        fillets.clear();
        if (!fillet_round(t, rho, grid, pieces, fillets)) break;
        merge_pieces(pieces);
    }
    return fillets;
}

}  // namespace offroad::planner::drivable
