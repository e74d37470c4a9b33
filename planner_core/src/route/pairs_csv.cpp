#include "offroad/route/pairs_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"

namespace offroad::route {

using common::InputError;

Endpoint parse_endpoint(const std::string& text, const char* what) {
    const auto bad = [&](const char* why) {
        return InputError(std::string("--") + what + " " + text + ": " + why);
    };
    std::vector<double> v;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty() && v.size() == 2) break;  // "lon,lat," = no bearing
        char* end = nullptr;
        const double d = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !std::isfinite(d))
            throw bad("expected LON,LAT[,BEARING] in degrees");
        v.push_back(d);
    }
    if (v.size() < 2 || v.size() > 3) throw bad("expected LON,LAT[,BEARING] in degrees");
    if (std::abs(v[0]) > 180.0 || std::abs(v[1]) > 90.0)
        throw bad("longitude or latitude out of range");
    Endpoint e{v[0], v[1], std::nullopt};
    if (v.size() == 3) e.bearing_deg = std::fmod(std::fmod(v[2], 360.0) + 360.0, 360.0);
    return e;
}

std::vector<PairRow> read_pairs(std::istream& in, const std::string& name) {
    std::string line;
    auto strip = [](std::string& s) {
        while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    };
    if (!std::getline(in, line)) throw InputError(name + ": pairs file is empty");
    strip(line);
    if (line != kPairsHeader)
        throw InputError(name + ": header must be " + std::string(kPairsHeader));
    std::vector<PairRow> rows;
    int number = 1;
    while (std::getline(in, line)) {
        ++number;
        strip(line);
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, ',')) f.push_back(item);
        if (line.back() == ',') f.emplace_back();
        if (f.size() != 6)
            throw InputError(name + ": line " + std::to_string(number) + ": expected 6 fields");
        try {
            rows.push_back(
                {parse_endpoint(f[0] + "," + f[1] + (f[2].empty() ? "" : "," + f[2]), "start"),
                 parse_endpoint(f[3] + "," + f[4] + (f[5].empty() ? "" : "," + f[5]), "goal")});
        } catch (const InputError& e) {
            throw InputError(name + ": line " + std::to_string(number) + ": " + e.what());
        }
    }
    return rows;
}

std::vector<PairRow> read_pairs_file(const std::string& path) {
    if (const auto problem = common::input_file_problem(path))
        throw InputError(path + ": pairs file " + *problem);
    std::ifstream in(path);
    if (!in) throw InputError(path + ": pairs file cannot be opened");
    return read_pairs(in, path);
}

}  // namespace offroad::route
