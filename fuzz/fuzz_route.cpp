// libFuzzer target: route export -> re-import. A route built from the input (segments of any kind
// and direction, points anywhere within 100 km of a small UTM 34S map, fewer than two points
// now and then) with arbitrary parameter strings and metric values is written as GeoJSON and GPX;
// a write may only be refused with common::InputError, and every file written must read back
// through OGR with the route's geometry (to the 7 decimals GeoJSON keeps) and one track segment
// per route segment.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include "fuzz_support.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/frame.hpp"
#include "offroad/route/export.hpp"

namespace {

using namespace offroad;

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "fuzz_route: %s\n", what.c_str());
    std::abort();
}

route::Route make_route(FuzzedDataProvider& in) {
    const geo::GridSpec& g = fuzz::utm34s_frame().grid();
    route::Route r;
    const int segments = in.ConsumeIntegralInRange(1, 6);
    for (int s = 0; s < segments; ++s) {
        route::Segment seg;
        seg.kind = static_cast<route::SegmentKind>(
            in.ConsumeIntegralInRange(0, route::kSegmentKindCount - 1));
        seg.reverse = in.ConsumeBool();
        const int points =
            in.ConsumeIntegralInRange(in.ConsumeIntegralInRange(0, 9) == 0 ? 0 : 2, 40);
        for (int k = 0; k < points; ++k) {
            // Mostly on the map, sometimes up to 100 km away; a repeated point now and then.
            const double reach = in.ConsumeBool() ? 200.0 : 100000.0;
            const double x = g.origin_x + in.ConsumeFloatingPointInRange(-reach, reach);
            const double y = g.origin_y + in.ConsumeFloatingPointInRange(-reach, reach);
            if (!seg.points_m.empty() && in.ConsumeIntegralInRange(0, 7) == 0)
                seg.points_m.push_back(seg.points_m.back());
            else
                seg.points_m.push_back({x, y});
        }
        r.segments.push_back(std::move(seg));
    }
    return r;
}

route::RouteInfo make_info(FuzzedDataProvider& in) {
    route::RouteInfo info;
    info.start = {in.ConsumeFloatingPoint<double>(), in.ConsumeFloatingPoint<double>(),
                  std::nullopt};
    if (in.ConsumeBool()) info.goal.bearing_deg = in.ConsumeFloatingPoint<double>();
    for (int k = in.ConsumeIntegralInRange(0, 3); k > 0; --k)
        info.parameters.emplace_back(in.ConsumeRandomLengthString(24),
                                     in.ConsumeRandomLengthString(64));
    for (int k = in.ConsumeIntegralInRange(0, 3); k > 0; --k)
        info.metrics.emplace_back(in.ConsumeRandomLengthString(24),
                                  in.ConsumeFloatingPoint<double>());
    if (in.ConsumeBool()) {
        const double z = in.ConsumeFloatingPointInRange(-500.0, 9000.0);
        info.elevation_m = [z](geo::XY) -> std::optional<double> { return z; };
        info.densify_step_m = in.ConsumeBool() ? 0.0 : in.ConsumeFloatingPointInRange(0.5, 50.0);
    }
    info.generator = in.ConsumeRandomLengthString(32);
    info.created_utc = "2026-12-17T00:00:00Z";
    return info;
}

using Dataset = std::unique_ptr<GDALDataset, void (*)(GDALDataset*)>;
Dataset open_vector(const std::string& path) {
    return {GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY),
            [](GDALDataset* d) { GDALClose(d); }};
}

/// The GeoJSON's first feature is the whole route: its points are the route's in lon/lat.
void check_geojson(const std::string& path, const route::Route& r, bool densified) {
    const auto ds = open_vector(path);
    if (!ds || ds->GetLayerCount() != 1) finding("the GeoJSON written does not open as one layer");
    OGRLayer* layer = ds->GetLayer(0);
    if (layer->GetFeatureCount() != static_cast<GIntBig>(r.segments.size()) + 1)
        finding("the GeoJSON has not one feature per segment plus the route");
    std::unique_ptr<OGRFeature> first(layer->GetNextFeature());
    const OGRGeometry* geom = first ? first->GetGeometryRef() : nullptr;
    if (geom == nullptr || wkbFlatten(geom->getGeometryType()) != wkbLineString)
        finding("the GeoJSON's route feature is not a LineString");
    const auto* line = geom->toLineString();
    const auto poly = r.polyline_m();
    if (densified) {
        if (line->getNumPoints() < static_cast<int>(poly.size()))
            finding("the densified GeoJSON route has fewer points than the route");
        return;
    }
    if (line->getNumPoints() != static_cast<int>(poly.size()))
        finding("the GeoJSON route has not the route's points");
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto ll = fuzz::utm34s_frame().planning_to_wgs84(poly[i].x, poly[i].y);
        const int k = static_cast<int>(i);
        if (!ll || std::abs(line->getX(k) - ll->x) > 1.01e-7 ||
            std::abs(line->getY(k) - ll->y) > 1.01e-7)
            finding("GeoJSON point " + std::to_string(i) + " moved");
    }
}

/// The GPX has one track with one track segment per route segment.
void check_gpx(const std::string& path, const route::Route& r) {
    const auto ds = open_vector(path);
    if (!ds) finding("the GPX written does not open");
    OGRLayer* tracks = ds->GetLayerByName("tracks");
    if (tracks == nullptr || tracks->GetFeatureCount() != 1) finding("the GPX has not one track");
    std::unique_ptr<OGRFeature> track(tracks->GetNextFeature());
    const OGRGeometry* geom = track ? track->GetGeometryRef() : nullptr;
    if (geom == nullptr || wkbFlatten(geom->getGeometryType()) != wkbMultiLineString ||
        geom->toMultiLineString()->getNumGeometries() != static_cast<int>(r.segments.size()))
        finding("the GPX track has not one segment per route segment");
}

/// The harness keeps a densified route under kHarnessPoints points by widening the step: the
/// export re-reads what it wrote through OGR, whose GPX reader grows a line one point at a time
/// (a realloc per point), which is quadratic under ASan: a route at the product's cap of 50 000
/// points took over two minutes there. The cap itself is tested by
/// RouteExport.DensifyingALongRouteAddsAtMostTheCapOfPoints.
constexpr double kHarnessPoints = 5000.0;

void bound_densifying(const route::Route& r, route::RouteInfo& info) {
    if (!(info.densify_step_m > 0.0)) return;
    info.densify_step_m = std::max(info.densify_step_m, r.length_m() / kHarnessPoints);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    const route::Route r = make_route(in);
    route::RouteInfo info = make_info(in);
    bound_densifying(r, info);
    const std::string base = "/tmp/offroad-fuzz-" + std::to_string(::getpid()) + "-route";
    const bool densified = info.elevation_m && info.densify_step_m > 0.0;
    try {
        route::write_geojson(r, fuzz::utm34s_frame(), info, base + ".geojson");
        check_geojson(base + ".geojson", r, densified);
    } catch (const common::InputError&) {
    }
    try {
        route::write_gpx(r, fuzz::utm34s_frame(), info, base + ".gpx");
        check_gpx(base + ".gpx", r);
    } catch (const common::InputError&) {
    }
    std::remove((base + ".geojson").c_str());
    std::remove((base + ".gpx").c_str());
    return 0;
}
