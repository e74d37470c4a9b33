#pragma once
// Land cover: a categorical raster (e.g. ESA WorldCover) read into the planning CRS with GDAL's
// warper (nearest neighbour) and mapped code by code to cell classes.

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"

namespace offroad::terrain {

/// Raster code -> cell class. Codes not in the map leave the cell as the vectors make it.
struct LandcoverMapping {
    std::map<int, map::CellClass> codes;
};

/// Parses "CODE=CLASS,CODE=CLASS,..." (CLASS: a ground class word — open, forest, scrub, grass,
/// wetland, loose, rock, built — or water, obstacle), or a preset name ("esa-worldcover").
/// Throws common::InputError naming the bad entry.
LandcoverMapping parse_landcover_map(std::string_view text);

/// The ESA WorldCover preset: 10 tree cover -> forest, 20 shrubland -> scrub, 30 grassland ->
/// grass, 40 cropland -> grass, 50 built-up -> built, 60 bare/sparse vegetation -> loose,
/// 70 snow and ice -> loose, 80 permanent water -> water, 90 herbaceous wetland -> wetland,
/// 95 mangroves -> wetland, 100 moss and lichen -> grass.
const LandcoverMapping& esa_worldcover();

/// A categorical raster in the planning CRS. Immutable; safe to share read-only.
class LandCover {
public:
    /// Opens a raster of one band of integer class codes (Byte to Int64, signed or not, with or
    /// without a colour table; an alpha band after it marks where there is data, as does a
    /// no-data value) and warps it to the planning CRS over the grid's extent at about its own
    /// resolution (nearest neighbour). Throws common::InputError naming the file: unreadable,
    /// several bands of values (a colour or multi-band image), a non-integer band, a block over
    /// geo::kMaxRasterBlockBytes, no CRS. Warnings (codes not in the mapping, with their shares;
    /// partial cover) go to diagnostics.
    static LandCover load(const std::string& path, const geo::PlanningFrame& frame,
                          const LandcoverMapping& mapping, common::Diagnostics& diagnostics);
    /// Codes on a north-up grid in planning metres (tests): like Terrain::from_elevation.
    static LandCover from_codes(std::vector<int> codes, int width, int height, double west_m,
                                double north_m, double pixel_m, const LandcoverMapping& mapping);

    /// The mapped class at a planning point (nearest pixel); nullopt where the raster has no
    /// data, does not reach, or the code is not mapped.
    std::optional<map::CellClass> class_at(geo::XY p_m) const;
    const std::string& source() const;
    std::size_t memory_bytes() const;

    struct Data;

private:
    explicit LandCover(std::shared_ptr<const Data> data);
    std::shared_ptr<const Data> data_;
};

}  // namespace offroad::terrain
