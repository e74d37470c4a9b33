#include "offroad/planner/drivable/pieces.hpp"

#include <algorithm>
#include <cmath>

#include "offroad/kinematics/corners.hpp"

namespace offroad::planner::drivable {

using geo::XY;

Piece piece_of(double a, double b) {
    Piece pc;
    pc.r = {a, b};
    return pc;
}

kinematics::Pose2 EndPoses::pose_at(double a, bool is_end) const {
    const double total = path.length();
    const XY q = path.point_at(a);
    double h = 0.0;
    if (!is_end)
        h = (a <= 1e-9 && start_heading_rad) ? *start_heading_rad : path.heading_at(a);
    else
        h = (a >= total - 1e-9 && goal_heading_rad) ? *goal_heading_rad : path.heading_at(a - 1e-9);
    return kinematics::Pose2{q.x, q.y, h};
}

double shortest_curve_m(const kinematics::Vehicle& vehicle, double rho, const kinematics::Pose2& a,
                        const kinematics::Pose2& b) {
    return vehicle.reverse ? kinematics::reeds_shepp_length(a, b, rho)
                           : kinematics::dubins_length(a, b, rho);
}

std::vector<Piece> detect_pieces(const Tagged& t, double rho, std::optional<double> start_heading,
                                 std::optional<double> goal_heading, double heading_tolerance_rad) {
    const double total = t.length();
    std::vector<Piece> pieces;
    for (const auto& pc : kinematics::corner_pieces(t.pts, rho))
        pieces.push_back(piece_of(pc.s_start_m, pc.s_end_m));
    if (start_heading &&
        std::abs(wrap_angle(*start_heading - t.heading_at(0.0))) > heading_tolerance_rad) {
        const double dh = std::abs(wrap_angle(*start_heading - t.heading_at(0.0)));
        pieces.push_back(
            piece_of(0.0, std::min(total, rho * std::min(3.0, 1.0 + std::tan(dh / 2)))));
    }
    if (goal_heading &&
        std::abs(wrap_angle(*goal_heading - t.heading_at(total))) > heading_tolerance_rad) {
        const double dh = std::abs(wrap_angle(*goal_heading - t.heading_at(total)));
        pieces.push_back(
            piece_of(std::max(0.0, total - rho * std::min(3.0, 1.0 + std::tan(dh / 2))), total));
    }
    return pieces;
}

bool clamp_to_fixed(std::vector<Piece>& pieces, const std::vector<Range>& fixed) {
    if (fixed.empty()) return false;
    bool changed = false;
    std::vector<Piece> out;
    for (auto& pc : pieces) {
        std::vector<Range> parts{pc.r};
        for (const Range& f : fixed) {
            std::vector<Range> next;
            for (const Range& r : parts) {
                if (r.b <= f.a || r.a >= f.b) {
                    next.push_back(r);
                    continue;
                }
                if (r.a < f.a) next.push_back({r.a, f.a});
                if (r.b > f.b) next.push_back({f.b, r.b});
            }
            parts = std::move(next);
        }
        if (parts.size() == 1 && parts.front().a == pc.r.a && parts.front().b == pc.r.b) {
            out.push_back(std::move(pc));
            continue;
        }
        changed = true;
        for (const Range& r : parts) {
            if (r.b - r.a < 1e-3) continue;
            Piece part = piece_of(r.a, r.b);
            part.level = pc.level;
            part.infeasible = pc.infeasible;
            part.sized = pc.sized;
            out.push_back(std::move(part));
        }
    }
    std::sort(out.begin(), out.end(), [](const Piece& x, const Piece& y) { return x.r.a < y.r.a; });
    pieces = std::move(out);
    return changed;
}

void merge_pieces(std::vector<Piece>& pieces) {
    std::sort(pieces.begin(), pieces.end(),
              [](const Piece& x, const Piece& y) { return x.r.a < y.r.a; });
    std::vector<Piece> out;
    for (auto& x : pieces) {
        if (!out.empty() && x.r.a <= out.back().r.b + 1e-9) {
            Piece& m = out.back();
            m.r.b = std::max(m.r.b, x.r.b);
            m.level = std::max(m.level, x.level);
            m.infeasible = std::max(m.infeasible, x.infeasible);
            m.solved = false;
            m.sized = false;
            m.pts.clear();
            m.rev.clear();
        } else {
            out.push_back(std::move(x));
        }
    }
    pieces = std::move(out);
}

namespace {

/// Cuts one piece longer than max_piece_m (see split_long) into `out`.
void cut_piece(const Piece& pc, const Tagged& t, double max_piece_m, std::vector<Piece>& out) {
    const double len = pc.r.b - pc.r.a;
    const int n = static_cast<int>(std::ceil(len / max_piece_m));
    const std::size_t first = out.size();
    double a = pc.r.a;
    for (int k = 1; k < n; ++k) {
        const double target = pc.r.a + len * k / n;
        const std::size_t seg = t.segment_at(target);
        // Not within half a metre of a vertex (the heading must be the segment's).
        const double mid = (target - t.s[seg] >= 0.5 && t.s[seg + 1] - target >= 0.5)
                               ? target
                               : 0.5 * (t.s[seg] + t.s[seg + 1]);
        if (mid - a < 1.0 || pc.r.b - mid < 1.0) continue;
        out.push_back(piece_of(a, mid - 0.5e-6));
        a = mid + 0.5e-6;
    }
    out.push_back(piece_of(a, pc.r.b));
    for (std::size_t k = first; k < out.size(); ++k)
        out[k].sized = true;  // no re-growing into each other
}

/// The first of the (non-empty) candidate ranges whose excess is within 0.5 m of the least (or
/// below 0.5 m); nullptr when none is (excesses that are not numbers).
const Range* least_excess(const std::vector<std::pair<Range, double>>& cand) {
    double least = cand[0].second;
    for (const auto& c : cand) least = std::min(least, c.second);
    const double good = std::max(0.5, least + 0.5);
    for (const auto& c : cand)
        if (c.second <= good) return &c.first;
    return nullptr;
}

}  // namespace

void split_long(std::vector<Piece>& pieces, const Tagged& t, double max_piece_m) {
    if (!(max_piece_m > 0.0)) return;
    std::vector<Piece> out;
    for (auto& pc : pieces) {
        const double len = pc.r.b - pc.r.a;
        if (pc.solved || pc.level > 0 || len <= max_piece_m) {
            out.push_back(std::move(pc));
            continue;
        }
        cut_piece(pc, t, max_piece_m, out);
    }
    pieces = std::move(out);
}

bool size_pieces(std::vector<Piece>& pieces, const EndPoses& ends,
                 const kinematics::Vehicle& vehicle, double rho) {
    const double total = ends.path.length();
    bool changed = false;
    const auto excess = [&](double a, double b) {
        return shortest_curve_m(vehicle, rho, ends.pose_at(a, false), ends.pose_at(b, true)) -
               (b - a);
    };
    for (auto& pc : pieces) {
        if (pc.solved || pc.sized || pc.level > 0) continue;
        pc.sized = true;
        const int steps = 16;
        const double step = 0.25 * rho;
        std::vector<std::pair<Range, double>> cand;
        for (int k = 0; k <= steps; ++k) {
            const Range r{std::max(0.0, pc.r.a - k * step), std::min(total, pc.r.b + k * step)};
            cand.push_back({r, excess(r.a, r.b)});
            if (r.a <= 0.0 && r.b >= total) break;
        }
        const Range* best = least_excess(cand);
        if (best != nullptr && (best->a < pc.r.a - 1e-9 || best->b > pc.r.b + 1e-9)) {
            pc.r = *best;
            changed = true;
        }
    }
    return changed;
}

}  // namespace offroad::planner::drivable
