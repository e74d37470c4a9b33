#pragma once
// MovingAI grid benchmark files (Sturtevant, movingai.com/benchmarks): `.map` octile maps into an
// OccupancyGrid and `.map.scen` scenario lists.

#include <string>
#include <vector>

#include "offroad/search/grid_search.hpp"
#include "offroad/search/occupancy.hpp"

namespace offroad::search {

/// Loads a `.map` file: header lines `type octile`, `height H`, `width W` (height and width in
/// either order), `map`, then H rows of W characters. `.`, `G` and `S` are passable, everything
/// else (`@`, `O`, `T`, `W`, ...) is blocked. CRLF line endings and trailing whitespace are
/// accepted; blank lines after the last row are ignored. Throws common::InputError
/// ("FILE:LINE: problem") on anything else.
OccupancyGrid load_movingai_map(const std::string& path);

/// One line of a scenario file.
struct Scenario {
    int bucket = 0;
    std::string map;  ///< map file name as written in the scenario
    int map_width = 0;
    int map_height = 0;
    Cell start;
    Cell goal;
    double optimal_length = 0.0;
    int line = 0;  ///< 1-based line number in the file, for messages
};

/// Loads a `.map.scen` file: `version 1` (or `version 1.0`), then one scenario per line with
/// the nine tab-separated fields `bucket map width height start_x start_y goal_x goal_y
/// optimal_length`. CRLF and blank lines are accepted. Throws common::InputError
/// ("FILE:LINE: problem") on a malformed line.
std::vector<Scenario> load_movingai_scenarios(const std::string& path);

}  // namespace offroad::search
