#include "offroad/hybrid/hybrid_astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "holonomic.hpp"
#include "offroad/collision/ground_rule.hpp"

namespace offroad::hybrid {

using kinematics::Curve;
using kinematics::PathPoint;
using kinematics::Pose2;

std::string_view to_string(HybridStatus s) {
    switch (s) {
        case HybridStatus::found:
            return "found";
        case HybridStatus::start_blocked:
            return "start_blocked";
        case HybridStatus::goal_blocked:
            return "goal_blocked";
        case HybridStatus::no_path:
            return "no_path";
        case HybridStatus::limit:
            return "limit";
        case HybridStatus::cancelled:
            return "cancelled";
    }
    return "?";
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::uint64_t kNoKey = std::numeric_limits<std::uint64_t>::max();

struct Node {
    Pose2 pose;
    double g = 0.0;
    double h = 0.0;
    int parent = -1;
    double kappa = 0.0;  ///< curvature of the primitive that reached this node
    int dir = 0;         ///< +1 forwards, -1 backwards, 0 the start node
    bool closed = false;
};

struct OpenEntry {
    double f;
    double h;
    double g;
    std::uint32_t seq;
    int node;
};
/// Priority: smaller f, then smaller h (closer to the goal), then earlier insertion.
struct WorseEntry {
    bool operator()(const OpenEntry& a, const OpenEntry& b) const {
        if (a.f != b.f) return a.f > b.f;
        if (a.h != b.h) return a.h > b.h;
        return a.seq > b.seq;
    }
};

class Search {
  public:
    Search(const HybridRequest& req, const HybridParams& params)
        : req_(req), params_(params), grid_(*req.grid) {}

    HybridResult run();

  private:
    bool free_at(double x, double y) const {
        return local::clears(grid_.distance_at(x, y), clearance_);
    }
    std::uint64_t key_of(const Pose2& p) const;
    int cell_of(double x, double y) const;
    double heuristic(const Pose2& p);
    bool primitive_free(const Pose2& from, double kappa, double s, Pose2& end) const;
    Curve analytic(const Pose2& from) const;
    bool curve_free(const Curve& c) const;
    bool limits_hit(HybridResult& r) const;
    void reconstruct(int node, const Curve* tail, HybridResult& r) const;
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }

    const HybridRequest& req_;
    const HybridParams& params_;
    const local::LocalGrid& grid_;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
    double clearance_ = 0.0;
    double rho_ = 0.0;
    double kappa_max_ = 0.0;
    double step_ = 0.0;
    double shot_berth_m_ =
        0.0;            ///< analytic curves keep at least this distance (0: clearance only)
    double res_ = 0.0;  ///< closed-set cell side
    std::uint64_t res_width_ = 1;  ///< closed-set cells per row
    double bin_rad_ = 0.0;
    bool reverse_ = false;
    detail::HolonomicField holo_;
    std::vector<Node> nodes_;
};

int Search::cell_of(double x, double y) const {
    if (!grid_.contains(x, y)) return -1;
    const int i = std::min(grid_.width - 1, static_cast<int>(x / grid_.cell_m));
    const int j = std::min(grid_.height - 1, static_cast<int>(y / grid_.cell_m));
    return j * grid_.width + i;
}

std::uint64_t Search::key_of(const Pose2& p) const {
    if (!grid_.contains(p.x_m, p.y_m)) return kNoKey;
    const auto i = static_cast<std::uint64_t>(std::max(0.0, p.x_m / res_));
    const auto j = static_cast<std::uint64_t>(std::max(0.0, p.y_m / res_));
    const std::uint64_t c = j * res_width_ + std::min(i, res_width_ - 1);
    double a = std::fmod(p.theta_rad, kTwoPi);
    if (a < 0.0) a += kTwoPi;
    int bin = static_cast<int>(a / bin_rad_);
    if (bin >= params_.heading_bins) bin = 0;
    return static_cast<std::uint64_t>(c) * static_cast<std::uint64_t>(params_.heading_bins) +
           static_cast<std::uint64_t>(bin);
}

double Search::heuristic(const Pose2& p) {
    const int c = cell_of(p.x_m, p.y_m);
    if (c < 0) return std::numeric_limits<double>::infinity();
    const double holo = static_cast<double>(holo_.at(c));
    if (!std::isfinite(holo)) return holo;
    const double nonholo = reverse_ ? kinematics::reeds_shepp_length(p, req_.goal, rho_)
                                    : kinematics::dubins_length(p, req_.goal, rho_);
    return std::max(holo, nonholo);
}

bool Search::primitive_free(const Pose2& from, double kappa, double s, Pose2& end) const {
    end = kinematics::advance(from, kappa, s);
    // Sampled by the ground rule (collision/ground_rule.hpp): between two clear samples the arc
    // keeps the clearance within collision::kSampleTolerance_m.
    const double check_step = collision::sample_step_m(grid_.cell_m);
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(s) / check_step - 1e-9)));
    for (int i = 1; i < n; ++i) {
        const Pose2 q = kinematics::advance(from, kappa, s * i / n);
        if (!free_at(q.x_m, q.y_m)) return false;
    }
    return free_at(end.x_m, end.y_m);
}

Curve Search::analytic(const Pose2& from) const {
    if (!reverse_) return kinematics::dubins_shortest(from, req_.goal, rho_);
    // A vehicle that may reverse: the shortest Reeds-Shepp curve, or the forward-only Dubins one
    // when it costs less by the search's own penalties for reversing and for stopping to change
    // direction (a driver does not back up to save a few metres).
    const Curve rs = kinematics::reeds_shepp_shortest(from, req_.goal, rho_);
    const Curve db = kinematics::dubins_shortest(from, req_.goal, rho_);
    const auto cost = [&](const Curve& c) {
        double total = 0.0;
        int last = 0;
        for (int k = 0; k < c.segment_count; ++k) {
            const double l = c.segments[static_cast<std::size_t>(k)].length_m;
            if (l == 0.0) continue;
            const int dir = l > 0.0 ? 1 : -1;
            total += std::abs(l) * (dir < 0 ? params_.reverse_penalty : 1.0);
            if (last != 0 && dir != last) total += params_.direction_switch_penalty;
            last = dir;
        }
        return c.valid ? total : std::numeric_limits<double>::infinity();
    };
    return cost(db) <= cost(rs) ? db : rs;
}

bool Search::curve_free(const Curve& c) const {
    // With a proximity preference the analytic curve must also keep the berth the search is
    // asked for, as far as the two end poses allow (else it would hug what the search avoids).
    return c.valid && c.visit(collision::sample_step_m(grid_.cell_m), [&](const PathPoint& p) {
        if (!free_at(p.x_m, p.y_m)) return false;
        return !(shot_berth_m_ > 0.0) ||
               static_cast<double>(grid_.distance_at(p.x_m, p.y_m)) >= shot_berth_m_;
    });
}

bool Search::limits_hit(HybridResult& r) const {
    if (params_.cancel != nullptr && params_.cancel->load(std::memory_order_relaxed)) {
        r.status = HybridStatus::cancelled;
        r.message = "cancelled";
        return true;
    }
    if (elapsed() > params_.time_limit_s) {
        r.status = HybridStatus::limit;
        r.message = "time limit of " + std::to_string(params_.time_limit_s) + " s reached";
        return true;
    }
    return false;
}

void Search::reconstruct(int node, const Curve* tail, HybridResult& r) const {
    std::vector<int> chain;
    for (int k = node; k >= 0; k = nodes_[static_cast<std::size_t>(k)].parent) chain.push_back(k);
    std::reverse(chain.begin(), chain.end());
    const Pose2& s0 = req_.start;
    // Points at most a quarter metre apart (and a cell): the chords of a full-lock arc then stay
    // within 2 degrees of its tangent, so the route's first and last segments show its end
    // headings even on coarse grids.
    const double sample_m = std::min(grid_.cell_m, 0.25);
    r.path.clear();
    r.path.push_back({s0.x_m, s0.y_m, kinematics::wrap_angle(s0.theta_rad), 0.0, false});
    r.length_m = 0.0;
    for (std::size_t c = 1; c < chain.size(); ++c) {
        const Node& from = nodes_[static_cast<std::size_t>(chain[c - 1])];
        const Node& to = nodes_[static_cast<std::size_t>(chain[c])];
        const double s = to.dir * step_;
        const int n = std::max(1, static_cast<int>(std::ceil(step_ / sample_m - 1e-9)));
        for (int i = 1; i <= n; ++i) {
            // The last point is the stored node pose itself (the exact start of the next piece).
            const Pose2 q = i == n ? to.pose : kinematics::advance(from.pose, to.kappa, s * i / n);
            r.path.push_back(
                {q.x_m, q.y_m, kinematics::wrap_angle(q.theta_rad), to.kappa, to.dir < 0});
        }
        r.length_m += step_;
    }
    if (tail != nullptr) {
        bool first = true;
        tail->visit(sample_m, [&](const PathPoint& p) {
            if (!first) r.path.push_back(p);
            first = false;
            return true;
        });
        r.length_m += tail->length_m();
    }
    // The end is the goal exactly (the analytic curve ends there already).
    PathPoint& last = r.path.back();
    last.x_m = req_.goal.x_m;
    last.y_m = req_.goal.y_m;
    last.theta_rad = kinematics::wrap_angle(req_.goal.theta_rad);
    if (r.path.size() > 1) {
        r.path.front().curvature = r.path[1].curvature;
        r.path.front().reverse = r.path[1].reverse;
    }
}

HybridResult Search::run() {
    HybridResult r;
    const int bins = params_.heading_bins;
    rho_ = req_.vehicle.min_turning_radius_m();
    clearance_ = req_.clearance_m >= 0.0 ? req_.clearance_m : req_.vehicle.clearance_m();
    reverse_ = req_.vehicle.reverse;
    auto finish = [&](HybridStatus st, std::string msg) {
        r.status = st;
        r.message = std::move(msg);
        r.seconds = elapsed();
        if (st != HybridStatus::found) {
            r.path.clear();
            r.length_m = 0.0;
        }
        return std::move(r);
    };
    if (!(rho_ > 0.0) || !std::isfinite(rho_))
        return finish(
            HybridStatus::no_path,
            "hybrid A* needs a minimum turning radius > 0 (this vehicle turns on the spot)");
    kappa_max_ = 1.0 / rho_;
    bin_rad_ = kTwoPi / bins;
    res_ = params_.xy_resolution_m > 0.0 ? params_.xy_resolution_m : std::max(grid_.cell_m, 0.5);
    res_width_ = static_cast<std::uint64_t>(std::ceil(grid_.width * grid_.cell_m / res_)) + 1;
    step_ = params_.step_m > 0.0 ? params_.step_m : std::max(1.5 * res_, rho_ * bin_rad_);

    const Pose2& start = req_.start;
    const Pose2& goal = req_.goal;
    if (params_.proximity_m > clearance_ && req_.berth_m > clearance_)
        shot_berth_m_ = std::min(params_.proximity_m, req_.berth_m) - 1e-6;
    if (!free_at(start.x_m, start.y_m))
        return finish(HybridStatus::start_blocked,
                      "start is outside the grid or closer than the clearance to an obstacle");
    if (!free_at(goal.x_m, goal.y_m))
        return finish(HybridStatus::goal_blocked,
                      "goal is outside the grid or closer than the clearance to an obstacle");

    if (std::hypot(goal.x_m - start.x_m, goal.y_m - start.y_m) < 1e-9 &&
        std::abs(kinematics::wrap_angle(goal.theta_rad - start.theta_rad)) < 1e-9) {
        r.path.push_back({goal.x_m, goal.y_m, kinematics::wrap_angle(goal.theta_rad), 0.0, false});
        return finish(HybridStatus::found, "");
    }

    // The analytic shot from the start first: in open terrain it often succeeds, and then the
    // Dijkstra heuristic (the dominant cost on a large open slice) is not needed at all.
    {
        ++r.analytic_shots;
        const Curve c = analytic(start);
        if (curve_free(c)) {
            reconstruct(-1, &c, r);
            return finish(HybridStatus::found, "");
        }
    }

    holo_ = detail::HolonomicField(grid_, clearance_, cell_of(goal.x_m, goal.y_m));
    const double h0 = heuristic(start);
    if (!std::isfinite(h0))
        return finish(HybridStatus::no_path,
                      "start and goal are not connected through cells with the clearance");

    // Curvatures: evenly spaced, straight in the middle; directions: forwards, then backwards.
    std::vector<double> kappas;
    const int levels = params_.steer_levels;
    for (int i = 0; i < levels; ++i) kappas.push_back(kappa_max_ * (2.0 * i / (levels - 1) - 1.0));
    kappas[static_cast<std::size_t>(levels / 2)] = 0.0;
    std::vector<int> dirs{1};
    if (reverse_) dirs.push_back(-1);

    std::unordered_map<std::uint64_t, int> index;
    index.reserve(1u << 14);
    nodes_.reserve(1u << 14);
    std::priority_queue<OpenEntry, std::vector<OpenEntry>, WorseEntry> open;
    std::uint32_t seq = 0;
    nodes_.push_back({start, 0.0, h0, -1, 0.0, 0, false});
    index.emplace(key_of(start), 0);
    open.push({h0, h0, 0.0, seq++, 0});

    const double every = params_.analytic_every > 0.0 ? params_.analytic_every : 10.0;
    double countdown = std::max(1.0, std::min(every, std::floor(h0 / (2.0 * rho_))));  // just tried
    while (!open.empty()) {
        const OpenEntry top = open.top();
        open.pop();
        Node& cur_ref = nodes_[static_cast<std::size_t>(top.node)];
        if (cur_ref.closed || top.g != cur_ref.g) continue;  // stale entry
        cur_ref.closed = true;
        const Node cur = cur_ref;  // copy: nodes_ may grow below
        ++r.expansions;
        if ((r.expansions & 63u) == 0 && limits_hit(r)) return finish(r.status, r.message);
        if (r.expansions > params_.max_expansions)
            return finish(
                HybridStatus::limit,
                "expansion limit of " + std::to_string(params_.max_expansions) + " reached");

        if (std::hypot(goal.x_m - cur.pose.x_m, goal.y_m - cur.pose.y_m) < 1e-9 &&
            std::abs(kinematics::wrap_angle(goal.theta_rad - cur.pose.theta_rad)) < 1e-9) {
            reconstruct(top.node, nullptr, r);
            return finish(HybridStatus::found, "");
        }

        countdown -= 1.0;
        if (countdown <= 0.0) {
            ++r.analytic_shots;
            const Curve c = analytic(cur.pose);
            if (curve_free(c)) {
                reconstruct(top.node, &c, r);
                return finish(HybridStatus::found, "");
            }
            countdown = std::max(1.0, std::min(every, std::floor(cur.h / (2.0 * rho_))));
        }

        const std::uint64_t cur_key = key_of(cur.pose);
        for (const int dir : dirs) {
            for (const double kappa : kappas) {
                Pose2 end;
                if (!primitive_free(cur.pose, kappa, dir * step_, end)) continue;
                const std::uint64_t k = key_of(end);
                if (k == kNoKey || k == cur_key) continue;
                double cost = step_ * (dir < 0 ? params_.reverse_penalty : 1.0);
                double factor = 1.0 + params_.steer_penalty * std::abs(kappa) / kappa_max_;
                if (cur.dir != 0)
                    factor +=
                        params_.steer_change_penalty * std::abs(kappa - cur.kappa) / kappa_max_;
                cost *= factor;
                if (params_.proximity_m > clearance_) {
                    const double d = static_cast<double>(grid_.distance_at(end.x_m, end.y_m));
                    if (d < params_.proximity_m)
                        cost += step_ * params_.proximity_weight * (params_.proximity_m - d) /
                                (params_.proximity_m - clearance_);
                }
                if (cur.dir != 0 && cur.dir != dir) cost += params_.direction_switch_penalty;
                const double g = cur.g + cost;
                const auto it = index.find(k);
                if (it != index.end()) {
                    const Node& old = nodes_[static_cast<std::size_t>(it->second)];
                    if (old.closed || old.g <= g) continue;
                }
                const double h = heuristic(end);
                if (!std::isfinite(h)) continue;
                int id;
                if (it != index.end()) {
                    id = it->second;
                } else {
                    id = static_cast<int>(nodes_.size());
                    nodes_.emplace_back();
                    index.emplace(k, id);
                }
                nodes_[static_cast<std::size_t>(id)] = {end, g, h, top.node, kappa, dir, false};
                open.push({g + h, h, g, seq++, id});
            }
        }
    }
    return finish(HybridStatus::no_path,
                  "every reachable state was expanded without reaching the goal");
}

}  // namespace

HybridResult hybrid_astar(const HybridRequest& request, const HybridParams& params) {
    if (request.grid == nullptr) throw std::invalid_argument("hybrid_astar: request.grid is null");
    const local::LocalGrid& g = *request.grid;
    if (g.width <= 0 || g.height <= 0 || !(g.cell_m > 0.0) ||
        g.distance_m.size() !=
            static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height))
        throw std::invalid_argument(
            "hybrid_astar: the grid has no distance field of width x height cells");
    if (params.heading_bins < 8)
        throw std::invalid_argument("hybrid_astar: heading_bins must be >= 8");
    if (params.steer_levels < 3 || params.steer_levels % 2 == 0)
        throw std::invalid_argument("hybrid_astar: steer_levels must be odd and >= 3");
    if (params.step_m < 0.0 || !std::isfinite(params.step_m))
        throw std::invalid_argument("hybrid_astar: step_m must be >= 0 (0 = auto)");
    Search search(request, params);
    return search.run();
}

}  // namespace offroad::hybrid
