// Writers of offroad-mapgen: GeoTIFF base image (GDAL), GeoJSON layers (OGR), pairs.csv, map.json.
#pragma once

#include <string>
#include <vector>

#include "world.hpp"

namespace offroad::mapgen {

// North-up geotransform in EPSG:4326 (lon/lat) with pixels square in metres at the map centre.
struct GeoRef {
  double lon0 = 0.0;  // west edge
  double lat0 = 0.0;  // north edge
  double dlon = 0.0;  // degrees per pixel (x)
  double dlat = 0.0;  // degrees per pixel (y), positive
  double lon(const World& w, Vec2 p) const { return lon0 + p.x / w.spec.pixel_size * dlon; }
  double lat(const World& w, Vec2 p) const { return lat0 - p.y / w.spec.pixel_size * dlat; }
};

GeoRef make_georef(const MapSpec& spec);

struct RasterOptions {
  int threads = 1;
  bool overviews = false;
};

// Returns an empty string on success, else an error message.
std::string write_geotiff(const World& world, const GeoRef& geo, const std::string& path, const RasterOptions& opt,
                          const Logger& log);

struct LayerFile {
  std::string file;
  std::string geometry;
  int features = 0;
};

// Writes the GeoJSON layers, pairs.csv and map.json into dir; returns "" or an error message.
std::string write_vectors(const World& world, const GeoRef& geo, const std::string& dir, std::vector<LayerFile>& files);
std::string write_pairs(const World& world, const GeoRef& geo, const std::string& path);
std::string write_manifest(const World& world, const GeoRef& geo, const std::string& path,
                           const std::vector<LayerFile>& files);

}  // namespace offroad::mapgen
