#include "offroad/geo/frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include "offroad/common/error.hpp"
#include "offroad/common/memory_budget.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::geo {

using common::InputError;

struct CoordTransform::Impl {
    struct Destroy {
        void operator()(OGRCoordinateTransformation* ct) const {
            OGRCoordinateTransformation::DestroyCT(ct);
        }
    };
    std::unique_ptr<OGRCoordinateTransformation, Destroy> ct;
    mutable std::mutex mutex;
};

CoordTransform::CoordTransform(const OGRSpatialReference& from, const OGRSpatialReference& to)
    : impl_(std::make_unique<Impl>()) {
    OGRSpatialReference src = from;
    OGRSpatialReference dst = to;
    src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    dst.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    take_gdal_error();
    impl_->ct.reset(OGRCreateCoordinateTransformation(&src, &dst));
    if (!impl_->ct)
        throw InputError("no coordinate transformation from " + describe_crs(src) + " to " +
                         describe_crs(dst) + " (" + take_gdal_error() + ")");
}

CoordTransform::~CoordTransform() = default;

bool CoordTransform::transform(std::vector<XY>& points) const {
    if (points.empty()) return true;
    std::vector<double> xs(points.size());
    std::vector<double> ys(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        xs[i] = points[i].x;
        ys[i] = points[i].y;
    }
    std::vector<int> ok(points.size(), 0);
    bool all = false;
    {
        const std::lock_guard lock(impl_->mutex);
        all = impl_->ct->Transform(points.size(), xs.data(), ys.data(), nullptr, ok.data()) != 0;
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i] = {xs[i], ys[i]};
        if (ok[i] == 0 || !std::isfinite(xs[i]) || !std::isfinite(ys[i])) all = false;
    }
    return all;
}

bool CoordTransform::transform(XY& point) const {
    double x = point.x;
    double y = point.y;
    const std::lock_guard lock(impl_->mutex);
    if (impl_->ct->Transform(1, &x, &y) == 0 || !std::isfinite(x) || !std::isfinite(y))
        return false;
    point = {x, y};
    return true;
}

bool CoordTransform::transform(OGRGeometry& geometry) const {
    const std::lock_guard lock(impl_->mutex);
    return geometry.transform(impl_->ct.get()) == OGRERR_NONE;
}

OGRSpatialReference wgs84_lonlat() {
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return srs;
}

PlanningFrame::PlanningFrame(PlanningFrame&&) noexcept = default;
PlanningFrame& PlanningFrame::operator=(PlanningFrame&&) noexcept = default;
PlanningFrame::~PlanningFrame() = default;

namespace {

/// Makes crs a local transverse Mercator centred on the raster (scale 1 at the centre), the
/// centre rounded to 1e-6 degree.
void set_local_transverse_mercator(const GeoRaster& raster, const Affine& pixel_affine,
                                   const OGRSpatialReference& raster_crs,
                                   const OGRSpatialReference& wgs84, OGRSpatialReference& crs) {
    // The raster centre in WGS 84 is the projection centre.
    double cx = 0.0;
    double cy = 0.0;
    pixel_affine.forward(raster.width() / 2.0, raster.height() / 2.0, cx, cy);
    XY centre{cx, cy};
    const CoordTransform to_ll(raster_crs, wgs84);
    if (!to_ll.transform(centre))
        throw InputError(raster.path() + ": cannot locate the raster centre in WGS 84");
    // Local transverse Mercator centred on the map, scale 1 there: planning metres are
    // ground metres to about 1e-6 within 10 km of the centre (UTM can be 0.04 % off).
    const double lon0 = std::round(centre.x * 1e6) / 1e6;
    const double lat0 = std::round(centre.y * 1e6) / 1e6;
    char name[128];
    std::snprintf(name, sizeof name, "Local Transverse Mercator %.6f %.6f (WGS 84)", lon0, lat0);
    crs.SetProjCS(name);
    crs.SetWellKnownGeogCS("WGS84");
    crs.SetTM(lat0, lon0, 1.0, 0.0, 0.0);
    crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
}

/// The raster's outline in planning coordinates: 64 points per edge so that curved edges are
/// followed, closed (last point = first). Throws when a point cannot be projected.
std::vector<XY> planning_outline(const PlanningFrame& frame, const GeoRaster& raster) {
    const double w = raster.width();
    const double h = raster.height();
    constexpr int kSteps = 64;
    std::vector<XY> outline;
    auto add_edge = [&](double x0, double y0, double x1, double y1) {
        for (int i = 0; i < kSteps; ++i) {
            const double t = static_cast<double>(i) / kSteps;
            outline.push_back({x0 + (x1 - x0) * t, y0 + (y1 - y0) * t});
        }
    };
    add_edge(0, 0, w, 0);
    add_edge(w, 0, w, h);
    add_edge(w, h, 0, h);
    add_edge(0, h, 0, 0);
    for (auto& p : outline) {
        const auto q = frame.pixel_to_planning(p.x, p.y);
        if (!q)
            throw InputError(raster.path() + ": raster corners cannot be projected to " +
                             frame.crs_name());
        p = *q;
    }
    outline.push_back(outline.front());
    return outline;
}

/// Sets grid's origin and size to square cells of side cell_m covering the outline's bounding box
/// (origin at its north-west corner); throws when that would be more than 2e9 cells.
void fit_grid_to_outline(const std::vector<XY>& outline, double cell_m, GridSpec& grid) {
    double minx = std::numeric_limits<double>::max();
    double miny = minx;
    double maxx = -minx;
    double maxy = -minx;
    for (const auto& p : outline) {
        minx = std::min(minx, p.x);
        maxx = std::max(maxx, p.x);
        miny = std::min(miny, p.y);
        maxy = std::max(maxy, p.y);
    }
    const double cols = std::ceil((maxx - minx) / cell_m - 1e-9);
    const double rows = std::ceil((maxy - miny) / cell_m - 1e-9);
    if (cols * rows > 2.0e9) {
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      "the planning grid of %.0f x %.0f cells of %.2f m is over the limit of "
                      "2e9 cells a grid may have (about %.0f GB): use a larger --cell-size",
                      cols, rows, cell_m, cols * rows * common::kPlanningBytesPerCell / 1e9);
        throw InputError(buf);
    }
    grid.origin_x = minx;
    grid.origin_y = maxy;
    grid.width = static_cast<int>(cols);
    grid.height = static_cast<int>(rows);
}

}  // namespace

PlanningFrame PlanningFrame::for_raster(const GeoRaster& raster,
                                        std::optional<double> cell_size_m) {
    ensure_gdal();
    PlanningFrame frame;
    frame.raster_crs_ = raster.crs();
    frame.raster_crs_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    frame.wgs84_ = wgs84_lonlat();
    frame.pixel_affine_ = raster.pixel_to_crs();

    // Planning CRS: the raster's own when it is projected in metres, else a local TM.
    const double w = raster.width();
    const double h = raster.height();
    const bool metric_projected =
        raster.crs().IsProjected() != 0 && std::abs(raster.crs().GetLinearUnits() - 1.0) < 1e-9;
    if (metric_projected) {
        frame.crs_ = frame.raster_crs_;
    } else {
        set_local_transverse_mercator(raster, frame.pixel_affine_, frame.raster_crs_, frame.wgs84_,
                                      frame.crs_);
    }
    // Transforms to and from WGS 84, and between raster and planning CRS when they differ.
    frame.to_wgs84_ = std::make_unique<CoordTransform>(frame.crs_, frame.wgs84_);
    frame.from_wgs84_ = std::make_unique<CoordTransform>(frame.wgs84_, frame.crs_);
    if (frame.raster_crs_.IsSame(&frame.crs_) == 0) {
        frame.raster_to_plan_ = std::make_unique<CoordTransform>(frame.raster_crs_, frame.crs_);
        frame.plan_to_raster_ = std::make_unique<CoordTransform>(frame.crs_, frame.raster_crs_);
    }
    frame.outline_ = planning_outline(frame, raster);

    // Ground size of one pixel at the centre.
    const auto c0 = frame.pixel_to_planning(w / 2.0, h / 2.0);
    const auto cx1 = frame.pixel_to_planning(w / 2.0 + 1.0, h / 2.0);
    const auto cy1 = frame.pixel_to_planning(w / 2.0, h / 2.0 + 1.0);
    if (!c0 || !cx1 || !cy1) throw InputError(raster.path() + ": cannot measure the pixel size");
    frame.pixel_w_m_ = std::hypot(cx1->x - c0->x, cx1->y - c0->y);
    frame.pixel_h_m_ = std::hypot(cy1->x - c0->x, cy1->y - c0->y);

    const double cell = cell_size_m.value_or(std::min(frame.pixel_w_m_, frame.pixel_h_m_));
    if (!(cell > 0.0) || !std::isfinite(cell))
        throw InputError("cell size must be a positive number of metres");
    frame.grid_.cell_size_m = cell;

    // Grid: the raster's own pixels when they are north-up cells of that size in the planning
    // CRS, else cells covering the outline's bounding box.
    const auto& gt = raster.pixel_to_crs().coefficients();
    const bool aligned = !frame.raster_to_plan_ && gt[2] == 0.0 && gt[4] == 0.0 &&
                         std::abs(gt[1] - cell) < 1e-9 * cell &&
                         std::abs(-gt[5] - cell) < 1e-9 * cell;
    if (aligned) {
        frame.grid_.origin_x = gt[0];
        frame.grid_.origin_y = gt[3];
        frame.grid_.width = raster.width();
        frame.grid_.height = raster.height();
    } else {
        fit_grid_to_outline(frame.outline_, cell, frame.grid_);
    }
    if (frame.grid_.width < 1 || frame.grid_.height < 1)
        throw InputError(raster.path() + ": raster extent is smaller than one cell");
    return frame;
}

std::optional<XY> PlanningFrame::wgs84_to_planning(double lon_deg, double lat_deg) const {
    XY p{lon_deg, lat_deg};
    if (!from_wgs84_->transform(p)) return std::nullopt;
    return p;
}

std::optional<XY> PlanningFrame::planning_to_wgs84(double x_m, double y_m) const {
    XY p{x_m, y_m};
    if (!to_wgs84_->transform(p)) return std::nullopt;
    return p;
}

std::optional<XY> PlanningFrame::pixel_to_planning(double px, double py) const {
    XY p;
    pixel_affine_.forward(px, py, p.x, p.y);
    if (raster_to_plan_ && !raster_to_plan_->transform(p)) return std::nullopt;
    return p;
}

std::optional<XY> PlanningFrame::planning_to_pixel(double x_m, double y_m) const {
    XY p{x_m, y_m};
    if (plan_to_raster_ && !plan_to_raster_->transform(p)) return std::nullopt;
    XY px;
    pixel_affine_.inverse(p.x, p.y, px.x, px.y);
    return px;
}

std::optional<XY> PlanningFrame::wgs84_to_grid(double lon_deg, double lat_deg) const {
    const auto p = wgs84_to_planning(lon_deg, lat_deg);
    if (!p) return std::nullopt;
    return grid_.planning_to_grid(p->x, p->y);
}

std::optional<XY> PlanningFrame::grid_to_wgs84(double u, double v) const {
    const XY p = grid_.grid_to_planning(u, v);
    return planning_to_wgs84(p.x, p.y);
}

std::optional<XY> PlanningFrame::pixel_to_wgs84(double px, double py) const {
    const auto p = pixel_to_planning(px, py);
    if (!p) return std::nullopt;
    return planning_to_wgs84(p->x, p->y);
}

std::optional<XY> PlanningFrame::wgs84_to_pixel(double lon_deg, double lat_deg) const {
    const auto p = wgs84_to_planning(lon_deg, lat_deg);
    if (!p) return std::nullopt;
    return planning_to_pixel(p->x, p->y);
}

std::optional<double> PlanningFrame::bearing_to_heading(double x_m, double y_m,
                                                        double bearing_deg) const {
    // Direction of true north at the point: step 1e-5 degree of latitude and project.
    const auto ll = planning_to_wgs84(x_m, y_m);
    if (!ll) return std::nullopt;
    const auto north = wgs84_to_planning(ll->x, ll->y + 1e-5);
    if (!north) return std::nullopt;
    const double north_heading = std::atan2(north->y - y_m, north->x - x_m);
    return north_heading - bearing_deg * M_PI / 180.0;
}

std::optional<double> PlanningFrame::heading_to_bearing(double x_m, double y_m,
                                                        double heading_rad) const {
    const auto ll = planning_to_wgs84(x_m, y_m);
    if (!ll) return std::nullopt;
    const auto north = wgs84_to_planning(ll->x, ll->y + 1e-5);
    if (!north) return std::nullopt;
    const double north_heading = std::atan2(north->y - y_m, north->x - x_m);
    double b = (north_heading - heading_rad) * 180.0 / M_PI;
    b = std::fmod(std::fmod(b, 360.0) + 360.0, 360.0);
    return b;
}

std::unique_ptr<CoordTransform> PlanningFrame::transform_from(
    const OGRSpatialReference& source) const {
    return std::make_unique<CoordTransform>(source, crs_);
}

}  // namespace offroad::geo
