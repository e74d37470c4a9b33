#include "offroad/terrain/route_report.hpp"

namespace offroad::terrain {

RouteReport report_route(const route::Route&, const map::IntermediateMap&, const Terrain*,
                         const VehicleProfile&, double) {
    return {};  // not implemented yet
}

}  // namespace offroad::terrain
