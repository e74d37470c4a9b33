// Profile JSON reading and writing (schema: docs/PROFILE.md).
#include "offroad/common/error.hpp"
#include "offroad/terrain/profile.hpp"

namespace offroad::terrain {

VehicleProfile load_profile(const std::string& path) {
    throw common::InputError(path + ": profile files are not implemented yet");
}

VehicleProfile parse_profile(std::string_view, std::string_view what) {
    throw common::InputError(std::string(what) + ": profile files are not implemented yet");
}

std::string to_json(const VehicleProfile& profile) { return "{\"base\": \"" + profile.name + "\"}"; }

}  // namespace offroad::terrain
