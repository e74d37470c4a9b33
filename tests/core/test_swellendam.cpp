// Acceptance checks on the real Swellendam data (skipped when ../shared/data is absent): the
// WGS 84 and UTM copies give the same classes, and the written grid puts buildings, dams and the
// park where the original vectors are (checked with OGR/GEOS, not with our rasteriser).

#include <cmath>
#include <memory>
#include <random>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>
#include <gtest/gtest.h>

#include "offroad/geo/gdal_env.hpp"
#include "offroad/map/grid_writer.hpp"
#include "offroad/map/map_builder.hpp"
#include "test_support.hpp"

namespace {

using offroad::map::CellClass;
using offroad::map::ClassCounts;
using offroad::map::FeatureClass;
using offroad::map::MapBuilder;

struct Built {
    std::unique_ptr<offroad::geo::GeoRaster> raster;
    std::unique_ptr<MapBuilder> builder;
};

Built build_swellendam(const std::string& raster_path, const std::string& dir) {
    Built b;
    b.raster = std::make_unique<offroad::geo::GeoRaster>(raster_path);
    b.builder = std::make_unique<MapBuilder>(*b.raster, 0.5);
    offroad::common::Diagnostics d;
    for (const char* f : {"trails", "roads", "water", "buildings"})
        b.builder->add_layer({dir + "/" + f + ".geojson", std::nullopt, std::nullopt}, d);
    b.builder->add_layer({dir + "/protected_areas.geojson", FeatureClass::restricted, std::nullopt}, d);
    b.builder->build();
    return b;
}

TEST(Swellendam, Wgs84AndUtmCopiesGiveTheSameClassCounts) {
    OFFROAD_REQUIRE_SHARED(wgs, "swellendam/ortho_3420B_wgs84.tif");
    OFFROAD_REQUIRE_SHARED(utm, "swellendam/ortho_3420B_utm34s.tif");
    const std::string dir = offroad::test::shared_data("swellendam");
    ClassCounts a{};
    ClassCounts b{};
    {
        const auto m = build_swellendam(wgs, dir);
        a = m.builder->map().count_classes();
        EXPECT_NEAR(m.builder->map().width(), 5100, 150);
        EXPECT_NEAR(m.builder->map().height(), 16900, 150);
    }
    {
        const auto m = build_swellendam(utm, dir);
        b = m.builder->map().count_classes();
    }
    for (int i = 0; i < offroad::map::kCellClassCount; ++i) {
        const auto cls = static_cast<CellClass>(i);
        const double x = static_cast<double>(a[static_cast<std::size_t>(i)]);
        const double y = static_cast<double>(b[static_cast<std::size_t>(i)]);
        const auto name = offroad::map::to_string(cls);
        if (cls == CellClass::tree || cls == CellClass::steep || cls == CellClass::ford ||
            cls == CellClass::barrier || (cls != CellClass::free && offroad::map::ground_of(cls))) {
            EXPECT_EQ(x + y, 0.0) << name;  // no tree, ground-cover layer, DEM, ford or rails here
            continue;
        }
        if (cls == CellClass::steep || (cls != CellClass::free && offroad::map::ground_of(cls))) {
            EXPECT_EQ(x + y, 0.0) << name;  // no ground-cover tags, land cover or DEM here
            continue;
        }
        EXPECT_GT(x, 10000.0) << name;
        if (cls == CellClass::outside) {
            // Not comparable: the WGS 84 copy is planned in a local transverse Mercator where
            // its footprint is almost the whole grid, the UTM copy in UTM 34S where its rotated
            // footprint leaves no-data triangles in its own bounding box. The ground covered
            // by data is compared instead, below.
            continue;
        }
        EXPECT_LE(std::abs(x - y), 0.02 * std::max(x, y)) << name << ": " << x << " vs " << y;
    }
    const auto inside = [](const ClassCounts& c) {
        std::size_t n = 0;
        for (int i = 0; i < offroad::map::kCellClassCount; ++i)
            if (static_cast<CellClass>(i) != CellClass::outside) n += c[static_cast<std::size_t>(i)];
        return static_cast<double>(n);
    };
    EXPECT_LE(std::abs(inside(a) - inside(b)), 0.02 * inside(a)) << inside(a) << " vs " << inside(b);
}

// The polygons of a vector file, read with OGR and reprojected by OGR into the grid CRS.
struct Polygons {
    std::vector<std::unique_ptr<OGRGeometry>> parts;
    std::vector<OGREnvelope> envelopes;
    OGREnvelope all;

    bool contains(const OGRPoint& p) const {
        for (std::size_t i = 0; i < parts.size(); ++i)
            if (envelopes[i].MinX <= p.getX() && p.getX() <= envelopes[i].MaxX && envelopes[i].MinY <= p.getY() && p.getY() <= envelopes[i].MaxY && parts[i]->Contains(&p)) return true;
        return false;
    }
    /// Distance to the nearest polygon (0 inside), or `cap` if none is nearer than cap.
    double distance(const OGRPoint& p, double cap) const {
        double best = cap;
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const auto& e = envelopes[i];
            if (p.getX() < e.MinX - best || p.getX() > e.MaxX + best || p.getY() < e.MinY - best ||
                p.getY() > e.MaxY + best)
                continue;
            best = std::min(best, parts[i]->Distance(&p));
        }
        return best;
    }
    double boundary_distance(const OGRPoint& p, double cap) const {
        double best = cap;
        for (const auto& g : parts) {
            std::unique_ptr<OGRGeometry> b(g->Boundary());
            if (b) best = std::min(best, b->Distance(&p));
        }
        return best;
    }
};

Polygons read_polygons(const std::string& path, const OGRSpatialReference& to) {
    Polygons out;
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
    if (!ds) return out;
    OGRSpatialReference dst = to;
    dst.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    auto add = [&](const OGRGeometry& g) {
        out.parts.emplace_back(g.clone());
        OGREnvelope e;
        g.getEnvelope(&e);
        out.envelopes.push_back(e);
        out.all.Merge(e);
    };
    for (auto& f : *ds->GetLayer(0)) {
        std::unique_ptr<OGRGeometry> g(f->GetGeometryRef()->clone());
        if (g->transformTo(&dst) != OGRERR_NONE) continue;
        if (wkbFlatten(g->getGeometryType()) == wkbPolygon) add(*g);
        else if (wkbFlatten(g->getGeometryType()) == wkbMultiPolygon)
            for (const auto* part : *g->toMultiPolygon()) add(*part);
    }
    return out;
}

TEST(Swellendam, WrittenGridMatchesTheOriginalVectorsWithinOneCell) {
    OFFROAD_REQUIRE_SHARED(wgs, "swellendam/ortho_3420B_wgs84.tif");
    const std::string dir = offroad::test::shared_data("swellendam");
    offroad::test::TempDir tmp("swellendam-grid");
    const std::string grid_path = tmp.file("grid.tif");
    {
        const auto m = build_swellendam(wgs, dir);
        offroad::map::write_grid_geotiff(m.builder->map(), m.builder->frame(), grid_path);
    }
    // Read the grid back with GDAL only.
    offroad::geo::ensure_gdal();
    std::unique_ptr<GDALDataset> grid(GDALDataset::Open(grid_path.c_str(), GDAL_OF_RASTER));
    ASSERT_TRUE(grid);
    const int w = grid->GetRasterXSize();
    const int h = grid->GetRasterYSize();
    double gt[6];
    ASSERT_EQ(grid->GetGeoTransform(gt), CE_None);
    const double cell = gt[1];
    EXPECT_DOUBLE_EQ(cell, 0.5);
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * h);
    ASSERT_EQ(grid->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, cells.data(), w, h, GDT_Byte, 0,
                                               0, nullptr),
              CE_None);
    ASSERT_NE(grid->GetRasterBand(1)->GetColorTable(), nullptr);
    const OGRSpatialReference* srs = grid->GetSpatialRef();
    ASSERT_NE(srs, nullptr);
    EXPECT_TRUE(srs->IsProjected());  // the planning CRS (local transverse Mercator)
    EXPECT_NE(std::string(srs->GetName()).find("Transverse Mercator"), std::string::npos);

    struct Check {
        const char* file;
        CellClass cls;
        std::vector<CellClass> allowed_inside;  // classes that may lie on the feature
    };
    const std::vector<Check> checks = {
        {"buildings", CellClass::obstacle, {CellClass::obstacle, CellClass::restricted, CellClass::outside}},
        {"water", CellClass::water, {CellClass::water, CellClass::obstacle, CellClass::restricted, CellClass::outside}},
        {"protected_areas", CellClass::restricted, {CellClass::restricted, CellClass::outside}},
    };
    std::mt19937 rng(7);
    for (const auto& check : checks) {
        const Polygons polys = read_polygons(dir + "/" + check.file + ".geojson", *srs);
        ASSERT_FALSE(polys.parts.empty()) << check.file;
        // (a) Cells of the class lie on the real feature, within one cell (diagonal).
        std::vector<std::size_t> of_class;
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (cells[i] == static_cast<std::uint8_t>(check.cls)) of_class.push_back(i);
        ASSERT_FALSE(of_class.empty()) << check.file;
        std::shuffle(of_class.begin(), of_class.end(), rng);
        of_class.resize(std::min<std::size_t>(of_class.size(), 3000));
        int far = 0;
        for (const std::size_t i : of_class) {
            const int c = static_cast<int>(i % static_cast<std::size_t>(w));
            const int r = static_cast<int>(i / static_cast<std::size_t>(w));
            OGRPoint p(gt[0] + (c + 0.5) * cell, gt[3] - (r + 0.5) * cell);
            const double limit = cell * std::sqrt(2.0) / 2.0 + 1e-6;  // centre to corner
            if (polys.distance(p, 1.0) > limit) ++far;
        }
        EXPECT_EQ(far, 0) << check.file << ": " << far << " of " << of_class.size()
                          << " cells are more than one cell from the real feature";
        // (b) Points on the real feature are covered by the class (or one that wins over it):
        // random points in each polygon's envelope that OGR says are inside it.
        int tested = 0;
        int missed = 0;
        for (std::size_t k = 0; k < polys.parts.size(); ++k) {
            const OGREnvelope& e = polys.envelopes[k];
            std::uniform_real_distribution<double> ux(e.MinX, e.MaxX);
            std::uniform_real_distribution<double> uy(e.MinY, e.MaxY);
            const int quota = std::max<int>(20, static_cast<int>(3000 / polys.parts.size()));
            int tested_here = 0;
            for (int t = 0; t < 50 * quota && tested_here < quota; ++t) {
                OGRPoint p(ux(rng), uy(rng));
                const int c = static_cast<int>(std::floor((p.getX() - gt[0]) / cell));
                const int r = static_cast<int>(std::floor((gt[3] - p.getY()) / cell));
                if (c < 0 || r < 0 || c >= w || r >= h) continue;
                if (!polys.parts[k]->Contains(&p)) continue;
                ++tested;
                ++tested_here;
                const auto v = static_cast<CellClass>(cells[static_cast<std::size_t>(r) * w + c]);
                bool ok = false;
                for (const auto a : check.allowed_inside) ok = ok || v == a;
                // A point within one cell of the outline may sit in a cell whose centre is out.
                if (!ok && polys.boundary_distance(p, 1.0) <= cell * std::sqrt(2.0)) ok = true;
                if (!ok) ++missed;
            }
        }
        EXPECT_GT(tested, 100) << check.file;
        EXPECT_EQ(missed, 0) << check.file << ": " << missed << " of " << tested
                             << " points on the real feature are not covered";
    }
}

}  // namespace

namespace {

// Swellendam's rivers.geojson: its waterway=river features are classified, but lie only in the
// margin around the orthophoto. The layer is refused with that reason, not as unclassifiable.
TEST(Swellendam, LayerOnlyNearTheRasterSaysSo) {
    OFFROAD_REQUIRE_SHARED(wgs, "swellendam/ortho_3420B_wgs84.tif");
    OFFROAD_REQUIRE_SHARED(rivers, "swellendam/rivers.geojson");
    offroad::geo::ensure_gdal();
    const offroad::geo::GeoRaster r(wgs);
    offroad::map::MapBuilder b(r, 0.5);
    offroad::common::Diagnostics d;
    const auto report = b.add_layer({rivers, std::nullopt, std::nullopt}, d);
    EXPECT_EQ(report.classified(), 0);
    EXPECT_EQ(report.unclassified, 0);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("no feature on the raster"), std::string::npos) << d.warnings[0];
    const offroad::test::TempDir dir("rivers");
    const auto cli = offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " info --raster " + wgs +
                                                    " --features " + rivers,
                                                dir.file("err.txt"));
    EXPECT_EQ(cli.exit_code, 2);
    EXPECT_NE(cli.err.find("rivers.geojson: no feature on the raster"), std::string::npos) << cli.err;
}

}  // namespace
