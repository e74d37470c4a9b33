#include "offroad/route/export.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <system_error>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_feature.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include <nlohmann/json.hpp>

#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::route {

using common::InputError;
using geo::XY;

namespace {

namespace fs = std::filesystem;

struct DatasetCloser {
    void operator()(GDALDataset* ds) const { GDALClose(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

/// Internal failure while writing; becomes "PATH: cannot be written (reason)".
struct WriteFailure {
    std::string reason;
};

[[noreturn]] void fail(const std::string& reason) {
    throw WriteFailure{reason};
}

/// The GDAL error text, or `fallback` when GDAL said nothing.
std::string gdal_reason(const std::string& fallback) {
    std::string why = geo::take_gdal_error();
    return why.empty() ? fallback : fallback + ": " + why;
}

/// A temporary file beside the target; removed on destruction unless committed.
class TempFile {
  public:
    explicit TempFile(const fs::path& target) {
        static std::atomic<unsigned> counter{0};
        const std::string name = target.filename().string();
        path_ = target.parent_path() / ("." + name + ".tmp-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter++) + target.extension().string());
        std::error_code ec;
        fs::remove(path_, ec);  // a stale file of ours (same pid) would make the driver refuse
    }
    ~TempFile() {
        if (!committed_) {
            std::error_code ec;
            fs::remove(path_, ec);
        }
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    const fs::path& path() const { return path_; }

    /// Flushes the file to disk and renames it over the target.
    void commit(const fs::path& target) {
        sync_path(path_, /*required=*/true);
        std::error_code ec;
        fs::rename(path_, target, ec);
        if (ec) fail(ec.message());
        committed_ = true;
        // Make the rename itself durable; best effort (some file systems refuse directory fsync).
        const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        sync_path(dir, /*required=*/false);
    }

  private:
    static void sync_path(const fs::path& p, bool required) {
        const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) {
            if (required)
                fail(std::string("cannot reopen the temporary file: ") + std::strerror(errno));
            return;
        }
        const int rc = ::fsync(fd);
        const int saved_errno = errno;
        ::close(fd);
        if (rc != 0 && required) fail(std::string("fsync failed: ") + std::strerror(saved_errno));
    }

    fs::path path_;
    bool committed_ = false;
};

/// Opens a freshly written file read-only with `driver_name` and checks it with `check`.
void verify(const fs::path& file, const char* driver_name,
            const std::function<void(GDALDataset&)>& check) {
    const char* const drivers[] = {driver_name, nullptr};
    DatasetPtr ds(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers,
                                    nullptr, nullptr));
    if (!ds) fail(gdal_reason("the written file cannot be read back"));
    check(*ds);
}

void expect_features(GDALDataset& ds, const char* layer_name, GIntBig expected) {
    OGRLayer* layer = layer_name != nullptr ? ds.GetLayerByName(layer_name) : ds.GetLayer(0);
    const GIntBig got = layer != nullptr ? layer->GetFeatureCount(TRUE) : -1;
    if (got != expected)
        fail("the written file is incomplete (" + std::to_string(got) + " of " +
             std::to_string(expected) + " features read back)");
}

/// Runs `write` on a temporary file beside `path`, then renames it over `path`. Every failure
/// becomes InputError("PATH: cannot be written (reason)") and leaves `path` untouched.
void write_atomically(const std::string& path, const std::function<void(const fs::path&)>& write) {
    try {
        const fs::path target(path);
        if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
            fail("not a file name");
        const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) fail("no such directory " + dir.string());
        TempFile tmp(target);
        write(tmp.path());
        tmp.commit(target);
    } catch (const WriteFailure& e) {
        throw InputError(path + ": cannot be written (" + e.reason + ")");
    } catch (const fs::filesystem_error& e) {
        throw InputError(path + ": cannot be written (" + e.code().message() + ")");
    } catch (const std::bad_alloc&) {
        throw InputError(path + ": cannot be written (out of memory)");
    }
}

GDALDriver& driver(const char* name) {
    geo::ensure_gdal();
    GDALDriver* d = GetGDALDriverManager()->GetDriverByName(name);
    if (d == nullptr) fail(std::string("GDAL has no ") + name + " driver");
    return *d;
}

bool driver_has_creation_option(GDALDriver& d, const char* option) {
    const char* list = d.GetMetadataItem(GDAL_DMD_CREATIONOPTIONLIST);
    return list != nullptr &&
           std::strstr(list, ("\"" + std::string(option) + "\"").c_str()) != nullptr;
}

DatasetPtr create_dataset(GDALDriver& d, const fs::path& file, const CPLStringList& options) {
    geo::take_gdal_error();
    DatasetPtr ds(d.Create(file.c_str(), 0, 0, 0, GDT_Unknown, options.List()));
    if (!ds) fail(gdal_reason("cannot create the temporary file " + file.string()));
    return ds;
}

/// Closes the dataset and fails if GDAL reported an error while flushing it.
void close_dataset(DatasetPtr& ds) {
    geo::take_gdal_error();
    ds.reset();
    const std::string why = geo::take_gdal_error();
    if (!why.empty()) fail(why);
}

// ---- WGS 84 geometry ----

/// Route points in WGS 84 (x = lon, y = lat): per segment, and the joined polyline; with their
/// elevations in metres (all empty: 2-D).
struct LonLatRoute {
    std::vector<std::vector<XY>> segments_deg;
    std::vector<XY> polyline_deg;
    std::vector<std::vector<double>> segments_z;
    std::vector<double> polyline_z;

    bool has_z() const { return !polyline_z.empty(); }
};

std::vector<XY> to_wgs84(const std::vector<XY>& points_m, const geo::PlanningFrame& frame,
                         const std::string& what) {
    std::vector<XY> out;
    out.reserve(points_m.size());
    for (std::size_t i = 0; i < points_m.size(); ++i) {
        const XY& p = points_m[i];
        const auto ll = frame.planning_to_wgs84(p.x, p.y);
        if (!ll) {
            char xy[96];
            std::snprintf(xy, sizeof xy, "(%.3f, %.3f)", p.x, p.y);
            fail(what + " point " + std::to_string(i) + " " + xy +
                 " cannot be transformed to WGS 84");
        }
        out.push_back(*ll);
    }
    return out;
}

/// Elevations of the polyline's points by the sampler, rounded to millimetres; unknown ones
/// interpolated linearly in arc length between the nearest known ones (held beyond the first and
/// last). Empty when no point has one.
std::vector<double> polyline_elevations(const std::vector<XY>& polyline_m,
                                        const std::function<std::optional<double>(XY)>& sampler) {
    const std::size_t n = polyline_m.size();
    std::vector<double> z(n, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> s(n, 0.0);  // arc length
    std::vector<std::size_t> known;
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0)
            s[i] = s[i - 1] + std::hypot(polyline_m[i].x - polyline_m[i - 1].x,
                                         polyline_m[i].y - polyline_m[i - 1].y);
        const std::optional<double> e = sampler(polyline_m[i]);
        if (e && std::isfinite(*e)) {
            z[i] = *e;
            known.push_back(i);
        }
    }
    if (known.empty()) return {};
    for (std::size_t i = 0; i < known.front(); ++i) z[i] = z[known.front()];
    for (std::size_t i = known.back() + 1; i < n; ++i) z[i] = z[known.back()];
    for (std::size_t k = 0; k + 1 < known.size(); ++k) {
        const std::size_t a = known[k];
        const std::size_t b = known[k + 1];
        for (std::size_t i = a + 1; i < b; ++i) {
            const double span = s[b] - s[a];
            const double t = span > 0.0 ? (s[i] - s[a]) / span : 0.0;
            z[i] = z[a] + t * (z[b] - z[a]);
        }
    }
    for (double& v : z) v = std::round(v * 1000.0) / 1000.0;
    return z;
}

/// Splits the polyline's elevations into the segments' points: a segment's first point is the
/// previous segment's last polyline point when they coincide (as Route::polyline_m joins them).
std::vector<std::vector<double>> segment_elevations(const Route& route,
                                                    const std::vector<XY>& polyline_m,
                                                    const std::vector<double>& polyline_z) {
    std::vector<std::vector<double>> out;
    std::size_t next = 0;  // polyline index of the next new point
    for (const Segment& segment : route.segments) {
        std::vector<double> z;
        for (std::size_t k = 0; k < segment.points_m.size(); ++k) {
            const XY& p = segment.points_m[k];
            const bool joined = k == 0 && next > 0 && polyline_m[next - 1].x == p.x &&
                                polyline_m[next - 1].y == p.y;
            z.push_back(polyline_z[joined ? next - 1 : next++]);
        }
        out.push_back(std::move(z));
    }
    return out;
}

/// The route with every edge split into ceil(length / step) equal parts (vertices kept), so
/// that elevations written with it follow the terrain between the route's own vertices; step is
/// step_m, or wider where that would add more than kMaxDensifiedPoints points.
Route densified(const Route& route, double step_m) {
    double length_m = 0.0;  // of the finite edges
    for (const Segment& seg : route.segments)
        for (std::size_t i = 1; i < seg.points_m.size(); ++i)
            if (const double len = std::hypot(seg.points_m[i].x - seg.points_m[i - 1].x,
                                              seg.points_m[i].y - seg.points_m[i - 1].y);
                std::isfinite(len))
                length_m += len;
    if (std::isfinite(length_m))
        step_m = std::max(step_m, length_m / static_cast<double>(kMaxDensifiedPoints));
    else
        return route;  // edges near the largest double: the checks after densifying refuse it
    Route out = route;
    for (Segment& seg : out.segments) {
        std::vector<XY> pts;
        for (std::size_t i = 0; i < seg.points_m.size(); ++i) {
            if (i > 0) {
                const XY a = seg.points_m[i - 1];
                const XY b = seg.points_m[i];
                const double len = std::hypot(b.x - a.x, b.y - a.y);
                // A non-finite edge is left whole (the checks after densifying refuse it).
                const auto parts =
                    std::isfinite(len) ? static_cast<int>(std::ceil(len / step_m - 1e-9)) : 1;
                for (int k = 1; k < parts; ++k) {
                    const double t = static_cast<double>(k) / parts;
                    pts.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
                }
            }
            pts.push_back(seg.points_m[i]);
        }
        seg.points_m = std::move(pts);
    }
    return out;
}

/// Checks the route and transforms it; nothing is written before this succeeds. With an
/// elevation sampler and densify_step_m > 0 the route is first densified.
LonLatRoute checked_lonlat(const Route& given, const geo::PlanningFrame& frame,
                           const RouteInfo& info) {
    const bool densify = info.elevation_m && info.densify_step_m > 0.0;
    const Route route = densify ? densified(given, info.densify_step_m) : given;
    const std::vector<XY> polyline_m = route.polyline_m();
    if (polyline_m.empty()) fail("route has no points");
    LonLatRoute out;
    for (std::size_t i = 0; i < route.segments.size(); ++i) {
        const std::string what = "segment " + std::to_string(i);
        if (route.segments[i].points_m.size() < 2) fail(what + " has fewer than 2 points");
        out.segments_deg.push_back(to_wgs84(route.segments[i].points_m, frame, what));
    }
    out.polyline_deg = to_wgs84(polyline_m, frame, "route");
    if (info.elevation_m) {
        out.polyline_z = polyline_elevations(polyline_m, info.elevation_m);
        if (out.has_z()) out.segments_z = segment_elevations(route, polyline_m, out.polyline_z);
    }
    return out;
}

/// A 2-D line string, or a 2.5-D one when z (one value per point) is given.
OGRLineString line_string(const std::vector<XY>& points_deg, const std::vector<double>& z = {}) {
    OGRLineString line;
    line.setNumPoints(static_cast<int>(points_deg.size()), FALSE);
    for (std::size_t i = 0; i < points_deg.size(); ++i) {
        if (z.empty())
            line.setPoint(static_cast<int>(i), points_deg[i].x, points_deg[i].y);
        else
            line.setPoint(static_cast<int>(i), points_deg[i].x, points_deg[i].y, z[i]);
    }
    return line;
}

// ---- GeoJSON ----

/// Rounds degrees to the 7 decimals the geometry is written with.
double round_7(double deg) {
    return std::isfinite(deg) ? std::round(deg * 1e7) / 1e7 : deg;
}

nlohmann::ordered_json endpoint_json(const Endpoint& e) {
    nlohmann::ordered_json j;
    j["lon"] = round_7(e.lon_deg);
    j["lat"] = round_7(e.lat_deg);
    j["bearing_deg"] = e.bearing_deg ? nlohmann::ordered_json(*e.bearing_deg) : nullptr;
    return j;
}

std::string json_text(const nlohmann::ordered_json& j) {
    // Non-finite numbers become null; invalid UTF-8 in user strings is replaced, not thrown.
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void add_field(OGRLayer& layer, const char* name, OGRFieldType type,
               OGRFieldSubType subtype = OFSTNone) {
    OGRFieldDefn field(name, type);
    field.SetSubType(subtype);
    if (layer.CreateField(&field) != OGRERR_NONE)
        fail(gdal_reason(std::string("cannot create field ") + name));
}

void create_feature(OGRLayer& layer, OGRFeature& feature) {
    if (layer.CreateFeature(&feature) != OGRERR_NONE) fail(gdal_reason("cannot write a feature"));
}

const char* const kGeoJsonFixedFields[] = {
    "role",  "kind", "direction",  "index",   "length_m", "length_by_kind_m", "length_by_ground_m",
    "start", "goal", "parameters", "created", "generator"};

void check_metric_names(const RouteInfo& info) {
    std::set<std::string> names(std::begin(kGeoJsonFixedFields), std::end(kGeoJsonFixedFields));
    for (const auto& [name, value] : info.metrics) {
        if (name.empty()) fail("a metric has an empty name");
        if (!names.insert(name).second)
            fail("metric name \"" + name + "\" is used twice or clashes with a route property");
    }
    std::set<std::string> ground;
    for (const auto& [name, metres] : info.length_by_ground_m) {
        if (name.empty()) fail("a length_by_ground_m entry has an empty name");
        if (!ground.insert(name).second)
            fail("length_by_ground_m name \"" + name + "\" is used twice");
    }
}

void write_geojson_file(const Route& route, const LonLatRoute& lonlat, const RouteInfo& info,
                        const fs::path& file) {
    GDALDriver& d = driver("GeoJSON");
    DatasetPtr ds = create_dataset(d, file, CPLStringList());

    OGRSpatialReference wgs84 =
        geo::wgs84_lonlat();  // lon, lat axis order (GDAL 3.6 wants non-const)
    CPLStringList layer_options;
    layer_options.SetNameValue("RFC7946", "YES");
    // 9 decimals (~1 mm): GDAL 3.6 drops a last digit that follows six zeros as "noise", so
    // with 7 decimals -34.00000088 was written as -34.0 (10 cm off, a kink in the route).
    layer_options.SetNameValue("COORDINATE_PRECISION", "9");
    layer_options.SetNameValue("WRITE_NAME", "NO");
    layer_options.SetNameValue("WRITE_BBOX", "NO");
    const OGRwkbGeometryType type = lonlat.has_z() ? wkbLineString25D : wkbLineString;
    OGRLayer* layer = ds->CreateLayer("route", &wgs84, type, layer_options.List());
    if (layer == nullptr) fail(gdal_reason("cannot create the layer"));

    add_field(*layer, "role", OFTString);
    add_field(*layer, "kind", OFTString);
    add_field(*layer, "direction", OFTString);
    add_field(*layer, "index", OFTInteger);
    add_field(*layer, "length_m", OFTReal);
    add_field(*layer, "length_by_kind_m", OFTString, OFSTJSON);
    add_field(*layer, "length_by_ground_m", OFTString, OFSTJSON);
    add_field(*layer, "start", OFTString, OFSTJSON);
    add_field(*layer, "goal", OFTString, OFSTJSON);
    add_field(*layer, "parameters", OFTString, OFSTJSON);
    for (const auto& [name, value] : info.metrics) add_field(*layer, name.c_str(), OFTReal);
    add_field(*layer, "created", OFTString);
    add_field(*layer, "generator", OFTString);

    // The whole route.
    {
        nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
        for (const auto& [kind, length_m] : route.length_by_kind_m())
            by_kind[std::string(to_string(kind))] = length_m;
        nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
        for (const auto& [name, value] : info.parameters) parameters[name] = value;

        OGRFeature feature(layer->GetLayerDefn());
        feature.SetField("role", "route");
        feature.SetField("length_m", route.length_m());
        feature.SetField("length_by_kind_m", json_text(by_kind).c_str());
        if (!info.length_by_ground_m.empty()) {
            nlohmann::ordered_json by_ground = nlohmann::ordered_json::object();
            for (const auto& [name, length_m] : info.length_by_ground_m) by_ground[name] = length_m;
            feature.SetField("length_by_ground_m", json_text(by_ground).c_str());
        }
        feature.SetField("start", json_text(endpoint_json(info.start)).c_str());
        feature.SetField("goal", json_text(endpoint_json(info.goal)).c_str());
        feature.SetField("parameters", json_text(parameters).c_str());
        for (const auto& [name, value] : info.metrics) {
            if (std::isfinite(value))
                feature.SetField(name.c_str(), value);
            else
                feature.SetFieldNull(feature.GetFieldIndex(name.c_str()));
        }
        const std::string created = info.created_utc.empty() ? now_utc_iso8601() : info.created_utc;
        feature.SetField("created", created.c_str());
        feature.SetField("generator", info.generator.c_str());
        const OGRLineString line = line_string(lonlat.polyline_deg, lonlat.polyline_z);
        feature.SetGeometry(&line);
        create_feature(*layer, feature);
    }
    // One feature per segment; the route-level fields stay unset (the driver omits them).
    for (std::size_t i = 0; i < route.segments.size(); ++i) {
        const Segment& segment = route.segments[i];
        OGRFeature feature(layer->GetLayerDefn());
        feature.SetField("role", "segment");
        feature.SetField("kind", std::string(to_string(segment.kind)).c_str());
        feature.SetField("direction", segment.reverse ? "reverse" : "forward");
        feature.SetField("index", static_cast<int>(i));
        feature.SetField("length_m", segment.length_m());
        const OGRLineString line = line_string(
            lonlat.segments_deg[i], lonlat.has_z() ? lonlat.segments_z[i] : std::vector<double>{});
        feature.SetGeometry(&line);
        create_feature(*layer, feature);
    }
    close_dataset(ds);

    const auto expected = static_cast<GIntBig>(1 + route.segments.size());
    verify(file, "GeoJSON", [&](GDALDataset& back) { expect_features(back, nullptr, expected); });
}

// ---- GPX ----

std::string gpx_description(const Route& route) {
    char text[64];
    std::snprintf(text, sizeof text, "%.1f m", route.length_m());
    std::string desc = std::string("length ") + text;
    const auto by_kind = route.length_by_kind_m();
    std::string sep = " (";
    for (const auto& [kind, length_m] : by_kind) {
        std::snprintf(text, sizeof text, " %.1f m", length_m);
        desc += sep + std::string(to_string(kind)) + text;
        sep = ", ";
    }
    if (!by_kind.empty()) desc += ")";
    if (const int c = route.cusps(); c > 0)
        desc += "; " + std::to_string(c) + (c == 1 ? " stop" : " stops") + " to change direction";
    return desc;
}

void set_if_present(OGRFeature& feature, const char* name, const std::string& value) {
    const int index = feature.GetFieldIndex(name);
    if (index >= 0) feature.SetField(index, value.c_str());
}

void write_gpx_file(const Route& route, const LonLatRoute& lonlat, const RouteInfo& info,
                    const fs::path& file) {
    GDALDriver& d = driver("GPX");
    CPLStringList options;
    options.SetNameValue("GPX_USE_EXTENSIONS", "NO");
    // GDAL >= 3.8 can name the creator; older drivers always write "GDAL <version>".
    if (driver_has_creation_option(d, "CREATOR"))
        options.SetNameValue("CREATOR", info.generator.c_str());
    if (driver_has_creation_option(d, "METADATA_TIME"))
        options.SetNameValue(
            "METADATA_TIME",
            (info.created_utc.empty() ? now_utc_iso8601() : info.created_utc).c_str());
    DatasetPtr ds = create_dataset(d, file, options);

    OGRSpatialReference wgs84 = geo::wgs84_lonlat();  // non-const for GDAL 3.6 CreateLayer
    const std::string desc = gpx_description(route);
    // GPX 1.1 puts every <rte> before any <trk>: write the route first.
    const bool z = lonlat.has_z();
    OGRLayer* routes =
        ds->CreateLayer("routes", &wgs84, z ? wkbLineString25D : wkbLineString, nullptr);
    if (routes == nullptr) fail(gdal_reason("cannot create the routes layer"));
    {
        std::vector<XY> rtepts_deg;
        std::vector<double> rtepts_z;
        for (std::size_t i = 0; i < lonlat.segments_deg.size(); ++i) {
            const std::vector<XY>& segment = lonlat.segments_deg[i];
            if (rtepts_deg.empty()) rtepts_deg.push_back(segment.front());
            rtepts_deg.push_back(segment.back());
            if (!z) continue;
            if (rtepts_z.empty()) rtepts_z.push_back(lonlat.segments_z[i].front());
            rtepts_z.push_back(lonlat.segments_z[i].back());
        }
        OGRFeature feature(routes->GetLayerDefn());
        set_if_present(feature, "name", "route");
        set_if_present(feature, "desc", "start, joins between segments, goal; " + desc);
        set_if_present(feature, "src", info.generator);
        const OGRLineString line = line_string(rtepts_deg, rtepts_z);
        feature.SetGeometry(&line);
        create_feature(*routes, feature);
    }
    OGRLayer* tracks =
        ds->CreateLayer("tracks", &wgs84, z ? wkbMultiLineString25D : wkbMultiLineString, nullptr);
    if (tracks == nullptr) fail(gdal_reason("cannot create the tracks layer"));
    {
        OGRMultiLineString multi;
        for (std::size_t i = 0; i < lonlat.segments_deg.size(); ++i) {
            const OGRLineString line = line_string(
                lonlat.segments_deg[i], z ? lonlat.segments_z[i] : std::vector<double>{});
            multi.addGeometry(&line);
        }
        OGRFeature feature(tracks->GetLayerDefn());
        set_if_present(feature, "name", "route");
        set_if_present(feature, "desc", desc);
        set_if_present(feature, "src", info.generator);
        feature.SetGeometry(&multi);
        create_feature(*tracks, feature);
    }
    close_dataset(ds);

    verify(file, "GPX", [](GDALDataset& back) {
        expect_features(back, "routes", 1);
        expect_features(back, "tracks", 1);
    });
}

}  // namespace

void write_geojson(const Route& route, const geo::PlanningFrame& frame, const RouteInfo& info,
                   const std::string& path) {
    write_atomically(path, [&](const fs::path& file) {
        check_metric_names(info);
        const LonLatRoute lonlat = checked_lonlat(route, frame, info);
        write_geojson_file(route, lonlat, info, file);
    });
}

void write_gpx(const Route& route, const geo::PlanningFrame& frame, const RouteInfo& info,
               const std::string& path) {
    write_atomically(path, [&](const fs::path& file) {
        const LonLatRoute lonlat = checked_lonlat(route, frame, info);
        write_gpx_file(route, lonlat, info, file);
    });
}

}  // namespace offroad::route
