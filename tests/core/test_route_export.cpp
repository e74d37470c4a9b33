// Route geometry helpers and GeoJSON / GPX export: read back with OGR, raw text checks, atomicity.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <cpl_conv.h>
#include <cpl_minixml.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <nlohmann/json.hpp>

#include "offroad/common/error.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/raster.hpp"
#include "offroad/route/export.hpp"
#include "offroad/route/route.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using offroad::common::InputError;
using offroad::geo::PlanningFrame;
using offroad::geo::XY;
using offroad::route::Route;
using offroad::route::RouteInfo;
using offroad::route::Segment;
using offroad::route::SegmentKind;
using offroad::test::TempDir;

struct DatasetCloser {
    void operator()(GDALDataset* ds) const { GDALClose(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

struct XmlDeleter {
    void operator()(CPLXMLNode* node) const { CPLDestroyXMLNode(node); }
};

// A frame over the default synthetic raster: 200 x 200 m in EPSG:32734 at (455000, 6234000).
class RouteExport : public ::testing::Test {
  protected:
    RouteExport() : dir_("route-export"), frame_(make_frame(dir_)) {}

    static PlanningFrame make_frame(const TempDir& dir) {
        const std::string tif = dir.file("map.tif");
        offroad::test::write_geotiff(tif, offroad::test::RasterSpec{});
        const offroad::geo::GeoRaster raster(tif);
        return PlanningFrame::for_raster(raster, std::nullopt);
    }

    // Three segments (trail 3 points, offroad 4 points, smoothed 3 points) sharing their joins.
    static Route three_segments() {
        const double x0 = 455000.0;
        const double y0 = 6234000.0;
        Route route;
        route.segments.push_back({SegmentKind::trail,
                                  {{x0 + 10.1234567, y0 - 20.7654321},
                                   {x0 + 30.5, y0 - 25.25},
                                   {x0 + 50.0, y0 - 40.0}}});
        route.segments.push_back({SegmentKind::offroad,
                                  {{x0 + 50.0, y0 - 40.0},
                                   {x0 + 60.0, y0 - 70.0},
                                   {x0 + 90.3, y0 - 80.1},
                                   {x0 + 120.0, y0 - 100.0}}});
        route.segments.push_back({SegmentKind::smoothed,
                                  {{x0 + 120.0, y0 - 100.0},
                                   {x0 + 150.0, y0 - 130.0},
                                   {x0 + 180.9876543, y0 - 170.1234567}}});
        return route;
    }

    RouteInfo info() const {
        RouteInfo i;
        const auto s = frame_.planning_to_wgs84(455010.1234567, 6233979.2345679);
        const auto g = frame_.planning_to_wgs84(455180.9876543, 6233829.8765433);
        i.start = {s->x, s->y, std::nullopt};
        i.goal = {g->x, g->y, 135.5};
        i.parameters = {{"vehicle", "landcruiser"}, {"cell_size_m", "1"}, {"algorithm", "jps"}};
        i.metrics = {{"plan_time_s", 0.25}, {"expanded_nodes", 12345.0}};
        i.created_utc = "2026-12-13T04:13:26Z";
        return i;
    }

    static std::string read_text(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    // Names of the files in dir_ other than the raster.
    std::vector<std::string> other_files() const {
        std::vector<std::string> out;
        for (const auto& entry : fs::recursive_directory_iterator(dir_.path())) {
            const std::string name = entry.path().filename().string();
            if (name != "map.tif") out.push_back(fs::relative(entry.path(), dir_.path()).string());
        }
        return out;
    }

    static DatasetPtr open_vector(const std::string& path, const char* driver) {
        offroad::geo::ensure_gdal();
        const char* const drivers[] = {driver, nullptr};
        return DatasetPtr(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                                            drivers, nullptr, nullptr));
    }

    void expect_point(const OGRLineString& line, int i, const XY& planning_m) const {
        const auto ll = frame_.planning_to_wgs84(planning_m.x, planning_m.y);
        ASSERT_TRUE(ll);
        EXPECT_NEAR(line.getX(i), ll->x, 1e-7) << "point " << i;
        EXPECT_NEAR(line.getY(i), ll->y, 1e-7) << "point " << i;
    }

    TempDir dir_;
    PlanningFrame frame_;
};

// Every number inside the "coordinates" arrays of a GeoJSON text.
std::vector<std::string> coordinate_numbers(const std::string& text) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while ((pos = text.find("\"coordinates\"", pos)) != std::string::npos) {
        pos = text.find('[', pos);
        int depth = 0;
        std::string number;
        for (; pos < text.size(); ++pos) {
            const char c = text[pos];
            if (c == '[') ++depth;
            if (c == ']') --depth;
            if ((c >= '0' && c <= '9') || c == '.' || c == '-' || c == 'e' || c == 'E' ||
                c == '+') {
                number += c;
            } else {
                if (!number.empty()) out.push_back(number);
                number.clear();
            }
            if (depth == 0) break;
        }
    }
    return out;
}

std::size_t decimals(const std::string& number) {
    const auto dot = number.find('.');
    if (dot == std::string::npos) return 0;
    const auto end = number.find_first_of("eE", dot);
    return (end == std::string::npos ? number.size() : end) - dot - 1;
}

TEST_F(RouteExport, RouteGeometryHelpers) {
    EXPECT_EQ(offroad::route::to_string(SegmentKind::trail), "trail");
    EXPECT_EQ(offroad::route::to_string(SegmentKind::offroad), "offroad");
    EXPECT_EQ(offroad::route::to_string(SegmentKind::hybrid_astar), "hybrid_astar");
    EXPECT_EQ(offroad::route::to_string(SegmentKind::smoothed), "smoothed");

    Route route;
    route.segments.push_back({SegmentKind::smoothed, {{0, 0}, {3, 4}}});         // 5 m
    route.segments.push_back({SegmentKind::trail, {{3, 4}, {3, 14}, {6, 18}}});  // 15 m
    route.segments.push_back({SegmentKind::smoothed, {{6, 18}, {6, 20}}});       // 2 m
    EXPECT_DOUBLE_EQ(route.segments[1].length_m(), 15.0);
    EXPECT_DOUBLE_EQ(route.length_m(), 22.0);
    const auto by_kind = route.length_by_kind_m();
    ASSERT_EQ(by_kind.size(), 2u);  // SegmentKind order: trail before smoothed
    EXPECT_EQ(by_kind[0].first, SegmentKind::trail);
    EXPECT_DOUBLE_EQ(by_kind[0].second, 15.0);
    EXPECT_EQ(by_kind[1].first, SegmentKind::smoothed);
    EXPECT_DOUBLE_EQ(by_kind[1].second, 7.0);
    const auto line = route.polyline_m();
    ASSERT_EQ(line.size(), 5u);
    EXPECT_DOUBLE_EQ(line[2].y, 14.0);
    EXPECT_DOUBLE_EQ(line[4].y, 20.0);
    EXPECT_TRUE(Route{}.polyline_m().empty());
    EXPECT_DOUBLE_EQ(Route{}.length_m(), 0.0);

    const std::string now = offroad::route::now_utc_iso8601();
    ASSERT_EQ(now.size(), 20u) << now;
    EXPECT_EQ(now[4], '-');
    EXPECT_EQ(now[10], 'T');
    EXPECT_EQ(now[19], 'Z');
}

TEST_F(RouteExport, GeoJsonReadsBackWithOgr) {
    const Route route = three_segments();
    const std::string path = dir_.file("route.geojson");
    offroad::route::write_geojson(route, frame_, info(), path);
    EXPECT_EQ(other_files(), std::vector<std::string>{"route.geojson"});

    const DatasetPtr ds = open_vector(path, "GeoJSON");
    ASSERT_TRUE(ds);
    ASSERT_EQ(ds->GetLayerCount(), 1);
    OGRLayer* layer = ds->GetLayer(0);
    ASSERT_EQ(layer->GetFeatureCount(), 4);
    layer->ResetReading();

    const OGRFeatureUniquePtr first(layer->GetNextFeature());
    ASSERT_TRUE(first);
    EXPECT_STREQ(first->GetFieldAsString("role"), "route");
    EXPECT_NEAR(first->GetFieldAsDouble("length_m"), route.length_m(), 1e-6);
    double sum_m = 0.0;
    for (const Segment& s : route.segments) sum_m += s.length_m();
    EXPECT_NEAR(first->GetFieldAsDouble("length_m"), sum_m, 1e-6);
    EXPECT_NEAR(first->GetFieldAsDouble("plan_time_s"), 0.25, 1e-12);
    EXPECT_GE(first->GetFieldIndex("created"),
              0);  // OGR reads it as a DateTime; text checked below
    EXPECT_STREQ(first->GetFieldAsString("generator"), "offroad-planner");
    const OGRGeometry* geometry = first->GetGeometryRef();
    ASSERT_NE(geometry, nullptr);
    ASSERT_EQ(wkbFlatten(geometry->getGeometryType()), wkbLineString);
    const auto* line = geometry->toLineString();
    const auto polyline_m = route.polyline_m();
    ASSERT_EQ(polyline_m.size(), 3u + 4u + 3u - 2u);
    ASSERT_EQ(line->getNumPoints(), static_cast<int>(polyline_m.size()));
    for (int i = 0; i < line->getNumPoints(); ++i)
        expect_point(*line, i, polyline_m[static_cast<std::size_t>(i)]);
    // lon, lat order (the raster is near 20.5 E, 34.0 S).
    EXPECT_NEAR(line->getX(0), 20.5, 0.05);
    EXPECT_NEAR(line->getY(0), -34.0, 0.05);

    const char* kinds[] = {"trail", "offroad", "smoothed"};
    for (int i = 0; i < 3; ++i) {
        const OGRFeatureUniquePtr f(layer->GetNextFeature());
        ASSERT_TRUE(f);
        EXPECT_STREQ(f->GetFieldAsString("role"), "segment");
        EXPECT_STREQ(f->GetFieldAsString("kind"), kinds[i]);
        EXPECT_EQ(f->GetFieldAsInteger("index"), i);
        const Segment& seg = route.segments[static_cast<std::size_t>(i)];
        EXPECT_NEAR(f->GetFieldAsDouble("length_m"), seg.length_m(), 1e-6);
        EXPECT_FALSE(f->IsFieldSetAndNotNull(f->GetFieldIndex("generator")));
        const auto* seg_line = f->GetGeometryRef()->toLineString();
        ASSERT_EQ(seg_line->getNumPoints(), static_cast<int>(seg.points_m.size()));
        for (int k = 0; k < seg_line->getNumPoints(); ++k)
            expect_point(*seg_line, k, seg.points_m[static_cast<std::size_t>(k)]);
    }
    EXPECT_FALSE(OGRFeatureUniquePtr(layer->GetNextFeature()));
}

TEST_F(RouteExport, GeoJsonRawTextIsRfc7946WithObjectProperties) {
    const Route route = three_segments();
    const std::string path = dir_.file("route.geojson");
    const RouteInfo ri = info();
    offroad::route::write_geojson(route, frame_, ri, path);
    const std::string text = read_text(path);

    const auto numbers = coordinate_numbers(text);
    EXPECT_EQ(numbers.size(), 2u * (8u + 3u + 4u + 3u));
    std::size_t max_decimals = 0;
    for (const std::string& n : numbers) max_decimals = std::max(max_decimals, decimals(n));
    // 9 decimals (~1 mm), not RFC 7946's suggested 6-7: see CoordinatesNearWholeDegreesAreKept.
    EXPECT_LE(max_decimals, 9u);
    EXPECT_GE(max_decimals, 7u);  // not rounded to centimetres or worse

    const auto j = nlohmann::json::parse(text);
    EXPECT_EQ(j.at("type"), "FeatureCollection");
    EXPECT_FALSE(j.contains("crs"));
    EXPECT_FALSE(j.contains("name"));
    const auto& features = j.at("features");
    ASSERT_EQ(features.size(), 4u);

    const auto& props = features[0].at("properties");
    EXPECT_EQ(props.at("role"), "route");
    ASSERT_TRUE(props.at("length_by_kind_m").is_object());
    const auto& by_kind = props.at("length_by_kind_m");
    EXPECT_EQ(by_kind.size(), 3u);
    EXPECT_NEAR(by_kind.at("trail").get<double>(), route.segments[0].length_m(), 1e-9);
    EXPECT_NEAR(by_kind.at("offroad").get<double>(), route.segments[1].length_m(), 1e-9);
    EXPECT_NEAR(by_kind.at("smoothed").get<double>(), route.segments[2].length_m(), 1e-9);
    EXPECT_FALSE(by_kind.contains("hybrid_astar"));

    const auto& start = props.at("start");
    ASSERT_TRUE(start.is_object());
    EXPECT_NEAR(start.at("lon").get<double>(), ri.start.lon_deg, 1e-7);
    EXPECT_NEAR(start.at("lat").get<double>(), ri.start.lat_deg, 1e-7);
    ASSERT_TRUE(start.contains("bearing_deg"));
    EXPECT_TRUE(start.at("bearing_deg").is_null());
    const auto& goal = props.at("goal");
    ASSERT_TRUE(goal.is_object());
    ASSERT_TRUE(goal.at("bearing_deg").is_number());
    EXPECT_DOUBLE_EQ(goal.at("bearing_deg").get<double>(), 135.5);

    const auto& parameters = props.at("parameters");
    ASSERT_TRUE(parameters.is_object());
    EXPECT_EQ(parameters.at("vehicle"), "landcruiser");
    EXPECT_EQ(parameters.at("cell_size_m"), "1");
    EXPECT_EQ(parameters.at("algorithm"), "jps");
    // Written in the given order.
    EXPECT_LT(text.find("\"vehicle\""), text.find("\"cell_size_m\""));
    EXPECT_LT(text.find("\"cell_size_m\""), text.find("\"algorithm\""));

    ASSERT_TRUE(props.at("expanded_nodes").is_number());
    EXPECT_DOUBLE_EQ(props.at("expanded_nodes").get<double>(), 12345.0);
    EXPECT_EQ(props.at("created"), "2026-12-13T04:13:26Z");
    EXPECT_EQ(props.at("generator"), "offroad-planner");
    EXPECT_FALSE(props.contains("kind"));
    EXPECT_FALSE(props.contains("index"));
    EXPECT_EQ(features[0].at("geometry").at("type"), "LineString");
    EXPECT_EQ(features[0].at("geometry").at("coordinates").size(), 8u);

    const char* kinds[] = {"trail", "offroad", "smoothed"};
    for (std::size_t i = 0; i < 3; ++i) {
        const auto& f = features[i + 1];
        const auto& p = f.at("properties");
        EXPECT_EQ(p.at("role"), "segment");
        EXPECT_EQ(p.at("kind"), kinds[i]);
        EXPECT_EQ(p.at("index"), static_cast<int>(i));
        EXPECT_TRUE(p.at("length_m").is_number());
        // Route-level properties are absent (or null) on segments.
        for (const char* key : {"length_by_kind_m", "start", "goal", "parameters", "created",
                                "generator", "plan_time_s"})
            EXPECT_TRUE(!p.contains(key) || p.at(key).is_null()) << key;
        EXPECT_EQ(f.at("geometry").at("coordinates").size(), route.segments[i].points_m.size());
        const auto& c0 = f.at("geometry").at("coordinates")[0];
        EXPECT_NEAR(c0[0].get<double>(), 20.5, 0.05);
        EXPECT_NEAR(c0[1].get<double>(), -34.0, 0.05);
    }
}

// Coordinates just off a whole degree survive the export (GDAL 3.6 writes -34.00000088 as
// -34.0 at 7 decimals, a 10 cm jump that shows as a kink in the route's curvature).
TEST_F(RouteExport, CoordinatesNearWholeDegreesAreKept) {
    const auto base = frame_.wgs84_to_planning(20.5, -34.0);
    ASSERT_TRUE(base);
    Route route;
    std::vector<XY> pts;
    for (int i = 0; i < 7; ++i)
        pts.push_back({base->x + 0.5 * i, base->y - 0.05 * i});  // just south of -34
    route.segments.push_back({SegmentKind::hybrid_astar, pts});
    const std::string path = dir_.file("near.geojson");
    offroad::route::write_geojson(route, frame_, info(), path);
    const auto ds = open_vector(path, "GeoJSON");
    ASSERT_TRUE(ds);
    const OGRLineString* line = nullptr;
    for (auto& f : *ds->GetLayer(0))
        if (std::string(f->GetFieldAsString("role")) == "route")
            line = f->GetGeometryRef()->toLineString()->clone();
    ASSERT_NE(line, nullptr);
    const std::unique_ptr<const OGRLineString> owned(line);
    ASSERT_EQ(line->getNumPoints(), 7);
    for (int i = 0; i < 7; ++i) {
        const auto ll = frame_.planning_to_wgs84(pts[static_cast<std::size_t>(i)].x,
                                                 pts[static_cast<std::size_t>(i)].y);
        EXPECT_NEAR(line->getY(i), ll->y, 2e-8) << "point " << i;  // ~2 mm
        EXPECT_NEAR(line->getX(i), ll->x, 2e-8) << "point " << i;
    }
}

TEST_F(RouteExport, GpxReadsBackWithOgrAndIsGpx11) {
    const Route route = three_segments();
    const std::string path = dir_.file("route.gpx");
    offroad::route::write_gpx(route, frame_, info(), path);
    EXPECT_EQ(other_files(), std::vector<std::string>{"route.gpx"});

    {
        const DatasetPtr ds = open_vector(path, "GPX");
        ASSERT_TRUE(ds);
        OGRLayer* tracks = ds->GetLayerByName("tracks");
        ASSERT_NE(tracks, nullptr);
        ASSERT_EQ(tracks->GetFeatureCount(), 1);
        tracks->ResetReading();
        const OGRFeatureUniquePtr trk(tracks->GetNextFeature());
        ASSERT_TRUE(trk);
        EXPECT_STREQ(trk->GetFieldAsString("name"), "route");
        EXPECT_NE(std::string(trk->GetFieldAsString("desc")).find("length"), std::string::npos);
        const OGRGeometry* g = trk->GetGeometryRef();
        ASSERT_NE(g, nullptr);
        ASSERT_EQ(wkbFlatten(g->getGeometryType()), wkbMultiLineString);
        const auto* multi = g->toMultiLineString();
        ASSERT_EQ(multi->getNumGeometries(), 3);
        for (int i = 0; i < 3; ++i) {
            const auto* part = multi->getGeometryRef(i);
            const Segment& seg = route.segments[static_cast<std::size_t>(i)];
            ASSERT_EQ(part->getNumPoints(), static_cast<int>(seg.points_m.size()));
            for (int k = 0; k < part->getNumPoints(); ++k)
                expect_point(*part, k, seg.points_m[static_cast<std::size_t>(k)]);
        }

        OGRLayer* routes = ds->GetLayerByName("routes");
        ASSERT_NE(routes, nullptr);
        ASSERT_EQ(routes->GetFeatureCount(), 1);
        routes->ResetReading();
        const OGRFeatureUniquePtr rte(routes->GetNextFeature());
        ASSERT_TRUE(rte);
        const auto* rline = rte->GetGeometryRef()->toLineString();
        ASSERT_EQ(rline->getNumPoints(), 4);
        expect_point(*rline, 0, route.segments[0].points_m.front());
        expect_point(*rline, 1, route.segments[0].points_m.back());
        expect_point(*rline, 2, route.segments[1].points_m.back());
        expect_point(*rline, 3, route.segments[2].points_m.back());
        EXPECT_NEAR(rline->getX(0), 20.5, 0.05);
        EXPECT_NEAR(rline->getY(0), -34.0, 0.05);
    }

    // GPX 1.1 root element, and the schema's element order: metadata?, wpt*, rte*, trk*.
    const std::unique_ptr<CPLXMLNode, XmlDeleter> xml(CPLParseXMLFile(path.c_str()));
    ASSERT_TRUE(xml);
    const CPLXMLNode* gpx = CPLGetXMLNode(xml.get(), "=gpx");
    ASSERT_NE(gpx, nullptr);
    EXPECT_STREQ(CPLGetXMLValue(gpx, "version", ""), "1.1");
    EXPECT_STREQ(CPLGetXMLValue(gpx, "xmlns", ""), "http://www.topografix.com/GPX/1/1");
    EXPECT_STRNE(CPLGetXMLValue(gpx, "creator", ""), "");
    const std::vector<std::string> order = {"metadata", "wpt", "rte", "trk", "extensions"};
    std::size_t rank = 0;
    int rte_count = 0;
    int trk_count = 0;
    int trkseg_count = 0;
    for (const CPLXMLNode* child = gpx->psChild; child != nullptr; child = child->psNext) {
        if (child->eType != CXT_Element) continue;
        const std::string name = child->pszValue;
        std::size_t r = 0;
        while (r < order.size() && order[r] != name) ++r;
        ASSERT_LT(r, order.size()) << "unexpected element <" << name << ">";
        EXPECT_GE(r, rank) << "<" << name << "> out of GPX 1.1 order";
        rank = r;
        if (name == "rte") ++rte_count;
        if (name == "trk") {
            ++trk_count;
            for (const CPLXMLNode* s = child->psChild; s != nullptr; s = s->psNext)
                if (s->eType == CXT_Element && std::string(s->pszValue) == "trkseg") ++trkseg_count;
        }
    }
    EXPECT_EQ(rte_count, 1);
    EXPECT_EQ(trk_count, 1);
    EXPECT_EQ(trkseg_count, 3);
}

TEST_F(RouteExport, MissingDirectoryThrowsNamingThePathAndLeavesNoTempFile) {
    const Route route = three_segments();
    for (const std::string name : {"route.geojson", "route.gpx"}) {
        const std::string path = dir_.file("missing/" + name);
        try {
            if (name.ends_with(".gpx"))
                offroad::route::write_gpx(route, frame_, info(), path);
            else
                offroad::route::write_geojson(route, frame_, info(), path);
            ADD_FAILURE() << "no exception for " << path;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(path + ": cannot be written (", 0), 0u) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
        EXPECT_TRUE(other_files().empty());
    }
}

TEST_F(RouteExport, FailedWriteLeavesExistingFileUnchanged) {
    Route bad = three_segments();
    bad.segments[1].points_m[2].x = std::numeric_limits<double>::quiet_NaN();
    for (const std::string name : {"route.geojson", "route.gpx"}) {
        const std::string path = dir_.file(name);
        offroad::test::write_text(path, "old contents\n");
        const auto write = [&](const Route& r) {
            if (name.ends_with(".gpx"))
                offroad::route::write_gpx(r, frame_, info(), path);
            else
                offroad::route::write_geojson(r, frame_, info(), path);
        };
        try {
            write(bad);
            ADD_FAILURE() << "no exception for " << path;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(path + ": cannot be written (", 0), 0u) << what;
            EXPECT_NE(what.find("segment 1 point 2"), std::string::npos) << what;
        }
        EXPECT_EQ(read_text(path), "old contents\n");
        EXPECT_EQ(other_files(), std::vector<std::string>{name});

        // A good write replaces it.
        write(three_segments());
        EXPECT_NE(read_text(path), "old contents\n");
        EXPECT_EQ(other_files(), std::vector<std::string>{name});
        fs::remove(path);
    }
}

TEST_F(RouteExport, FailedRenameRemovesTheTempFile) {
    // The target is a non-empty directory: the file is written, then the rename fails.
    const std::string path = dir_.file("route.geojson");
    fs::create_directories(path);
    offroad::test::write_text(dir_.file("route.geojson/keep"), "x");
    EXPECT_THROW(offroad::route::write_geojson(three_segments(), frame_, info(), path), InputError);
    EXPECT_EQ(other_files(), (std::vector<std::string>{"route.geojson", "route.geojson/keep"}));
}

TEST_F(RouteExport, EmptyRouteIsAnInputError) {
    const std::string path = dir_.file("route.geojson");
    for (const Route& route : {Route{}, Route{{Segment{SegmentKind::trail, {}}}}}) {
        try {
            offroad::route::write_geojson(route, frame_, info(), path);
            ADD_FAILURE() << "no exception";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("route has no points"), std::string::npos)
                << e.what();
        }
        EXPECT_THROW(offroad::route::write_gpx(route, frame_, info(), dir_.file("route.gpx")),
                     InputError);
    }
    EXPECT_TRUE(other_files().empty());
}

TEST_F(RouteExport, MetricNameClashIsAnInputError) {
    RouteInfo ri = info();
    ri.metrics.emplace_back("length_m", 1.0);
    EXPECT_THROW(
        offroad::route::write_geojson(three_segments(), frame_, ri, dir_.file("route.geojson")),
        InputError);
    EXPECT_TRUE(other_files().empty());
}

// ---- elevation, length by ground, route report metrics ----

// A tilted plane over the map: 120 m at the raster's north-west corner, +0.1 m per metre east,
// +0.05 m per metre south; unknown (nullopt) east of x0 + hole_from_m.
std::function<std::optional<double>(XY)> plane_sampler(double hole_from_m = 1e9) {
    return [hole_from_m](XY p) -> std::optional<double> {
        const double dx = p.x - 455000.0;
        if (dx >= hole_from_m) return std::nullopt;
        return 120.0 + 0.1 * dx + 0.05 * (6234000.0 - p.y);
    };
}

TEST_F(RouteExport, GeoJsonCoordinatesCarryTheElevation) {
    const Route route = three_segments();
    RouteInfo ri = info();
    ri.elevation_m = plane_sampler();
    const std::string path = dir_.file("route3d.geojson");
    offroad::route::write_geojson(route, frame_, ri, path);

    const DatasetPtr ds = open_vector(path, "GeoJSON");
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayer(0);
    EXPECT_TRUE(OGR_GT_HasZ(layer->GetGeomType())) << OGRGeometryTypeToName(layer->GetGeomType());
    layer->ResetReading();
    const OGRFeatureUniquePtr first(layer->GetNextFeature());
    ASSERT_TRUE(first);
    const OGRGeometry* g = first->GetGeometryRef();
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->getGeometryType(), wkbLineString25D);
    const auto* line = g->toLineString();
    const auto polyline_m = route.polyline_m();
    ASSERT_EQ(line->getNumPoints(), static_cast<int>(polyline_m.size()));
    for (int i = 0; i < line->getNumPoints(); ++i) {
        const XY& p = polyline_m[static_cast<std::size_t>(i)];
        expect_point(*line, i, p);
        EXPECT_NEAR(line->getZ(i), *ri.elevation_m(p), 6e-4) << "point " << i;
    }
    for (const Segment& seg : route.segments) {
        const OGRFeatureUniquePtr f(layer->GetNextFeature());
        ASSERT_TRUE(f);
        const auto* seg_line = f->GetGeometryRef()->toLineString();
        ASSERT_TRUE(seg_line->Is3D());
        ASSERT_EQ(seg_line->getNumPoints(), static_cast<int>(seg.points_m.size()));
        for (int k = 0; k < seg_line->getNumPoints(); ++k)
            EXPECT_NEAR(seg_line->getZ(k),
                        *ri.elevation_m(seg.points_m[static_cast<std::size_t>(k)]), 6e-4);
    }
    // Raw text: three numbers per position (RFC 7946 section 3.1.1).
    const auto j = nlohmann::json::parse(read_text(path));
    for (const auto& f : j.at("features"))
        for (const auto& position : f.at("geometry").at("coordinates"))
            EXPECT_EQ(position.size(), 3u) << position.dump();
    EXPECT_EQ(coordinate_numbers(read_text(path)).size(), 3u * (8u + 3u + 4u + 3u));
}

TEST_F(RouteExport, UnknownElevationsAreInterpolatedAlongTheRoute) {
    const Route route = three_segments();
    RouteInfo ri = info();
    ri.elevation_m = plane_sampler(55.0);  // known for the first 3 route points only
    const std::string path = dir_.file("partial.geojson");
    offroad::route::write_geojson(route, frame_, ri, path);
    const auto j = nlohmann::json::parse(read_text(path));
    const auto& coords = j.at("features")[0].at("geometry").at("coordinates");
    const auto polyline_m = route.polyline_m();
    ASSERT_EQ(coords.size(), polyline_m.size());
    // Points 0..2 (x <= 50) are known; 3..7 lie beyond the last known one and keep its value.
    const double last_known = *ri.elevation_m(polyline_m[2]);
    for (std::size_t i = 0; i < coords.size(); ++i) {
        ASSERT_EQ(coords[i].size(), 3u);
        const double expected = i <= 2 ? *ri.elevation_m(polyline_m[i]) : last_known;
        EXPECT_NEAR(coords[i][2].get<double>(), expected, 6e-4) << i;
    }

    // A gap between known points is interpolated linearly in arc length.
    const auto gap = [](XY p) -> std::optional<double> {
        const double dx = p.x - 455000.0;
        if (dx > 55.0 && dx < 130.0) return std::nullopt;  // route points 3, 4, 5 unknown
        return dx;
    };
    ri.elevation_m = gap;
    offroad::route::write_geojson(route, frame_, ri, path);
    const auto k = nlohmann::json::parse(read_text(path));
    const auto& c2 = k.at("features")[0].at("geometry").at("coordinates");
    std::vector<double> s(polyline_m.size(), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i)
        s[i] = s[i - 1] + std::hypot(polyline_m[i].x - polyline_m[i - 1].x,
                                     polyline_m[i].y - polyline_m[i - 1].y);
    const double z2 = 50.0;
    const double z6 = 150.0;
    for (std::size_t i = 3; i <= 5; ++i)
        EXPECT_NEAR(c2[i][2].get<double>(), z2 + (z6 - z2) * (s[i] - s[2]) / (s[6] - s[2]), 6e-4)
            << i;
    // The segments carry the same values at their joins.
    const auto& seg1 = k.at("features")[2].at("geometry").at("coordinates");
    EXPECT_NEAR(seg1[0][2].get<double>(), c2[2][2].get<double>(), 1e-9);
    EXPECT_NEAR(seg1[2][2].get<double>(), c2[4][2].get<double>(), 1e-9);

    // Unknown everywhere: plain 2-D.
    ri.elevation_m = [](XY) -> std::optional<double> { return std::nullopt; };
    offroad::route::write_geojson(route, frame_, ri, path);
    const auto flat = nlohmann::json::parse(read_text(path));
    EXPECT_EQ(flat.at("features")[0].at("geometry").at("coordinates")[0].size(), 2u);
}

TEST_F(RouteExport, GpxPointsHaveEle) {
    const Route route = three_segments();
    RouteInfo ri = info();
    ri.elevation_m = plane_sampler();
    const std::string path = dir_.file("route3d.gpx");
    offroad::route::write_gpx(route, frame_, ri, path);

    const std::unique_ptr<CPLXMLNode, XmlDeleter> xml(CPLParseXMLFile(path.c_str()));
    ASSERT_TRUE(xml);
    const CPLXMLNode* gpx = CPLGetXMLNode(xml.get(), "=gpx");
    ASSERT_NE(gpx, nullptr);
    std::vector<double> trk_ele;
    std::vector<double> rte_ele;
    for (const CPLXMLNode* child = gpx->psChild; child != nullptr; child = child->psNext) {
        if (child->eType != CXT_Element) continue;
        const std::string name = child->pszValue;
        for (const CPLXMLNode* a = child->psChild; a != nullptr; a = a->psNext) {
            if (a->eType != CXT_Element) continue;
            if (name == "rte" && std::string(a->pszValue) == "rtept") {
                const char* ele = CPLGetXMLValue(a, "ele", nullptr);
                ASSERT_NE(ele, nullptr) << "rtept without <ele>";
                rte_ele.push_back(std::atof(ele));
            }
            if (name != "trk" || std::string(a->pszValue) != "trkseg") continue;
            for (const CPLXMLNode* pt = a->psChild; pt != nullptr; pt = pt->psNext) {
                if (pt->eType != CXT_Element || std::string(pt->pszValue) != "trkpt") continue;
                const char* ele = CPLGetXMLValue(pt, "ele", nullptr);
                ASSERT_NE(ele, nullptr) << "trkpt without <ele>";
                trk_ele.push_back(std::atof(ele));
            }
        }
    }
    std::vector<double> expected;
    for (const Segment& seg : route.segments)
        for (const XY& p : seg.points_m) expected.push_back(*ri.elevation_m(p));
    ASSERT_EQ(trk_ele.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(trk_ele[i], expected[i], 1e-3) << i;
    ASSERT_EQ(rte_ele.size(), 4u);
    EXPECT_NEAR(rte_ele[0], *ri.elevation_m(route.segments[0].points_m.front()), 1e-3);
    EXPECT_NEAR(rte_ele[3], *ri.elevation_m(route.segments[2].points_m.back()), 1e-3);

    // OGR reads the track as 2.5-D with the same elevations (config option GPX_ELE_AS_25D, read
    // when the layers are made).
    CPLSetThreadLocalConfigOption("GPX_ELE_AS_25D", "YES");
    const DatasetPtr ds = open_vector(path, "GPX");
    CPLSetThreadLocalConfigOption("GPX_ELE_AS_25D", nullptr);
    ASSERT_TRUE(ds);
    OGRLayer* tracks = ds->GetLayerByName("tracks");
    ASSERT_NE(tracks, nullptr);
    tracks->ResetReading();
    const OGRFeatureUniquePtr trk(tracks->GetNextFeature());
    ASSERT_TRUE(trk);
    const auto* part = trk->GetGeometryRef()->toMultiLineString()->getGeometryRef(1);
    ASSERT_TRUE(part->Is3D());
    EXPECT_NEAR(part->getZ(2), *ri.elevation_m(route.segments[1].points_m[2]), 1e-3);

    // Without a sampler there is no <ele>.
    offroad::route::write_gpx(route, frame_, info(), path);
    EXPECT_EQ(read_text(path).find("<ele>"), std::string::npos);
}

TEST_F(RouteExport, LengthByGroundAndReportMetricsAreProperties) {
    const Route route = three_segments();
    RouteInfo ri = info();
    ri.length_by_ground_m = {{"trail", 812.0}, {"free", 40.5}, {"forest", 12.25}};
    for (const auto& m : std::vector<std::pair<std::string, double>>{{"eta_s", 321.5},
                                                                     {"climb_m", 12.0},
                                                                     {"descent_m", 3.5},
                                                                     {"max_grade_pct", 14.2},
                                                                     {"max_slope_deg", 9.75}})
        ri.metrics.push_back(m);
    const std::string path = dir_.file("ground.geojson");
    offroad::route::write_geojson(route, frame_, ri, path);

    // Through OGR: a JSON string field holding an object.
    const DatasetPtr ds = open_vector(path, "GeoJSON");
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayer(0);
    layer->ResetReading();
    const OGRFeatureUniquePtr first(layer->GetNextFeature());
    ASSERT_TRUE(first);
    const int index = first->GetFieldIndex("length_by_ground_m");
    ASSERT_GE(index, 0);
    EXPECT_EQ(first->GetFieldDefnRef(index)->GetSubType(), OFSTJSON);
    const auto by_ground = nlohmann::json::parse(first->GetFieldAsString(index));
    ASSERT_TRUE(by_ground.is_object());
    EXPECT_EQ(by_ground.size(), 3u);
    EXPECT_DOUBLE_EQ(by_ground.at("trail").get<double>(), 812.0);
    EXPECT_DOUBLE_EQ(by_ground.at("free").get<double>(), 40.5);
    EXPECT_DOUBLE_EQ(by_ground.at("forest").get<double>(), 12.25);
    EXPECT_DOUBLE_EQ(first->GetFieldAsDouble("eta_s"), 321.5);

    // Raw text: an object in the given order, and the metrics as numbers.
    const std::string text = read_text(path);
    const auto props = nlohmann::json::parse(text).at("features")[0].at("properties");
    ASSERT_TRUE(props.at("length_by_ground_m").is_object());
    EXPECT_LT(text.find("\"free\""), text.find("\"forest\""));
    for (const char* key : {"eta_s", "climb_m", "descent_m", "max_grade_pct", "max_slope_deg"})
        EXPECT_TRUE(props.at(key).is_number()) << key;
    EXPECT_DOUBLE_EQ(props.at("max_slope_deg").get<double>(), 9.75);
    // Segments do not repeat it; a route without it omits it.
    const auto seg_props = nlohmann::json::parse(text).at("features")[1].at("properties");
    EXPECT_TRUE(!seg_props.contains("length_by_ground_m") ||
                seg_props.at("length_by_ground_m").is_null());
    offroad::route::write_geojson(route, frame_, info(), path);
    const auto plain = nlohmann::json::parse(read_text(path)).at("features")[0].at("properties");
    EXPECT_TRUE(!plain.contains("length_by_ground_m") || plain.at("length_by_ground_m").is_null());

    // A name given twice is refused, naming it.
    ri.length_by_ground_m.emplace_back("trail", 1.0);
    try {
        offroad::route::write_geojson(route, frame_, ri, dir_.file("twice.geojson"));
        ADD_FAILURE() << "no exception";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("\"trail\" is used twice"), std::string::npos)
            << e.what();
    }
}

/// The route LineString of a written GeoJSON route (its first feature's geometry), or null.
std::unique_ptr<OGRLineString> route_line(GDALDataset& ds) {
    OGRLayer* layer = ds.GetLayer(0);
    if (layer == nullptr) return nullptr;
    layer->ResetReading();
    const OGRFeatureUniquePtr first(layer->GetNextFeature());
    const OGRGeometry* g = first ? first->GetGeometryRef() : nullptr;
    if (g == nullptr || wkbFlatten(g->getGeometryType()) != wkbLineString) return nullptr;
    return std::unique_ptr<OGRLineString>(g->toLineString()->clone());
}

}  // namespace

TEST_F(RouteExport, DensifiedElevationsEveryStepKeepTheVertices) {
    const Route route = three_segments();
    RouteInfo ri = info();
    ri.elevation_m = plane_sampler();
    ri.densify_step_m = 1.0;
    const std::string path = dir_.file("dense.geojson");
    offroad::route::write_geojson(route, frame_, ri, path);
    const DatasetPtr ds = open_vector(path, "GeoJSON");
    ASSERT_TRUE(ds);
    const auto line = route_line(*ds);
    ASSERT_TRUE(line);
    const auto polyline_m = route.polyline_m();
    const double length_m = offroad::route::polyline_length(polyline_m);
    // At least one point per metre, every original vertex among them, in order.
    EXPECT_GE(line->getNumPoints(), static_cast<int>(std::floor(length_m)));
    std::size_t next_vertex = 0;
    for (int i = 0; i < line->getNumPoints() && next_vertex < polyline_m.size(); ++i) {
        OGRPoint pt;
        line->getPoint(i, &pt);
        const auto p_m = frame_.wgs84_to_planning(pt.getX(), pt.getY());
        ASSERT_TRUE(p_m);
        EXPECT_NEAR(line->getZ(i), *ri.elevation_m(*p_m), 6e-4) << "point " << i;
        const XY& v = polyline_m[next_vertex];
        if (std::hypot(p_m->x - v.x, p_m->y - v.y) < 1e-3) ++next_vertex;
    }
    EXPECT_EQ(next_vertex, polyline_m.size());
    // Without densify_step_m the vertices are written as they are (the tests above).
}

// Found by fuzz_route (a 62-byte input ran for minutes): a route of 524 km densified at 0.5 m
// would be over a million points; the step widens so that at most kMaxDensifiedPoints are added,
// evenly, and the route's own vertices stay.
TEST_F(RouteExport, DensifyingALongRouteAddsAtMostTheCapOfPoints) {
    const double x0 = 455000.0;
    const double y0 = 6234000.0;
    Route route;
    route.segments.push_back({SegmentKind::offroad, {{x0, y0}, {x0 + 200000.0, y0}}});
    route.segments.push_back(
        {SegmentKind::offroad, {{x0 + 200000.0, y0}, {x0 + 200000.0, y0 - 100000.0}, {x0, y0}}});
    RouteInfo ri = info();
    ri.elevation_m = plane_sampler();
    ri.densify_step_m = 0.5;
    const std::string path = dir_.file("long.geojson");
    offroad::route::write_geojson(route, frame_, ri, path);
    const DatasetPtr ds = open_vector(path, "GeoJSON");
    ASSERT_TRUE(ds);
    const auto line = route_line(*ds);
    ASSERT_TRUE(line);
    const double length_m = 200000.0 + 100000.0 + std::hypot(200000.0, 100000.0);
    const auto cap = static_cast<int>(offroad::route::kMaxDensifiedPoints);
    EXPECT_LE(line->getNumPoints(), cap + 5);
    EXPECT_GE(line->getNumPoints(), cap - 5);
    // Evenly: no gap between consecutive written points over the widened step (plus rounding).
    const double step_m = length_m / cap;
    double widest_m = 0.0;
    for (int i = 0; i < line->getNumPoints(); i += 997) {  // a sample of the gaps
        if (i + 1 >= line->getNumPoints()) break;
        OGRPoint a;
        OGRPoint b;
        line->getPoint(i, &a);
        line->getPoint(i + 1, &b);
        const auto pa = frame_.wgs84_to_planning(a.getX(), a.getY());
        const auto pb = frame_.wgs84_to_planning(b.getX(), b.getY());
        ASSERT_TRUE(pa && pb);
        widest_m = std::max(widest_m, std::hypot(pb->x - pa->x, pb->y - pa->y));
    }
    EXPECT_LE(widest_m, step_m * 1.01);
    EXPECT_GT(widest_m, step_m * 0.5);
    // The corners are among the points.
    for (const XY v : {XY{x0 + 200000.0, y0}, XY{x0 + 200000.0, y0 - 100000.0}}) {
        bool seen = false;
        for (int i = 0; i < line->getNumPoints() && !seen; ++i) {
            OGRPoint pt;
            line->getPoint(i, &pt);
            const auto p_m = frame_.wgs84_to_planning(pt.getX(), pt.getY());
            seen = p_m && std::hypot(p_m->x - v.x, p_m->y - v.y) < 1e-3;
        }
        EXPECT_TRUE(seen) << v.x << ", " << v.y;
    }
}
