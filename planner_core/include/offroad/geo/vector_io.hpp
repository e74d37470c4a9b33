#pragma once
// Reading vector feature files with OGR (GeoJSON, GeoPackage, Shapefile, KML, GPX, ...),
// reprojected into the planning CRS and clipped to the grid's extent.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "offroad/common/diagnostics.hpp"
#include "offroad/geo/frame.hpp"

namespace offroad::geo {

using Tags = std::map<std::string, std::string>;
using Line = std::vector<XY>;            ///< polyline, planning CRS metres
using Ring = std::vector<XY>;            ///< closed ring (first == last not required)
using PolygonRings = std::vector<Ring>;  ///< outer ring first, then holes

/// Most vertices one feature may have; a file with a larger one is refused (InputError). OSM's
/// largest ways have 2000 nodes and a national park's outline some 10^4 vertices; a million-vertex
/// polygon costs seconds and hundreds of MB per pass of the rasteriser.
inline constexpr std::size_t kMaxFeatureVertices = 250000;
/// A projected coordinate farther than this from its CRS's origin is nowhere on Earth (the
/// equator is 40 075 km long): such a file is refused.
inline constexpr double kMaxProjectedCoordinateM = 4.0e7;

/// One vector feature in planning coordinates with its attributes as OSM-style string tags.
struct VectorFeature {
    std::string source;  ///< "file.geojson" or "file.gpkg:layer"
    long long fid = -1;  ///< feature id in its layer (for messages)
    Tags tags;           ///< non-empty attribute values ("", "None" and nulls dropped)
    std::vector<XY> points;
    std::vector<Line> lines;
    std::vector<PolygonRings> polygons;
    bool valid_ogc = true;  ///< false when OGR reports the geometry invalid (e.g. self-crossing)
    bool repaired = false;  ///< invalid as read, repaired by OGR's MakeValid (now valid)
};

/// Per-file reading summary.
struct VectorFileSummary {
    std::string path;
    int layers = 0;
    int features_read = 0;     ///< features in the file
    int features_inside = 0;   ///< features that reach the grid extent (after clipping)
    int features_skipped = 0;  ///< features without usable geometry
};

/// Reads every layer of a vector file. Features are reprojected from their layer CRS (WGS 84 when
/// the layer has none, with a warning) into the frame's CRS and clipped to the grid extent grown by
/// clip_margin_m (so buffered lines just outside still count). A file ending in .gz (krems.osm.gz,
/// layer.geojson.gz) is read decompressed through GDAL's /vsigzip/. Throws common::InputError
/// when the file is missing, unreadable, bzip2-compressed (.bz2: no GDAL virtual file system; the
/// message says to decompress it) or not a regular file, or when a feature has more than
/// kMaxFeatureVertices vertices or a coordinate that is NaN/Inf or nowhere on Earth (a geographic
/// CRS: beyond +-360 / +-90.5 degrees; a projected one: kMaxProjectedCoordinateM); other unusable
/// single features (no geometry, not reprojectable, degenerate) become warnings.
std::vector<VectorFeature> read_vector_file(const std::string& path, const PlanningFrame& frame,
                                            double clip_margin_m, common::Diagnostics& diagnostics,
                                            VectorFileSummary* summary = nullptr);

/// Parses GDAL OSM driver "other_tags" ("k"=>"v","k2"=>"v2") into tags.
void parse_other_tags(const std::string& hstore, Tags& tags);

}  // namespace offroad::geo
