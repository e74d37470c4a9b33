#include "test_support.hpp"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>

#include <sys/wait.h>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "offroad/geo/gdal_env.hpp"

namespace offroad::test {

TempDir::TempDir(const std::string& name) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("offroad-test-" + name + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

void write_geotiff(const std::string& path, const RasterSpec& spec) {
    geo::ensure_gdal();
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    const int bands = spec.alpha_zero_columns ? 2 : 1;
    char** options = nullptr;
    if (spec.alpha_zero_columns) options = CSLSetNameValue(options, "ALPHA", "YES");
    std::unique_ptr<GDALDataset> ds(
        drv->Create(path.c_str(), spec.width, spec.height, bands, GDT_Byte, options));
    CSLDestroy(options);
    if (!ds) throw std::runtime_error("cannot create " + path);
    if (spec.geotransform) {
        auto gt = *spec.geotransform;
        ds->SetGeoTransform(gt.data());
    }
    if (spec.epsg) {
        OGRSpatialReference srs;
        srs.importFromEPSG(*spec.epsg);
        ds->SetSpatialRef(&srs);
    }
    std::vector<unsigned char> row(static_cast<std::size_t>(spec.width));
    for (int r = 0; r < spec.height; ++r) {
        for (int c = 0; c < spec.width; ++c)
            row[static_cast<std::size_t>(c)] = static_cast<unsigned char>((c * 7 + r * 3) % 251);
        if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, r, spec.width, 1, row.data(), spec.width, 1,
                                           GDT_Byte, 0, 0, nullptr) != CE_None)
            throw std::runtime_error("cannot write " + path);
        if (spec.alpha_zero_columns) {
            std::vector<unsigned char> alpha(row.size());
            for (int c = 0; c < spec.width; ++c)
                alpha[static_cast<std::size_t>(c)] = c < *spec.alpha_zero_columns ? 0 : 255;
            ds->GetRasterBand(2)->SetColorInterpretation(GCI_AlphaBand);
            if (ds->GetRasterBand(2)->RasterIO(GF_Write, 0, r, spec.width, 1, alpha.data(),
                                               spec.width, 1, GDT_Byte, 0, 0, nullptr) != CE_None)
                throw std::runtime_error("cannot write " + path);
        }
    }
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string feature_collection(const std::vector<std::pair<std::string, std::string>>& features,
                               int epsg) {
    std::ostringstream s;
    s << "{\"type\":\"FeatureCollection\",";
    if (epsg != 4326)
        s << "\"crs\":{\"type\":\"name\",\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::" << epsg
          << "\"}},";
    s << "\"features\":[";
    for (std::size_t i = 0; i < features.size(); ++i) {
        if (i > 0) s << ",";
        s << "{\"type\":\"Feature\",\"properties\":" << features[i].first
          << ",\"geometry\":" << features[i].second << "}";
    }
    s << "]}";
    return s.str();
}

std::string coords(const std::vector<std::array<double, 2>>& points) {
    std::ostringstream s;
    s.precision(12);
    s << "[";
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i > 0) s << ",";
        s << "[" << points[i][0] << "," << points[i][1] << "]";
    }
    s << "]";
    return s.str();
}

CommandResult run_command(const std::string& command, const std::string& err_file) {
    const std::string cmd = command + (err_file.empty() ? " 2>&1" : " 2>" + err_file);
    CommandResult res;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (pipe == nullptr) return res;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr)
        res.out += buf.data();
    const int status = ::pclose(pipe);
    res.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (!err_file.empty()) {
        std::ifstream e(err_file);
        res.err.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
    }
    return res;
}

std::string shared_data(const std::string& relative) {
    const std::filesystem::path p = std::filesystem::path(OFFROAD_SHARED_DATA_DIR) / relative;
    std::error_code ec;
    return std::filesystem::exists(p, ec) ? p.string() : std::string();
}

std::pair<double, double> end_headings_rad(const std::vector<geo::XY>& pts, double min_m) {
    const auto far = [&](const geo::XY& a, const geo::XY& b) {
        return std::hypot(b.x - a.x, b.y - a.y) >= min_m;
    };
    std::size_t a = 1;
    while (a + 1 < pts.size() && !far(pts[0], pts[a])) ++a;
    std::size_t b = pts.size() - 2;
    while (b > 0 && !far(pts[b], pts.back())) --b;
    return {std::atan2(pts[a].y - pts[0].y, pts[a].x - pts[0].x),
            std::atan2(pts.back().y - pts[b].y, pts.back().x - pts[b].x)};
}

std::string demo_map_args(const std::string& demo_dir) {
    const std::filesystem::path demo(demo_dir);
    // Appended piece by piece (GCC 12's -Wrestrict misreads "literal" + std::string here).
    std::string a = "--raster ";
    a += (demo / "base.tif").string();
    a += " --features";
    for (const char* f : {"trails", "roads", "rivers", "water", "buildings", "trees"}) {
        a += ' ';
        a += (demo / (std::string(f) + ".geojson")).string();
    }
    a += " --layer restricted=";
    a += (demo / "restricted.geojson").string();
    return a;
}

std::array<double, 2> utm34s_to_lonlat(const std::array<double, 2>& utm) {
    OGRSpatialReference from;
    OGRSpatialReference to;
    from.importFromEPSG(32734);
    to.importFromEPSG(4326);
    from.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    to.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const std::unique_ptr<OGRCoordinateTransformation> ct(
        OGRCreateCoordinateTransformation(&from, &to));
    double x = utm[0];
    double y = utm[1];
    if (!ct || !ct->Transform(1, &x, &y))
        throw std::runtime_error("utm34s_to_lonlat: the transformation failed");
    return {x, y};
}

}  // namespace offroad::test
