#include "map_options.hpp"

#include <cstdlib>
#include <filesystem>

#include "offroad/common/error.hpp"
#include "offroad/common/memory_budget.hpp"

namespace offroad::cli {

using common::InputError;

namespace {

/// "car4x4, tracked, atv"
std::string preset_list() {
    std::string out;
    for (const auto name : terrain::preset_names())
        out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

void add_terrain_options(CLI::App& app, MapOptions& o) {
    const auto& profile = planner::default_params().profile;
    app.add_option("--dem", o.dem,
                   "Elevation model (any GDAL raster with a CRS: GeoTIFF, SRTM .hgt, VRT; metres), "
                   "warped to the planning CRS: its slope limits where the vehicle may drive");
    app.add_flag("--allow-partial-dem", o.allow_partial_dem,
                 "Warn instead of failing when the DEM does not cover the whole map (uncovered "
                 "cells: unknown ground, passable at the off-road speed, no grade)");
    app.add_option("--max-slope", o.max_slope_deg,
                   "Steepest terrain the vehicle may drive on, degrees; steeper cells are blocked "
                   "(default: the profile's max_slope_deg, " +
                       profile.name + ": " + planner::format_default(profile.max_slope_deg) + ")");
    app.add_option("--landcover", o.landcover,
                   "Categorical land-cover raster (e.g. ESA WorldCover) painted under the vector "
                   "features, codes mapped by --landcover-map");
    app.add_option("--landcover-map", o.landcover_map,
                   "CODE=CLASS,... (CLASS: open, forest, scrub, grass, wetland, loose, rock, "
                   "built, water, obstacle) or the preset esa-worldcover (default " +
                       o.landcover_map + ")");
    app.add_option("--profile", o.profile,
                   "Vehicle profile: a JSON file (speeds in km/h per ground class, slope limit, "
                   "grade function; docs/PROFILE.md) or a preset: " +
                       preset_list() + " (default " + profile.name + ")");
}

}  // namespace

terrain::VehicleProfile resolve_profile(const MapOptions& options) {
    const std::string& spec = options.profile;
    const bool file = spec.ends_with(".json") || spec.find('/') != std::string::npos ||
                      std::filesystem::exists(spec);
    terrain::VehicleProfile profile = file ? terrain::load_profile(spec) : terrain::preset(spec);
    if (options.max_slope_deg) {
        const double deg = *options.max_slope_deg;
        if (!(deg > 0.0 && deg < 90.0))
            throw InputError("--max-slope " + planner::format_default(deg) +
                             ": expected degrees in (0, 90)");
        profile.max_slope_deg = deg;
    }
    return profile;
}

void MapOptions::add_to(CLI::App& app) {
    app.add_option("--raster", raster, "Georeferenced raster (GeoTIFF or any GDAL raster)")
        ->required();
    app.add_option("--features", features,
                   "Vector files classified feature by feature from OSM tags (repeatable)");
    app.add_option("--layer", layers,
                   "CLASS=FILE[:WIDTH_M]: vector file forced to a class (trail, road, obstacle, "
                   "water, tree, restricted, passable), optional buffer width in metres");
    app.add_option("--cell-size", cell_size_m,
                   "Grid cell side in metres (default: the raster's ground resolution, kept within "
                   "[clearance / 8, clearance / 2])");
    app.add_option("--max-memory", max_memory_mb,
                   "Memory budget in MB: a planning grid estimated to need more is refused before "
                   "it is allocated (default: half the machine's RAM)");
    app.add_flag("--allow-empty-layers", allow_empty_layers,
                 "Warn instead of failing when a vector file puts no feature on the map");
    add_terrain_options(app, *this);
}

map::LayerInput parse_layer_spec(const std::string& spec) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
        throw InputError("--layer " + spec + ": expected CLASS=FILE[:WIDTH_M]");
    map::LayerInput in;
    const std::string cls = spec.substr(0, eq);
    in.forced_class = map::feature_class_from_string(cls);
    if (!in.forced_class)
        throw InputError("--layer " + spec + ": unknown class '" + cls +
                         "' (trail, road, obstacle, water, tree, restricted, passable)");
    std::string rest = spec.substr(eq + 1);
    const auto colon = rest.rfind(':');
    if (colon != std::string::npos && colon + 1 < rest.size()) {
        const std::string tail = rest.substr(colon + 1);
        char* end = nullptr;
        const double w = std::strtod(tail.c_str(), &end);
        if (end != tail.c_str() && *end == '\0') {
            if (!(w > 0.0)) throw InputError("--layer " + spec + ": width must be positive metres");
            in.width_m = w;
            rest = rest.substr(0, colon);
        }
    }
    in.path = rest;
    return in;
}

namespace {

/// --dem and --landcover into the builder (before its layers are read and it is built).
void load_terrain(const MapOptions& options, LoadedMap& loaded) {
    common::Stopwatch sw;
    if (!options.dem.empty()) {
        terrain::DemOptions dem_options;
        dem_options.allow_partial = options.allow_partial_dem;
        loaded.terrain = std::make_shared<const terrain::Terrain>(terrain::Terrain::load(
            options.dem, loaded.builder->frame(), dem_options, loaded.diagnostics));
        loaded.builder->set_terrain(loaded.terrain, loaded.profile.max_slope_deg);
        loaded.times.add("dem", sw.elapsed_s());
    }
    const bool default_mapping = options.landcover_map == MapOptions{}.landcover_map;
    if (options.landcover.empty() && default_mapping) return;
    // A --landcover-map given without --landcover is still checked.
    const terrain::LandcoverMapping mapping = terrain::parse_landcover_map(options.landcover_map);
    if (!options.landcover.empty()) {
        sw.restart();
        loaded.landcover = std::make_shared<const terrain::LandCover>(terrain::LandCover::load(
            options.landcover, loaded.builder->frame(), mapping, loaded.diagnostics));
        loaded.builder->set_landcover(loaded.landcover);
        loaded.times.add("landcover", sw.elapsed_s());
    }
}

}  // namespace

LoadedMap load_map(const MapOptions& options) {
    LoadedMap loaded;
    if (options.cell_size_m && !(*options.cell_size_m > 0.0))
        throw InputError("--cell-size must be a positive number of metres");
    if (options.cell_size_m && *options.cell_size_m < 0.01)
        throw InputError("--cell-size " + std::to_string(*options.cell_size_m) +
                         " m is below the 0.01 m minimum");
    if (options.max_memory_mb && !(*options.max_memory_mb > 0.0))
        throw InputError("--max-memory must be a positive number of MB");
    loaded.profile = resolve_profile(options);
    if (options.dem.empty() && options.allow_partial_dem)
        throw InputError("--allow-partial-dem needs --dem FILE");
    std::vector<map::LayerInput> inputs;
    for (const auto& f : options.features) inputs.push_back({f, std::nullopt, std::nullopt});
    for (const auto& l : options.layers) inputs.push_back(parse_layer_spec(l));

    common::Stopwatch sw;
    loaded.raster = std::make_unique<geo::GeoRaster>(options.raster);
    loaded.times.add("open_raster", sw.elapsed_s());
    sw.restart();
    loaded.cell =
        planner::choose_cell_size(*loaded.raster, options.cell_size_m, options.clearance_m);
    if (!loaded.cell.warning.empty()) loaded.diagnostics.warn(loaded.cell.warning);
    planner::check_grid_budget(*loaded.raster, loaded.cell.cell_m,
                               options.max_memory_mb.value_or(common::default_memory_budget_mb()));
    loaded.builder = std::make_unique<map::MapBuilder>(*loaded.raster, loaded.cell.cell_m);
    loaded.builder->set_vehicle_access(loaded.profile.access);
    loaded.times.add("frame", sw.elapsed_s());
    load_terrain(options, loaded);
    sw.restart();
    for (const auto& in : inputs) {
        auto report = loaded.builder->add_layer(in, loaded.diagnostics);
        if (!options.allow_empty_layers && report.classified() == 0) {
            const auto& f = report.file;
            if (f.features_read == 0)
                throw InputError(in.path +
                                 ": layer is empty (no features; --allow-empty-layers "
                                 "to continue)");
            if (f.features_inside == 0 && f.features_skipped == f.features_read)
                throw InputError(in.path + ": none of its " + std::to_string(f.features_read) +
                                 " features has a valid geometry");
            if (f.features_inside == 0)
                throw InputError(in.path + ": no feature inside the raster " + options.raster +
                                 " (" + std::to_string(f.features_read) +
                                 " read; --allow-empty-layers to continue)");
            if (report.unclassified == 0)  // classified, but only in the margin around the raster
                throw InputError(in.path + ": no feature on the raster " + options.raster + " (" +
                                 std::to_string(f.features_inside) +
                                 " only near its edge; --allow-empty-layers to continue)");
            throw InputError(in.path + ": none of its " + std::to_string(report.unclassified) +
                             " features matched a classification rule (use --layer CLASS=FILE)");
        }
        loaded.layers.push_back(std::move(report));
    }
    loaded.times.add("read_vectors", sw.elapsed_s());
    loaded.builder->build(&loaded.times);
    return loaded;
}

}  // namespace offroad::cli
