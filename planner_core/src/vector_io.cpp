#include "offroad/geo/vector_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"
#include "offroad/geo/gdal_env.hpp"

namespace offroad::geo {

using common::InputError;

namespace {

struct DatasetCloser {
    void operator()(GDALDataset* ds) const { GDALClose(ds); }
};

bool is_absent(const std::string& value) {
    return value.empty() || value == "None";
}

Ring ring_points(const OGRLinearRing& ring) {
    Ring out;
    out.reserve(static_cast<std::size_t>(ring.getNumPoints()));
    for (int i = 0; i < ring.getNumPoints(); ++i) out.push_back({ring.getX(i), ring.getY(i)});
    return out;
}

void collect(const OGRGeometry& g, VectorFeature& f) {
    switch (wkbFlatten(g.getGeometryType())) {
        case wkbPoint: {
            const auto& p = *g.toPoint();
            if (!p.IsEmpty()) f.points.push_back({p.getX(), p.getY()});
            break;
        }
        case wkbLineString: {
            const auto& ls = *g.toLineString();
            Line line;
            for (int i = 0; i < ls.getNumPoints(); ++i) line.push_back({ls.getX(i), ls.getY(i)});
            if (line.size() >= 2)
                f.lines.push_back(std::move(line));
            else if (line.size() == 1)
                f.points.push_back(line.front());
            break;
        }
        case wkbPolygon: {
            const auto& poly = *g.toPolygon();
            if (poly.IsEmpty() || poly.getExteriorRing() == nullptr) break;
            PolygonRings rings;
            rings.push_back(ring_points(*poly.getExteriorRing()));
            for (int i = 0; i < poly.getNumInteriorRings(); ++i)
                rings.push_back(ring_points(*poly.getInteriorRing(i)));
            if (rings.front().size() >= 3) f.polygons.push_back(std::move(rings));
            break;
        }
        case wkbMultiPoint:
        case wkbMultiLineString:
        case wkbMultiPolygon:
        case wkbGeometryCollection: {
            for (const auto* part : *g.toGeometryCollection())
                if (part != nullptr) collect(*part, f);
            break;
        }
        default: {
            // Curves and others: linearise and retry.
            std::unique_ptr<OGRGeometry> linear(g.getLinearGeometry());
            if (linear && wkbFlatten(linear->getGeometryType()) != wkbFlatten(g.getGeometryType()))
                collect(*linear, f);
            break;
        }
    }
}

}  // namespace

void parse_other_tags(const std::string& hstore, Tags& tags) {
    // Format: "key"=>"value","key2"=>"value2" with \" escapes.
    std::size_t i = 0;
    auto read_quoted = [&](std::string& out) {
        while (i < hstore.size() && hstore[i] != '"') ++i;
        if (i >= hstore.size()) return false;
        ++i;
        out.clear();
        while (i < hstore.size() && hstore[i] != '"') {
            if (hstore[i] == '\\' && i + 1 < hstore.size()) ++i;
            out.push_back(hstore[i++]);
        }
        if (i >= hstore.size()) return false;
        ++i;
        return true;
    };
    std::string key;
    std::string value;
    while (read_quoted(key)) {
        const auto arrow = hstore.find("=>", i);
        if (arrow == std::string::npos) break;
        i = arrow + 2;
        if (!read_quoted(value)) break;
        if (!is_absent(value) && tags.find(key) == tags.end()) tags[key] = value;
    }
}

namespace {

using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

/// Where a coordinate of a layer's CRS can be at all. Geographic: longitude within +-360 and
/// latitude within +-90.5 degrees, lat_is_x saying which data axis is the latitude. Projected:
/// |x|, |y| within bound (kMaxProjectedCoordinateM in the CRS's units).
struct CoordBounds {
    bool geographic = true;
    bool lat_is_x = false;
    double bound = 360.0;
};

CoordBounds coord_bounds(const OGRSpatialReference* srs) {
    if (srs == nullptr || srs->IsEmpty()) return {};  // read as WGS 84 lon/lat
    if (srs->IsGeographic()) {
        // The data's first axis is the CRS's axis mapping[0]; the CRS's first axis is the
        // latitude when EPSG says so (EPSG:4326), the longitude otherwise (OGC:CRS84).
        const std::vector<int>& mapping = srs->GetDataAxisToSRSAxisMapping();
        const bool first_is_lat = srs->EPSGTreatsAsLatLong() != 0;
        const int data_x_axis = mapping.empty() ? 1 : std::abs(mapping[0]);
        return {true, (data_x_axis == 1) == first_is_lat, 360.0};
    }
    const double metres_per_unit = srs->GetLinearUnits();
    return {false, false,
            kMaxProjectedCoordinateM / (metres_per_unit > 0.0 ? metres_per_unit : 1.0)};
}

/// Scans a geometry's vertices as read: their count and the first that is not a finite number
/// or lies where nothing on Earth can be (outside CoordBounds).
class VertexScan : public OGRDefaultConstGeometryVisitor {
  public:
    explicit VertexScan(CoordBounds bounds) : bounds_(bounds) {}
    using OGRDefaultConstGeometryVisitor::visit;
    void visit(const OGRPoint* p) override {
        ++count;
        if (bad) return;
        const double x = p->getX();
        const double y = p->getY();
        if (!std::isfinite(x) || !std::isfinite(y) || (p->Is3D() && !std::isfinite(p->getZ()))) {
            bad = "a coordinate that is not a finite number";
        } else if (bounds_.geographic ? std::abs(bounds_.lat_is_x ? y : x) > 360.0 ||
                                            std::abs(bounds_.lat_is_x ? x : y) > 90.5
                                      : std::max(std::abs(x), std::abs(y)) > bounds_.bound) {
            bad = bounds_.geographic ? "a coordinate that is no longitude/latitude"
                                     : "a coordinate more than 40 000 km from its CRS's origin";
        }
        if (bad) {
            char at[80];
            std::snprintf(at, sizeof at, " (%.6g, %.6g)", x, y);
            bad->append(at);
        }
    }
    std::size_t count = 0;
    std::optional<std::string> bad;  ///< what is wrong with the first bad vertex

  private:
    CoordBounds bounds_;
};

bool ends_with_ci(const std::string& s, std::string_view tail) {
    if (s.size() < tail.size()) return false;
    for (std::size_t i = 0; i < tail.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - tail.size() + i])) != tail[i])
            return false;
    return true;
}

/// Opens path as a read-only vector dataset; throws InputError when it is missing or unreadable.
/// A gzip-compressed file (.gz: krems.osm.gz, roads.geojson.gz) is read through GDAL's
/// /vsigzip/; bzip2 (.bz2) is no GDAL virtual file system and is refused with what to do.
DatasetPtr open_vector_dataset(const std::string& path) {
    // A directory may be a vector dataset (a folder of Shapefiles): GDAL decides.
    if (const auto problem = common::input_file_problem(path, true)) {
        if (*problem == "does not exist") throw InputError(path + ": vector file does not exist");
        throw InputError(path + ": " + *problem + ", not a vector file");
    }
    if (ends_with_ci(path, ".bz2"))
        throw InputError(path + ": bzip2-compressed files cannot be read; decompress it first "
                                "(bunzip2 -k) and give the file it makes");
    const std::string open_path = ends_with_ci(path, ".gz") ? "/vsigzip/" + path : path;
    take_gdal_error();
    DatasetPtr ds(GDALDataset::Open(open_path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds) {
        const std::string why = take_gdal_error();
        throw InputError(path + ": cannot be read as a vector file" +
                         (why.empty() ? "" : " (" + why + ")"));
    }
    return ds;
}

/// The grid extent grown by a margin, as a polygon to clip with and its envelope.
struct ClipArea {
    OGRPolygon box;
    OGREnvelope env;
};

/// Fills clip with the frame's grid extent grown by margin_m on every side.
void make_clip_area(const PlanningFrame& frame, double margin_m, ClipArea& clip) {
    const GridSpec& grid = frame.grid();
    const double x0 = grid.origin_x - margin_m;
    const double x1 = grid.origin_x + grid.width * grid.cell_size_m + margin_m;
    const double y1 = grid.origin_y + margin_m;
    const double y0 = grid.origin_y - grid.height * grid.cell_size_m - margin_m;
    OGRLinearRing ring;
    ring.addPoint(x0, y0);
    ring.addPoint(x1, y0);
    ring.addPoint(x1, y1);
    ring.addPoint(x0, y1);
    ring.addPoint(x0, y0);
    clip.box.addRing(&ring);
    clip.box.getEnvelope(&clip.env);
}

/// Reads the features of one layer of a vector file into planning coordinates.
struct LayerReader {
    const std::string& path;
    const PlanningFrame& frame;
    const ClipArea& clip;
    common::Diagnostics& diagnostics;
    VectorFileSummary& sum;
    CoordBounds bounds{};  ///< of the layer being read

    /// Transform from the layer's CRS (WGS 84 lon/lat, with a warning, when it has none).
    std::unique_ptr<CoordTransform> transform_of(OGRLayer& layer) const {
        const OGRSpatialReference* layer_srs = layer.GetSpatialRef();
        if (layer_srs == nullptr || layer_srs->IsEmpty()) {
            diagnostics.warn(path + ": layer '" + layer.GetName() +
                             "' has no CRS; assuming WGS 84 lon/lat");
            return frame.transform_from(wgs84_lonlat());
        }
        return frame.transform_from(*layer_srs);
    }

    /// Warns that a feature is skipped and counts it.
    void skip(long long fid, const std::string& why) const {
        ++sum.features_skipped;
        diagnostics.warn(path + ": feature " + std::to_string(fid) + " " + why + "; skipped");
    }

    /// Throws InputError (the whole file is refused) when the feature has more than
    /// kMaxFeatureVertices vertices, or a vertex that is NaN/Inf or nowhere on Earth.
    void check_vertices(long long fid, const OGRGeometry& geom) const {
        VertexScan scan(bounds);
        geom.accept(&scan);
        const std::string feature = path + ": feature " + std::to_string(fid);
        if (scan.count > kMaxFeatureVertices)
            throw InputError(feature + " has " + std::to_string(scan.count) +
                             " vertices, more than the limit of " +
                             std::to_string(kMaxFeatureVertices) +
                             " per feature (simplify it, e.g. ogr2ogr -simplify)");
        if (scan.bad) throw InputError(feature + " has " + *scan.bad);
    }

    /// The feature's geometry reprojected into the planning CRS, or null (skipped) when it has
    /// none or cannot be reprojected; check_vertices first.
    std::unique_ptr<OGRGeometry> planning_geometry(OGRFeature& feature,
                                                   const CoordTransform& ct) const {
        const OGRGeometry* geom = feature.GetGeometryRef();
        if (geom == nullptr || geom->IsEmpty()) {
            skip(feature.GetFID(), "has no readable geometry");
            return nullptr;
        }
        check_vertices(feature.GetFID(), *geom);
        std::unique_ptr<OGRGeometry> g(geom->clone());
        if (!ct.transform(*g)) {
            take_gdal_error();  // the reason is the skip's; it must not fail the next read
            skip(feature.GetFID(), "cannot be reprojected to the planning CRS");
            return nullptr;
        }
        return g;
    }

    /// The polygons of g (a polygon, a multipolygon, or the polygons of a collection, as
    /// MakeValid may return one with the lines a bow-tie's crossing leaves); null when none.
    static std::unique_ptr<OGRGeometry> polygonal_part(const OGRGeometry& g) {
        const auto type = wkbFlatten(g.getGeometryType());
        if (type == wkbPolygon || type == wkbMultiPolygon)
            return std::unique_ptr<OGRGeometry>(g.clone());
        if (type != wkbGeometryCollection) return nullptr;
        auto multi = std::make_unique<OGRMultiPolygon>();
        for (const OGRGeometry* part : *g.toGeometryCollection()) {
            const auto pt = wkbFlatten(part->getGeometryType());
            if (pt == wkbPolygon) multi->addGeometry(part);
            if (pt == wkbMultiPolygon)
                for (const OGRPolygon* poly : *part->toMultiPolygon()) multi->addGeometry(poly);
        }
        if (multi->IsEmpty()) return nullptr;
        return multi;
    }

    /// Records whether a polygonal g is valid (OGC) in vf — repairing it with OGR's MakeValid
    /// when that gives polygons — and clips g to the clip area when it crosses its edge; false
    /// when g lies wholly outside or nothing of it is left.
    bool clip_to_area(std::unique_ptr<OGRGeometry>& g, VectorFeature& vf) const {
        OGREnvelope env;
        g->getEnvelope(&env);
        if (!env.Intersects(clip.env)) return false;  // wholly outside the raster
        const bool polygonal =
            OGR_GT_IsSubClassOf(wkbFlatten(g->getGeometryType()), wkbCurvePolygon) ||
            wkbFlatten(g->getGeometryType()) == wkbMultiPolygon;
        if (polygonal) {
            vf.valid_ogc = g->IsValid() != 0;
            take_gdal_error();  // IsValid reports details as errors; they are not fatal here
            if (!vf.valid_ogc) {
                // Repaired by OGR's MakeValid (GEOS) when it gives a valid polygonal result;
                // else kept as it is and filled by the winding-number rule.
                std::unique_ptr<OGRGeometry> fixed(g->MakeValid());
                take_gdal_error();
                if (fixed && !fixed->IsEmpty() && fixed->IsValid()) {
                    std::unique_ptr<OGRGeometry> areas(polygonal_part(*fixed));
                    if (areas && !areas->IsEmpty()) {
                        g = std::move(areas);
                        vf.valid_ogc = true;
                        vf.repaired = true;
                    }
                }
                take_gdal_error();
            }
        }
        if (!clip.env.Contains(env)) {
            std::unique_ptr<OGRGeometry> clipped(vf.valid_ogc ? g->Intersection(&clip.box)
                                                              : nullptr);
            take_gdal_error();
            if (clipped) {
                if (clipped->IsEmpty()) return false;
                g = std::move(clipped);
            }
        }
        return true;
    }

    /// Copies the set, non-absent attribute values into tags, then the "other_tags" hstore.
    static void copy_tags(OGRFeature& feature, const OGRFeatureDefn& defn, int other_tags_index,
                          Tags& tags) {
        for (int i = 0; i < defn.GetFieldCount(); ++i) {
            if (i == other_tags_index || !feature.IsFieldSetAndNotNull(i)) continue;
            std::string value = feature.GetFieldAsString(i);
            if (!is_absent(value)) tags[defn.GetFieldDefn(i)->GetNameRef()] = value;
        }
        if (other_tags_index >= 0 && feature.IsFieldSetAndNotNull(other_tags_index))
            parse_other_tags(feature.GetFieldAsString(other_tags_index), tags);
    }

    /// Appends the layer's features that reach the clip area to out, tagged with source.
    void read(OGRLayer& layer, const std::string& source, std::vector<VectorFeature>& out) {
        const std::unique_ptr<CoordTransform> ct = transform_of(layer);
        bounds = coord_bounds(layer.GetSpatialRef());
        const OGRFeatureDefn* defn = layer.GetLayerDefn();
        const int other_tags_index = defn->GetFieldIndex("other_tags");
        layer.ResetReading();
        take_gdal_error();
        for (;;) {
            std::unique_ptr<OGRFeature> feature(layer.GetNextFeature());
            if (!feature) {
                const std::string why = take_gdal_error();
                if (!why.empty())
                    throw InputError(path + ": error while reading features (" + why + ")");
                break;
            }
            ++sum.features_read;
            std::unique_ptr<OGRGeometry> g = planning_geometry(*feature, *ct);
            if (!g) continue;
            VectorFeature vf;
            vf.source = source;
            vf.fid = feature->GetFID();
            if (!clip_to_area(g, vf)) continue;
            collect(*g, vf);
            if (vf.points.empty() && vf.lines.empty() && vf.polygons.empty()) {
                skip(vf.fid, "has degenerate geometry (too few points)");
                continue;
            }
            if (vf.repaired)
                diagnostics.warn(path + ": feature " + std::to_string(vf.fid) +
                                 " has an invalid polygon (self-intersecting?); repaired with "
                                 "OGR's MakeValid");
            else if (!vf.valid_ogc)
                diagnostics.warn(path + ": feature " + std::to_string(vf.fid) +
                                 " has an invalid polygon (self-intersecting?); filled by the "
                                 "winding-number rule");
            copy_tags(*feature, *defn, other_tags_index, vf.tags);
            ++sum.features_inside;
            out.push_back(std::move(vf));
        }
    }
};

}  // namespace

std::vector<VectorFeature> read_vector_file(const std::string& path, const PlanningFrame& frame,
                                            double clip_margin_m, common::Diagnostics& diagnostics,
                                            VectorFileSummary* summary) {
    ensure_gdal();
    const DatasetPtr ds = open_vector_dataset(path);
    VectorFileSummary local;
    VectorFileSummary& sum = summary != nullptr ? *summary : local;
    sum = VectorFileSummary{};
    sum.path = path;
    sum.layers = ds->GetLayerCount();
    if (sum.layers == 0) throw InputError(path + ": contains no vector layer");

    ClipArea clip;
    make_clip_area(frame, clip_margin_m, clip);
    LayerReader reader{path, frame, clip, diagnostics, sum};
    const std::string file_name = std::filesystem::path(path).filename().string();
    std::vector<VectorFeature> out;
    for (OGRLayer* layer : ds->GetLayers()) {
        const std::string source = sum.layers > 1 ? file_name + ":" + layer->GetName() : file_name;
        reader.read(*layer, source, out);
    }
    return out;
}

}  // namespace offroad::geo
