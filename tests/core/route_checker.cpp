#include "route_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include "offroad/geo/gdal_env.hpp"
#include "offroad/terrain/profile.hpp"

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

/// Full deck width of a bridge feature: its width tag, else its est_width tag, else `outline`
/// (the deck outline's chord across it, when given), else the highway's class width.
double deck_width_m(OGRFeature& f, const std::string& label, std::optional<double> outline) {
    for (const char* key : {"width", "est_width"})
        if (const std::string w = tag(f, key); !w.empty()) {
            if (const auto m = width_tag_m(w)) return *m;
            fail(label + ": bridge " + key + " '" + w + "' is not a length in metres");
        }
    if (outline) return *outline;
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

/// A north-up raster's pixel grid: its geotransform and size.
struct PixelGrid {
    std::array<double, 6> gt{};
    int width = 0;
    int height = 0;
    /// Continuous pixel coordinates (column, row) of a point in the raster's CRS.
    std::pair<double, double> pixel(double x, double y) const {
        return {(x - gt[0]) / gt[1], (y - gt[3]) / gt[5]};
    }
};

PixelGrid pixel_grid(GDALDataset& ds, const std::string& path) {
    PixelGrid g;
    if (ds.GetGeoTransform(g.gt.data()) != CE_None) fail(path + ": has no geotransform");
    if (g.gt[2] != 0.0 || g.gt[4] != 0.0) fail(path + ": is not north-up (rotated geotransform)");
    g.width = ds.GetRasterXSize();
    g.height = ds.GetRasterYSize();
    if (g.width < 2 || g.height < 2) fail(path + ": has fewer than 2 x 2 pixels");
    return g;
}

/// Band 1 of a raster as floats, with its no-data value, sampled bilinearly between pixel centres.
struct FloatBand {
    PixelGrid grid;
    std::vector<float> values;
    std::optional<double> nodata;

    bool valid(float v) const {
        return std::isfinite(v) && !(nodata && v == static_cast<float>(*nodata));
    }
    /// nullopt outside the raster (beyond half a pixel past the outer centres) or when one of the
    /// four pixels is no-data.
    std::optional<double> bilinear(double x, double y) const {
        auto [u, v] = grid.pixel(x, y);
        u -= 0.5;
        v -= 0.5;
        if (!(u >= -0.5 && v >= -0.5 && u <= grid.width - 0.5 && v <= grid.height - 0.5))
            return std::nullopt;
        u = std::clamp(u, 0.0, grid.width - 1.0);
        v = std::clamp(v, 0.0, grid.height - 1.0);
        const int c0 = std::min(static_cast<int>(u), grid.width - 2);
        const int r0 = std::min(static_cast<int>(v), grid.height - 2);
        const double fu = u - c0;
        const double fv = v - r0;
        const auto at = [&](int r, int c) {
            return values[static_cast<std::size_t>(r) * static_cast<std::size_t>(grid.width) +
                          static_cast<std::size_t>(c)];
        };
        const float a = at(r0, c0), b = at(r0, c0 + 1), c = at(r0 + 1, c0), d = at(r0 + 1, c0 + 1);
        if (!valid(a) || !valid(b) || !valid(c) || !valid(d)) return std::nullopt;
        return (a * (1 - fu) + b * fu) * (1 - fv) + (c * (1 - fu) + d * fu) * fv;
    }
};

FloatBand read_float_band(GDALDataset& ds, const std::string& path) {
    FloatBand band;
    band.grid = pixel_grid(ds, path);
    GDALRasterBand* b = ds.GetRasterBand(1);
    if (b == nullptr) fail(path + ": has no band");
    int has_nodata = 0;
    const double nodata = b->GetNoDataValue(&has_nodata);
    if (has_nodata != 0) band.nodata = nodata;
    band.values.resize(static_cast<std::size_t>(band.grid.width) *
                       static_cast<std::size_t>(band.grid.height));
    if (b->RasterIO(GF_Read, 0, 0, band.grid.width, band.grid.height, band.values.data(),
                    band.grid.width, band.grid.height, GDT_Float32, 0, 0) != CE_None)
        fail(path + ": cannot be read");
    return band;
}

/// Band 1 of a byte raster (a written class grid) with its CRS.
struct ByteGrid {
    PixelGrid grid;
    std::vector<std::uint8_t> cells;
    OGRSpatialReference srs;

    /// The byte under a point in the grid's CRS; nullopt outside the grid.
    std::optional<std::uint8_t> at(double x, double y) const {
        const auto [u, v] = grid.pixel(x, y);
        if (!(u >= 0.0 && v >= 0.0 && u < grid.width && v < grid.height)) return std::nullopt;
        return cells[static_cast<std::size_t>(v) * static_cast<std::size_t>(grid.width) +
                     static_cast<std::size_t>(u)];
    }
};

ByteGrid read_byte_grid(const std::string& path) {
    const Dataset ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds) fail(path + ": cannot be opened as a raster");
    ByteGrid g;
    g.grid = pixel_grid(*ds, path);
    const OGRSpatialReference* srs = ds->GetSpatialRef();
    if (srs == nullptr || srs->IsEmpty()) fail(path + ": has no CRS");
    g.srs = *srs;
    g.srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    GDALRasterBand* b = ds->GetRasterBand(1);
    // offroad-plan info --write-grid: the class band, and a second band of structures.
    const int n = ds->GetRasterCount();
    if (n < 1 || n > 2 || b->GetRasterDataType() != GDT_Byte ||
        (n == 2 && std::string(ds->GetRasterBand(2)->GetDescription()) != "structure"))
        fail(path + ": is not a class grid (one byte band, and optionally a structure band)");
    g.cells.resize(static_cast<std::size_t>(g.grid.width) *
                   static_cast<std::size_t>(g.grid.height));
    if (b->RasterIO(GF_Read, 0, 0, g.grid.width, g.grid.height, g.cells.data(), g.grid.width,
                    g.grid.height, GDT_Byte, 0, 0) != CE_None)
        fail(path + ": cannot be read");
    return g;
}

/// The checker's own words for the class bytes of a written grid (planner: map::CellClass).
constexpr std::array<const char*, kGridClasses> kClassNames{
    "free",  "trail", "road",    "obstacle", "water", "tree",  "restricted", "outside", "forest",
    "scrub", "grass", "wetland", "loose",    "rock",  "built", "steep",      "ford",    "barrier"};

/// Whether a vehicle may drive on a cell of this class byte: free, trail, road, ground 8..14,
/// ford (16).
constexpr bool drivable_class(std::uint8_t code) {
    return code <= 2 || (code >= 8 && code <= 14) || code == 16;
}

/// A point on a line at some distance along it (Z interpolated when the line has one).
struct LinePoint {
    double x = 0.0;
    double y = 0.0;
    std::optional<double> z;
};

/// Points at distances along a line (in its CRS's units), by binary search in the cumulative
/// lengths of its vertices.
class LineWalker {
  public:
    explicit LineWalker(const OGRLineString& line) : line_(line) {
        cum_.push_back(0.0);
        for (int i = 1; i < line.getNumPoints(); ++i)
            cum_.push_back(cum_.back() + std::hypot(line.getX(i) - line.getX(i - 1),
                                                    line.getY(i) - line.getY(i - 1)));
    }
    double length() const { return cum_.back(); }
    LinePoint at(double d) const {
        const int n = line_.getNumPoints();
        if (n == 1 || d <= 0.0) return point(0, 0, 0.0);
        const auto it = std::upper_bound(cum_.begin(), cum_.end(), d);
        if (it == cum_.end()) return point(n - 1, n - 1, 0.0);
        const int i = static_cast<int>(it - cum_.begin());  // cum_[i - 1] <= d < cum_[i]
        const double seg =
            cum_[static_cast<std::size_t>(i)] - cum_[static_cast<std::size_t>(i - 1)];
        return point(i - 1, i, seg > 0.0 ? (d - cum_[static_cast<std::size_t>(i - 1)]) / seg : 0.0);
    }
    /// 0, step, 2 step, ... and the end when the last step is partial (by more than 1e-9).
    std::vector<double> stations(double step) const {
        std::vector<double> out;
        for (int i = 0; i * step <= length(); ++i) out.push_back(i * step);
        if (length() - out.back() > 1e-9) out.push_back(length());
        return out;
    }

  private:
    LinePoint point(int a, int b, double t) const {
        LinePoint p{line_.getX(a) + t * (line_.getX(b) - line_.getX(a)),
                    line_.getY(a) + t * (line_.getY(b) - line_.getY(a)), std::nullopt};
        if (line_.Is3D()) p.z = line_.getZ(a) + t * (line_.getZ(b) - line_.getZ(a));
        return p;
    }
    const OGRLineString& line_;
    std::vector<double> cum_;
};

/// Runs a GDAL utility's options constructor on a list of arguments.
CPLStringList arguments(std::initializer_list<std::string> args) {
    CPLStringList list;
    for (const auto& a : args) list.AddString(a.c_str());
    return list;
}

/// The smaller side, in metres of EPSG:epsg, of the DEM's pixel at the DEM's centre: the DEM's
/// own resolution.
double native_resolution_m(GDALDataset& src, const std::string& path, int epsg) {
    std::array<double, 6> gt{};
    if (src.GetGeoTransform(gt.data()) != CE_None) fail(path + ": has no geotransform");
    OGRSpatialReference from(*src.GetSpatialRef());
    from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference to;
    to.importFromEPSG(epsg);
    to.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const std::unique_ptr<OGRCoordinateTransformation> ct(
        OGRCreateCoordinateTransformation(&from, &to));
    const double u = src.GetRasterXSize() / 2.0;
    const double v = src.GetRasterYSize() / 2.0;
    std::array<double, 3> x{};
    std::array<double, 3> y{};
    const std::array<std::array<double, 2>, 3> px{{{u, v}, {u + 1, v}, {u, v + 1}}};
    for (std::size_t i = 0; i < 3; ++i) {
        x[i] = gt[0] + px[i][0] * gt[1] + px[i][1] * gt[2];
        y[i] = gt[3] + px[i][0] * gt[4] + px[i][1] * gt[5];
    }
    if (!ct || !ct->Transform(3, x.data(), y.data()))
        fail(path + ": its centre cannot be projected to EPSG:" + std::to_string(epsg));
    const double res =
        std::min(std::hypot(x[1] - x[0], y[1] - y[0]), std::hypot(x[2] - x[0], y[2] - y[0]));
    if (!(res > 0.0) || !std::isfinite(res)) fail(path + ": its pixel size cannot be measured");
    return res;
}

/// `gdalwarp -of MEM -t_srs EPSG:N -tr R R -r bilinear -dstnodata -32768 SRC`, R the DEM's own
/// resolution (native_resolution_m).
Dataset warp_to_epsg(GDALDataset& src, const std::string& path, int epsg) {
    char res[32];
    std::snprintf(res, sizeof res, "%.12g", native_resolution_m(src, path, epsg));
    CPLStringList args = arguments({"-of", "MEM", "-t_srs", "EPSG:" + std::to_string(epsg), "-tr",
                                    res, res, "-r", "bilinear", "-dstnodata", "-32768"});
    GDALWarpAppOptions* options = GDALWarpAppOptionsNew(args.List(), nullptr);
    GDALDatasetH in = GDALDataset::ToHandle(&src);
    int usage_error = 0;
    GDALDatasetH out = GDALWarp("", nullptr, 1, &in, options, &usage_error);
    GDALWarpAppOptionsFree(options);
    if (out == nullptr)
        fail(path + ": cannot be warped to EPSG:" + std::to_string(epsg) + " (" +
             CPLGetLastErrorMsg() + ")");
    return Dataset(GDALDataset::FromHandle(out));
}

/// `gdaldem slope -of MEM -compute_edges SRC` (Horn, degrees, scale 1: metres in x, y and z).
Dataset slope_of(GDALDataset& dem, const std::string& path) {
    CPLStringList args = arguments({"-of", "MEM", "-compute_edges"});
    GDALDEMProcessingOptions* options = GDALDEMProcessingOptionsNew(args.List(), nullptr);
    int usage_error = 0;
    GDALDatasetH out =
        GDALDEMProcessing("", GDALDataset::ToHandle(&dem), "slope", nullptr, options, &usage_error);
    GDALDEMProcessingOptionsFree(options);
    if (out == nullptr)
        fail(path + ": its slope cannot be computed (" + CPLGetLastErrorMsg() + ")");
    return Dataset(GDALDataset::FromHandle(out));
}

/// A profile by preset name or JSON file, as offroad-plan --profile takes it.
terrain::VehicleProfile library_profile(const std::string& spec) {
    const bool file = spec.ends_with(".json") || spec.find('/') != std::string::npos ||
                      std::filesystem::exists(spec);
    try {
        return file ? terrain::load_profile(spec) : terrain::preset(spec);
    } catch (const std::exception& e) {
        fail(std::string("profile: ") + e.what());
    }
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
        case RouteProblem::slope:
            return "slope";
        case RouteProblem::eta:
            return "eta";
    }
    return "?";
}

struct CheckerDem::Impl {
    std::string path;
    FloatBand elevation;
    FloatBand slope;
};

CheckerDem::CheckerDem(const std::string& dem_path, int epsg) : impl_(std::make_unique<Impl>()) {
    geo::ensure_gdal();
    impl_->path = dem_path;
    const Dataset src(GDALDataset::Open(dem_path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!src) fail(dem_path + ": cannot be opened as a raster");
    const OGRSpatialReference* srs = src->GetSpatialRef();
    if (srs == nullptr || srs->IsEmpty()) fail(dem_path + ": has no CRS");
    const Dataset warped = warp_to_epsg(*src, dem_path, epsg);
    const Dataset slope = slope_of(*warped, dem_path);
    impl_->elevation = read_float_band(*warped, dem_path);
    impl_->slope = read_float_band(*slope, dem_path);
}

CheckerDem::~CheckerDem() = default;

std::optional<double> CheckerDem::elevation_m(double x, double y) const {
    return impl_->elevation.bilinear(x, y);
}
std::optional<double> CheckerDem::slope_deg(double x, double y) const {
    return impl_->slope.bilinear(x, y);
}
double CheckerDem::pixel_m() const {
    return impl_->elevation.grid.gt[1];
}
const std::string& CheckerDem::path() const {
    return impl_->path;
}

EtaProfile EtaProfile::from_spec(const std::string& spec) {
    const terrain::VehicleProfile p = library_profile(spec);
    static_assert(std::tuple_size_v<decltype(p.speed_kmh)> == kGridClasses);
    EtaProfile out;
    out.name = p.name;
    std::copy(p.speed_kmh.begin(), p.speed_kmh.end(), out.speed_kmh.begin());
    out.speed_kmh[16] = p.access.ford_kmh;  // a ford's cells: the profile's ford speed
    out.max_slope_deg = p.max_slope_deg;
    out.critical_grade_pct = p.grade.critical_grade_pct;
    out.downhill_weight = p.grade.downhill_weight;
    out.min_factor = p.grade.min_factor;
    return out;
}

double EtaProfile::grade_factor(double grade) const {
    const double gc = critical_grade_pct > 0.0 ? critical_grade_pct / 100.0
                                               : std::tan(max_slope_deg * M_PI / 180.0);
    const double r = std::abs(grade) / gc;
    const double weight = grade >= 0.0 ? 1.0 : downhill_weight;
    return std::max(min_factor, 1.0 - weight * r * r);
}

struct VectorRouteChecker::Impl {
    OGRSpatialReference utm;
    int epsg = 0;
    mutable OGRSpatialReference wgs84;
    std::vector<Obstacle> obstacles;
    std::unique_ptr<OGRGeometry> bridge_decks;  ///< union of the bridge decks (UTM), or null
    std::vector<std::unique_ptr<OGRGeometry>> deck_outlines;  ///< man_made=bridge polygons (UTM)
    std::unique_ptr<OGRGeometry> map_area;  ///< the map raster's footprint (UTM), or null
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

    void add_outlines(const std::string& path);
    /// The chord across the deck outline around the middle of `line` (UTM): the deck's width
    /// there, when an outline holds that middle.
    std::optional<double> outline_width(const OGRGeometry& line) const;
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

    std::unique_ptr<CheckerDem> dem;
    /// The corridors of the mapped ways the slope check leaves out (UTM), and its prepared form.
    std::unique_ptr<OGRGeometry> engineered;
    OGRPreparedGeometryH engineered_prepared = nullptr;
    ~Impl() {
        if (engineered_prepared != nullptr) OGRDestroyPreparedGeometry(engineered_prepared);
    }
    bool on_engineered_way(double x, double y) const {
        if (!engineered) return false;
        OGRPoint p(x, y);
        if (engineered_prepared != nullptr)
            return OGRPreparedGeometryContains(engineered_prepared, OGRGeometry::ToHandle(&p));
        return engineered->Contains(&p);
    }
    std::optional<double> max_slope_deg;  ///< the slope check is on
    double slope_tolerance_deg = 1.0;
    /// The ETA check: the written grid, UTM -> its CRS (null when the same), the profile.
    struct Eta {
        ByteGrid grid;
        std::unique_ptr<OGRCoordinateTransformation> to_grid;
        EtaProfile profile;
        double tolerance = 0.02;
        std::string path;
    };
    std::unique_ptr<Eta> eta;

    /// The role=route feature in UTM and its eta_s property; problem set when there is none.
    struct RouteRead {
        std::unique_ptr<OGRGeometry> utm;
        std::optional<double> eta_s;
        RouteVerdict problem;
    };
    RouteRead read_route(const std::string& geojson_path) const;
    SlopeAlong slope_of(const OGRLineString& line) const;
    double eta_of(const OGRLineString& line) const;
    RouteVerdict slope_problem(const OGRLineString& line) const;
    RouteVerdict eta_problem(const std::string& geojson_path, const OGRLineString& line,
                             std::optional<double> eta_s) const;
};

void VectorRouteChecker::Impl::add_outlines(const std::string& path) {
    for_each_feature(path, [&](OGRFeature& f, const std::string& where) {
        if (tag(f, "man_made") != "bridge") return;
        auto g = feature_utm(f, path + where);
        if (areal(*g)) deck_outlines.push_back(std::move(g));
    });
}

std::optional<double> VectorRouteChecker::Impl::outline_width(const OGRGeometry& g) const {
    if (deck_outlines.empty() || wkbFlatten(g.getGeometryType()) != wkbLineString)
        return std::nullopt;
    const auto* line = g.toLineString();
    const double len = line->get_Length();
    if (!(len > 0.0)) return std::nullopt;
    // The middle and the direction there, by GEOS's own measures along the line.
    OGRPoint mid;
    line->Value(len / 2.0, &mid);
    OGRPoint a;
    OGRPoint b;
    line->Value(std::max(0.0, len / 2.0 - 0.05), &a);
    line->Value(std::min(len, len / 2.0 + 0.05), &b);
    const double dx = b.getX() - a.getX();
    const double dy = b.getY() - a.getY();
    const double d = std::hypot(dx, dy);
    if (!(d > 0.0)) return std::nullopt;
    OGRLineString across;
    across.addPoint(mid.getX() - dy / d * 500.0, mid.getY() + dx / d * 500.0);
    across.addPoint(mid.getX() + dy / d * 500.0, mid.getY() - dx / d * 500.0);
    for (const auto& outline : deck_outlines) {
        if (!outline->Contains(&mid)) continue;
        std::unique_ptr<OGRGeometry> cut(outline->Intersection(&across));
        if (!cut) continue;
        // The piece of the cut through the middle (a concave outline may cut it several times).
        const auto piece_length = [&](const OGRGeometry& piece) -> std::optional<double> {
            if (wkbFlatten(piece.getGeometryType()) != wkbLineString) return std::nullopt;
            if (piece.Distance(&mid) > 1e-6) return std::nullopt;
            return piece.toLineString()->get_Length();
        };
        if (const auto w = piece_length(*cut)) return w;
        if (const auto* many = dynamic_cast<const OGRGeometryCollection*>(cut.get()))
            for (int i = 0; i < many->getNumGeometries(); ++i)
                if (const auto w = piece_length(*many->getGeometryRef(i))) return w;
    }
    return std::nullopt;
}

void VectorRouteChecker::Impl::add_bridges(const std::string& path) {
    for_each_feature(path, [&](OGRFeature& f, const std::string& where) {
        const std::string label = path + where;
        const std::string b = tag(f, "bridge");
        if (b.empty() || b == "no") return;
        const auto g = feature_utm(f, label);
        if (areal(*g)) return;  // the planner carves bridges with their lines and points only
        std::unique_ptr<OGRGeometry> deck(
            g->Buffer(deck_width_m(f, label, outline_width(*g)) / 2.0, 16));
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
    for (const auto& path : bridge_files) impl_->add_outlines(path);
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

VectorRouteChecker::Impl::RouteRead VectorRouteChecker::Impl::read_route(
    const std::string& geojson_path) const {
    RouteRead out;
    const Dataset ds = open_vector(geojson_path);
    if (!ds) {
        out.problem = {RouteProblem::unreadable, geojson_path + ": cannot be read"};
        return out;
    }
    bool found = false;
    for (OGRLayer* layer : ds->GetLayers()) {
        for (auto& f : *layer) {
            if (tag(*f, "role") != "route" || f->GetGeometryRef() == nullptr) continue;
            out.utm = to_utm(*f->GetGeometryRef());
            if (const int i = f->GetFieldIndex("eta_s"); i >= 0 && f->IsFieldSetAndNotNull(i))
                out.eta_s = f->GetFieldAsDouble(i);
            found = true;
            break;
        }
        if (found) break;
    }
    if (found && !out.utm)
        out.problem = {RouteProblem::unreadable,
                       geojson_path + ": the route cannot be reprojected"};
    else if (!out.utm || wkbFlatten(out.utm->getGeometryType()) != wkbLineString)
        out.problem = {RouteProblem::no_route, geojson_path + ": no route LineString"};
    return out;
}

SlopeAlong VectorRouteChecker::Impl::slope_of(const OGRLineString& line) const {
    const LineWalker walk(line);
    SlopeAlong s;
    LinePoint worst;
    for (const double d : walk.stations(1.0)) {
        const LinePoint p = walk.at(d);
        ++s.samples;
        if (on_engineered_way(p.x, p.y)) {
            ++s.exempt_samples;
            continue;
        }
        const auto slope = dem->slope_deg(p.x, p.y);
        if (!slope) {
            ++s.unknown_samples;
        } else if (*slope > s.max_slope_deg ||
                   s.samples - s.unknown_samples - s.exempt_samples == 1) {
            s.max_slope_deg = *slope;
            s.distance_m = d;
            worst = p;
        }
    }
    OGRPoint p(worst.x, worst.y);
    p.assignSpatialReference(const_cast<OGRSpatialReference*>(&utm));
    p.transformTo(&wgs84);  // wgs84 is mutable: OGR's transformTo takes a non-const CRS
    s.lon = p.getX();
    s.lat = p.getY();
    return s;
}

RouteVerdict VectorRouteChecker::Impl::slope_problem(const OGRLineString& line) const {
    if (!max_slope_deg) return {};
    const SlopeAlong s = slope_of(line);
    std::ostringstream why;
    if (s.unknown_samples + s.exempt_samples == s.samples) {
        if (s.exempt_samples > 0) return {};  // wholly on mapped ways
        why << "the DEM " << dem->path() << " has no slope under any of the route's " << s.samples
            << " samples";
        return {RouteProblem::slope, why.str()};
    }
    if (s.max_slope_deg <= *max_slope_deg + slope_tolerance_deg) return {};
    why.precision(10);
    why << "terrain slope " << std::round(s.max_slope_deg * 100.0) / 100.0 << " deg at " << s.lon
        << "," << s.lat << " (" << std::round(s.distance_m) << " m along the route) exceeds "
        << *max_slope_deg << " + " << slope_tolerance_deg << " deg";
    return {RouteProblem::slope, why.str()};
}

double VectorRouteChecker::Impl::eta_of(const OGRLineString& line) const {
    const LineWalker walk(line);
    const std::vector<double> st = walk.stations(1.0);
    std::vector<std::optional<double>> z;
    for (const double d : st) {
        const LinePoint p = walk.at(d);
        // The route's own elevations (the exported Z) when it has them, else the DEM's.
        z.push_back(p.z ? p.z : (dem ? dem->elevation_m(p.x, p.y) : std::nullopt));
    }
    const std::size_t steps = st.size() - 1;
    std::vector<double> mx(steps);
    std::vector<double> my(steps);
    for (std::size_t i = 0; i < steps; ++i) {
        const LinePoint m = walk.at(0.5 * (st[i] + st[i + 1]));
        mx[i] = m.x;
        my[i] = m.y;
    }
    if (eta->to_grid && steps > 0 &&
        !eta->to_grid->Transform(static_cast<int>(steps), mx.data(), my.data()))
        fail("the route cannot be transformed to the CRS of the grid " + eta->path);
    double t = 0.0;
    for (std::size_t i = 0; i < steps; ++i) {
        const double len = st[i + 1] - st[i];
        const std::uint8_t code = eta->grid.at(mx[i], my[i]).value_or(7);  // outside the grid
        double v = code < kGridClasses ? eta->profile.speed_kmh[code] : 0.0;
        if (!(v > 0.0)) v = 1.0;  // impassable ground counts at 1 km/h
        const double factor = z[i] && z[i + 1] && len > 1e-9
                                  ? eta->profile.grade_factor((*z[i + 1] - *z[i]) / len)
                                  : 1.0;
        t += len / (v / 3.6 * factor);
    }
    return t;
}

RouteVerdict VectorRouteChecker::Impl::eta_problem(const std::string& geojson_path,
                                                   const OGRLineString& line,
                                                   std::optional<double> eta_s) const {
    if (!eta) return {};
    if (!eta_s) return {RouteProblem::eta, geojson_path + ": the route has no eta_s property"};
    const double expected = eta_of(line);
    const double diff = std::abs(*eta_s - expected) / std::max(expected, 1e-9);
    if (diff <= eta->tolerance) return {};
    std::ostringstream why;
    why << "eta_s " << *eta_s << " s differs from the recomputed " << expected << " s by "
        << std::round(diff * 1000.0) / 10.0 << " % (allowed " << eta->tolerance * 100.0
        << " %; grid " << eta->path << ", profile " << eta->profile.name << ")";
    return {RouteProblem::eta, why.str()};
}

RouteVerdict VectorRouteChecker::verdict(const std::string& geojson_path, double clearance_m,
                                         double tolerance_m, double start_lon, double start_lat,
                                         double goal_lon, double goal_lat, double end_tolerance_m,
                                         double max_curvature) const {
    const Impl::RouteRead route = impl_->read_route(geojson_path);
    if (!route.problem.ok()) return route.problem;
    const auto& line = *route.utm->toLineString();
    const double need = clearance_m - tolerance_m;
    // In order, each only when the ones before it passed.
    if (auto v =
            impl_->ends_problem(line, start_lon, start_lat, goal_lon, goal_lat, end_tolerance_m);
        !v.ok())
        return v;
    if (auto v = impl_->map_problem(line, need); !v.ok()) return v;
    if (auto v = impl_->curvature_problem(geojson_path, line, max_curvature); !v.ok()) return v;
    if (auto v = impl_->obstacle_problem(line, clearance_m, need); !v.ok()) return v;
    if (auto v = impl_->slope_problem(line); !v.ok()) return v;
    return impl_->eta_problem(geojson_path, line, route.eta_s);
}

void VectorRouteChecker::set_engineered_ways(const std::vector<std::string>& files) {
    static const std::vector<std::string> kNotForCars = {"path",     "footway", "bridleway",
                                                         "cycleway", "steps",   "pedestrian"};
    OGRMultiPolygon corridors;
    for (const auto& path : files)
        for_each_feature(path, [&](OGRFeature& f, const std::string& where) {
            const std::string h = tag(f, "highway");
            if (h.empty() ||
                std::find(kNotForCars.begin(), kNotForCars.end(), h) != kNotForCars.end())
                return;
            const auto g = impl_->feature_utm(f, path + where);
            if (areal(*g)) return;
            double width_m = h == "track" ? 3.0 : 6.0;
            if (const std::string w = tag(f, "width"); !w.empty())
                if (const auto m = width_tag_m(w)) width_m = *m;
            std::unique_ptr<OGRGeometry> c(g->Buffer(width_m / 2.0 + 1.0, 8));
            if (!c) return;
            if (wkbFlatten(c->getGeometryType()) == wkbPolygon) {
                corridors.addGeometry(c.get());
            } else if (const auto* many = dynamic_cast<const OGRGeometryCollection*>(c.get())) {
                for (int i = 0; i < many->getNumGeometries(); ++i)
                    if (wkbFlatten(many->getGeometryRef(i)->getGeometryType()) == wkbPolygon)
                        corridors.addGeometry(many->getGeometryRef(i));
            }
        });
    std::unique_ptr<OGRGeometry> all;
    if (!corridors.IsEmpty()) all.reset(corridors.UnionCascaded());
    if (impl_->engineered_prepared != nullptr) {
        OGRDestroyPreparedGeometry(impl_->engineered_prepared);
        impl_->engineered_prepared = nullptr;
    }
    impl_->engineered = std::move(all);
    if (impl_->engineered && OGRHasPreparedGeometrySupport())
        impl_->engineered_prepared =
            OGRCreatePreparedGeometry(OGRGeometry::ToHandle(impl_->engineered.get()));
}

void VectorRouteChecker::set_dem(const std::string& dem_path) {
    if (!impl_->dem || impl_->dem->path() != dem_path)
        impl_->dem = std::make_unique<CheckerDem>(dem_path, impl_->epsg);
}

void VectorRouteChecker::set_slope_limit(const std::string& dem_path, double max_slope_deg,
                                         double tolerance_deg) {
    if (!(max_slope_deg > 0.0 && max_slope_deg < 90.0))
        fail("max slope " + std::to_string(max_slope_deg) + ": expected degrees in (0, 90)");
    if (!(tolerance_deg >= 0.0)) fail("slope tolerance must be zero or more degrees");
    set_dem(dem_path);
    impl_->max_slope_deg = max_slope_deg;
    impl_->slope_tolerance_deg = tolerance_deg;
}

void VectorRouteChecker::set_eta_check(const std::string& grid_path, const EtaProfile& profile,
                                       double relative_tolerance) {
    if (!(relative_tolerance >= 0.0)) fail("ETA tolerance must be zero or more");
    auto eta = std::make_unique<Impl::Eta>();
    eta->grid = read_byte_grid(grid_path);
    eta->path = grid_path;
    eta->profile = profile;
    eta->tolerance = relative_tolerance;
    if (!eta->grid.srs.IsSame(&impl_->utm)) {
        eta->to_grid.reset(OGRCreateCoordinateTransformation(&impl_->utm, &eta->grid.srs));
        if (!eta->to_grid)
            fail(grid_path +
                 ": its CRS cannot be reached from EPSG:" + std::to_string(impl_->epsg));
    }
    impl_->eta = std::move(eta);
}

std::optional<double> VectorRouteChecker::recompute_eta_s(const std::string& geojson_path) const {
    if (!impl_->eta) return std::nullopt;
    const Impl::RouteRead route = impl_->read_route(geojson_path);
    if (!route.problem.ok()) return std::nullopt;
    return impl_->eta_of(*route.utm->toLineString());
}

std::optional<double> VectorRouteChecker::route_eta_s(const std::string& geojson_path) const {
    return impl_->read_route(geojson_path).eta_s;
}

std::optional<SlopeAlong> VectorRouteChecker::slope_along(const std::string& geojson_path) const {
    if (!impl_->dem) return std::nullopt;
    const Impl::RouteRead route = impl_->read_route(geojson_path);
    if (!route.problem.ok()) return std::nullopt;
    return impl_->slope_of(*route.utm->toLineString());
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

struct GridConnectivity::Impl {
    ByteGrid grid;
    std::array<bool, kGridClasses> passable{};  ///< per class byte: traversable (by the profile)
    std::vector<std::uint8_t> usable;           ///< 1: traversable and clear of every blocked cell
    std::size_t usable_count = 0;
    struct Run {
        int c0, c1;  ///< columns, inclusive
    };
    std::vector<Run> runs;               ///< usable runs, row by row
    std::vector<std::size_t> row_first;  ///< runs of row r: [row_first[r], row_first[r + 1])
    std::vector<std::uint32_t> root;     ///< component of each run (its union-find root)
    std::unique_ptr<OGRCoordinateTransformation> from_wgs84;

    std::size_t index(int r, int c) const {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(grid.grid.width) +
               static_cast<std::size_t>(c);
    }
    void mark_usable(double radius_cells);
    void join_runs();
    /// The run holding cell (r, c); nullopt when the cell is not usable.
    std::optional<std::size_t> run_of(int r, int c) const;
    /// The cell of a lon/lat point, or why it cannot be used ("start ...").
    std::pair<std::optional<std::size_t>, std::string> end_run(double lon, double lat,
                                                               const char* what) const;
};

void GridConnectivity::Impl::mark_usable(double radius_cells) {
    const int w = grid.grid.width;
    const int h = grid.grid.height;
    const auto open = [&](int r, int c) {
        const std::uint8_t code = grid.cells[index(r, c)];
        return code < kGridClasses && passable[code];
    };
    usable.assign(grid.cells.size(), 0);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) usable[index(r, c)] = open(r, c) ? 1 : 0;
    // The disc of cells whose centres are within the radius of a blocked cell's centre.
    const int k = static_cast<int>(std::floor(radius_cells));
    std::vector<std::pair<int, int>> disc;
    for (int dr = -k; dr <= k; ++dr)
        for (int dc = -k; dc <= k; ++dc)
            if (dr * dr + dc * dc <= radius_cells * radius_cells) disc.emplace_back(dr, dc);
    // Only blocked cells with an open 4-neighbour can be the nearest blocked cell of an open one.
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            if (open(r, c)) continue;
            const bool edge = (r > 0 && open(r - 1, c)) || (r + 1 < h && open(r + 1, c)) ||
                              (c > 0 && open(r, c - 1)) || (c + 1 < w && open(r, c + 1));
            if (!edge) continue;
            for (const auto& [dr, dc] : disc) {
                const int rr = r + dr;
                const int cc = c + dc;
                if (rr >= 0 && rr < h && cc >= 0 && cc < w) usable[index(rr, cc)] = 0;
            }
        }
    // Beyond the grid's edge is blocked: rows and columns within the radius of it.
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const int to_edge = std::min({r + 1, c + 1, h - r, w - c});  // cells, centre to centre
            if (to_edge <= radius_cells) usable[index(r, c)] = 0;
        }
    usable_count = static_cast<std::size_t>(std::count(usable.begin(), usable.end(), 1));
}

void GridConnectivity::Impl::join_runs() {
    const int w = grid.grid.width;
    const int h = grid.grid.height;
    row_first.assign(1, 0);
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w;) {
            if (usable[index(r, c)] == 0) {
                ++c;
                continue;
            }
            const int c0 = c;
            while (c < w && usable[index(r, c)] != 0) ++c;
            runs.push_back({c0, c - 1});
        }
        row_first.push_back(runs.size());
    }
    std::vector<std::uint32_t> parent(runs.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<std::uint32_t>(i);
    const auto find = [&parent](std::uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    };
    for (int r = 1; r < h; ++r) {  // runs of row r against the overlapping runs of row r - 1
        std::size_t j = row_first[static_cast<std::size_t>(r - 1)];
        const std::size_t j_end = row_first[static_cast<std::size_t>(r)];
        for (std::size_t i = j_end; i < row_first[static_cast<std::size_t>(r + 1)]; ++i) {
            while (j < j_end && runs[j].c1 < runs[i].c0) ++j;
            for (std::size_t k = j; k < j_end && runs[k].c0 <= runs[i].c1; ++k)
                parent[find(static_cast<std::uint32_t>(i))] = find(static_cast<std::uint32_t>(k));
        }
    }
    root.resize(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) root[i] = find(static_cast<std::uint32_t>(i));
}

std::optional<std::size_t> GridConnectivity::Impl::run_of(int r, int c) const {
    const auto first =
        runs.begin() + static_cast<std::ptrdiff_t>(row_first[static_cast<std::size_t>(r)]);
    const auto last =
        runs.begin() + static_cast<std::ptrdiff_t>(row_first[static_cast<std::size_t>(r + 1)]);
    const auto it =
        std::upper_bound(first, last, c, [](int col, const Run& run) { return col < run.c0; });
    if (it == first || std::prev(it)->c1 < c) return std::nullopt;
    return static_cast<std::size_t>(std::prev(it) - runs.begin());
}

std::pair<std::optional<std::size_t>, std::string> GridConnectivity::Impl::end_run(
    double lon, double lat, const char* what) const {
    double x = lon;
    double y = lat;
    if (!from_wgs84->Transform(1, &x, &y))
        return {std::nullopt, std::string(what) + " cannot be projected to the grid's CRS"};
    const auto [u, v] = grid.grid.pixel(x, y);
    if (!(u >= 0.0 && v >= 0.0 && u < grid.grid.width && v < grid.grid.height))
        return {std::nullopt, std::string(what) + " is outside the grid"};
    const int r = static_cast<int>(v);
    const int c = static_cast<int>(u);
    if (const auto run = run_of(r, c)) return {run, ""};
    const std::uint8_t code = grid.cells[index(r, c)];
    if (code >= 16 || !passable[code]) {
        const std::string name = code < kGridClasses ? kClassNames[code] : std::to_string(code);
        return {std::nullopt, std::string(what) + " cell is not usable (class " + name + ")"};
    }
    return {std::nullopt, std::string(what) + " is within the clearance of a blocked cell"};
}

GridConnectivity::GridConnectivity(const std::string& grid_path, double clearance_m,
                                   const EtaProfile* profile)
    : impl_(std::make_unique<Impl>()) {
    geo::ensure_gdal();
    if (!(clearance_m >= 0.0)) fail("clearance must be zero or more metres");
    impl_->grid = read_byte_grid(grid_path);
    const auto& gt = impl_->grid.grid.gt;
    const double cell_m = std::abs(gt[1]);
    if (std::abs(std::abs(gt[5]) - cell_m) > 1e-9 * cell_m)
        fail(grid_path + ": cells are not square");
    for (std::size_t i = 0; i < impl_->passable.size(); ++i)
        impl_->passable[i] = drivable_class(static_cast<std::uint8_t>(i)) &&
                             (profile == nullptr || profile->speed_kmh[i] > 0.0);
    impl_->mark_usable((clearance_m + 1e-4) / cell_m);
    impl_->join_runs();
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    impl_->from_wgs84.reset(OGRCreateCoordinateTransformation(&wgs84, &impl_->grid.srs));
    if (!impl_->from_wgs84) fail(grid_path + ": its CRS cannot be reached from WGS 84");
}

GridConnectivity::~GridConnectivity() = default;

std::size_t GridConnectivity::usable_cells() const {
    return impl_->usable_count;
}

GridConnectivity::Answer GridConnectivity::connected(double start_lon, double start_lat,
                                                     double goal_lon, double goal_lat) const {
    const auto [s, why_s] = impl_->end_run(start_lon, start_lat, "start");
    if (!s) return {false, why_s};
    const auto [g, why_g] = impl_->end_run(goal_lon, goal_lat, "goal");
    if (!g) return {false, why_g};
    if (impl_->root[*s] != impl_->root[*g])
        return {false, "no path of usable cells joins start and goal"};
    return {true, ""};
}

}  // namespace offroad::test
