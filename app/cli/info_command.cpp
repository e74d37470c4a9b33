#include "info_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "map_options.hpp"
#include "offroad/common/error.hpp"
#include "offroad/map/crossings.hpp"
#include "offroad/map/grid_writer.hpp"
#include "offroad/planner/defaults.hpp"

namespace offroad::cli {

namespace {

struct InfoOptions {
    MapOptions map;
    bool json = false;
    std::string write_grid;
};

/// What `info` reports besides the loaded map itself.
struct InfoFigures {
    map::ClassCounts counts;
    std::size_t trail_line_cells = 0;
    double elevation_min_m = std::numeric_limits<double>::quiet_NaN();  ///< of the warped DEM
    double elevation_max_m = std::numeric_limits<double>::quiet_NaN();
    double total_s = 0.0;
    double rss_mb = 0.0;
};

/// Share (0..1) of the grid's cells of class c.
double share(const LoadedMap& m, const InfoFigures& f, map::CellClass c) {
    const double n = static_cast<double>(m.builder->map().grid().cell_count());
    return n > 0.0 ? static_cast<double>(f.counts[static_cast<std::size_t>(c)]) / n : 0.0;
}

/// The ground classes (open, forest, ...) in class order.
std::vector<map::GroundClass> ground_classes() {
    std::vector<map::GroundClass> out;
    for (int g = 0; g < map::kGroundClassCount; ++g)
        out.push_back(static_cast<map::GroundClass>(g));
    return out;
}

/// The terrain part of the --json report: profile, DEM, land cover, ground shares, steep share.
void terrain_json(nlohmann::ordered_json& j, const LoadedMap& m, const InfoFigures& f) {
    j["profile"] = m.profile.name;
    j["max_slope_deg"] = m.profile.max_slope_deg;
    if (m.terrain) {
        const auto& t = *m.terrain;
        j["dem"] = {{"path", t.source()},
                    {"pixel_m", t.pixel_m()},
                    {"width", t.width()},
                    {"height", t.height()},
                    {"coverage", t.coverage()},
                    {"elevation_min_m", f.elevation_min_m},
                    {"elevation_max_m", f.elevation_max_m}};
    } else {
        j["dem"] = nullptr;
    }
    j["landcover"] = m.landcover ? nlohmann::ordered_json{{"path", m.landcover->source()}}
                                 : nlohmann::ordered_json(nullptr);
    nlohmann::ordered_json ground;
    for (const auto g : ground_classes())
        ground[std::string(map::to_string(g))] = share(m, f, map::ground_cell(g));
    j["ground_share"] = ground;
    j["steep_share"] = share(m, f, map::CellClass::steep);
}

/// The text report's terrain lines.
void print_terrain(const LoadedMap& m, const InfoFigures& f) {
    std::printf("profile   %s (max slope %g deg)\n", m.profile.name.c_str(),
                m.profile.max_slope_deg);
    if (m.terrain) {
        const auto& t = *m.terrain;
        std::printf(
            "dem       %s: warped to %.2f m pixels (%d x %d), covers %.1f %% of the map, "
            "elevation %.1f .. %.1f m\n",
            t.source().c_str(), t.pixel_m(), t.width(), t.height(), 100.0 * t.coverage(),
            f.elevation_min_m, f.elevation_max_m);
    } else {
        std::printf("dem       none (no slope limit, no grade)\n");
    }
    std::printf("landcover %s\n", m.landcover ? m.landcover->source().c_str() : "none");
    std::printf("ground   ");
    for (const auto g : ground_classes())
        std::printf(" %s %.1f %%", std::string(map::to_string(g)).c_str(),
                    100.0 * share(m, f, map::ground_cell(g)));
    std::printf("\nsteep (> %g\u00b0): %.1f %%\n", m.profile.max_slope_deg,
                100.0 * share(m, f, map::CellClass::steep));
}

/// What the tag rules did, summed over the layers: features per rule and the levels.
struct RuleFigures {
    std::vector<int> rules = std::vector<int>(map::tag_rules().size(), 0);
    int off_ground = 0, way_decks = 0, way_tunnels = 0, underground = 0, crossing_nodes = 0,
        crossings = 0, fords = 0;
};
RuleFigures rule_figures(const LoadedMap& m) {
    RuleFigures r;
    for (const auto& l : m.layers) {
        for (std::size_t i = 0; i < r.rules.size() && i < l.rules.size(); ++i)
            r.rules[i] += l.rules[i];
        r.off_ground += l.off_ground;
        r.way_decks += l.way_decks;
        r.way_tunnels += l.way_tunnels;
        r.underground += l.underground_ways;
        r.crossing_nodes += l.level_crossing_nodes;
        r.crossings += l.level_crossings;
        r.fords += l.fords;
    }
    return r;
}

nlohmann::ordered_json rules_json(const LoadedMap& m) {
    const RuleFigures r = rule_figures(m);
    nlohmann::ordered_json rules = nlohmann::ordered_json::array();
    const auto table = map::tag_rules();
    for (std::size_t i = 0; i < table.size(); ++i)
        rules.push_back({{"tags", std::string(table[i].tags)},
                         {"class", std::string(map::to_string(table[i].cls))},
                         {"features", r.rules[i]}});
    return {{"rules", rules},
            {"levels",
             {{"off_ground", r.off_ground},
              {"way_decks", r.way_decks},
              {"way_tunnels", r.way_tunnels},
              {"underground_ways", r.underground},
              {"level_crossing_nodes", r.crossing_nodes},
              {"level_crossings", r.crossings},
              {"fords", r.fords}}}};
}

nlohmann::ordered_json layers_json(const LoadedMap& m) {
    nlohmann::ordered_json layers = nlohmann::ordered_json::array();
    for (const auto& l : m.layers) {
        nlohmann::ordered_json lj;
        lj["path"] = l.path;
        lj["class"] = l.forced_class ? std::string(map::to_string(*l.forced_class)) : "auto";
        lj["features_read"] = l.file.features_read;
        lj["features_inside"] = l.file.features_inside;
        lj["features_skipped"] = l.file.features_skipped;
        lj["unclassified"] = l.unclassified;
        lj["closed_ways"] = l.closed_ways;
        lj["steep_pieces"] = l.steep_pieces;
        nlohmann::ordered_json per;
        for (int i = 0; i < map::kFeatureClassCount; ++i)
            if (l.features[static_cast<std::size_t>(i)] > 0)
                per[std::string(map::to_string(static_cast<map::FeatureClass>(i)))] =
                    l.features[static_cast<std::size_t>(i)];
        lj["features"] = per;
        layers.push_back(lj);
    }
    return layers;
}

/// The --json report.
nlohmann::ordered_json info_json(const InfoOptions& opt, const LoadedMap& m, const InfoFigures& f) {
    const auto& builder = *m.builder;
    const auto& grid = builder.map().grid();
    const auto feature_counts = builder.feature_counts();
    nlohmann::ordered_json j;
    j["raster"] = {{"path", m.raster->path()},
                   {"width", m.raster->width()},
                   {"height", m.raster->height()},
                   {"bands", m.raster->band_count()},
                   {"crs", m.raster->crs_name()},
                   {"pixel_width_m", builder.frame().raster_pixel_width_m()},
                   {"pixel_height_m", builder.frame().raster_pixel_height_m()}};
    j["planning_crs"] = builder.frame().crs_name();
    j["grid_width"] = grid.width;
    j["grid_height"] = grid.height;
    j["cell_size_m"] = grid.cell_size_m;
    j["cell_size_reason"] = m.cell.reason;
    j["clearance_m"] = opt.map.clearance_m;
    j["grid_origin_m"] = {grid.origin_x, grid.origin_y};
    nlohmann::ordered_json cc;
    for (int i = 0; i < map::kCellClassCount; ++i)
        cc[std::string(map::to_string(static_cast<map::CellClass>(i)))] =
            f.counts[static_cast<std::size_t>(i)];
    j["class_cells"] = cc;
    j["trail_line_cells"] = f.trail_line_cells;
    nlohmann::ordered_json fc;
    for (int i = 0; i < map::kFeatureClassCount; ++i)
        fc[std::string(map::to_string(static_cast<map::FeatureClass>(i)))] =
            feature_counts[static_cast<std::size_t>(i)];
    j["features"] = fc;
    j["layers"] = layers_json(m);
    const nlohmann::ordered_json rj = rules_json(m);
    j["rules"] = rj.at("rules");
    j["levels"] = rj.at("levels");
    j["ways"] = {{"closed", m.builder->closed_way_count()},
                 {"steep_pieces", m.builder->steep_piece_count()},
                 {"barrier_nodes", m.builder->barrier_counts().first},
                 {"barriers_closed", m.builder->barrier_counts().second}};
    terrain_json(j, m, f);
    nlohmann::ordered_json times;
    for (const auto& [stage, s] : m.times.stages()) times[stage] = s;
    times["total"] = f.total_s;
    j["times_s"] = times;
    j["map_memory_mb"] = static_cast<double>(builder.map().memory_bytes()) / (1024.0 * 1024.0);
    j["peak_rss_mb"] = f.rss_mb;
    j["warnings"] = m.diagnostics.warnings;
    if (!opt.write_grid.empty()) j["grid_file"] = opt.write_grid;
    return j;
}

/// The text report's lines of what each tag rule did.
void print_rules(const LoadedMap& m) {
    const RuleFigures r = rule_figures(m);
    const auto table = map::tag_rules();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (r.rules[i] > 0)
            std::printf("rule      %s: %d\n", std::string(table[i].tags).c_str(), r.rules[i]);
    std::printf(
        "levels    %d water/rail/motorway features on bridges or underground (not on the "
        "map), %d way decks (%d in tunnels or building passages), %d ways underground (in the "
        "network only), %d level crossings made at %d railway=level_crossing nodes, %d fords "
        "(ford=yes ways and nodes)\n",
        r.off_ground, r.way_decks, r.way_tunnels, r.underground, r.crossings, r.crossing_nodes,
        r.fords);
}

/// The text report's class table: features and cells per class.
void print_classes(const LoadedMap& m, const InfoFigures& f) {
    const auto feature_counts = m.builder->feature_counts();
    std::printf("%-11s %9s %12s %8s\n", "class", "features", "cells", "share");
    const double n = static_cast<double>(m.builder->map().grid().cell_count());
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const auto c = static_cast<map::CellClass>(i);
        int fcount = -1;
        for (int k = 0; k < map::kFeatureClassCount; ++k)
            if (map::to_string(static_cast<map::FeatureClass>(k)) == map::to_string(c))
                fcount = feature_counts[static_cast<std::size_t>(k)];
        const std::string fs = fcount >= 0 ? std::to_string(fcount) : "-";
        std::printf("%-11s %9s %12zu %7.2f%%\n", std::string(map::to_string(c)).c_str(), fs.c_str(),
                    f.counts[static_cast<std::size_t>(i)],
                    100.0 * static_cast<double>(f.counts[static_cast<std::size_t>(i)]) / n);
    }
    std::printf("%-11s %9d\n", "passable",
                feature_counts[static_cast<std::size_t>(map::FeatureClass::passable)]);
}

/// The text report.
void print_info(const InfoOptions& opt, const LoadedMap& m, const InfoFigures& f) {
    const auto& builder = *m.builder;
    const auto& grid = builder.map().grid();
    std::printf("raster    %s: %d x %d px, %d bands, %s, pixel %.3f x %.3f m\n",
                m.raster->path().c_str(), m.raster->width(), m.raster->height(),
                m.raster->band_count(), m.raster->crs_name().c_str(),
                builder.frame().raster_pixel_width_m(), builder.frame().raster_pixel_height_m());
    std::printf("planning  %s\n", builder.frame().crs_name().c_str());
    std::printf("grid      %d x %d cells of %.3f m (%.1f M cells, map %.1f MB)\n", grid.width,
                grid.height, grid.cell_size_m, static_cast<double>(grid.cell_count()) / 1e6,
                static_cast<double>(builder.map().memory_bytes()) / (1024.0 * 1024.0));
    std::printf("          %s\n", m.cell.reason.c_str());
    for (const auto& l : m.layers) {
        std::printf("layer     %s [%s]: %d read, %d inside, %d unclassified\n", l.path.c_str(),
                    l.forced_class ? std::string(map::to_string(*l.forced_class)).c_str() : "auto",
                    l.file.features_read, l.file.features_inside, l.unclassified);
    }
    print_classes(m, f);
    print_rules(m);
    const auto [barriers, closing] = builder.barrier_counts();
    std::printf("barriers  %d barrier nodes on trails and roads, %d of them closed to %s\n",
                barriers, closing, m.profile.name.c_str());
    std::printf(
        "ways      %s: %d closed to it (highway type or access), %d steep pieces "
        "(grade along the way over %.0f deg)\n",
        m.profile.name.c_str(), builder.closed_way_count(), builder.steep_piece_count(),
        builder.max_slope_deg());
    print_terrain(m, f);
    std::printf("trail centreline cells: %zu\n", f.trail_line_cells);
    std::printf("times (s)");
    for (const auto& [stage, s] : m.times.stages()) std::printf("  %s %.3f", stage.c_str(), s);
    std::printf("  total %.3f\n", f.total_s);
    std::printf("peak RSS  %.1f MB\n", f.rss_mb);
    if (!opt.write_grid.empty()) std::printf("grid file %s\n", opt.write_grid.c_str());
}

int run_info(const InfoOptions& opt) {
    LoadedMap m = load_map(opt.map);
    const auto& builder = *m.builder;
    InfoFigures f;
    common::Stopwatch sw;
    f.counts = builder.map().count_classes();
    f.trail_line_cells = builder.map().trail_lines().count();
    if (m.terrain) {
        double lo = std::numeric_limits<double>::infinity();
        double hi = -lo;
        for (const float z : m.terrain->elevation_raster())
            if (std::isfinite(z)) {
                lo = std::min(lo, static_cast<double>(z));
                hi = std::max(hi, static_cast<double>(z));
            }
        if (lo <= hi) {
            f.elevation_min_m = lo;
            f.elevation_max_m = hi;
        }
    }
    m.times.add("count", sw.elapsed_s());
    if (!opt.write_grid.empty()) {
        sw.restart();
        const auto structures = map::map_structures(builder);
        map::write_grid_geotiff(builder.map(), builder.frame(), opt.write_grid, &structures);
        m.times.add("write_grid", sw.elapsed_s());
    }
    f.total_s = m.times.total_s();
    f.rss_mb = common::peak_rss_mb();
    if (opt.json)
        std::cout << info_json(opt, m, f).dump(2) << "\n";
    else
        print_info(opt, m, f);
    for (const auto& w : m.diagnostics.warnings)
        std::cerr << "offroad-plan: warning: " << w << "\n";
    return 0;
}

}  // namespace

void register_info_command(CLI::App& app, int& exit_code) {
    auto opt = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand("info", "Build the intermediate map and report on it");
    opt->map.add_to(*sub);
    sub->add_option("--clearance", opt->map.clearance_m,
                    "Clearance the map is planned at, metres (default " +
                        planner::format_default(planner::default_params().clearance_m) +
                        ", the default vehicle's): the default cell size follows from it");
    sub->add_flag("--json", opt->json, "Print one JSON object instead of text");
    sub->add_option(
        "--write-grid", opt->write_grid,
        "Write the intermediate map as a class-code GeoTIFF (grid CRS, colour table; the byte "
        "is the cell class: 0 free, 1 trail, 2 road, 3 obstacle, 4 water, 5 tree, 6 "
        "restricted, 7 outside, 8..14 forest, scrub, grass, wetland, loose, rock, "
        "built, 15 steep, 16 ford, 17 barrier: rails and motorways)");
    sub->callback([opt, &exit_code] { exit_code = run_info(*opt); });
}

}  // namespace offroad::cli
