// offroad-mapgen: deterministic, seeded synthetic map generator for benchmarks and demos.
#include <gdal_priv.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "output.hpp"
#include "world.hpp"

namespace {

using namespace offroad::mapgen;

const char* kUsage =
    "usage: offroad-mapgen --out DIR [--preset demo|map1|map2] [--width PX --height PX]\n"
    "                      [--pixel-size M] [--seed N] [--lon DEG --lat DEG] [--quiet]\n"
    "\n"
    "Generates a deterministic synthetic off-road map into DIR: base.tif (RGB GeoTIFF,\n"
    "EPSG:4326), trails/roads/rivers/water/buildings/trees/restricted .geojson, pairs.csv\n"
    "(100 benchmark start/goal poses) and map.json.\n"
    "\n"
    "  --out DIR         output directory (created if absent)\n"
    "  --preset NAME     demo: 1600x1200 px at 0.5 m (default); map1: 5000x16000 px and\n"
    "                    map2: 6000x4000 px, both at 0.2 m\n"
    "  --width PX        raster width, overrides the preset\n"
    "  --height PX       raster height, overrides the preset\n"
    "  --pixel-size M    ground size of a pixel in metres, overrides the preset\n"
    "  --seed N          random seed (default 1); same arguments give identical output\n"
    "  --lon DEG         longitude of the map centre (default 20.5)\n"
    "  --lat DEG         latitude of the map centre (default -34.0)\n"
    "  --quiet           no progress messages on stderr\n"
    "  --help            show this help\n";

struct UsageError {
  std::string msg;
};

double parse_double(const std::string& opt, const std::string& v) {
  size_t pos = 0;
  double d = 0;
  try {
    d = std::stod(v, &pos);
  } catch (...) {
    pos = std::string::npos;
  }
  if (pos != v.size() || !std::isfinite(d)) throw UsageError{"invalid value for " + opt + ": '" + v + "'"};
  return d;
}

long long parse_int(const std::string& opt, const std::string& v) {
  size_t pos = 0;
  long long d = 0;
  try {
    d = std::stoll(v, &pos);
  } catch (...) {
    pos = std::string::npos;
  }
  if (pos != v.size()) throw UsageError{"invalid integer for " + opt + ": '" + v + "'"};
  return d;
}

uint64_t parse_seed(const std::string& v) {
  size_t pos = 0;
  unsigned long long d = 0;
  try {
    if (!v.empty() && v[0] == '-') throw 0;
    d = std::stoull(v, &pos);
  } catch (...) {
    pos = std::string::npos;
  }
  if (pos != v.size()) throw UsageError{"invalid value for --seed: '" + v + "'"};
  return d;
}

struct Args {
  MapSpec spec;
  std::string out;
  bool quiet = false;
  bool help = false;
};

Args parse(int argc, char** argv) {
  Args a;
  std::string preset = "demo";
  long long width = -1, height = -1;
  double pixel = -1.0;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i) {
    std::string opt = args[i], val;
    bool has_val = false;
    if (const size_t eq = opt.find('='); opt.rfind("--", 0) == 0 && eq != std::string::npos) {
      val = opt.substr(eq + 1);
      opt = opt.substr(0, eq);
      has_val = true;
    }
    auto value = [&]() -> std::string {
      if (has_val) return val;
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) throw UsageError{"missing value for " + opt};
      return args[++i];
    };
    if (opt == "--help" || opt == "-h") {
      a.help = true;
    } else if (opt == "--quiet" || opt == "-q") {
      a.quiet = true;
    } else if (opt == "--out") {
      a.out = value();
      if (a.out.empty()) throw UsageError{"empty --out"};
    } else if (opt == "--preset") {
      preset = value();
      if (preset != "demo" && preset != "map1" && preset != "map2")
        throw UsageError{"unknown preset '" + preset + "' (expected demo, map1 or map2)"};
    } else if (opt == "--width") {
      width = parse_int(opt, value());
    } else if (opt == "--height") {
      height = parse_int(opt, value());
    } else if (opt == "--pixel-size") {
      pixel = parse_double(opt, value());
      if (!(pixel >= 0.01 && pixel <= 100.0)) throw UsageError{"--pixel-size must be in [0.01, 100] metres"};
    } else if (opt == "--seed") {
      a.spec.seed = parse_seed(value());
    } else if (opt == "--lon") {
      a.spec.lon = parse_double(opt, value());
      if (a.spec.lon < -180.0 || a.spec.lon > 180.0) throw UsageError{"--lon must be in [-180, 180]"};
    } else if (opt == "--lat") {
      a.spec.lat = parse_double(opt, value());
      if (a.spec.lat < -80.0 || a.spec.lat > 80.0) throw UsageError{"--lat must be in [-80, 80]"};
    } else {
      throw UsageError{"unknown argument '" + args[i] + "' (see --help)"};
    }
  }
  if (a.help) return a;
  if (a.out.empty()) throw UsageError{"--out DIR is required (see --help)"};
  a.spec.preset = preset;
  if (preset == "map1") {
    a.spec.width = 5000;
    a.spec.height = 16000;
    a.spec.pixel_size = 0.2;
  } else if (preset == "map2") {
    a.spec.width = 6000;
    a.spec.height = 4000;
    a.spec.pixel_size = 0.2;
  } else {
    a.spec.width = 1600;
    a.spec.height = 1200;
    a.spec.pixel_size = 0.5;
  }
  if (width >= 0) {
    if (width < 64 || width > 200000) throw UsageError{"--width must be in [64, 200000]"};
    a.spec.width = static_cast<int>(width);
  }
  if (height >= 0) {
    if (height < 64 || height > 200000) throw UsageError{"--height must be in [64, 200000]"};
    a.spec.height = static_cast<int>(height);
  }
  if (pixel > 0.0) a.spec.pixel_size = pixel;
  if (a.spec.width * a.spec.pixel_size < 50.0 || a.spec.height * a.spec.pixel_size < 50.0)
    throw UsageError{"the map must be at least 50 m on each side"};
  if (a.spec.width * a.spec.pixel_size > 50000.0 || a.spec.height * a.spec.pixel_size > 50000.0)
    throw UsageError{"the map must be at most 50 km on each side"};
  return a;
}

int fail(const std::string& msg) {
  std::fprintf(stderr, "offroad-mapgen: error: %s\n", msg.c_str());
  return 2;
}

void quiet_gdal_handler(CPLErr cls, CPLErrorNum, const char* msg) {
  if (cls == CE_Failure || cls == CE_Fatal) std::fprintf(stderr, "offroad-mapgen: GDAL: %s\n", msg);
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    args = parse(argc, argv);
  } catch (const UsageError& e) {
    return fail(e.msg);
  }
  if (args.help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Logger log = [&](const std::string& m) {
    if (!args.quiet) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "offroad-mapgen: [%6.2f s] %s\n", t, m.c_str());
    }
  };

  namespace fs = std::filesystem;
  const fs::path out(args.out);
  {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) return fail("cannot create output directory '" + args.out + "'");
    const fs::path probe = out / ".offroad-mapgen-write-test";
    {
      std::ofstream f(probe);
      if (!f || !(f << "x") || (f.close(), !f)) return fail("output directory '" + args.out + "' is not writable");
    }
    fs::remove(probe, ec);
  }

  CPLSetErrorHandler(quiet_gdal_handler);
  GDALAllRegister();
  GDALSetCacheMax64(static_cast<GIntBig>(64) << 20);

  const MapSpec& s = args.spec;
  log("generating " + s.preset + " map: " + std::to_string(s.width) + "x" + std::to_string(s.height) + " px at " +
      std::to_string(s.pixel_size).substr(0, 5) + " m, seed " + std::to_string(s.seed));
  World world;
  try {
    world = generate_world(s, log);
  } catch (const std::exception& e) {
    return fail(std::string("generation failed: ") + e.what());
  }
  const GeoRef geo = make_georef(s);

  std::vector<LayerFile> files;
  if (std::string err = write_vectors(world, geo, out.string(), files); !err.empty()) return fail(err);
  if (std::string err = write_pairs(world, geo, (out / "pairs.csv").string()); !err.empty()) return fail(err);
  if (std::string err = write_manifest(world, geo, (out / "map.json").string(), files); !err.empty()) return fail(err);
  log("vector layers written");

  RasterOptions ropt;
  ropt.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  ropt.overviews = static_cast<long long>(s.width) * s.height > 1600LL * 1200LL;
  if (std::string err = write_geotiff(world, geo, (out / "base.tif").string(), ropt, log); !err.empty())
    return fail(err);

  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "offroad-mapgen: wrote %s (preset %s, %dx%d px, %.3g m/px, seed %llu): %zu trail ways, %zu roads, %zu "
      "rivers/streams, %zu lakes, %zu buildings, %zu trees, %zu restricted areas, %zu pairs in %.2f s\n",
      out.string().c_str(), s.preset.c_str(), s.width, s.height, s.pixel_size, static_cast<unsigned long long>(s.seed),
      world.trails.size(), world.roads.size(), world.rivers.size(), world.water.size(), world.buildings.size(),
      world.trees.size(), world.restricted.size(), world.pairs.size(), secs);
  return 0;
}
