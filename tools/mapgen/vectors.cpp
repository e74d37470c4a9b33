// GeoJSON layers through OGR, plus pairs.csv and map.json.
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "output.hpp"

namespace offroad::mapgen {
namespace {

std::vector<std::string> field_names(const std::vector<const Tags*>& tags) {
  std::vector<std::string> names;
  for (const Tags* t : tags)
    for (const auto& kv : *t)
      if (std::find(names.begin(), names.end(), kv.first) == names.end()) names.push_back(kv.first);
  return names;
}

struct LayerWriter {
  GDALDataset* ds = nullptr;
  OGRLayer* layer = nullptr;
  std::vector<std::string> fields;
  std::string err;

  LayerWriter(const std::string& path, const std::string& name, OGRwkbGeometryType type,
              const std::vector<std::string>& names)
      : fields(names) {
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GeoJSON");
    if (!drv) {
      err = "GDAL GeoJSON driver not available";
      return;
    }
    VSIUnlink(path.c_str());
    ds = drv->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr);
    if (!ds) {
      err = "cannot create " + path + ": " + CPLGetLastErrorMsg();
      return;
    }
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    CPLStringList lco;
    lco.SetNameValue("RFC7946", "YES");
    lco.SetNameValue("COORDINATE_PRECISION", "7");
    lco.SetNameValue("WRITE_NAME", "YES");
    layer = ds->CreateLayer(name.c_str(), &srs, type, lco.List());
    if (!layer) {
      err = "cannot create layer " + name + ": " + CPLGetLastErrorMsg();
      return;
    }
    for (const std::string& f : fields) {
      OGRFieldDefn def(f.c_str(), OFTString);
      if (layer->CreateField(&def) != OGRERR_NONE) err = "cannot create field " + f;
    }
  }
  ~LayerWriter() {
    if (ds) GDALClose(ds);
  }
  void add(std::unique_ptr<OGRGeometry> geom, const Tags& tags) {
    if (!err.empty()) return;
    OGRFeature feat(layer->GetLayerDefn());
    for (const auto& [k, v] : tags) feat.SetField(k.c_str(), v.c_str());
    feat.SetGeometryDirectly(geom.release());
    if (layer->CreateFeature(&feat) != OGRERR_NONE) err = std::string("writing feature failed: ") + CPLGetLastErrorMsg();
  }
};

}  // namespace

std::string write_vectors(const World& w, const GeoRef& geo, const std::string& dir, std::vector<LayerFile>& files) {
  auto ll = [&](Vec2 p) { return std::pair<double, double>{geo.lon(w, p), geo.lat(w, p)}; };
  auto line = [&](const Polyline& pl) {
    auto g = std::make_unique<OGRLineString>();
    for (Vec2 p : pl) {
      const auto [x, y] = ll(p);
      g->addPoint(x, y);
    }
    return g;
  };
  auto ring = [&](const Ring& r) {
    auto g = std::make_unique<OGRLinearRing>();
    for (Vec2 p : r) {
      const auto [x, y] = ll(p);
      g->addPoint(x, y);
    }
    g->closeRings();
    return g;
  };
  auto polygon = [&](const Polygon& poly) {
    auto g = std::make_unique<OGRPolygon>();
    g->addRingDirectly(ring(poly.outer).release());
    for (const Ring& h : poly.holes) g->addRingDirectly(ring(h).release());
    return g;
  };
  auto write_lines = [&](const std::string& name, const std::vector<LineFeature>& feats) -> std::string {
    std::vector<const Tags*> tags;
    for (const auto& f : feats) tags.push_back(&f.tags);
    LayerWriter lw(dir + "/" + name + ".geojson", name, wkbLineString, field_names(tags));
    for (const auto& f : feats) lw.add(line(f.pts), f.tags);
    files.push_back({name + ".geojson", "LineString", static_cast<int>(feats.size())});
    return lw.err;
  };
  auto write_polys = [&](const std::string& name, const std::vector<PolyFeature>& feats) -> std::string {
    std::vector<const Tags*> tags;
    for (const auto& f : feats) tags.push_back(&f.tags);
    LayerWriter lw(dir + "/" + name + ".geojson", name, wkbPolygon, field_names(tags));
    for (const auto& f : feats) lw.add(polygon(f.poly), f.tags);
    files.push_back({name + ".geojson", "Polygon", static_cast<int>(feats.size())});
    return lw.err;
  };
  std::string err;
  if (err.empty()) err = write_lines("trails", w.trails);
  if (err.empty()) err = write_lines("roads", w.roads);
  if (err.empty()) err = write_lines("rivers", w.rivers);
  if (err.empty()) err = write_polys("water", w.water);
  if (err.empty()) err = write_polys("buildings", w.buildings);
  if (err.empty()) {
    std::vector<const Tags*> tags;
    for (const auto& t : w.trees) tags.push_back(&t.tags);
    LayerWriter lw(dir + "/trees.geojson", "trees", wkbPoint, field_names(tags));
    for (const auto& t : w.trees) {
      const auto [x, y] = ll(t.p);
      lw.add(std::make_unique<OGRPoint>(x, y), t.tags);
    }
    files.push_back({"trees.geojson", "Point", static_cast<int>(w.trees.size())});
    err = lw.err;
  }
  if (err.empty()) err = write_polys("restricted", w.restricted);
  return err;
}

std::string write_pairs(const World& w, const GeoRef& geo, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return "cannot write " + path;
  std::fprintf(f, "start_lon,start_lat,start_bearing,goal_lon,goal_lat,goal_bearing\n");
  for (const auto& [a, b] : w.pairs)
    std::fprintf(f, "%.7f,%.7f,%.1f,%.7f,%.7f,%.1f\n", geo.lon(w, a.p), geo.lat(w, a.p), a.bearing_deg, geo.lon(w, b.p),
                 geo.lat(w, b.p), b.bearing_deg);
  const bool ok = std::fclose(f) == 0;
  return ok ? "" : "cannot write " + path;
}

std::string write_manifest(const World& w, const GeoRef& geo, const std::string& path,
                           const std::vector<LayerFile>& files) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return "cannot write " + path;
  const MapSpec& s = w.spec;
  const double west = geo.lon0, north = geo.lat0;
  const double east = geo.lon0 + s.width * geo.dlon, south = geo.lat0 - s.height * geo.dlat;
  std::fprintf(f, "{\n");
  std::fprintf(f, "  \"generator\": \"offroad-mapgen\",\n");
  std::fprintf(f, "  \"preset\": \"%s\",\n", s.preset.c_str());
  std::fprintf(f, "  \"width\": %d,\n  \"height\": %d,\n", s.width, s.height);
  std::fprintf(f, "  \"pixel_size_m\": %.6g,\n", s.pixel_size);
  std::fprintf(f, "  \"seed\": %llu,\n", static_cast<unsigned long long>(s.seed));
  std::fprintf(f, "  \"crs\": \"EPSG:4326\",\n");
  std::fprintf(f, "  \"centre\": {\"lon\": %.7f, \"lat\": %.7f},\n", s.lon, s.lat);
  std::fprintf(f, "  \"bbox\": {\"west\": %.9f, \"south\": %.9f, \"east\": %.9f, \"north\": %.9f},\n", west, south, east,
               north);
  std::fprintf(f, "  \"extent_m\": {\"width\": %.3f, \"height\": %.3f},\n", w.width_m, w.height_m);
  std::fprintf(f, "  \"geotransform\": [%.12f, %.15g, 0, %.12f, 0, %.15g],\n", geo.lon0, geo.dlon, geo.lat0, -geo.dlat);
  std::fprintf(f, "  \"raster\": \"base.tif\",\n");
  std::fprintf(f, "  \"pairs\": \"pairs.csv\",\n");
  std::fprintf(f, "  \"pair_count\": %d,\n", static_cast<int>(w.pairs.size()));
  std::fprintf(f, "  \"layers\": [\n");
  for (size_t i = 0; i < files.size(); ++i)
    std::fprintf(f, "    {\"file\": \"%s\", \"geometry\": \"%s\", \"features\": %d}%s\n", files[i].file.c_str(),
                 files[i].geometry.c_str(), files[i].features, i + 1 < files.size() ? "," : "");
  std::fprintf(f, "  ]\n}\n");
  const bool ok = std::fclose(f) == 0;
  return ok ? "" : "cannot write " + path;
}

}  // namespace offroad::mapgen
