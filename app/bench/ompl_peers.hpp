#pragma once
// The OMPL peers of `offroad-bench table`: RRT* and Informed RRT* in a 2-D RealVectorStateSpace,
// RRT* in a DubinsStateSpace of rho_min, all on the map's clearance grid as validity checker;
// ompl_plan_guarded runs one query in a forked child so that an OMPL assertion abort is a failed
// query, not a dead benchmark.

#include <string>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::bench {

enum class OmplPlanner { rrtstar, informed_rrtstar };

/// One query. Points in planning metres, headings planning-frame radians (Dubins only).
struct OmplQuery {
    const search::OccupancyGrid* grid = nullptr;  ///< free cells keep the clearance
    const geo::GridSpec* spec = nullptr;
    geo::XY start_m;
    geo::XY goal_m;
    double start_heading_rad = 0.0;
    double goal_heading_rad = 0.0;
    double time_limit_s = 10.0;
    double rho_m = 0.0;  ///< > 0: DubinsStateSpace(rho_m), else 2-D
    OmplPlanner planner = OmplPlanner::rrtstar;
};

struct OmplOutcome {
    bool found = false;             ///< an exact solution (approximate ones are failures)
    double time_s = 0.0;            ///< wall time of the whole query (the anytime budget)
    double first_solution_s = -1;   ///< when the first exact solution appeared; -1: none
    std::vector<geo::XY> points_m;  ///< the solution (Dubins: interpolated every ~0.25 m)
    std::string status;             ///< OMPL's status, or "abort (signal N)"
};

/// Runs the query in this process: solve until the first exact solution or the time limit,
/// then go on improving it for what is left of the limit (RRT* is anytime: the paper gives it
/// 10 s per query).
OmplOutcome ompl_plan(const OmplQuery& q);

/// ompl_plan in a forked child; the outcome comes back through a pipe. A child killed by a signal
/// (Debian's OMPL 1.5.2 DubinsStateSpace asserts on some queries) gives found = false with the
/// signal in `status`.
OmplOutcome ompl_plan_guarded(const OmplQuery& q);

/// Silences OMPL's console output and seeds its random generator (call once, before planning).
void ompl_init(unsigned long seed);

}  // namespace offroad::bench
