#include "map_options.hpp"

#include <cstdlib>

#include "offroad/common/error.hpp"

namespace offroad::cli {

using common::InputError;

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
    app.add_flag("--allow-empty-layers", allow_empty_layers,
                 "Warn instead of failing when a vector file puts no feature on the map");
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

LoadedMap load_map(const MapOptions& options) {
    LoadedMap loaded;
    if (options.cell_size_m && !(*options.cell_size_m > 0.0))
        throw InputError("--cell-size must be a positive number of metres");
    std::vector<map::LayerInput> inputs;
    for (const auto& f : options.features) inputs.push_back({f, std::nullopt, std::nullopt});
    for (const auto& l : options.layers) inputs.push_back(parse_layer_spec(l));

    common::Stopwatch sw;
    loaded.raster = std::make_unique<geo::GeoRaster>(options.raster);
    loaded.times.add("open_raster", sw.elapsed_s());
    sw.restart();
    loaded.cell = planner::choose_cell_size(*loaded.raster, options.cell_size_m, options.clearance_m);
    if (!loaded.cell.warning.empty()) loaded.diagnostics.warn(loaded.cell.warning);
    loaded.builder = std::make_unique<map::MapBuilder>(*loaded.raster, loaded.cell.cell_m);
    loaded.times.add("frame", sw.elapsed_s());
    sw.restart();
    for (const auto& in : inputs) {
        auto report = loaded.builder->add_layer(in, loaded.diagnostics);
        if (!options.allow_empty_layers && report.classified() == 0) {
            const auto& f = report.file;
            if (f.features_read == 0)
                throw InputError(in.path + ": layer is empty (no features; --allow-empty-layers "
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
