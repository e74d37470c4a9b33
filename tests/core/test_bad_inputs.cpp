// Bad input gives a clear one-line error (exit 2 from the CLI) or a warning, never a crash.

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <cpl_string.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include "offroad/common/diagnostics.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/map/map_builder.hpp"
#include "offroad/planner/defaults.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::Diagnostics;
using offroad::common::InputError;
using offroad::geo::GeoRaster;
using offroad::map::MapBuilder;
using offroad::test::RasterSpec;
using offroad::test::TempDir;

using CliResult = offroad::test::CommandResult;

CliResult run_cli(const std::string& args) {
    return offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " " + args);
}

int line_count(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n' ? 1 : 0;
    return n;
}

// Expects exit 2 and exactly one line "offroad-plan: error: ..." containing `needle`.
void expect_one_line_error(const std::string& args, const std::string& needle) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_EQ(line_count(r.out), 1) << r.out;
    EXPECT_EQ(r.out.rfind("offroad-plan: error: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << "missing '" << needle << "' in: " << r.out;
}

struct BadInputs : ::testing::Test {
    TempDir dir{"bad"};
    std::string raster;
    void SetUp() override {
        raster = dir.file("ok.tif");
        offroad::test::write_geotiff(raster, RasterSpec{});
    }
    std::string info(const std::string& rest) const {
        return "info --raster " + raster + " " + rest;
    }
};

std::string data(const std::string& name) {
    return std::string(OFFROAD_TEST_DATA_DIR) + "/" + name;
}

TEST_F(BadInputs, MissingRaster) {
    EXPECT_THROW(GeoRaster(dir.file("nope.tif")), InputError);
    expect_one_line_error("info --raster " + dir.file("nope.tif"),
                          "nope.tif: raster file does not exist");
}

TEST_F(BadInputs, CorruptTiff) {
    const std::string path = dir.file("corrupt.tif");
    std::string bytes = "II*";
    bytes.push_back('\0');
    for (int i = 0; i < 5000; ++i) bytes.push_back(static_cast<char>((i * 131) % 256));
    offroad::test::write_text(path, bytes);
    try {
        GeoRaster r(path);
        FAIL() << "corrupt TIFF accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("corrupt.tif: cannot be read as a raster"),
                  std::string::npos)
            << e.what();
    }
    expect_one_line_error("info --raster " + path, "corrupt.tif: cannot be read as a raster");
    // A truncated real TIFF too.
    std::ifstream in(raster, std::ios::binary);
    std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    offroad::test::write_text(dir.file("truncated.tif"), whole.substr(0, 300));
    expect_one_line_error("info --raster " + dir.file("truncated.tif"), "truncated.tif");
}

TEST_F(BadInputs, TiffWithoutGeoreferencing) {
    RasterSpec spec;
    spec.epsg.reset();
    spec.geotransform.reset();
    offroad::test::write_geotiff(dir.file("plain.tif"), spec);
    expect_one_line_error("info --raster " + dir.file("plain.tif"),
                          "plain.tif: raster has no georeferencing");
    RasterSpec no_crs;
    no_crs.epsg.reset();
    offroad::test::write_geotiff(dir.file("nocrs.tif"), no_crs);
    expect_one_line_error("info --raster " + dir.file("nocrs.tif"),
                          "no coordinate reference system");
}

TEST_F(BadInputs, RasterPathIsADirectory) {
    expect_one_line_error("info --raster " + dir.path().string(), "is a directory");
}

TEST_F(BadInputs, GeoJsonWithInvalidGeometry) {
    // A polygon ring of two points, and coordinates that are not numbers: no usable geometry.
    expect_one_line_error(info("--features " + data("invalid_geometry.geojson")),
                          "invalid_geometry.geojson: none of its 2 features has a valid geometry");
    // The library reports each such feature as a warning and goes on.
    const GeoRaster r(raster);
    MapBuilder b(r, std::nullopt);
    Diagnostics d;
    const auto report =
        b.add_layer({data("invalid_geometry.geojson"), std::nullopt, std::nullopt}, d);
    EXPECT_EQ(report.file.features_skipped, 2);
    EXPECT_GE(d.warnings.size(), 2u);
    // A self-intersecting polygon (a bow-tie) is repaired with OGR's MakeValid, with a warning
    // naming the feature; the CLI succeeds and the repaired triangles block their cells.
    const CliResult ok = run_cli(info("--features " + data("bowtie.geojson")));
    EXPECT_EQ(ok.exit_code, 0) << ok.out;
    EXPECT_NE(ok.out.find("warning: "), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("feature 0 has an invalid polygon (self-intersecting?); repaired with "
                          "OGR's MakeValid"),
              std::string::npos)
        << ok.out;
    MapBuilder bow(r, 1.0);
    Diagnostics bd;
    bow.add_layer({data("bowtie.geojson"), std::nullopt, std::nullopt}, bd);
    bow.build();
    EXPECT_EQ(bow.map().at(20, 12), offroad::map::CellClass::obstacle);  // the upper triangle
    EXPECT_EQ(bow.map().at(20, 28), offroad::map::CellClass::obstacle);  // the lower one
    EXPECT_EQ(bow.map().at(12, 20), offroad::map::CellClass::free);      // beside the crossing
}

TEST_F(BadInputs, UnparseableGeoJson) {
    expect_one_line_error(info("--features " + data("truncated.geojson")),
                          "truncated.geojson: cannot be read as a vector file");
}

TEST_F(BadInputs, MissingVectorFile) {
    expect_one_line_error(info("--features " + dir.file("gone.geojson")),
                          "gone.geojson: vector file does not exist");
}

TEST_F(BadInputs, EmptyLayer) {
    expect_one_line_error(info("--layer restricted=" + data("empty.geojson")),
                          "empty.geojson: layer is empty");
    const GeoRaster r(raster);
    MapBuilder b(r, std::nullopt);
    Diagnostics d;
    b.add_layer({data("empty.geojson"), std::nullopt, std::nullopt}, d);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("no feature inside the raster"), std::string::npos);
    const CliResult ok = run_cli(info("--allow-empty-layers --features " + data("empty.geojson")));
    EXPECT_EQ(ok.exit_code, 0) << ok.out;
}

TEST_F(BadInputs, LayerEntirelyOutsideTheRaster) {
    expect_one_line_error(info("--features " + data("outside.geojson")),
                          "outside.geojson: no feature inside the raster");
    const GeoRaster r(raster);
    MapBuilder b(r, std::nullopt);
    Diagnostics d;
    const auto report = b.add_layer({data("outside.geojson"), std::nullopt, std::nullopt}, d);
    EXPECT_EQ(report.file.features_read, 2);
    EXPECT_EQ(report.file.features_inside, 0);
    ASSERT_EQ(d.warnings.size(), 1u);
}

TEST_F(BadInputs, BadArguments) {
    expect_one_line_error(info("--layer bogus=" + data("empty.geojson")), "unknown class 'bogus'");
    expect_one_line_error(info("--layer water"), "expected CLASS=FILE");
    expect_one_line_error(info("--cell-size -1"), "--cell-size must be a positive");
    expect_one_line_error(info("--cell-size abc"), "cell-size");
    expect_one_line_error("info", "raster");
    expect_one_line_error("frobnicate", "frobnicate");
}

// A raster header that claims 200 000 x 200 000 px (a 7 MB sparse GeoTIFF) at 0.5 m cells: the
// grid's estimate (160 G cells) is refused against the budget before anything that size is
// allocated, in about a second; an explicit --max-memory refuses the 200 x 200 test map at 0.01 m
// and accepts it at 1 m; bad budgets and cells below 1 cm are refused.
TEST_F(BadInputs, MemoryBudgetRefusesHugeGridsBeforeAllocating) {
    const std::string huge = dir.file("huge.tif");
    {
        offroad::geo::ensure_gdal();
        GDALDriverH drv = GDALGetDriverByName("GTiff");
        char** opts = nullptr;
        opts = CSLSetNameValue(opts, "SPARSE_OK", "YES");
        opts = CSLSetNameValue(opts, "TILED", "YES");
        GDALDatasetH ds = GDALCreate(drv, huge.c_str(), 200000, 200000, 1, GDT_Byte, opts);
        CSLDestroy(opts);
        ASSERT_NE(ds, nullptr);
        double gt[6] = {400000.0, 0.5, 0.0, 6300000.0, 0.0, -0.5};
        GDALSetGeoTransform(ds, gt);
        OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
        OSRImportFromEPSG(srs, 32734);
        GDALSetSpatialRef(ds, srs);
        OSRDestroySpatialReference(srs);
        GDALClose(ds);
    }
    expect_one_line_error("info --raster " + huge + " --cell-size 0.5",
                          "the planning grid of 200000 x 200000 cells of 0.50 m needs about");
    expect_one_line_error("plan --raster " + huge + " --start 20.5,-34.0 --goal 20.6,-34.0",
                          "over the memory budget of");
    expect_one_line_error(info("--cell-size 0.01 --max-memory 200"),
                          "the planning grid of 20000 x 20000 cells of 0.01 m");
    const CliResult fits = run_cli(info("--cell-size 1 --max-memory 200"));
    EXPECT_EQ(fits.exit_code, 0) << fits.out;
    expect_one_line_error(info("--max-memory 0"), "--max-memory must be a positive number of MB");
    expect_one_line_error(info("--cell-size 0.005"), "is below the 0.01 m minimum");
}

TEST_F(BadInputs, GoodInputSucceedsWithJson) {
    const CliResult r = run_cli(info("--cell-size 1 --json"));
    EXPECT_EQ(r.exit_code, 0) << r.out;
    for (const char* key :
         {"\"grid_width\": 200", "\"grid_height\": 200", "\"cell_size_m\": 1.0", "\"class_cells\"",
          "\"features\"", "\"times_s\"", "\"total\"", "\"peak_rss_mb\"", "\"free\": 40000"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
}

// Without --cell-size the 1 m raster is planned at clearance / 2 = 0.6 m, and info says why; a
// coarser --cell-size warns with the consequence, a --clearance changes the default.
TEST_F(BadInputs, DefaultCellSizeFollowsTheClearanceAndSaysSo) {
    const CliResult d = run_cli(info("--json"));
    ASSERT_EQ(d.exit_code, 0) << d.out;
    for (const char* key : {"\"grid_width\": 334", "\"cell_size_m\": 0.6",
                            "\"cell_size_reason\": \"cell size 0.6 m (clearance 1.2 m / 2; the "
                            "raster's 1 m is coarser)\""})
        EXPECT_NE(d.out.find(key), std::string::npos) << key << " in " << d.out;
    EXPECT_NE(d.out.find("\"warnings\": []"), std::string::npos) << d.out;
    const CliResult text = run_cli(info(""));
    EXPECT_NE(text.out.find("cell size 0.6 m (clearance 1.2 m / 2"), std::string::npos) << text.out;
    const CliResult wide = run_cli(info("--clearance 3 --json"));
    EXPECT_NE(wide.out.find("\"cell_size_m\": 1.0"), std::string::npos) << wide.out;
    EXPECT_NE(wide.out.find("the raster's resolution"), std::string::npos) << wide.out;
    const CliResult coarse = run_cli(info("--cell-size 2"));
    EXPECT_EQ(coarse.exit_code, 0) << coarse.out;
    EXPECT_NE(
        coarse.out.find(
            "offroad-plan: warning: cell size 2 m is coarser than 0.6 m (clearance 1.2 m / 2): "
            "routes keep up to a cell more than the clearance"),
        std::string::npos)
        << coarse.out;
}

// plan's options are checked before the map is read, each with its own one-line error.
TEST_F(BadInputs, BadPlanOptions) {
    const std::string plan = "plan --raster " + raster + " --start 20.5,-34 --goal 20.51,-34 ";
    expect_one_line_error(plan + "--vehicle tank",
                          "--vehicle tank: expected bicycle, diff or skid");
    expect_one_line_error(plan + "--max-steer 95", "--max-steer must be in (0, 89) degrees");
    expect_one_line_error(plan + "--wheelbase 0", "--wheelbase must be positive metres");
    expect_one_line_error(plan + "--margin -1", "--margin must be zero or more metres");
    expect_one_line_error(plan + "--comfort-detour -0.1",
                          "--comfort-detour must be a fraction of zero or more");
    expect_one_line_error(plan + "--offroad-cost 0.5", "--offroad-cost must be 1 or more");
    expect_one_line_error(plan + "--time-limit 0", "--time-limit must be positive seconds");
    expect_one_line_error(plan + "--search bfs", "--search bfs: expected jps or astar");
    expect_one_line_error(plan + "--trail-method x",
                          "--trail-method x: expected graph or wavefront");
    expect_one_line_error("plan --raster " + raster + " --start 20.5,-34",
                          "--start and --goal are both required");
    expect_one_line_error(plan + "--pairs p.csv", "--pairs cannot be combined with --start/--goal");
}

TEST_F(BadInputs, UnwritableGridOutput) {
    expect_one_line_error(info("--write-grid /nonexistent-dir/x.tif"), "/nonexistent-dir/x.tif");
}

// The help texts print the library's defaults (planner::default_params()), not copies of them.
TEST(CliHelp, PlanAndInfoHelpPrintTheLibraryDefaults) {
    const auto& d = offroad::planner::default_params();
    const auto& v = d.drivable_params.vehicle;
    const auto f = [](double x) { return offroad::planner::format_default(x); };
    const CliResult plan = run_cli("plan --help");
    EXPECT_EQ(plan.exit_code, 0) << plan.out;
    for (const std::string& s : std::vector<std::string>{
             "(default " + f(d.time_limit_s) + ")", "width/2 + margin = " + f(d.clearance_m) + ")",
             "(default " + f(d.offroad_cost_factor) + "; 1 = shortest)",
             "(default " + f(d.comfort_clearance_m) + "; 0 or <= the clearance: off)",
             "shortest route (default " + f(d.comfort_detour) + ")",
             "wheelbase in metres (default " + f(v.wheelbase_m) + ")",
             "steering angle in degrees (default 30)",
             "width in metres (default " + f(v.width_m) + ")",
             "(default " + std::string(offroad::planner::to_string(d.search)) + ")",
             "(default graph)", "(default bicycle)", "(the default; kept for scripts)",
             "(the desktop app's default)"})
        EXPECT_NE(plan.out.find(s), std::string::npos) << "missing '" << s << "' in:\n" << plan.out;
    const CliResult info = run_cli("info --help");
    EXPECT_NE(info.out.find("(default " + f(d.clearance_m) + ", the default vehicle's)"),
              std::string::npos)
        << info.out;
}

}  // namespace

namespace {

// Files as they come (issue 26 point 7): a gzip-compressed OSM or GeoJSON file is read through
// /vsigzip/ (the same features as the plain file), a bzip2 one is refused with what to do.
TEST_F(BadInputs, GzipVectorFilesAreReadAndBzip2OnesRefusedWithWhatToDo) {
    const std::string plain = dir.file("trails.geojson");
    offroad::test::write_text(
        plain, offroad::test::feature_collection(
                   {{R"({"highway":"track"})",
                     R"({"type":"LineString","coordinates":[[455010,6233990],[455190,6233810]]})"},
                    {R"({"building":"yes"})",
                     R"({"type":"Polygon","coordinates":[[[455050,6233950],[455060,6233950],)"
                     R"([455060,6233940],[455050,6233940],[455050,6233950]]]})"}}));
    ASSERT_EQ(offroad::test::run_command("gzip -k -f " + plain).exit_code, 0);
    // Refused by its name: its content is never read (so no bzip2 tool is needed here).
    offroad::test::write_text(plain + ".bz2", "BZh9 not read\n");
    const GeoRaster r(raster);
    std::array<int, 2> classified{};
    int k = 0;
    for (const std::string& path : {plain, plain + ".gz"}) {
        MapBuilder b(r, std::nullopt);
        Diagnostics d;
        const auto report = b.add_layer({path, std::nullopt, std::nullopt}, d);
        classified[static_cast<std::size_t>(k++)] = report.classified();
        EXPECT_EQ(report.file.features_read, 2) << path;
    }
    EXPECT_EQ(classified[0], 2);
    EXPECT_EQ(classified[1], classified[0]);
    const CliResult gz = run_cli(info("--features " + plain + ".gz"));
    EXPECT_EQ(gz.exit_code, 0) << gz.out;
    expect_one_line_error(info("--features " + plain + ".bz2"),
                          "trails.geojson.bz2: bzip2-compressed files cannot be read; "
                          "decompress it first");
    // A .gz that is not gzip data: refused like any unreadable file, naming it.
    offroad::test::write_text(dir.file("fake.geojson.gz"), "not gzip at all\n");
    expect_one_line_error(info("--features " + dir.file("fake.geojson.gz")),
                          "fake.geojson.gz: cannot be read as a vector file");
}

}  // namespace
