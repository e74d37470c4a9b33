// The synthetic world produced by offroad-mapgen: vector features in the local metric frame
// (x east, y south, metres from the top-left raster corner) plus rendering hints.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "geometry.hpp"

namespace offroad::mapgen {

using Tags = std::vector<std::pair<std::string, std::string>>;

enum class LineStyle { Track, Path, TrailBridge, Road, RoadBridge, River, Stream };

struct LineFeature {
  Polyline pts;
  Tags tags;
  LineStyle style = LineStyle::Track;
  double half_width = 1.0;  // drawn half width in metres
};

enum class PolyStyle { Lake, Building, Restricted };

struct PolyFeature {
  Polygon poly;
  Tags tags;
  PolyStyle style = PolyStyle::Lake;
  uint32_t colour = 0;   // buildings: roof colour 0xRRGGBB
  bool gable = false;    // buildings: rectangular roof with a ridge along ridge_dir
  Vec2 ridge_dir{1.0, 0.0};
  Vec2 centre;
  Box bbox;
};

struct TreeFeature {
  Vec2 p;
  double radius = 2.0;
  uint32_t colour = 0;
  Tags tags;
};

struct Pose {
  Vec2 p;
  double bearing_deg = 0.0;
};

struct MapSpec {
  std::string preset = "demo";
  int width = 1600;
  int height = 1200;
  double pixel_size = 0.5;
  uint64_t seed = 1;
  double lon = 20.5;
  double lat = -34.0;
};

struct World {
  MapSpec spec;
  double width_m = 0.0;
  double height_m = 0.0;
  std::vector<LineFeature> trails;
  std::vector<LineFeature> roads;
  std::vector<LineFeature> rivers;  // rivers and streams
  std::vector<PolyFeature> water;
  std::vector<PolyFeature> buildings;
  std::vector<TreeFeature> trees;
  std::vector<PolyFeature> restricted;
  std::vector<std::pair<Pose, Pose>> pairs;
  // statistics for the summary line
  int trail_nodes = 0;
  int trail_junctions = 0;
  int trail_dead_ends = 0;
  int bridges = 0;
};

using Logger = std::function<void(const std::string&)>;

// Generates all vector features (deterministic for a given spec).
World generate_world(const MapSpec& spec, const Logger& log);

}  // namespace offroad::mapgen
