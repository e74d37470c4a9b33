// offroad-route-check: the test-only vector route checker as a command, for benchmarks:
//   offroad-route-check --dir D --pairs P.csv --clearance M --epsg N [--tolerance M]
//       --obstacles F[:BUFFER_M] ... [--waterways F ...] [--bridges F ...] [--max-curvature K]
// Checks every D/route_NNN.geojson against the original vector files; prints
// "N passed, M failed" and exits 1 when any failed.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/route_checker.hpp"

int main(int argc, char** argv) {
    std::string dir;
    std::string pairs;
    double clearance = 1.2;
    double tolerance = 0.5;
    double max_curvature = 0.0;
    int epsg = 32734;
    std::vector<offroad::test::ObstacleSource> sources;
    std::vector<std::string> bridges;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i];
        const std::string v = argv[i + 1];
        if (k == "--dir") dir = v;
        else if (k == "--pairs") pairs = v;
        else if (k == "--clearance") clearance = std::stod(v);
        else if (k == "--tolerance") tolerance = std::stod(v);
        else if (k == "--max-curvature") max_curvature = std::stod(v);
        else if (k == "--epsg") epsg = std::stoi(v);
        else if (k == "--bridges") bridges.push_back(v);
        else if (k == "--waterways") sources.push_back({v, 1.5, true});
        else if (k == "--obstacles") {
            const auto colon = v.rfind(':');
            if (colon != std::string::npos) sources.push_back({v.substr(0, colon), std::stod(v.substr(colon + 1)), false});
            else sources.push_back({v, 0.0, false});
        } else {
            std::cerr << "offroad-route-check: unknown option " << k << "\n";
            return 2;
        }
    }
    const offroad::test::VectorRouteChecker checker(sources, bridges, epsg);
    std::ifstream in(pairs);
    std::string line;
    std::getline(in, line);
    int index = 0;
    int passed = 0;
    int failed = 0;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string f[6];
        for (auto& x : f) std::getline(ss, x, ',');
        char name[48];
        std::snprintf(name, sizeof name, "route_%03d.geojson", index);
        const auto path = std::filesystem::path(dir) / name;
        if (std::filesystem::exists(path)) {
            const std::string problem = checker.check(path.string(), clearance, tolerance, std::stod(f[0]),
                                                      std::stod(f[1]), std::stod(f[3]), std::stod(f[4]), 1.0,
                                                      max_curvature);
            if (problem.empty()) {
                ++passed;
            } else {
                ++failed;
                std::cout << "pair " << index << ": " << problem << "\n";
            }
        }
        ++index;
    }
    std::cout << passed << " passed, " << failed << " failed\n";
    return failed == 0 ? 0 : 1;
}
