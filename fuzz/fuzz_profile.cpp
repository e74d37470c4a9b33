// libFuzzer target: the vehicle profile JSON reader (terrain::parse_profile) and its round trip:
// a profile that parses must write (to_json) and read back to an equal profile.
#include <cstdlib>
#include <string_view>

#include "fuzz_support.hpp"
#include "offroad/common/error.hpp"
#include "offroad/terrain/profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace offroad;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const terrain::VehicleProfile p = terrain::parse_profile(text, "fuzz");
        if (!(terrain::parse_profile(terrain::to_json(p), "round trip") == p)) std::abort();
    } catch (const common::InputError&) {
    }
    return 0;
}
