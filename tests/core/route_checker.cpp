#include "route_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "offroad/geo/gdal_env.hpp"

namespace offroad::test {

namespace {

struct Closer {
    void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, Closer>;

/// An obstacle in UTM with its envelope and where it comes from ("buildings.geojson feature 3").
struct Obstacle {
    std::unique_ptr<OGRGeometry> geometry;
    OGREnvelope envelope;
    std::string label;
};

std::string tag(OGRFeature& f, const char* key) {
    const int i = f.GetFieldIndex(key);
    if (i < 0 || !f.IsFieldSetAndNotNull(i)) return "";
    std::string v = f.GetFieldAsString(i);
    return v == "None" ? "" : v;
}

[[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("route checker: " + what);
}

Dataset open_vector(const std::string& path) {
    return Dataset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
}

/// Calls fn(feature, where) for every feature of every layer of the vector file; `where` names
/// the layer when there are several and the feature id (" layer roads feature 3", " feature 3").
/// Throws when the file cannot be opened.
void for_each_feature(const std::string& path,
                      const std::function<void(OGRFeature&, const std::string&)>& fn) {
    const Dataset ds = open_vector(path);
    if (!ds) fail(path + ": cannot be opened as a vector file");
    const int layers = ds->GetLayerCount();
    for (OGRLayer* layer : ds->GetLayers()) {
        const std::string prefix =
            layers > 1 ? std::string(" layer ") + layer->GetName() : std::string();
        for (auto& f : *layer) fn(*f, prefix + " feature " + std::to_string(f->GetFID()));
    }
}

bool areal(const OGRGeometry& g) {
    const auto type = wkbFlatten(g.getGeometryType());
    return type == wkbPolygon || type == wkbMultiPolygon;
}

/// A width tag in metres ("3", "3.5", "3.5 m", "3,5"); nullopt when it is not one.
std::optional<double> width_tag_m(const std::string& value) {
    std::string s = value;
    std::replace(s.begin(), s.end(), ',', '.');
    char* end = nullptr;
    const double w = std::strtod(s.c_str(), &end);
    std::string rest(end);
    rest.erase(std::remove(rest.begin(), rest.end(), ' '), rest.end());
    if (end == s.c_str() || !std::isfinite(w) || w <= 0.0 || !(rest.empty() || rest == "m"))
        return std::nullopt;
    return w;
}

/// Full deck width of a bridge feature: its width tag, else the highway's class width.
double deck_width_m(OGRFeature& f, const std::string& label) {
    if (const std::string w = tag(f, "width"); !w.empty()) {
        if (const auto m = width_tag_m(w)) return *m;
        fail(label + ": bridge width '" + w + "' is not a length in metres");
    }
    const std::string h = tag(f, "highway");
    if (h.empty()) fail(label + ": bridge without a width tag or a highway tag to take one from");
    const bool trail =
        h == "track" || h == "path" || h == "footway" || h == "bridleway" || h == "cycleway";
    return trail ? 3.0 : 6.0;
}

double turn_curvature(const OGRPoint& p0, const OGRPoint& p1, const OGRPoint& p2) {
    const double ax = p1.getX() - p0.getX();
    const double ay = p1.getY() - p0.getY();
    const double bx = p2.getX() - p1.getX();
    const double by = p2.getY() - p1.getY();
    const double la = std::hypot(ax, ay);
    const double lb = std::hypot(bx, by);
    if (la < 1e-9 || lb < 1e-9) return 0.0;
    const double turn = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    return std::abs(turn) / (0.5 * (la + lb));
}

}  // namespace

std::string_view to_string(RouteProblem p) {
    switch (p) {
        case RouteProblem::none:
            return "none";
        case RouteProblem::unreadable:
            return "unreadable";
        case RouteProblem::no_route:
            return "no_route";
        case RouteProblem::off_start:
            return "off_start";
        case RouteProblem::off_goal:
            return "off_goal";
        case RouteProblem::outside_map:
            return "outside_map";
        case RouteProblem::curvature:
            return "curvature";
        case RouteProblem::obstacle:
            return "obstacle";
    }
    return "?";
}

struct VectorRouteChecker::Impl {
    OGRSpatialReference utm;
    int epsg = 0;
    mutable OGRSpatialReference wgs84;
    std::vector<Obstacle> obstacles;
    std::unique_ptr<OGRGeometry> bridge_decks;  ///< union of the bridge decks (UTM), or null
    std::unique_ptr<OGRGeometry> map_area;      ///< the map raster's footprint (UTM), or null
    std::string map_path;

    /// The geometry in UTM (lon/lat WGS 84 when it has no CRS); null when it cannot be
    /// reprojected.
    std::unique_ptr<OGRGeometry> to_utm(const OGRGeometry& g) const {
        std::unique_ptr<OGRGeometry> out(g.clone());
        out->assignSpatialReference(g.getSpatialReference() != nullptr ? g.getSpatialReference()
                                                                       : &wgs84);
        if (out->transformTo(const_cast<OGRSpatialReference*>(&utm)) != OGRERR_NONE) return nullptr;
        return out;
    }
    /// The feature's geometry in UTM; throws naming the feature when it has none or it cannot
    /// be reprojected.
    std::unique_ptr<OGRGeometry> feature_utm(OGRFeature& f, const std::string& label) const {
        const OGRGeometry* g = f.GetGeometryRef();
        if (g == nullptr || g->IsEmpty()) fail(label + ": has no geometry");
        auto out = to_utm(*g);
        if (!out) fail(label + ": cannot be reprojected to EPSG:" + std::to_string(epsg));
        return out;
    }
    OGRPoint point(double lon, double lat) const {
        OGRPoint p(lon, lat);
        p.assignSpatialReference(&wgs84);
        p.transformTo(const_cast<OGRSpatialReference*>(&utm));
        return p;
    }

    void add_bridges(const std::string& path);
    void add_source(const ObstacleSource& src);
    void set_map(const std::string& raster_path);

    RouteVerdict ends_problem(const OGRLineString& line, double start_lon, double start_lat,
                              double goal_lon, double goal_lat, double end_tolerance_m) const;
    RouteVerdict map_problem(const OGRLineString& line, double need_m) const;
    RouteVerdict curvature_problem(const std::string& geojson_path, const OGRLineString& line,
                                   double max_curvature) const;
    RouteVerdict obstacle_problem(const OGRLineString& line, double clearance_m,
                                  double need_m) const;
};

void VectorRouteChecker::Impl::add_bridges(const std::string& path) {
    for_each_feature(path, [&](OGRFeature& f, const std::string& where) {
        const std::string label = path + where;
        const std::string b = tag(f, "bridge");
        if (b.empty() || b == "no") return;
        const auto g = feature_utm(f, label);
        if (areal(*g)) return;  // the planner carves bridges with their lines and points only
        std::unique_ptr<OGRGeometry> deck(g->Buffer(deck_width_m(f, label) / 2.0, 16));
        bridge_decks = bridge_decks ? std::unique_ptr<OGRGeometry>(bridge_decks->Union(deck.get()))
                                    : std::move(deck);
    });
}

void VectorRouteChecker::Impl::add_source(const ObstacleSource& src) {
    for_each_feature(src.path, [&](OGRFeature& f, const std::string& where) {
        const std::string label = src.path + where;
        auto g = feature_utm(f, label);
        if (!areal(*g)) {
            double r = src.buffer_m;
            if (const std::string d = tag(f, "diameter_crown"); !d.empty()) {
                const auto m = width_tag_m(d);
                if (!m) fail(label + ": diameter_crown '" + d + "' is not a length in metres");
                r = *m / 2.0;
            }
            if (src.waterway_widths) {
                const std::string w = tag(f, "waterway");
                r = w == "river" ? 5.0 : (w.empty() ? src.buffer_m : 1.5);
            }
            if (!(r > 0.0))
                fail(label + ": a line or point with a 0 m buffer (give the file a buffer)");
            g.reset(g->Buffer(r, 16));
            if (bridge_decks && src.waterway_widths) g.reset(g->Difference(bridge_decks.get()));
        }
        if (!g) fail(label + ": its obstacle area cannot be computed");
        if (g->IsEmpty()) return;  // a waterway wholly under bridge decks
        Obstacle o{std::move(g), {}, std::filesystem::path(src.path).filename().string() + where};
        o.geometry->getEnvelope(&o.envelope);
        obstacles.push_back(std::move(o));
    });
}

void VectorRouteChecker::Impl::set_map(const std::string& raster_path) {
    const Dataset ds(GDALDataset::Open(raster_path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds) fail(raster_path + ": cannot be opened as a raster");
    std::array<double, 6> gt{};
    if (ds->GetGeoTransform(gt.data()) != CE_None) fail(raster_path + ": has no geotransform");
    const OGRSpatialReference* srs = ds->GetSpatialRef();
    if (srs == nullptr || srs->IsEmpty()) fail(raster_path + ": has no CRS");
    OGRSpatialReference own(*srs);
    own.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    // The pixel rectangle's outline, 64 points a side so that it bends as it should in UTM.
    const double w = ds->GetRasterXSize();
    const double h = ds->GetRasterYSize();
    const std::array<std::array<double, 2>, 5> corners{{{0, 0}, {w, 0}, {w, h}, {0, h}, {0, 0}}};
    OGRLinearRing ring;
    for (std::size_t c = 0; c + 1 < corners.size(); ++c)
        for (int k = 0; k < 64; ++k) {
            const double px = corners[c][0] + (corners[c + 1][0] - corners[c][0]) * k / 64.0;
            const double py = corners[c][1] + (corners[c + 1][1] - corners[c][1]) * k / 64.0;
            ring.addPoint(gt[0] + px * gt[1] + py * gt[2], gt[3] + px * gt[4] + py * gt[5]);
        }
    ring.closeRings();
    auto area = std::make_unique<OGRPolygon>();
    area->addRing(&ring);
    area->assignSpatialReference(&own);
    if (area->transformTo(&utm) != OGRERR_NONE)
        fail(raster_path + ": its footprint cannot be reprojected");
    map_area = std::move(area);
    map_path = raster_path;
}

VectorRouteChecker::VectorRouteChecker(const std::vector<ObstacleSource>& sources,
                                       const std::vector<std::string>& bridge_files, int utm_epsg,
                                       const std::string& map_raster)
    : impl_(std::make_unique<Impl>()) {
    geo::ensure_gdal();
    if (impl_->utm.importFromEPSG(utm_epsg) != OGRERR_NONE)
        fail("EPSG:" + std::to_string(utm_epsg) + " is not a known CRS");
    impl_->utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    impl_->epsg = utm_epsg;
    impl_->wgs84.importFromEPSG(4326);
    impl_->wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    for (const auto& path : bridge_files) impl_->add_bridges(path);
    for (const auto& src : sources) impl_->add_source(src);
    if (!map_raster.empty()) impl_->set_map(map_raster);
}

VectorRouteChecker::~VectorRouteChecker() = default;

std::size_t VectorRouteChecker::obstacle_count() const {
    return impl_->obstacles.size();
}

double VectorRouteChecker::distance_to_obstacles(double lon, double lat) const {
    const OGRPoint p = impl_->point(lon, lat);
    double best = std::numeric_limits<double>::max();
    for (const auto& o : impl_->obstacles) best = std::min(best, o.geometry->Distance(&p));
    return best;
}

std::optional<std::pair<double, double>> VectorRouteChecker::end_bearings_deg(
    const std::string& geojson_path) {
    // From the segments, in runs of one direction: the heading at an end is that of its run
    // (turned by 180 degrees where it is driven backwards), never measured across a cusp.
    const auto runs = direction_runs(geojson_path);
    if (runs.empty() || runs.front().second.size() < 2 || runs.back().second.size() < 2)
        return std::nullopt;
    // GeoJSON is lon/lat (x = lon, y = lat) whatever the axis order of EPSG:4326.
    using P = std::array<double, 2>;
    const auto bearing = [](const P& a, const P& b) {
        const double d2r = M_PI / 180.0;
        const double p1 = a[1] * d2r;
        const double p2 = b[1] * d2r;
        const double dl = (b[0] - a[0]) * d2r;
        const double v =
            std::atan2(std::sin(dl) * std::cos(p2),
                       std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl));
        return std::fmod(v / d2r + 360.0, 360.0);
    };
    const auto metres = [](const P& a, const P& b) {
        const double lat = a[1] * M_PI / 180.0;
        return std::hypot((b[0] - a[0]) * 111320.0 * std::cos(lat), (b[1] - a[1]) * 110540.0);
    };
    // From each end to the first vertex of its run at least 0.2 m away (the exported coordinates
    // are rounded, so a centimetre-long first segment has no meaningful direction), or the run's
    // other end when it is shorter.
    const auto& f = runs.front().second;
    std::size_t a = 1;
    while (a + 1 < f.size() && metres(f[0], f[a]) < 0.2) ++a;
    const auto& l = runs.back().second;
    std::size_t b = l.size() - 2;
    while (b > 0 && metres(l[b], l.back()) < 0.2) --b;
    const double flip0 = runs.front().first ? 180.0 : 0.0;
    const double flip1 = runs.back().first ? 180.0 : 0.0;
    return std::make_pair(std::fmod(bearing(f[0], f[a]) + flip0, 360.0),
                          std::fmod(bearing(l[b], l.back()) + flip1, 360.0));
}

std::vector<std::pair<bool, std::vector<std::array<double, 2>>>> VectorRouteChecker::direction_runs(
    const std::string& geojson_path) {
    std::vector<std::pair<bool, std::vector<std::array<double, 2>>>> runs;
    const Dataset ds = open_vector(geojson_path);
    if (!ds) return runs;
    std::vector<std::pair<int, std::pair<bool, std::vector<std::array<double, 2>>>>> segs;
    for (OGRLayer* layer : ds->GetLayers()) {
        for (auto& f : *layer) {
            const OGRGeometry* g = f->GetGeometryRef();
            if (tag(*f, "role") != "segment" || g == nullptr ||
                wkbFlatten(g->getGeometryType()) != wkbLineString)
                continue;
            std::vector<std::array<double, 2>> pts;
            const auto* line = g->toLineString();
            for (int i = 0; i < line->getNumPoints(); ++i)
                pts.push_back({line->getX(i), line->getY(i)});
            segs.push_back({f->GetFieldAsInteger("index"),
                            {tag(*f, "direction") == "reverse", std::move(pts)}});
        }
    }
    std::sort(segs.begin(), segs.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto& [index, seg] : segs) {
        if (runs.empty() || runs.back().first != seg.first) {
            runs.push_back(std::move(seg));
            continue;
        }
        auto& pts = runs.back().second;
        pts.insert(pts.end(), seg.second.begin() + (pts.empty() ? 0 : 1), seg.second.end());
    }
    return runs;
}

double VectorRouteChecker::bearing_difference_deg(double a_deg, double b_deg) {
    const double d = std::fmod(std::fabs(a_deg - b_deg), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

RouteVerdict VectorRouteChecker::Impl::ends_problem(const OGRLineString& line, double start_lon,
                                                    double start_lat, double goal_lon,
                                                    double goal_lat, double end_tolerance_m) const {
    const OGRPoint s = point(start_lon, start_lat);
    const OGRPoint g = point(goal_lon, goal_lat);
    OGRPoint first;
    OGRPoint last;
    line.StartPoint(&first);
    line.EndPoint(&last);
    std::ostringstream why;
    if (first.Distance(&s) > end_tolerance_m) {
        why << "starts " << first.Distance(&s) << " m from the start (allowed " << end_tolerance_m
            << " m)";
        return {RouteProblem::off_start, why.str()};
    }
    if (last.Distance(&g) > end_tolerance_m) {
        why << "ends " << last.Distance(&g) << " m from the goal (allowed " << end_tolerance_m
            << " m)";
        return {RouteProblem::off_goal, why.str()};
    }
    return {};
}

RouteVerdict VectorRouteChecker::Impl::map_problem(const OGRLineString& line, double need_m) const {
    if (!map_area) return {};
    std::ostringstream why;
    if (!map_area->Contains(&line)) {
        const std::unique_ptr<OGRGeometry> off(line.Difference(map_area.get()));
        const double off_m = off && wkbFlatten(off->getGeometryType()) == wkbLineString
                                 ? off->toLineString()->get_Length()
                                 : (off && wkbFlatten(off->getGeometryType()) == wkbMultiLineString
                                        ? off->toMultiLineString()->get_Length()
                                        : 0.0);
        why << "leaves the map " << map_path << " (" << off_m << " m of the route outside it)";
        return {RouteProblem::outside_map, why.str()};
    }
    const std::unique_ptr<OGRGeometry> edge(map_area->Boundary());
    const double d = line.Distance(edge.get());
    if (d < need_m) {
        why << "passes " << d << " m from the edge of the map " << map_path << " (needs " << need_m
            << " m)";
        return {RouteProblem::outside_map, why.str()};
    }
    return {};
}

RouteVerdict VectorRouteChecker::Impl::curvature_problem(const std::string& geojson_path,
                                                         const OGRLineString& line,
                                                         double max_curvature) const {
    if (!(max_curvature > 0.0)) return {};
    // Per run driven in one direction: a cusp (stop, then the other way) is not a turn.
    const auto runs = direction_runs(geojson_path);
    double k = 0.0;
    if (runs.size() > 1) {
        for (const auto& [reverse, pts] : runs) {
            OGRLineString run;
            for (const auto& q : pts) run.addPoint(q[0], q[1]);
            const auto utm_run = to_utm(run);
            if (!utm_run)
                return {RouteProblem::unreadable, geojson_path + ": a run cannot be reprojected"};
            k = std::max(k, max_curvature_of(*utm_run, 1.0));
        }
    } else {
        k = max_curvature_of(line, 1.0);
    }
    if (k <= max_curvature) return {};
    std::ostringstream why;
    why << "curvature " << k << " 1/m exceeds " << max_curvature;
    return {RouteProblem::curvature, why.str()};
}

RouteVerdict VectorRouteChecker::Impl::obstacle_problem(const OGRLineString& line,
                                                        double clearance_m, double need_m) const {
    OGREnvelope re;
    line.getEnvelope(&re);
    for (const auto& o : obstacles) {
        const auto& e = o.envelope;
        if (e.MaxX < re.MinX - clearance_m || e.MinX > re.MaxX + clearance_m ||
            e.MaxY < re.MinY - clearance_m || e.MinY > re.MaxY + clearance_m)
            continue;
        const double d = line.Distance(o.geometry.get());
        if (d < need_m) {
            std::ostringstream why;
            why << "passes " << d << " m from obstacle " << o.label << " (needs " << need_m
                << " m)";
            return {RouteProblem::obstacle, why.str()};
        }
    }
    return {};
}

RouteVerdict VectorRouteChecker::verdict(const std::string& geojson_path, double clearance_m,
                                         double tolerance_m, double start_lon, double start_lat,
                                         double goal_lon, double goal_lat, double end_tolerance_m,
                                         double max_curvature) const {
    const Dataset ds = open_vector(geojson_path);
    if (!ds) return {RouteProblem::unreadable, geojson_path + ": cannot be read"};
    std::unique_ptr<OGRGeometry> route;
    bool found = false;
    for (OGRLayer* layer : ds->GetLayers()) {
        for (auto& f : *layer) {
            if (tag(*f, "role") != "route" || f->GetGeometryRef() == nullptr) continue;
            route = impl_->to_utm(*f->GetGeometryRef());
            found = true;
            break;
        }
        if (found) break;
    }
    if (found && !route)
        return {RouteProblem::unreadable, geojson_path + ": the route cannot be reprojected"};
    if (!route || wkbFlatten(route->getGeometryType()) != wkbLineString)
        return {RouteProblem::no_route, geojson_path + ": no route LineString"};
    const auto& line = *route->toLineString();
    const double need = clearance_m - tolerance_m;
    // In order, each only when the ones before it passed.
    if (auto v =
            impl_->ends_problem(line, start_lon, start_lat, goal_lon, goal_lat, end_tolerance_m);
        !v.ok())
        return v;
    if (auto v = impl_->map_problem(line, need); !v.ok()) return v;
    if (auto v = impl_->curvature_problem(geojson_path, line, max_curvature); !v.ok()) return v;
    return impl_->obstacle_problem(line, clearance_m, need);
}

std::string VectorRouteChecker::check(const std::string& geojson_path, double clearance_m,
                                      double tolerance_m, double start_lon, double start_lat,
                                      double goal_lon, double goal_lat, double end_tolerance_m,
                                      double max_curvature) const {
    return verdict(geojson_path, clearance_m, tolerance_m, start_lon, start_lat, goal_lon, goal_lat,
                   end_tolerance_m, max_curvature)
        .message;
}

double VectorRouteChecker::max_curvature_of(const OGRGeometry& g, double step_m) {
    const auto* line = g.toLineString();
    const double len = line->get_Length();
    const auto at = [&](double d) {
        OGRPoint p;
        line->Value(d, &p);
        return p;
    };
    std::vector<OGRPoint> pts;
    for (int i = 0; i * step_m <= len; ++i) pts.push_back(at(i * step_m));
    double worst = 0.0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
        worst = std::max(worst, turn_curvature(pts[i - 1], pts[i], pts[i + 1]));
    // The final partial step: the last three samples at step_m spacing ending at the end.
    const double last_sample_m = static_cast<double>(pts.size() - 1) * step_m;
    if (len >= 2.0 * step_m && len - last_sample_m > 1e-9)
        worst = std::max(worst, turn_curvature(at(len - 2.0 * step_m), at(len - step_m), at(len)));
    else if (len < 2.0 * step_m && len >= 0.2 * step_m)
        worst = std::max(worst, turn_curvature(at(0.0), at(0.5 * len), at(len)));
    return worst;
}

}  // namespace offroad::test
