#include "offroad/terrain/landcover.hpp"

#include "offroad/common/error.hpp"

namespace offroad::terrain {

struct LandCover::Data {
    std::string source;
};

LandCover::LandCover(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

LandcoverMapping parse_landcover_map(std::string_view text) {
    throw common::InputError("--landcover-map " + std::string(text) + ": not implemented yet");
}

const LandcoverMapping& esa_worldcover() {
    static const LandcoverMapping m;
    return m;
}

LandCover LandCover::load(const std::string& path, const geo::PlanningFrame&,
                          const LandcoverMapping&, common::Diagnostics&) {
    throw common::InputError(path + ": land cover is not implemented yet");
}

LandCover LandCover::from_codes(std::vector<int>, int, int, double, double, double,
                                const LandcoverMapping&) {
    return LandCover(std::make_shared<Data>());
}

std::optional<map::CellClass> LandCover::class_at(geo::XY) const { return std::nullopt; }
const std::string& LandCover::source() const { return data_->source; }
std::size_t LandCover::memory_bytes() const { return 0; }

}  // namespace offroad::terrain
