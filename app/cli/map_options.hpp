#pragma once
// Map options shared by offroad-plan subcommands (--raster, --features, --layer, --cell-size) and
// the code that loads a map from them.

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

    void add_to(CLI::App& app);
};

/// A loaded, built map with what loading it reported.
struct LoadedMap {
    std::unique_ptr<geo::GeoRaster> raster;
    std::unique_ptr<map::MapBuilder> builder;
    std::vector<map::LayerReport> layers;
    planner::CellSizeChoice cell;  ///< the cell size and why (its warning is in diagnostics)
    common::Diagnostics diagnostics;
    common::StageTimes times;
};

/// Parses "CLASS=FILE[:WIDTH_M]"; throws common::InputError with the offending text.
map::LayerInput parse_layer_spec(const std::string& spec);

/// Opens the raster, chooses the cell size (planner::choose_cell_size: --cell-size or the default
/// for options.clearance_m), reads and classifies every layer, builds the map. Throws
/// common::InputError on bad input; with allow_empty_layers false, a file that puts no feature on
/// the map is an error.
LoadedMap load_map(const MapOptions& options);

}  // namespace offroad::cli
