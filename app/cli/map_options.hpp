#pragma once
// Map options shared by offroad-plan subcommands (--raster, --features, --layer, --cell-size, the
// terrain: --dem, --max-slope, --landcover, --landcover-map, --profile) and the code that loads a
// map from them.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/cell_size.hpp"
#include "offroad/planner/defaults.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::cli {

/// What the user asked for on the command line.
struct MapOptions {
    std::string raster;
    std::vector<std::string> features;  ///< auto-classified by tags
    std::vector<std::string> layers;    ///< CLASS=FILE[:WIDTH_M]
    std::optional<double> cell_size_m;
    /// The clearance the map is planned at (metres): the default cell size follows from it
    /// (planner::choose_cell_size). Set by the subcommand before load_map; default the library's.
    double clearance_m = planner::default_params().clearance_m;
    bool allow_empty_layers = false;
    std::string dem;                      ///< --dem FILE: elevation (any GDAL raster with a CRS)
    bool allow_partial_dem = false;       ///< --allow-partial-dem
    std::optional<double> max_slope_deg;  ///< --max-slope DEG; default the profile's
    std::string landcover;                ///< --landcover FILE: categorical raster
    std::string landcover_map = "esa-worldcover";  ///< --landcover-map CODE=CLASS,...|preset
    std::string profile = "car4x4";                ///< --profile FILE.json|PRESET
    /// --max-memory MB: the planning grid's estimated footprint must fit (default: half the
    /// machine's physical memory, common::default_memory_budget_mb).
    std::optional<double> max_memory_mb;

    void add_to(CLI::App& app);
};

/// The vehicle profile of --profile (a preset name, or a JSON file: a value ending in .json or
/// naming an existing file) with --max-slope applied. Throws common::InputError naming the file
/// or the preset.
terrain::VehicleProfile resolve_profile(const MapOptions& options);

/// A loaded, built map with what loading it reported.
struct LoadedMap {
    std::unique_ptr<geo::GeoRaster> raster;
    std::unique_ptr<map::MapBuilder> builder;
    map::TerrainPtr terrain;          ///< --dem, or null
    map::LandCoverPtr landcover;      ///< --landcover, or null
    terrain::VehicleProfile profile;  ///< --profile with --max-slope applied
    std::vector<map::LayerReport> layers;
    planner::CellSizeChoice cell;  ///< the cell size and why (its warning is in diagnostics)
    common::Diagnostics diagnostics;
    common::StageTimes times;
};

/// Parses "CLASS=FILE[:WIDTH_M]"; throws common::InputError with the offending text.
map::LayerInput parse_layer_spec(const std::string& spec);

/// Resolves the profile, opens the raster, chooses the cell size (planner::choose_cell_size:
/// --cell-size or the default for options.clearance_m), loads the DEM (terrain::Terrain::load in
/// the builder's frame; MapBuilder::set_terrain with the profile's slope limit) and the land cover
/// (terrain::LandCover::load with --landcover-map), reads and classifies every layer, builds the
/// map (stage times "dem" and "landcover" besides the builder's). Throws
/// common::InputError on bad input; with allow_empty_layers false, a file that puts no feature on
/// the map is an error.
LoadedMap load_map(const MapOptions& options);

}  // namespace offroad::cli
