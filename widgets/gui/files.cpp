#include "gui/files.hpp"

#include <exception>
#include <memory>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QUndoStack>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include "gui/commands.hpp"
#include "offroad/common/error.hpp"
#include "offroad/geo/gdal_env.hpp"
#include "offroad/geo/vector_io.hpp"
#include "offroad/map/classify.hpp"
#include "offroad/route/export.hpp"

namespace offroad::gui {

namespace {
QString tr(const char* s) { return QCoreApplication::translate("Files", s); }
}  // namespace

FileKind fileKind(const QString& path) {
    const QString ext = QFileInfo(path).suffix().toLower();
    static const QStringList raster = {"tif", "tiff", "vrt", "img", "jp2", "png", "jpg", "jpeg", "ecw", "sid", "asc"};
    static const QStringList vector = {"geojson", "gpkg", "shp", "kml", "kmz", "gpx", "osm", "pbf", "gml", "fgb", "sqlite"};
    if (ext == "hgt") return FileKind::dem;
    if (raster.contains(ext)) return isDemRaster(path) ? FileKind::dem : FileKind::raster;
    if (vector.contains(ext)) return FileKind::vector;
    // Compressed vector files (krems.osm.gz is read through /vsigzip/; .bz2 gets its message).
    if (ext == "gz" || ext == "bz2") {
        const QString inner = QFileInfo(QFileInfo(path).completeBaseName()).suffix().toLower();
        if (vector.contains(inner) || inner == "json") return FileKind::vector;
    }
    if (ext == "offroad") return FileKind::project;
    if (ext == "json") {
        QFile f(path);
        if (f.open(QIODevice::ReadOnly)) {
            const QByteArray head = f.read(4096);
            if (head.contains("\"offroad-planner-project\"")) return FileKind::project;
            if (head.contains("\"FeatureCollection\"") || head.contains("\"Feature\"")) return FileKind::vector;
        }
    }
    return FileKind::unknown;
}

bool isDemRaster(const QString& path) {
    if (QFileInfo(path).suffix().toLower() == "hgt") return true;
    geo::ensure_gdal();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    CPLPopErrorHandler();
    if (!ds) return false;
    // One band of values, perhaps with an alpha band after it (terrain::Terrain::load's rule).
    const int n = ds->GetRasterCount();
    const bool one_band =
        n == 1 || (n == 2 && ds->GetRasterBand(2)->GetColorInterpretation() == GCI_AlphaBand);
    if (!one_band || ds->GetRasterBand(1)->GetColorInterpretation() == GCI_AlphaBand ||
        ds->GetRasterBand(1)->GetColorInterpretation() == GCI_PaletteIndex)
        return false;
    const GDALDataType t = ds->GetRasterBand(1)->GetRasterDataType();
    const bool numeric = t == GDT_Int16 || t == GDT_UInt16 || t == GDT_Int32 || t == GDT_UInt32 ||
                         t == GDT_Float32 || t == GDT_Float64;
    const OGRSpatialReference* srs = ds->GetSpatialRef();
    return numeric && srs != nullptr && !srs->IsEmpty();
}

QString demFileFilter() {
    return tr("Elevation (*.tif *.tiff *.hgt *.vrt *.img *.asc *.dem);;All files (*)");
}

QString rasterFileFilter() {
    return tr("Rasters (*.tif *.tiff *.vrt *.img *.jp2 *.png *.jpg);;All files (*)");
}
QString vectorFileFilter() {
    return tr("Vector files (*.geojson *.json *.gpkg *.shp *.kml *.gpx *.osm *.pbf *.fgb *.osm.gz "
              "*.geojson.gz);;All files (*)");
}

route::RouteInfo routeInfo(const Session& session, const PlanOutcome& o) {
    route::RouteInfo info;
    const auto* frame = session.frame();
    auto endpoint = [&](const planner::Pose& p) {
        route::Endpoint e;
        if (frame)
            if (const auto ll = frame->planning_to_wgs84(p.position_m.x, p.position_m.y)) {
                e.lon_deg = ll->x;
                e.lat_deg = ll->y;
            }
        e.bearing_deg = p.bearing_deg;
        return e;
    };
    info.start = endpoint(o.start);
    info.goal = endpoint(o.goal);
    info.parameters = planner::export_parameters(o.settings.toParams(), frame ? frame->grid().cell_size_m : 0.0);
    info.metrics = planner::export_metrics(o.result);
    info.generator = ("offroad-planner " + QCoreApplication::applicationVersion()).trimmed().toStdString();
    return info;
}

namespace {
QString exportRoute(const Session& session, const QString& path, bool gpx) {
    const auto& o = session.lastOutcome();
    if (!o || !o->result.ok() || o->result.route.empty()) return tr("No route to export: plan first (F5)");
    if (!session.frame()) return tr("No map");
    try {
        const auto info = routeInfo(session, *o);
        if (gpx) route::write_gpx(o->result.route, *session.frame(), info, path.toStdString());
        else route::write_geojson(o->result.route, *session.frame(), info, path.toStdString());
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what()).section('\n', 0, 0);
    }
    return {};
}
}  // namespace

QString exportRouteGeoJson(const Session& session, const QString& path) { return exportRoute(session, path, false); }
QString exportRouteGpx(const Session& session, const QString& path) { return exportRoute(session, path, true); }

QString exportAreas(const Session& session, const QString& path) {
    const auto* frame = session.frame();
    if (!frame) return tr("No map");
    if (session.areas().empty()) return tr("There are no drawn areas to export");
    geo::ensure_gdal();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GeoJSON");
    if (!drv) return tr("GDAL has no GeoJSON driver");
    const QString tmp = path + ".part";
    QFile::remove(tmp);
    {
        std::unique_ptr<GDALDataset> ds(drv->Create(tmp.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
        if (!ds) return QStringLiteral("%1: %2").arg(path, tr("cannot be written"));
        OGRSpatialReference wgs84 = geo::wgs84_lonlat();
        char** opts = nullptr;
        opts = CSLSetNameValue(opts, "RFC7946", "YES");
        OGRLayer* layer = ds->CreateLayer("user_areas", &wgs84, wkbPolygon, opts);
        CSLDestroy(opts);
        if (!layer) return QStringLiteral("%1: %2").arg(path, tr("cannot create layer"));
        OGRFieldDefn cls("class", OFTString);
        layer->CreateField(&cls);
        for (const auto& [id, area] : session.areas()) {
            OGRLinearRing ring;
            for (const auto& p : area.ring_m) {
                const auto ll = frame->planning_to_wgs84(p.x, p.y);
                if (!ll) return tr("An area cannot be converted to WGS 84");
                ring.addPoint(ll->x, ll->y);
            }
            ring.closeRings();
            OGRPolygon poly;
            poly.addRing(&ring);
            OGRFeature f(layer->GetLayerDefn());
            f.SetField("class", std::string(map::to_string(area.kind)).c_str());
            f.SetGeometry(&poly);
            if (layer->CreateFeature(&f) != OGRERR_NONE)
                return QStringLiteral("%1: %2").arg(path, tr("cannot write a feature"));
        }
    }
    QFile::remove(path);
    if (!QFile::rename(tmp, path)) return QStringLiteral("%1: %2").arg(path, tr("cannot be replaced"));
    return {};
}

int importAreas(Session& session, const QString& path, QString* error) {
    const auto* frame = session.frame();
    if (!frame) {
        if (error) *error = tr("Open a map before importing areas");
        return 0;
    }
    std::vector<geo::VectorFeature> features;
    common::Diagnostics diag;
    try {
        features = geo::read_vector_file(path.toStdString(), *frame, 0.0, diag);
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what()).section('\n', 0, 0);
        return 0;
    }
    std::vector<UserArea> areas;
    for (const auto& f : features) {
        map::FeatureClass kind = map::FeatureClass::restricted;
        if (auto it = f.tags.find("class"); it != f.tags.end()) {
            if (it->second == "passable") kind = map::FeatureClass::passable;
        } else if (const auto c = map::classify_by_tags(f.tags); c && c->cls == map::FeatureClass::passable) {
            kind = map::FeatureClass::passable;
        }
        for (const auto& poly : f.polygons) {
            if (poly.empty() || poly.front().size() < 3) continue;
            geo::Ring ring = poly.front();  // outer ring; drawn areas have no holes
            if (ring.size() > 3 && ring.front().x == ring.back().x && ring.front().y == ring.back().y) ring.pop_back();
            areas.push_back({kind, std::move(ring)});
        }
    }
    if (areas.empty()) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, tr("no polygon inside the map"));
        return 0;
    }
    auto* macro = new QUndoCommand(tr("Import %1 areas").arg(areas.size()));
    for (auto& a : areas) new AddAreaCommand(session, std::move(a), macro);
    session.undoStack()->push(macro);
    return static_cast<int>(areas.size());
}

}  // namespace offroad::gui
