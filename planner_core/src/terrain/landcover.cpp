#include "offroad/terrain/landcover.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gdal.h>

#include "gdal_warp.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::terrain {

/// The mapped class of every pixel (kNone: no data, not mapped) on a north-up planning grid.
struct LandCover::Data {
    int width = 0, height = 0;
    double west_m = 0, north_m = 0, pixel_m = 1;
    std::string source;
    std::vector<std::uint8_t> classes;
};

namespace {

constexpr std::uint8_t kNone = 0xFF;
constexpr int kNoData = std::numeric_limits<std::int32_t>::min();
constexpr std::string_view kClassWords =
    "open, forest, scrub, grass, wetland, loose, rock, built, water, obstacle";

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

/// A class word of a mapping: a ground word, water or obstacle.
std::optional<map::CellClass> mapping_class(std::string_view word) {
    if (const auto g = map::ground_class_from_string(word)) return map::ground_cell(*g);
    if (word == "water") return map::CellClass::water;
    if (word == "obstacle") return map::CellClass::obstacle;
    return std::nullopt;
}

const LandcoverMapping* preset(std::string_view name) {
    if (name == "esa-worldcover") return &esa_worldcover();
    return nullptr;
}

[[noreturn]] void bad_entry(std::string_view text, std::string_view entry, const std::string& why) {
    throw common::InputError("--landcover-map \"" + std::string(text) + "\": entry \"" +
                             std::string(entry) + "\" " + why);
}

std::uint8_t class_byte(const LandcoverMapping& mapping, int code) {
    const auto it = mapping.codes.find(code);
    return it == mapping.codes.end() ? kNone : static_cast<std::uint8_t>(it->second);
}

}  // namespace

LandCover::LandCover(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

LandcoverMapping parse_landcover_map(std::string_view text) {
    LandcoverMapping out;
    std::map<int, map::CellClass> explicit_codes;
    std::string_view rest = text;
    if (trim(text).empty())
        throw common::InputError("--landcover-map: empty (give CODE=CLASS,... or esa-worldcover)");
    while (true) {
        const auto comma = rest.find(',');
        const std::string_view entry = trim(rest.substr(0, comma));
        const auto eq = entry.find('=');
        if (eq == std::string_view::npos) {
            const LandcoverMapping* p = preset(entry);
            if (p == nullptr)
                bad_entry(text, entry, "is neither CODE=CLASS nor a preset (esa-worldcover)");
            out.codes.insert(p->codes.begin(), p->codes.end());
        } else {
            const std::string_view code_text = trim(entry.substr(0, eq));
            const std::string_view word = trim(entry.substr(eq + 1));
            int code = 0;
            const auto [end, ec] =
                std::from_chars(code_text.data(), code_text.data() + code_text.size(), code);
            if (code_text.empty() || ec != std::errc() ||
                end != code_text.data() + code_text.size())
                bad_entry(text, entry, "has no integer code before '='");
            const auto cls = mapping_class(word);
            if (!cls)
                bad_entry(text, entry,
                          "has an unknown class \"" + std::string(word) + "\" (use " +
                              std::string(kClassWords) + ")");
            if (!explicit_codes.emplace(code, *cls).second)
                bad_entry(text, entry, "maps code " + std::to_string(code) + " a second time");
        }
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    for (const auto& [code, cls] : explicit_codes) out.codes[code] = cls;  // over a preset
    return out;
}

const LandcoverMapping& esa_worldcover() {
    using map::CellClass;
    static const LandcoverMapping m{{
        {10, CellClass::forest},   // tree cover
        {20, CellClass::scrub},    // shrubland
        {30, CellClass::grass},    // grassland
        {40, CellClass::grass},    // cropland
        {50, CellClass::built},    // built-up
        {60, CellClass::loose},    // bare / sparse vegetation
        {70, CellClass::loose},    // snow and ice
        {80, CellClass::water},    // permanent water bodies
        {90, CellClass::wetland},  // herbaceous wetland
        {95, CellClass::wetland},  // mangroves
        {100, CellClass::grass},   // moss and lichen
    }};
    return m;
}

namespace {

/// Band 1 of the warped dataset as codes, no data as kNoData.
std::vector<std::int32_t> read_codes(GDALDatasetH ds) {
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    const int w = GDALGetRasterXSize(ds);
    const int h = GDALGetRasterYSize(ds);
    std::vector<std::int32_t> codes(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    if (GDALRasterIO(band, GF_Read, 0, 0, w, h, codes.data(), w, h, GDT_Int32, 0, 0) != CE_None)
        throw std::runtime_error("reading the warped band failed: " + geo::take_gdal_error());
    return codes;
}

using detail::percent;

/// Warnings about the pixels inside the grid's extent: codes present but not mapped (with
/// their shares), and no data (partial cover).
void report_codes(const std::string& path, const std::vector<std::int32_t>& codes,
                  const LandCover::Data& d, const geo::GridSpec& g, const LandcoverMapping& mapping,
                  common::Diagnostics& diagnostics) {
    std::map<int, std::size_t> unmapped;
    std::size_t inside = 0;
    std::size_t no_data = 0;
    for (int r = 0; r < d.height; ++r) {
        const double y = d.north_m - (r + 0.5) * d.pixel_m;
        if (y > g.origin_y || y < g.origin_y - g.height * g.cell_size_m) continue;
        for (int c = 0; c < d.width; ++c) {
            const double x = d.west_m + (c + 0.5) * d.pixel_m;
            if (x < g.origin_x || x > g.origin_x + g.width * g.cell_size_m) continue;
            ++inside;
            const int code = codes[static_cast<std::size_t>(r) * d.width + c];
            if (code == kNoData)
                ++no_data;
            else if (mapping.codes.count(code) == 0)
                ++unmapped[code];
        }
    }
    if (inside == 0) return;
    const auto n = static_cast<double>(inside);
    if (!unmapped.empty()) {
        std::string list;
        for (const auto& [code, count] : unmapped)
            list += (list.empty() ? "" : ", ") + std::to_string(code) + " (" +
                    percent(static_cast<double>(count) / n) + ")";
        diagnostics.warn("land cover " + path + " has codes not in the mapping: " + list +
                         "; those cells keep the class the vectors give");
    }
    if (no_data > 0)
        diagnostics.warn("land cover " + path + " has no data at " +
                         percent(static_cast<double>(no_data) / n) +
                         " of the map; those cells keep the class the vectors give");
}

}  // namespace

LandCover LandCover::load(const std::string& path, const geo::PlanningFrame& frame,
                          const LandcoverMapping& mapping, common::Diagnostics& diagnostics) {
    const detail::SourceRaster src = detail::open_source(path, "land cover");
    if (GDALDataTypeIsInteger(src.type) == 0 || GDALDataTypeIsComplex(src.type) != 0)
        throw common::InputError(path + ": the land cover's band is " +
                                 GDALGetDataTypeName(src.type) + ", not integer class codes");
    const double res_m = detail::source_resolution_m(src, frame);
    const detail::DatasetPtr warped =
        detail::warp_to_frame(src, frame, res_m, {"near", "Int32", std::to_string(kNoData)}, 1);
    const GDALDatasetH wh = detail::handle(warped);
    std::array<double, 6> gt{};
    GDALGetGeoTransform(wh, gt.data());
    auto d = std::make_shared<Data>();
    d->source = path;
    d->width = GDALGetRasterXSize(wh);
    d->height = GDALGetRasterYSize(wh);
    d->west_m = gt[0];
    d->north_m = gt[3];
    d->pixel_m = gt[1];
    std::vector<std::int32_t> codes;
    try {
        codes = read_codes(wh);
    } catch (const std::runtime_error& e) {
        throw common::InputError(path + ": " + e.what());
    }
    report_codes(path, codes, *d, frame.grid(), mapping, diagnostics);
    d->classes.resize(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i)
        d->classes[i] = codes[i] == kNoData ? kNone : class_byte(mapping, codes[i]);
    return LandCover(std::move(d));
}

LandCover LandCover::from_codes(std::vector<int> codes, int width, int height, double west_m,
                                double north_m, double pixel_m, const LandcoverMapping& mapping) {
    if (width <= 0 || height <= 0 || !(pixel_m > 0.0) ||
        codes.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw std::invalid_argument("LandCover::from_codes: size or pixel does not match");
    auto d = std::make_shared<Data>();
    d->width = width;
    d->height = height;
    d->west_m = west_m;
    d->north_m = north_m;
    d->pixel_m = pixel_m;
    d->classes.resize(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i) d->classes[i] = class_byte(mapping, codes[i]);
    return LandCover(std::move(d));
}

std::optional<map::CellClass> LandCover::class_at(geo::XY p_m) const {
    const Data& d = *data_;
    const double fx = (p_m.x - d.west_m) / d.pixel_m;
    const double fy = (d.north_m - p_m.y) / d.pixel_m;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < d.width && fy < d.height)) return std::nullopt;
    const auto c = static_cast<std::size_t>(fx);
    const auto r = static_cast<std::size_t>(fy);
    const std::uint8_t v = d.classes[r * static_cast<std::size_t>(d.width) + c];
    if (v == kNone) return std::nullopt;
    return static_cast<map::CellClass>(v);
}

const std::string& LandCover::source() const {
    return data_->source;
}
std::size_t LandCover::memory_bytes() const {
    return data_->classes.size() + sizeof(Data);
}

}  // namespace offroad::terrain
