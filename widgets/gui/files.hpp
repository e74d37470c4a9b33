#pragma once
// File operations of the desktop app: route export (the CLI's GeoJSON/GPX writers), user-area
// export/import as GeoJSON, and telling raster, vector and project files apart.

#include <QString>
#include <QStringList>

#include "gui/session.hpp"
#include "offroad/route/route.hpp"

namespace offroad::gui {

enum class FileKind { raster, dem, vector, project, unknown };
/// By extension (and, for .json, by a look at the content). A raster is a DEM when it is an SRTM
/// .hgt file, or has one band of values (perhaps with an alpha band after it, as
/// terrain::Terrain::load accepts) that is no palette, whose type is not 8-bit (Int16, UInt16,
/// Int32, UInt32, Float32, Float64), and a CRS (isDemRaster); any other raster is a map (a
/// colour or multi-band image among them, which Terrain::load refuses). A categorical (byte)
/// land-cover raster cannot be told from a grey map raster: it is added only by File ▸ Add Land
/// Cover.
FileKind fileKind(const QString& path);
/// The DEM rule above, read with GDAL (false when GDAL cannot open the file).
bool isDemRaster(const QString& path);
QString rasterFileFilter();
QString demFileFilter();
QString vectorFileFilter();

/// What the route files carry beside the geometry (as the CLI writes it).
route::RouteInfo routeInfo(const Session& session, const PlanOutcome& outcome);

/// Writes the last route; returns an empty string on success, else one line.
QString exportRouteGeoJson(const Session& session, const QString& path);
QString exportRouteGpx(const Session& session, const QString& path);

/// Writes the user areas as a GeoJSON FeatureCollection (WGS 84) with a "class" property
/// (restricted or passable); empty on success, else one line.
QString exportAreas(const Session& session, const QString& path);
/// Reads polygons of a vector file as user areas (class from a "class" property or the tags,
/// else keep-out), pushed as one undo step. Returns the number added; *error on failure.
int importAreas(Session& session, const QString& path, QString* error);

}  // namespace offroad::gui
