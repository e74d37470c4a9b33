#include "ompl_peers.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "offroad/common/stats.hpp"

namespace offroad::bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void ompl_init(unsigned long seed) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
}

namespace {

ob::RealVectorBounds map_bounds(const geo::GridSpec& spec) {
    ob::RealVectorBounds b(2);
    b.setLow(0, spec.origin_x);
    b.setHigh(0, spec.origin_x + spec.width * spec.cell_size_m);
    b.setLow(1, spec.origin_y - spec.height * spec.cell_size_m);
    b.setHigh(1, spec.origin_y);
    return b;
}

/// Position of a state of either space.
geo::XY position(const ob::State* s, bool dubins) {
    if (dubins) {
        const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY()};
    }
    const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
    return {rv->values[0], rv->values[1]};
}

void set_state(ob::ScopedState<>& s, const geo::XY& p, double heading, bool dubins) {
    if (dubins) {
        heading = std::remainder(heading, 2.0 * M_PI);  // SO(2) bounds: [-pi, pi]
        auto* se2 = s->as<ob::SE2StateSpace::StateType>();
        se2->setXY(p.x, p.y);
        se2->setYaw(heading);
    } else {
        s[0] = p.x;
        s[1] = p.y;
    }
}

ob::StateSpacePtr make_space(const OmplQuery& q) {
    if (q.rho_m > 0.0) {
        auto s = std::make_shared<ob::DubinsStateSpace>(q.rho_m);
        s->setBounds(map_bounds(*q.spec));
        return s;
    }
    auto s = std::make_shared<ob::RealVectorStateSpace>(2);
    s->setBounds(map_bounds(*q.spec));
    return s;
}

}  // namespace

OmplOutcome ompl_plan(const OmplQuery& q) {
    const bool dubins = q.rho_m > 0.0;
    const auto space = make_space(q);
    og::SimpleSetup ss(space);
    const auto& grid = *q.grid;
    const auto& spec = *q.spec;
    ss.setStateValidityChecker([&grid, &spec, dubins](const ob::State* s) {
        const geo::XY p = position(s, dubins);
        const geo::XY g = spec.planning_to_grid(p.x, p.y);
        return grid.free(static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y)));
    });
    // Motions checked every half cell.
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * spec.cell_size_m /
                                                                 space->getMaximumExtent());
    ob::ScopedState<> start(space);
    ob::ScopedState<> goal(space);
    set_state(start, q.start_m, q.start_heading_rad, dubins);
    set_state(goal, q.goal_m, q.goal_heading_rad, dubins);
    ss.setStartAndGoalStates(start, goal);
    const auto si = ss.getSpaceInformation();
    ss.getProblemDefinition()->setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(si));
    if (q.planner == OmplPlanner::informed_rrtstar)
        ss.setPlanner(std::make_shared<og::InformedRRTstar>(si));
    else
        ss.setPlanner(std::make_shared<og::RRTstar>(si));
    OmplOutcome out;
    common::Stopwatch sw;
    ss.setup();
    // RRT* hands its path to the problem definition only when solve() returns, so the first
    // solution is seen through the intermediate-solution callback (called on every improvement,
    // the first included): solve stops there, records the time, then improves for the rest.
    bool first = false;
    ss.getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
            if (!first) out.first_solution_s = sw.elapsed_s();
            first = true;
        });
    auto status = ss.solve(ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(q.time_limit_s),
        ob::PlannerTerminationCondition([&first] { return first; })));
    if (ss.haveExactSolutionPath()) {
        if (out.first_solution_s < 0.0) out.first_solution_s = sw.elapsed_s();
        const double left = q.time_limit_s - sw.elapsed_s();
        if (left > 0.0) status = ss.solve(left);
    }
    out.time_s = sw.elapsed_s();
    out.status = status.asString();
    out.found = ss.haveExactSolutionPath();
    if (!out.found) return out;
    og::PathGeometric path = ss.getSolutionPath();
    if (dubins) path.interpolate(static_cast<unsigned>(std::ceil(path.length() / 0.25)) + 2);
    for (const auto* s : path.getStates()) out.points_m.push_back(position(s, dubins));
    return out;
}

namespace {

std::string serialise(const OmplOutcome& o) {
    std::ostringstream ss;
    ss.precision(17);
    ss << o.found << ' ' << o.time_s << ' ' << o.first_solution_s << ' ' << o.points_m.size();
    for (const auto& p : o.points_m) ss << ' ' << p.x << ' ' << p.y;
    ss << '\n' << o.status;
    return ss.str();
}

OmplOutcome deserialise(const std::string& text) {
    std::istringstream ss(text);
    OmplOutcome o;
    std::size_t n = 0;
    ss >> o.found >> o.time_s >> o.first_solution_s >> n;
    for (std::size_t i = 0; i < n && ss; ++i) {
        geo::XY p;
        ss >> p.x >> p.y;
        o.points_m.push_back(p);
    }
    ss >> std::ws;
    std::getline(ss, o.status);
    if (!ss && o.status.empty()) o.status = "no result from the child";
    return o;
}

}  // namespace

OmplOutcome ompl_plan_guarded(const OmplQuery& q) {
    int fds[2];
    if (pipe(fds) != 0) return {false, 0.0, -1, {}, "pipe failed"};
    std::fflush(nullptr);
    common::Stopwatch sw;
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return {false, 0.0, -1, {}, "fork failed"};
    }
    if (pid == 0) {
        close(fds[0]);
        const std::string text = serialise(ompl_plan(q));
        std::size_t done = 0;
        while (done < text.size()) {
            const ssize_t w = write(fds[1], text.data() + done, text.size() - done);
            if (w <= 0) break;
            done += static_cast<std::size_t>(w);
        }
        close(fds[1]);
        _exit(0);
    }
    close(fds[1]);
    std::string text;
    char buf[65536];
    ssize_t r = 0;
    while ((r = read(fds[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(r));
    close(fds[0]);
    int wstatus = 0;
    waitpid(pid, &wstatus, 0);
    if (WIFSIGNALED(wstatus))
        return {false,
                sw.elapsed_s(),
                -1,
                {},
                "abort (signal " + std::to_string(WTERMSIG(wstatus)) + ")"};
    if (text.empty()) return {false, sw.elapsed_s(), -1, {}, "no result from the child"};
    return deserialise(text);
}

}  // namespace offroad::bench
