// libFuzzer target: the MovingAI readers (.map and .map.scen) on the same bytes.
#include "fuzz_support.hpp"
#include "offroad/common/error.hpp"
#include "offroad/search/movingai.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const std::string path = fuzz::scratch_file(data, size, "input.map");
    try {
        const auto grid = search::load_movingai_map(path);
        (void)grid;
    } catch (const common::InputError&) {
    }
    try {
        const auto scenarios = search::load_movingai_scenarios(path);
        (void)scenarios;
    } catch (const common::InputError&) {
    }
    return 0;
}
