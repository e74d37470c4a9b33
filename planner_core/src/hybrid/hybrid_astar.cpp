// Hybrid A*'s search loop: the open list and closed set over (position cell, heading bin), the
// expansion of a state by the motion table, analytic shots, limits and the path reconstruction.

#include "offroad/hybrid/hybrid_astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "offroad/hybrid/analytic_expansion.hpp"
#include "offroad/hybrid/cost_model.hpp"
#include "offroad/hybrid/footprint_checker.hpp"
#include "offroad/hybrid/heuristic.hpp"
#include "offroad/hybrid/motion_table.hpp"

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
/// Two poses closer than this (metres, and radians in heading) are the same pose.
constexpr double kSamePose = 1e-9;

bool same_pose(const Pose2& a, const Pose2& b) {
    return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) < kSamePose &&
           std::abs(kinematics::wrap_angle(b.theta_rad - a.theta_rad)) < kSamePose;
}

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

/// The closed set's key of a pose: (xy_m cell, heading bin); kNoKey outside the grid.
class StateKey {
  public:
    StateKey(const local::LocalGrid& grid, const Resolution& res, int bins)
        : grid_(grid),
          res_(res.xy_m),
          width_(static_cast<std::uint64_t>(std::ceil(grid.width * grid.cell_m / res.xy_m)) + 1),
          bin_rad_(res.bin_rad),
          bins_(bins) {}

    std::uint64_t operator()(const Pose2& p) const {
        if (!grid_.contains(p.x_m, p.y_m)) return kNoKey;
        const auto i = static_cast<std::uint64_t>(std::max(0.0, p.x_m / res_));
        const auto j = static_cast<std::uint64_t>(std::max(0.0, p.y_m / res_));
        const std::uint64_t c = j * width_ + std::min(i, width_ - 1);
        double a = std::fmod(p.theta_rad, kTwoPi);
        if (a < 0.0) a += kTwoPi;
        int bin = static_cast<int>(a / bin_rad_);
        if (bin >= bins_) bin = 0;
        return static_cast<std::uint64_t>(c) * static_cast<std::uint64_t>(bins_) +
               static_cast<std::uint64_t>(bin);
    }

  private:
    const local::LocalGrid& grid_;
    double res_;
    std::uint64_t width_;  ///< closed-set cells per row
    double bin_rad_;
    int bins_;
};

/// The pieces one search runs with (built once the start and goal are known to be usable).
struct Parts {
    const MotionTable& table;
    Heuristic& heuristic;
    AnalyticExpansion& shots;
    const FootprintChecker& checker;
    const StateKey& key;
};

class Search {
  public:
    Search(const HybridRequest& req, const HybridParams& params)
        : req_(req), params_(params), grid_(*req.grid) {}

    HybridResult run();

  private:
    HybridResult finish(HybridStatus st, std::string msg);
    /// With a cost model: the best complete path when there is one (found), else finish(st).
    HybridResult stop(HybridStatus st, std::string msg);
    /// With a cost model: the shot from node (-1 = the start) at `pose`, whose state has cost g
    /// and priority f. Its cost is computed first and the collision check is made only when the
    /// shot would end the search or be the best complete path so far (in open ground most
    /// shots are clear but too dear). Returns true when it ends the search (then r_ holds the
    /// path); a clear shot that does not is kept as the best complete path when it is.
    bool costed_shot(int node, double g, double f, const Pose2& pose);
    /// Cost of the shot c by the search's rule (penalties x travel cost / length).
    double shot_cost(const AnalyticExpansion& shots, const Curve& c) const;
    HybridResult search(const FootprintChecker& checker, AnalyticExpansion& shots,
                        const Resolution& res);
    HybridResult loop(const Parts& parts);
    void expand(const Parts& parts, const Node& cur, int cur_id);
    bool limits_hit();
    void reconstruct(int node, const Curve* tail);
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }

    const HybridRequest& req_;
    const HybridParams& params_;
    const local::LocalGrid& grid_;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
    HybridResult r_;
    double step_m_ = 0.0;
    std::vector<Node> nodes_;
    std::unordered_map<std::uint64_t, int> index_;
    std::priority_queue<OpenEntry, std::vector<OpenEntry>, WorseEntry> open_;
    std::uint32_t seq_ = 0;
    // --- travel cost (cm_ non-null only when the request's cost is not uniform on the grid) ---
    std::optional<CostModel> model_;
    const CostModel* cm_ = nullptr;
    const AnalyticExpansion* shots_ = nullptr;
    bool have_best_ = false;  ///< a complete path is known
    double best_cost_ = std::numeric_limits<double>::infinity();
    int best_node_ = -1;  ///< its last search node (-1: the start)
    std::optional<Curve> best_tail_;
    std::size_t best_since_ = 0;  ///< expansions when the first complete path was found
};

HybridResult Search::finish(HybridStatus st, std::string msg) {
    r_.status = st;
    r_.message = std::move(msg);
    r_.seconds = elapsed();
    r_.cost_aware = cm_ != nullptr;
    if (st != HybridStatus::found) {
        r_.path.clear();
        r_.length_m = 0.0;
    } else if (cm_ != nullptr) {
        r_.travel_cost = cm_->path_cost(r_.path);
    }
    return std::move(r_);
}

HybridResult Search::stop(HybridStatus st, std::string msg) {
    if (!have_best_ || st == HybridStatus::cancelled) return finish(st, std::move(msg));
    reconstruct(best_node_, best_tail_ ? &*best_tail_ : nullptr);
    return finish(HybridStatus::found, "");
}

double Search::shot_cost(const AnalyticExpansion& shots, const Curve& c) const {
    const double len = c.length_m();
    if (!(len > 0.0)) return 0.0;
    return shots.cost(c) * cm_->curve_cost(c) / len;
}

bool Search::costed_shot(int node, double g, double f, const Pose2& pose) {
    const Curve c = shots_->shortest(pose);
    const double total = g + shot_cost(*shots_, c);
    if (!std::isfinite(total)) return false;
    const bool ends = total <= (1.0 + params_.cost_tolerance) * f;
    if ((!ends && total >= best_cost_) || !shots_->clear(c)) return false;
    if (ends) {
        reconstruct(node, &c);
        return true;
    }
    if (total < best_cost_) {
        if (!have_best_) best_since_ = r_.expansions;
        have_best_ = true;
        best_cost_ = total;
        best_node_ = node;
        best_tail_ = c;
    }
    return false;
}

bool Search::limits_hit() {
    if (params_.cancel != nullptr && params_.cancel->load(std::memory_order_relaxed)) {
        r_.status = HybridStatus::cancelled;
        r_.message = "cancelled";
        return true;
    }
    if (elapsed() > params_.time_limit_s) {
        r_.status = HybridStatus::limit;
        r_.message = "time limit of " + std::to_string(params_.time_limit_s) + " s reached";
        return true;
    }
    return false;
}

void Search::reconstruct(int node, const Curve* tail) {
    HybridResult& r = r_;
    std::vector<int> chain;
    for (int k = node; k >= 0; k = nodes_[static_cast<std::size_t>(k)].parent) chain.push_back(k);
    std::reverse(chain.begin(), chain.end());
    const Pose2& s0 = req_.start;
    const double sample_m = std::min(grid_.cell_m, params_.path_spacing_m);
    r.path.clear();
    r.path.push_back({s0.x_m, s0.y_m, kinematics::wrap_angle(s0.theta_rad), 0.0, false});
    r.length_m = 0.0;
    for (std::size_t c = 1; c < chain.size(); ++c) {
        const Node& from = nodes_[static_cast<std::size_t>(chain[c - 1])];
        const Node& to = nodes_[static_cast<std::size_t>(chain[c])];
        const double s = to.dir * step_m_;
        const int n = std::max(1, static_cast<int>(std::ceil(step_m_ / sample_m - 1e-9)));
        for (int i = 1; i <= n; ++i) {
            // The last point is the stored node pose itself (the exact start of the next piece).
            const Pose2 q = i == n ? to.pose : kinematics::advance(from.pose, to.kappa, s * i / n);
            r.path.push_back(
                {q.x_m, q.y_m, kinematics::wrap_angle(q.theta_rad), to.kappa, to.dir < 0});
        }
        r.length_m += step_m_;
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
    const double rho = req_.vehicle.min_turning_radius_m();
    const double clearance =
        req_.clearance_m >= 0.0 ? req_.clearance_m : req_.vehicle.clearance_m();
    if (!(rho > 0.0) || !std::isfinite(rho))
        return finish(
            HybridStatus::no_path,
            "hybrid A* needs a minimum turning radius > 0 (this vehicle turns on the spot)");
    const Resolution res = resolve(params_, grid_.cell_m, rho);
    step_m_ = res.step_m;
    if (req_.travel_cost != nullptr) {
        model_.emplace(grid_, *req_.travel_cost, NetworkPricing::as_open);
        if (!model_->uniform()) cm_ = &*model_;
    }

    const FootprintChecker checker(grid_, clearance);
    if (!checker.point_free(req_.start.x_m, req_.start.y_m))
        return finish(HybridStatus::start_blocked,
                      "start is outside the grid or closer than the clearance to an obstacle");
    if (!checker.point_free(req_.goal.x_m, req_.goal.y_m))
        return finish(HybridStatus::goal_blocked,
                      "goal is outside the grid or closer than the clearance to an obstacle");
    if (same_pose(req_.start, req_.goal)) {
        const Pose2& goal = req_.goal;
        r_.path.push_back({goal.x_m, goal.y_m, kinematics::wrap_angle(goal.theta_rad), 0.0, false});
        return finish(HybridStatus::found, "");
    }

    AnalyticExpansion shots(params_, checker, req_.goal, rho, req_.vehicle.reverse,
                            shot_berth_m(params_, clearance, req_.berth_m));
    // The analytic shot from the start first: in open terrain it often succeeds, and then the
    // Dijkstra heuristic (the dominant cost on a large open slice) is not needed at all.
    ++r_.analytic_shots;
    shots_ = &shots;
    if (cm_ != nullptr) {
        // With a cost model the shot competes with the search: f of the start is h0, which the
        // search computes; a clear shot is kept as a complete path here.
        costed_shot(-1, 0.0, 0.0, req_.start);
    } else if (const std::optional<Curve> c = shots.shoot(req_.start)) {
        reconstruct(-1, &*c);
        return finish(HybridStatus::found, "");
    }
    return search(checker, shots, res);
}

HybridResult Search::search(const FootprintChecker& checker, AnalyticExpansion& shots,
                            const Resolution& res) {
    const double rho = req_.vehicle.min_turning_radius_m();
    Heuristic heuristic(grid_, checker.clearance_m(), req_.goal, rho, req_.vehicle.reverse, cm_);
    const double h0 = heuristic(req_.start);
    if (!std::isfinite(h0))
        return stop(HybridStatus::no_path,
                    "start and goal are not connected through cells with the clearance");
    if (have_best_ && best_cost_ <= (1.0 + params_.cost_tolerance) * h0)
        return stop(HybridStatus::found, "");  // the start's shot is cheap enough
    const MotionTable table(params_, rho, res.step_m, req_.vehicle.reverse, checker.clearance_m());
    const StateKey key(grid_, res, params_.heading_bins);
    const Parts parts{table, heuristic, shots, checker, key};
    index_.reserve(1u << 14);
    nodes_.reserve(1u << 14);
    nodes_.push_back({req_.start, 0.0, h0, -1, 0.0, 0, false});
    index_.emplace(key(req_.start), 0);
    open_.push({h0, h0, 0.0, seq_++, 0});
    // Just tried from the start; the schedule reads metres (h / min_per_m with a cost model).
    shots.schedule(cm_ != nullptr ? h0 / cm_->min_per_m() : h0);
    return loop(parts);
}

HybridResult Search::loop(const Parts& parts) {
    while (!open_.empty()) {
        const OpenEntry top = open_.top();
        open_.pop();
        Node& cur_ref = nodes_[static_cast<std::size_t>(top.node)];
        if (cur_ref.closed || top.g != cur_ref.g) continue;  // stale entry
        cur_ref.closed = true;
        const Node cur = cur_ref;  // copy: nodes_ may grow below
        if (have_best_ && (top.f * (1.0 + params_.cost_tolerance) >= best_cost_ ||
                           r_.expansions - best_since_ >= params_.cost_extra_expansions))
            return stop(HybridStatus::found, "");
        ++r_.expansions;
        if (r_.expansions % params_.limit_check_every == 0 && limits_hit())
            return stop(r_.status, r_.message);
        if (r_.expansions > params_.max_expansions)
            return stop(
                HybridStatus::limit,
                "expansion limit of " + std::to_string(params_.max_expansions) + " reached");
        if (same_pose(cur.pose, req_.goal)) {
            reconstruct(top.node, nullptr);
            return finish(HybridStatus::found, "");
        }
        if (parts.shots.due()) {
            ++r_.analytic_shots;
            if (cm_ != nullptr) {
                if (costed_shot(top.node, cur.g, top.f, cur.pose))
                    return finish(HybridStatus::found, "");
            } else if (const std::optional<Curve> c = parts.shots.shoot(cur.pose)) {
                reconstruct(top.node, &*c);
                return finish(HybridStatus::found, "");
            }
            parts.shots.schedule(cm_ != nullptr ? cur.h / cm_->min_per_m() : cur.h);
        }
        expand(parts, cur, top.node);
    }
    return stop(HybridStatus::no_path,
                "every reachable state was expanded without reaching the goal");
}

void Search::expand(const Parts& parts, const Node& cur, int cur_id) {
    const std::uint64_t cur_key = parts.key(cur.pose);
    for (const Primitive& prim : parts.table.primitives()) {
        Pose2 end;
        if (!parts.checker.primitive_free(cur.pose, prim.kappa, prim.dir * parts.table.step_m(),
                                          end))
            continue;
        const std::uint64_t k = parts.key(end);
        if (k == kNoKey || k == cur_key) continue;
        const double d =
            parts.table.uses_proximity() ? parts.checker.distance_m(end.x_m, end.y_m) : 0.0;
        double step_cost = parts.table.cost(prim, cur.kappa, cur.dir, d);
        if (cm_ != nullptr) {
            // Penalties keep their weight relative to the ground: x travel cost per metre.
            const double s = prim.dir * parts.table.step_m();
            step_cost *= cm_->arc_cost(cur.pose, prim.kappa, s) / parts.table.step_m();
            if (!std::isfinite(step_cost)) continue;
        }
        const double g = cur.g + step_cost;
        const auto it = index_.find(k);
        if (it != index_.end()) {
            const Node& old = nodes_[static_cast<std::size_t>(it->second)];
            if (old.closed || old.g <= g) continue;
        }
        const double h = parts.heuristic(end);
        if (!std::isfinite(h)) continue;
        int id;
        if (it != index_.end()) {
            id = it->second;
        } else {
            id = static_cast<int>(nodes_.size());
            nodes_.emplace_back();
            index_.emplace(k, id);
        }
        nodes_[static_cast<std::size_t>(id)] = {end, g, h, cur_id, prim.kappa, prim.dir, false};
        open_.push({g + h, h, g, seq_++, id});
    }
}

void validate(const HybridRequest& request, const HybridParams& params) {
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
    const auto non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
    const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    if (!non_negative(params.step_m))
        throw std::invalid_argument("hybrid_astar: step_m must be >= 0 (0 = auto)");
    if (!non_negative(params.xy_resolution_m) || !non_negative(params.auto_xy_resolution_floor_m))
        throw std::invalid_argument(
            "hybrid_astar: xy_resolution_m and auto_xy_resolution_floor_m must be >= 0");
    if (!positive(params.auto_step_cells) || !positive(params.analytic_every) ||
        !positive(params.analytic_expansion_ratio) || !positive(params.path_spacing_m))
        throw std::invalid_argument(
            "hybrid_astar: auto_step_cells, analytic_every, analytic_expansion_ratio and "
            "path_spacing_m must be > 0");
    if (params.limit_check_every == 0)
        throw std::invalid_argument("hybrid_astar: limit_check_every must be >= 1");
}

}  // namespace

HybridResult hybrid_astar(const HybridRequest& request, const HybridParams& params) {
    validate(request, params);
    Search search(request, params);
    return search.run();
}

}  // namespace offroad::hybrid
