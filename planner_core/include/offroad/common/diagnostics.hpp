#pragma once
// Diagnostics: warnings collected while loading maps, for the CLI or GUI to show.

#include <string>
#include <vector>

namespace offroad::common {

/// Non-fatal problems found while loading input (empty layer, skipped feature, ...).
struct Diagnostics {
    std::vector<std::string> warnings;

    void warn(std::string message) { warnings.push_back(std::move(message)); }
};

}  // namespace offroad::common
