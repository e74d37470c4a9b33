// libFuzzer target: the start/goal text of the CLI: route::read_pairs (the --pairs CSV) and
// route::parse_endpoint (--start / --goal) on the same bytes. Bad input may only end in
// common::InputError; what is accepted must be finite, on the globe, bearings in [0, 360).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "offroad/common/error.hpp"
#include "offroad/route/pairs_csv.hpp"

namespace {

void check(const offroad::route::Endpoint& e) {
    const bool ok = std::isfinite(e.lon_deg) && std::isfinite(e.lat_deg) &&
                    std::abs(e.lon_deg) <= 180.0 && std::abs(e.lat_deg) <= 90.0 &&
                    (!e.bearing_deg || (*e.bearing_deg >= 0.0 && *e.bearing_deg < 360.0));
    if (!ok) {
        std::fprintf(stderr, "fuzz_pairs: accepted %g, %g, bearing %g\n", e.lon_deg, e.lat_deg,
                     e.bearing_deg.value_or(-1.0));
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        std::istringstream in(text);
        for (const auto& row : route::read_pairs(in, "input.csv")) {
            check(row.start);
            check(row.goal);
        }
    } catch (const common::InputError&) {
    }
    try {
        check(route::parse_endpoint(text, "start"));
    } catch (const common::InputError&) {
    }
    return 0;
}
