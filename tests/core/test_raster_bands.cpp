// Rasters whose bands break an assumption (issue 24): multi-band, palette, alpha, signed and
// complex land covers and DEMs through Terrain::load / LandCover::load (the shared opener), a
// band-interleaved file cut short in its last band through the pixel probe, and map rasters whose
// first band is alpha or whose no-data differs by band through GeoRaster::read_validity_mask.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::Diagnostics;
using offroad::common::InputError;
using offroad::geo::GeoRaster;
using offroad::geo::PlanningFrame;
using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::terrain::DemOptions;
using offroad::terrain::esa_worldcover;
using offroad::terrain::LandCover;
using offroad::terrain::parse_landcover_map;
using offroad::terrain::Terrain;
using offroad::test::TempDir;

constexpr int kSide = 60;  ///< pixels per side of the test rasters

/// A GeoTIFF in UTM 34S, 10 m pixels, kSide x kSide from (454800, 6234200): covers the test map
/// (455000..455200, 6233800..6234000) with 200 m to spare. value(band, x, y) of each pixel
/// centre; colour interpretations, no-data values and a colour table per band as given.
struct BandSpec {
    std::function<double(int band, double x, double y)> value;
    std::vector<GDALColorInterp> interp;        ///< empty: GDAL's default
    std::vector<std::optional<double>> nodata;  ///< per band
    bool colour_table = false;                  ///< band 1 gets a colour table (palette)
    std::vector<std::string> options;           ///< creation options (INTERLEAVE, ...)
};

void write_bands(const std::string& path, int bands, GDALDataType type, const BandSpec& spec) {
    offroad::geo::ensure_gdal();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    char** opts = nullptr;
    for (const auto& o : spec.options) opts = CSLAddString(opts, o.c_str());
    std::unique_ptr<GDALDataset> ds(drv->Create(path.c_str(), kSide, kSide, bands, type, opts));
    CSLDestroy(opts);
    ASSERT_TRUE(ds) << path;
    double gt[6] = {454800.0, 10.0, 0.0, 6234200.0, 0.0, -10.0};
    ds->SetGeoTransform(gt);
    OGRSpatialReference srs;
    srs.importFromEPSG(32734);
    ds->SetSpatialRef(&srs);
    for (int b = 1; b <= bands; ++b) {
        GDALRasterBand* band = ds->GetRasterBand(b);
        if (static_cast<std::size_t>(b) <= spec.interp.size())
            band->SetColorInterpretation(spec.interp[static_cast<std::size_t>(b - 1)]);
        if (static_cast<std::size_t>(b) <= spec.nodata.size() &&
            spec.nodata[static_cast<std::size_t>(b - 1)])
            band->SetNoDataValue(*spec.nodata[static_cast<std::size_t>(b - 1)]);
        if (b == 1 && spec.colour_table) {
            GDALColorTable table;
            for (int i = 0; i < 256; ++i) {
                const GDALColorEntry e{static_cast<short>(i), static_cast<short>(255 - i), 0, 255};
                table.SetColorEntry(i, &e);
            }
            band->SetColorTable(&table);
        }
        std::vector<double> v(kSide * kSide);
        for (int r = 0; r < kSide; ++r)
            for (int c = 0; c < kSide; ++c)
                v[static_cast<std::size_t>(r * kSide + c)] =
                    spec.value(b, 454800.0 + (c + 0.5) * 10.0, 6234200.0 - (r + 0.5) * 10.0);
        ASSERT_EQ(band->RasterIO(GF_Write, 0, 0, kSide, kSide, v.data(), kSide, kSide, GDT_Float64,
                                 0, 0, nullptr),
                  CE_None);
    }
}

/// The map: a 200 m x 200 m byte raster in UTM 34S at 1 m (west 455000, north 6234000).
struct Map {
    TempDir dir{"raster_bands"};
    std::unique_ptr<GeoRaster> raster;
    std::unique_ptr<PlanningFrame> frame;
    Map() {
        offroad::test::write_geotiff(dir.file("map.tif"), {});
        raster = std::make_unique<GeoRaster>(dir.file("map.tif"));
        frame = std::make_unique<PlanningFrame>(PlanningFrame::for_raster(*raster, 1.0));
    }
};

/// The InputError's text of f(), or "" when it throws none.
std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

constexpr double kWestHalf = 455100.0;  // x: west of it forest (10), east grass (30)

double codes(int /*band*/, double x, double /*y*/) {
    return x < kWestHalf ? 10.0 : 30.0;
}

TEST(RasterBands, ColourLandCoverOfThreeBandsIsRefusedNamingTheFileAndTheCount) {
    for (const GDALDataType type : {GDT_Byte, GDT_Float32}) {
        SCOPED_TRACE(GDALGetDataTypeName(type));
        const Map m;
        const std::string path = m.dir.file("rgb.tif");
        write_bands(path, 3, type,
                    {codes, {GCI_RedBand, GCI_GreenBand, GCI_BlueBand}, {}, false, {}});
        Diagnostics diag;
        const std::string why =
            error_of([&] { LandCover::load(path, *m.frame, esa_worldcover(), diag); });
        EXPECT_NE(why.find(path + ": the land cover has 3 bands; it must be one band of class "
                                  "codes"),
                  std::string::npos)
            << why;
        EXPECT_EQ(why.find('\n'), std::string::npos) << why;
        // The same rule for a DEM.
        const std::string dem_why = error_of([&] {
            DemOptions options;
            Terrain::load(path, *m.frame, options, diag);
        });
        EXPECT_NE(dem_why.find(path + ": the DEM has 3 bands; it must be one band of elevations"),
                  std::string::npos)
            << dem_why;
    }
}

TEST(RasterBands, TwoValueBandsOrABandAfterAnAlphaAreRefusedToo) {
    const Map m;
    const std::string two = m.dir.file("two.tif");
    write_bands(two, 2, GDT_Float32, {codes, {}, {}, false, {}});
    const std::string alpha_first = m.dir.file("alpha_first.tif");
    write_bands(alpha_first, 2, GDT_Byte, {codes, {GCI_AlphaBand, GCI_GrayIndex}, {}, false, {}});
    Diagnostics diag;
    for (const auto& path : {two, alpha_first}) {
        DemOptions options;
        EXPECT_NE(error_of([&] {
                      Terrain::load(path, *m.frame, options, diag);
                  }).find("the DEM has 2 bands"),
                  std::string::npos);
        EXPECT_NE(error_of([&] {
                      LandCover::load(path, *m.frame, esa_worldcover(), diag);
                  }).find("the land cover has 2 bands"),
                  std::string::npos);
    }
}

TEST(RasterBands, LandCoverWithAnAlphaBandHasNoDataWhereTheAlphaIsZero) {
    const Map m;
    const std::string path = m.dir.file("codes_alpha.tif");
    // Alpha 0 south of y = 6233900 (the map's southern half), 200 (more than half covered)
    // north of it.
    const auto value = [](int band, double x, double y) {
        if (band == 2) return y < 6233900.0 ? 0.0 : 200.0;
        return codes(band, x, y);
    };
    write_bands(path, 2, GDT_Byte, {value, {GCI_GrayIndex, GCI_AlphaBand}, {}, false, {}});
    Diagnostics diag;
    const LandCover lc = LandCover::load(path, *m.frame, esa_worldcover(), diag);
    EXPECT_EQ(lc.class_at({455050.0, 6233950.0}), CellClass::forest);
    EXPECT_EQ(lc.class_at({455150.0, 6233950.0}), CellClass::grass);
    EXPECT_FALSE(lc.class_at({455050.0, 6233850.0}).has_value());
    EXPECT_FALSE(lc.class_at({455150.0, 6233850.0}).has_value());
    ASSERT_EQ(diag.warnings.size(), 1U);
    EXPECT_NE(diag.warnings[0].find("no data at 50.0 % of the map"), std::string::npos)
        << diag.warnings[0];
}

TEST(RasterBands, PaletteLandCoverIsReadByItsCodesNotItsColours) {
    const Map m;
    const std::string path = m.dir.file("palette.tif");
    write_bands(path, 1, GDT_Byte, {codes, {GCI_PaletteIndex}, {}, true, {}});
    {
        std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER));
        ASSERT_TRUE(ds);
        ASSERT_NE(ds->GetRasterBand(1)->GetColorTable(), nullptr);
    }
    Diagnostics diag;
    const LandCover lc = LandCover::load(path, *m.frame, esa_worldcover(), diag);
    EXPECT_EQ(lc.class_at({455050.0, 6233950.0}), CellClass::forest);
    EXPECT_EQ(lc.class_at({455150.0, 6233850.0}), CellClass::grass);
    EXPECT_TRUE(diag.warnings.empty()) << diag.warnings.front();
}

TEST(RasterBands, SignedLandCoverCodesMapAndUnmappedOnesAreCounted) {
    const Map m;
    const std::string path = m.dir.file("int16.tif");
    // CORINE-style Int16: -5 west, 312 east, 999 in a 20 m strip east of x = 455160.
    const auto value = [](int, double x, double) {
        if (x >= 455160.0 && x < 455180.0) return 999.0;
        return x < kWestHalf ? -5.0 : 312.0;
    };
    write_bands(path, 1, GDT_Int16, {value, {}, {}, false, {}});
    Diagnostics diag;
    const LandCover lc =
        LandCover::load(path, *m.frame, parse_landcover_map("-5=wetland,312=forest"), diag);
    EXPECT_EQ(lc.class_at({455050.0, 6233950.0}), CellClass::wetland);
    EXPECT_EQ(lc.class_at({455130.0, 6233950.0}), CellClass::forest);
    EXPECT_FALSE(lc.class_at({455170.0, 6233950.0}).has_value());
    ASSERT_EQ(diag.warnings.size(), 1U);
    EXPECT_NE(diag.warnings[0].find("codes not in the mapping: 999 (10.0 %)"), std::string::npos)
        << diag.warnings[0];
}

TEST(RasterBands, DemWithAnAlphaBandIsUnknownGroundWhereTheAlphaIsZero) {
    const Map m;
    const std::string path = m.dir.file("dem_alpha.tif");
    // Alpha 0 east of x = 455150, 100 (less than half covered: no data) in a strip west of
    // x = 455030, 200 (more than half: data) elsewhere.
    const auto value = [](int band, double x, double /*y*/) {
        if (band == 2) return x > 455150.0 ? 0.0 : x < 455030.0 ? 100.0 : 200.0;
        return 100.0 + 0.1 * (x - 455000.0);  // 5.71° everywhere
    };
    write_bands(path, 2, GDT_Float32, {value, {GCI_GrayIndex, GCI_AlphaBand}, {}, false, {}});
    Diagnostics diag;
    DemOptions options;
    options.allow_partial = true;
    const Terrain t = Terrain::load(path, *m.frame, options, diag);
    ASSERT_TRUE(t.elevation_m({455050.0, 6233900.0}));
    EXPECT_NEAR(*t.elevation_m({455050.0, 6233900.0}), 105.0, 0.01);
    EXPECT_NEAR(*t.slope_deg({455050.0, 6233900.0}), 5.71, 0.01);
    EXPECT_FALSE(t.elevation_m({455190.0, 6233900.0}).has_value());
    EXPECT_FALSE(t.elevation_m({455010.0, 6233900.0}).has_value());
    EXPECT_LT(t.coverage(), 0.70);
    EXPECT_GT(t.coverage(), 0.50);
    ASSERT_FALSE(diag.warnings.empty());
    EXPECT_NE(diag.warnings.back().find("has no data at"), std::string::npos)
        << diag.warnings.back();
}

TEST(RasterBands, ComplexDemIsRefusedAndAnIntegerDemIsRead) {
    const Map m;
    const std::string complex = m.dir.file("complex.tif");
    write_bands(complex, 1, GDT_CFloat32, {codes, {}, {}, false, {}});
    Diagnostics diag;
    DemOptions options;
    const std::string why = error_of([&] { Terrain::load(complex, *m.frame, options, diag); });
    EXPECT_NE(why.find(complex + ": the DEM's band is CFloat32, not elevations"), std::string::npos)
        << why;
    const std::string ints = m.dir.file("int16_dem.tif");
    write_bands(ints, 1, GDT_Int16, {[](int, double, double) { return 812.0; }, {}, {}, false, {}});
    const Terrain t = Terrain::load(ints, *m.frame, options, diag);
    EXPECT_NEAR(*t.elevation_m({455100.0, 6233900.0}), 812.0, 1e-6);
}

/// A band-interleaved 3-band GeoTIFF (one strip per band, uncompressed) cut short inside its
/// last band's strip: its header, band 1 and band 2 read.
std::string band3_truncated(const Map& m) {
    const std::string whole = m.dir.file("planar.tif");
    write_bands(whole, 3, GDT_Byte,
                {codes, {}, {}, false, {"INTERLEAVE=BAND", "BLOCKYSIZE=" + std::to_string(kSide)}});
    const auto size = std::filesystem::file_size(whole);
    std::ifstream in(whole, std::ios::binary);
    std::vector<char> bytes(size);
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    // One strip of kSide^2 bytes per band; the header and tags may come before or after them.
    // Keep band 3's strip's first half and nothing after it.
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(whole.c_str(), GDAL_OF_RASTER));
    const char* off = ds->GetRasterBand(3)->GetMetadataItem("BLOCK_OFFSET_0_0", "TIFF");
    EXPECT_NE(off, nullptr);
    const auto strip3 = static_cast<std::size_t>(std::stoull(off != nullptr ? off : "0"));
    ds.reset();
    const std::size_t strip = kSide * kSide;
    EXPECT_LE(strip3 + strip, size);
    const std::string cut = m.dir.file("band3_truncated.tif");
    std::ofstream(cut, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(strip3 + strip / 2));
    return cut;
}

TEST(RasterBands, AFileCutShortInItsLastBandIsRefusedByThePixelProbe) {
    const Map m;
    const std::string cut = band3_truncated(m);
    // Band 1's first and last pixel still read: the old probe passed this file.
    {
        std::unique_ptr<GDALDataset> ds(GDALDataset::Open(cut.c_str(), GDAL_OF_RASTER));
        ASSERT_TRUE(ds);
        std::uint8_t v = 0;
        EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, kSide - 1, kSide - 1, 1, 1, &v, 1, 1,
                                                 GDT_Byte, 0, 0, nullptr),
                  CE_None);
        EXPECT_EQ(
            offroad::geo::probe_raster_pixels(GDALDataset::ToHandle(ds.get())).rfind("band 3: ", 0),
            0U);
    }
    const std::string why = error_of([&] { GeoRaster raster(cut); });
    EXPECT_NE(why.find(cut + ": raster pixels cannot be read, the file is truncated or corrupt "
                             "(band 3: "),
              std::string::npos)
        << why;
}

TEST(RasterBands, ValidityMaskComesFromAnAlphaBandThatIsTheFirstBand) {
    const Map m;
    const std::string path = m.dir.file("argb.tif");
    // Band 1 alpha: 0 (transparent) west of x = 455100.
    const auto value = [](int band, double x, double) {
        if (band == 1) return x < kWestHalf ? 0.0 : 255.0;
        return 120.0;
    };
    write_bands(path, 4, GDT_Byte,
                {value, {GCI_AlphaBand, GCI_RedBand, GCI_GreenBand, GCI_BlueBand}, {}, false, {}});
    const GeoRaster raster(path);
    const auto mask = raster.read_validity_mask();
    ASSERT_FALSE(mask.valid.empty()) << "the alpha band in front was ignored";
    // Pixel columns: 0..39, x = 454800 + 10 c; column 20 is x = 455000..455010.
    EXPECT_FALSE(mask.is_valid(25.5, 20.5));  // x = 455055
    EXPECT_TRUE(mask.is_valid(35.5, 20.5));   // x = 455155
}

TEST(RasterBands, ValidityMaskWithNoDataPerBandIsValidWhereAnyBandHasData) {
    const Map m;
    const std::string path = m.dir.file("rgb_nodata.tif");
    // No data = 0 in each band; red is 0 west of x = 455100 (where green and blue are not), all
    // three are 0 south of y = 6233900.
    const auto value = [](int band, double x, double y) {
        if (y < 6233900.0) return 0.0;
        if (band == 1 && x < kWestHalf) return 0.0;
        return 90.0;
    };
    write_bands(path, 3, GDT_Byte,
                {value, {GCI_RedBand, GCI_GreenBand, GCI_BlueBand}, {0.0, 0.0, 0.0}, false, {}});
    const GeoRaster raster(path);
    const auto mask = raster.read_validity_mask();
    ASSERT_FALSE(mask.valid.empty());
    EXPECT_TRUE(mask.is_valid(25.5, 20.5));   // red has no data, green and blue have
    EXPECT_TRUE(mask.is_valid(35.5, 20.5));   // all three have data
    EXPECT_FALSE(mask.is_valid(25.5, 35.5));  // none has
    EXPECT_FALSE(mask.is_valid(35.5, 35.5));
}

}  // namespace

namespace {

// fuzz_dem finding: a Float64 DEM with values beyond Float32's range (+-1e306) warped to
// Float32 became +-infinity, and the bilinear elevation between them NaN (inf - inf). Values
// that are not finite are no data now.
TEST(RasterBands, DemValuesBeyondFloat32AreNoDataNotNaN) {
    const Map m;
    const std::string path = m.dir.file("huge.tif");
    // West of x = 455100 alternating +-1e306, east of it 100 m.
    const auto value = [](int, double x, double y) {
        if (x >= kWestHalf) return 100.0;
        return (static_cast<int>((x - 454800.0) / 10.0) + static_cast<int>(y / 10.0)) % 2 == 0
                   ? 1e306
                   : -1e306;
    };
    write_bands(path, 1, GDT_Float64, {value, {}, {}, false, {}});
    Diagnostics diag;
    DemOptions options;
    options.allow_partial = true;
    const Terrain t = Terrain::load(path, *m.frame, options, diag);
    for (double x = 455000.5; x < 455200.0; x += 3.0)
        for (double y = 6233800.5; y < 6234000.0; y += 3.0) {
            const auto z = t.elevation_m({x, y});
            const auto s = t.slope_deg({x, y});
            if (z) {
                EXPECT_TRUE(std::isfinite(*z)) << x << " " << y;
            }
            if (s) {
                EXPECT_TRUE(*s >= 0.0 && *s <= 90.0) << x << " " << y;
            }
        }
    EXPECT_FALSE(t.elevation_m({455050.0, 6233900.0}).has_value());
    ASSERT_TRUE(t.elevation_m({455160.0, 6233900.0}).has_value());
    EXPECT_NEAR(*t.elevation_m({455160.0, 6233900.0}), 100.0, 1e-6);
}

}  // namespace
