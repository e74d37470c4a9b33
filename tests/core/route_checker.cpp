#include "route_checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "offroad/geo/gdal_env.hpp"

namespace offroad::test {

struct VectorRouteChecker::Impl {
    OGRSpatialReference utm;
    mutable OGRSpatialReference wgs84;
    std::vector<std::unique_ptr<OGRGeometry>> obstacles;
    std::vector<OGREnvelope> envelopes;

    std::unique_ptr<OGRGeometry> to_utm(const OGRGeometry& g) const {
        std::unique_ptr<OGRGeometry> out(g.clone());
        out->assignSpatialReference(g.getSpatialReference() != nullptr ? g.getSpatialReference()
                                                                       : &wgs84);
        if (out->transformTo(const_cast<OGRSpatialReference*>(&utm)) != OGRERR_NONE) return nullptr;
        return out;
    }
    OGRPoint point(double lon, double lat) const {
        OGRPoint p(lon, lat);
        p.assignSpatialReference(&wgs84);
        p.transformTo(const_cast<OGRSpatialReference*>(&utm));
        return p;
    }
};

namespace {

struct Closer {
    void operator()(GDALDataset* d) const { GDALClose(d); }
};

std::string tag(OGRFeature& f, const char* key) {
    const int i = f.GetFieldIndex(key);
    if (i < 0 || !f.IsFieldSetAndNotNull(i)) return "";
    std::string v = f.GetFieldAsString(i);
    return v == "None" ? "" : v;
}

}  // namespace

VectorRouteChecker::VectorRouteChecker(const std::vector<ObstacleSource>& sources,
                                       const std::vector<std::string>& bridge_files, int utm_epsg)
    : impl_(std::make_unique<Impl>()) {
    geo::ensure_gdal();
    impl_->utm.importFromEPSG(utm_epsg);
    impl_->utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    impl_->wgs84.importFromEPSG(4326);
    impl_->wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    // Bridge areas: bridge lines buffered generously (they are where rivers may be crossed).
    std::unique_ptr<OGRGeometry> bridges;
    for (const auto& path : bridge_files) {
        std::unique_ptr<GDALDataset, Closer> ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
        if (!ds) continue;
        for (auto& f : *ds->GetLayer(0)) {
            const std::string b = tag(*f, "bridge");
            if (b.empty() || b == "no" || f->GetGeometryRef() == nullptr) continue;
            auto g = impl_->to_utm(*f->GetGeometryRef());
            if (!g) continue;
            std::unique_ptr<OGRGeometry> area(g->Buffer(4.0));
            bridges = bridges ? std::unique_ptr<OGRGeometry>(bridges->Union(area.get()))
                              : std::move(area);
        }
    }
    for (const auto& src : sources) {
        std::unique_ptr<GDALDataset, Closer> ds(
            GDALDataset::Open(src.path.c_str(), GDAL_OF_VECTOR));
        if (!ds) throw std::runtime_error("checker: cannot open " + src.path);
        for (auto& f : *ds->GetLayer(0)) {
            if (f->GetGeometryRef() == nullptr) continue;
            auto g = impl_->to_utm(*f->GetGeometryRef());
            if (!g) continue;
            const auto type = wkbFlatten(g->getGeometryType());
            const bool areal = type == wkbPolygon || type == wkbMultiPolygon;
            if (!areal) {
                double r = src.buffer_m;
                if (const std::string d = tag(*f, "diameter_crown"); !d.empty())
                    r = std::stod(d) / 2.0;
                if (src.waterway_widths) {
                    const std::string w = tag(*f, "waterway");
                    r = w == "river" ? 5.0 : (w.empty() ? src.buffer_m : 1.5);
                }
                g.reset(g->Buffer(r, 16));
                if (bridges && src.waterway_widths) g.reset(g->Difference(bridges.get()));
            }
            if (!g || g->IsEmpty()) continue;
            OGREnvelope e;
            g->getEnvelope(&e);
            impl_->envelopes.push_back(e);
            impl_->obstacles.push_back(std::move(g));
        }
    }
}

VectorRouteChecker::~VectorRouteChecker() = default;

std::size_t VectorRouteChecker::obstacle_count() const {
    return impl_->obstacles.size();
}

double VectorRouteChecker::distance_to_obstacles(double lon, double lat) const {
    const OGRPoint p = impl_->point(lon, lat);
    double best = std::numeric_limits<double>::max();
    for (const auto& g : impl_->obstacles) best = std::min(best, g->Distance(&p));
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
    std::unique_ptr<GDALDataset, Closer> ds(
        GDALDataset::Open(geojson_path.c_str(), GDAL_OF_VECTOR));
    if (!ds) return runs;
    std::vector<std::pair<int, std::pair<bool, std::vector<std::array<double, 2>>>>> segs;
    for (auto& f : *ds->GetLayer(0)) {
        const OGRGeometry* g = f->GetGeometryRef();
        if (tag(*f, "role") != "segment" || g == nullptr ||
            wkbFlatten(g->getGeometryType()) != wkbLineString)
            continue;
        std::vector<std::array<double, 2>> pts;
        const auto* line = g->toLineString();
        for (int i = 0; i < line->getNumPoints(); ++i)
            pts.push_back({line->getX(i), line->getY(i)});
        segs.push_back(
            {f->GetFieldAsInteger("index"), {tag(*f, "direction") == "reverse", std::move(pts)}});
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

std::string VectorRouteChecker::check(const std::string& geojson_path, double clearance_m,
                                      double tolerance_m, double start_lon, double start_lat,
                                      double goal_lon, double goal_lat, double end_tolerance_m,
                                      double max_curvature) const {
    std::unique_ptr<GDALDataset, Closer> ds(
        GDALDataset::Open(geojson_path.c_str(), GDAL_OF_VECTOR));
    if (!ds) return geojson_path + ": cannot be read";
    std::unique_ptr<OGRGeometry> route;
    for (auto& f : *ds->GetLayer(0)) {
        if (tag(*f, "role") == "route" && f->GetGeometryRef() != nullptr) {
            route = impl_->to_utm(*f->GetGeometryRef());
            break;
        }
    }
    if (!route || wkbFlatten(route->getGeometryType()) != wkbLineString)
        return geojson_path + ": no route LineString";
    const auto* line = route->toLineString();
    std::ostringstream why;
    const OGRPoint s = impl_->point(start_lon, start_lat);
    const OGRPoint g = impl_->point(goal_lon, goal_lat);
    OGRPoint first;
    OGRPoint last;
    line->StartPoint(&first);
    line->EndPoint(&last);
    if (first.Distance(&s) > end_tolerance_m) {
        why << "starts " << first.Distance(&s) << " m from the start";
        return why.str();
    }
    if (last.Distance(&g) > end_tolerance_m) {
        why << "ends " << last.Distance(&g) << " m from the goal";
        return why.str();
    }
    if (max_curvature > 0.0) {
        // Per run driven in one direction: a cusp (stop, then the other way) is not a turn.
        const auto runs = direction_runs(geojson_path);
        double k = 0.0;
        if (runs.size() > 1) {
            for (const auto& [reverse, pts] : runs) {
                OGRLineString run;
                for (const auto& q : pts) run.addPoint(q[0], q[1]);
                const auto utm = impl_->to_utm(run);
                k = std::max(k, max_curvature_of(*utm, 1.0));
            }
        } else {
            k = max_curvature_of(*line, 1.0);
        }
        if (k > max_curvature) {
            why << "curvature " << k << " 1/m exceeds " << max_curvature;
            return why.str();
        }
    }
    OGREnvelope re;
    line->getEnvelope(&re);
    const double need = clearance_m - tolerance_m;
    for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
        const auto& e = impl_->envelopes[i];
        if (e.MaxX < re.MinX - clearance_m || e.MinX > re.MaxX + clearance_m ||
            e.MaxY < re.MinY - clearance_m || e.MinY > re.MaxY + clearance_m)
            continue;
        const double d = line->Distance(impl_->obstacles[i].get());
        if (d < need) {
            why << "passes " << d << " m from obstacle " << i << " (needs " << need << " m)";
            return why.str();
        }
    }
    return "";
}

double VectorRouteChecker::max_curvature_of(const OGRGeometry& g, double step_m) {
    const auto* line = g.toLineString();
    const double len = line->get_Length();
    std::vector<OGRPoint> pts;
    for (double d = 0.0; d <= len; d += step_m) {
        OGRPoint p;
        line->Value(d, &p);
        pts.push_back(p);
    }
    double worst = 0.0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const double ax = pts[i].getX() - pts[i - 1].getX();
        const double ay = pts[i].getY() - pts[i - 1].getY();
        const double bx = pts[i + 1].getX() - pts[i].getX();
        const double by = pts[i + 1].getY() - pts[i].getY();
        const double turn = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
        const double la = std::hypot(ax, ay);
        const double lb = std::hypot(bx, by);
        if (la < 1e-9 || lb < 1e-9) continue;
        worst = std::max(worst, std::abs(turn) / (0.5 * (la + lb)));
    }
    return worst;
}

}  // namespace offroad::test
