// LandCover: --landcover-map parsing, the ESA WorldCover preset, categorical rasters warped
// (nearest neighbour) into the planning frame and looked up by planning point.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/terrain/landcover.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::Diagnostics;
using offroad::common::InputError;
using offroad::geo::GeoRaster;
using offroad::geo::PlanningFrame;
using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::terrain::esa_worldcover;
using offroad::terrain::LandCover;
using offroad::terrain::LandcoverMapping;
using offroad::terrain::parse_landcover_map;
using offroad::test::TempDir;

TEST(LandCoverMap, ParsesCodeClassPairs) {
    const auto m =
        parse_landcover_map("10=forest,20=scrub, 30 = grass ,80=water,90=obstacle,7=open");
    const std::map<int, CellClass> expected{{10, CellClass::forest},   {20, CellClass::scrub},
                                            {30, CellClass::grass},    {80, CellClass::water},
                                            {90, CellClass::obstacle}, {7, CellClass::free}};
    EXPECT_EQ(m.codes, expected);
    const auto all = parse_landcover_map(
        "1=open,2=forest,3=scrub,4=grass,5=wetland,6=loose,7=rock,8=built,9=water,10=obstacle");
    EXPECT_EQ(all.codes.size(), 10U);
    EXPECT_EQ(all.codes.at(7), CellClass::rock);
    EXPECT_EQ(parse_landcover_map("-5=wetland").codes.at(-5), CellClass::wetland);
}

TEST(LandCoverMap, PresetIsTheDocumentedEsaWorldCoverTable) {
    const std::map<int, CellClass> documented{
        {10, CellClass::forest},  {20, CellClass::scrub}, {30, CellClass::grass},
        {40, CellClass::grass},   {50, CellClass::built}, {60, CellClass::loose},
        {70, CellClass::loose},   {80, CellClass::water}, {90, CellClass::wetland},
        {95, CellClass::wetland}, {100, CellClass::grass}};
    EXPECT_EQ(esa_worldcover().codes, documented);
    EXPECT_EQ(parse_landcover_map("esa-worldcover").codes, documented);
    EXPECT_EQ(parse_landcover_map(" esa-worldcover ").codes, documented);
    // Entries after the preset override it.
    const auto m = parse_landcover_map("esa-worldcover,80=obstacle,5=rock");
    EXPECT_EQ(m.codes.at(80), CellClass::obstacle);
    EXPECT_EQ(m.codes.at(5), CellClass::rock);
    EXPECT_EQ(m.codes.at(10), CellClass::forest);
    EXPECT_EQ(m.codes.size(), documented.size() + 1);
}

TEST(LandCoverMap, BadEntriesAreOneLineErrorsNamingTheEntry) {
    const std::vector<std::pair<std::string, std::string>> bad{
        {"10=forst", "10=forst"},
        {"10=forest,x=scrub", "x=scrub"},
        {"10", "\"10\""},
        {"10=trail", "10=trail"},
        {"10=free", "10=free"},
        {"10=forest,10=scrub", "10=scrub"},
        {"10=forest,,20=grass", "\"\""},
        {"10.5=grass", "10.5=grass"},
        {"worldcover", "worldcover"},
        {"=grass", "=grass"},
        {"99999999999=grass", "99999999999=grass"}};
    for (const auto& [text, entry] : bad) {
        try {
            parse_landcover_map(text);
            ADD_FAILURE() << "no error for " << text;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(entry), std::string::npos) << text << ": " << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    }
    EXPECT_THROW(parse_landcover_map(""), InputError);
    EXPECT_THROW(parse_landcover_map("  "), InputError);
}

TEST(LandCover, FromCodesLooksUpTheNearestPixel) {
    // 3 x 2 pixels of 10 m, west 1000, north 2000.
    const LandCover lc = LandCover::from_codes({10, 20, 80, 30, 55, 10}, 3, 2, 1000.0, 2000.0, 10.0,
                                               esa_worldcover());
    EXPECT_EQ(lc.class_at({1005.0, 1995.0}), CellClass::forest);
    EXPECT_EQ(lc.class_at({1019.9, 1990.1}), CellClass::scrub);
    EXPECT_EQ(lc.class_at({1020.1, 1999.9}), CellClass::water);
    EXPECT_EQ(lc.class_at({1000.1, 1980.1}), CellClass::grass);
    EXPECT_FALSE(lc.class_at({1015.0, 1985.0}).has_value());  // 55: not mapped
    EXPECT_EQ(lc.class_at({1029.9, 1980.1}), CellClass::forest);
    for (const XY q :
         {XY{999.9, 1995.0}, XY{1030.1, 1995.0}, XY{1005.0, 2000.1}, XY{1005.0, 1979.9}})
        EXPECT_FALSE(lc.class_at(q).has_value()) << q.x << " " << q.y;
    EXPECT_EQ(lc.source(), "");
    EXPECT_GE(lc.memory_bytes(), 6U);
    EXPECT_THROW(LandCover::from_codes({1, 2}, 3, 1, 0, 0, 1, esa_worldcover()),
                 std::invalid_argument);
}

/// The map: 200 m x 200 m in UTM 34S (west 455000, north 6234000).
struct Map {
    TempDir dir{"landcover"};
    std::unique_ptr<GeoRaster> raster;
    std::unique_ptr<PlanningFrame> frame;
    Map() {
        offroad::test::write_geotiff(dir.file("map.tif"), {});
        raster = std::make_unique<GeoRaster>(dir.file("map.tif"));
        frame = std::make_unique<PlanningFrame>(PlanningFrame::for_raster(*raster, 0.5));
    }
};

/// A land-cover GeoTIFF in WGS 84 (0.0001 degree pixels around the map) whose pixel codes are
/// code(x, y) of the pixel centre's planning coordinates; no data = 0.
void write_wgs84_codes(const Map& m, const std::string& path, GDALDataType type,
                       const std::function<int(double, double)>& code, bool with_crs = true) {
    offroad::geo::ensure_gdal();
    const auto centre = m.frame->grid_to_wgs84(200.0, 200.0);
    const double west = centre->x - 0.003;
    const double north = centre->y + 0.003;
    const int n = 60;
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::unique_ptr<GDALDataset> ds(drv->Create(path.c_str(), n, n, 1, type, nullptr));
    ASSERT_TRUE(ds);
    double gt[6] = {west, 0.0001, 0.0, north, 0.0, -0.0001};
    ds->SetGeoTransform(gt);
    if (with_crs) {
        OGRSpatialReference srs;
        srs.importFromEPSG(4326);
        ds->SetSpatialRef(&srs);
    }
    ds->GetRasterBand(1)->SetNoDataValue(0.0);
    std::vector<int> v(n * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            const auto p =
                m.frame->wgs84_to_planning(west + (c + 0.5) * 0.0001, north - (r + 0.5) * 0.0001);
            v[static_cast<std::size_t>(r * n + c)] = code(p->x, p->y);
        }
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, n, n, v.data(), n, n, GDT_Int32, 0, 0,
                                             nullptr),
              CE_None);
}

/// West half forest (10), east half water (80), a 40 m strip of unmapped 55 from x = 455100,
/// and no data (0) south of y = 6233850.
int quarters(double x, double y) {
    if (y < 6233850.0) return 0;
    if (x >= 455100.0 && x < 455140.0) return 55;
    return x < 455100.0 ? 10 : 80;
}

TEST(LandCover, LoadsARasterInAnotherCrsNearestNeighbour) {
    for (const GDALDataType type : {GDT_Byte, GDT_Int16}) {
        SCOPED_TRACE(GDALGetDataTypeName(type));
        const Map m;
        const std::string path = m.dir.file("lc.tif");
        write_wgs84_codes(m, path, type, quarters);
        Diagnostics diag;
        const LandCover lc = LandCover::load(path, *m.frame, esa_worldcover(), diag);
        EXPECT_EQ(lc.source(), path);
        EXPECT_EQ(lc.class_at({455050.0, 6233950.0}), CellClass::forest);
        EXPECT_EQ(lc.class_at({455010.0, 6233990.0}), CellClass::forest);
        EXPECT_EQ(lc.class_at({455170.0, 6233950.0}), CellClass::water);
        EXPECT_EQ(lc.class_at({455190.0, 6233880.0}), CellClass::water);
        EXPECT_FALSE(lc.class_at({455120.0, 6233950.0}).has_value());  // 55: not mapped
        EXPECT_FALSE(lc.class_at({455050.0, 6233820.0}).has_value());  // no data
        EXPECT_FALSE(lc.class_at({465000.0, 6233950.0}).has_value());  // far outside
        // Warnings: the unmapped code with its share, and the no-data part of the map.
        ASSERT_EQ(diag.warnings.size(), 2U);
        EXPECT_NE(diag.warnings[0].find("codes not in the mapping: 55 ("), std::string::npos)
            << diag.warnings[0];
        EXPECT_NE(diag.warnings[0].find(path), std::string::npos) << diag.warnings[0];
        EXPECT_NE(diag.warnings[1].find("no data at"), std::string::npos) << diag.warnings[1];
        // With 55 mapped there is no unmapped-code warning, and the strip has a class.
        Diagnostics diag2;
        const LandCover lc2 =
            LandCover::load(path, *m.frame, parse_landcover_map("esa-worldcover,55=rock"), diag2);
        EXPECT_EQ(lc2.class_at({455120.0, 6233950.0}), CellClass::rock);
        ASSERT_EQ(diag2.warnings.size(), 1U);
        EXPECT_NE(diag2.warnings[0].find("no data at"), std::string::npos);
    }
}

TEST(LandCover, NonIntegerBandIsAnErrorNamingTheFile) {
    const Map m;
    const std::string path = m.dir.file("float.tif");
    write_wgs84_codes(m, path, GDT_Float32, quarters);
    Diagnostics diag;
    try {
        LandCover::load(path, *m.frame, esa_worldcover(), diag);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_NE(what.find("Float32"), std::string::npos) << what;
    }
}

TEST(LandCover, RasterWithoutCrsOrUnreadableIsAnErrorNamingTheFile) {
    const Map m;
    const std::string nocrs = m.dir.file("nocrs.tif");
    write_wgs84_codes(m, nocrs, GDT_Byte, quarters, false);
    const std::string text = m.dir.file("lc.txt");
    offroad::test::write_text(text, "10 20 30\n");
    Diagnostics diag;
    for (const std::string& f : {nocrs, text}) {
        try {
            LandCover::load(f, *m.frame, esa_worldcover(), diag);
            ADD_FAILURE() << "no error for " << f;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
        }
    }
}

}  // namespace
