// Profile JSON reading and writing (schema: docs/PROFILE.md).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"
#include "offroad/terrain/profile.hpp"

namespace offroad::terrain {

namespace {

using common::InputError;
using map::CellClass;
using Json = nlohmann::json;

/// The speed keys in the order to_json writes them ("free" is read as a synonym of "open").
constexpr CellClass kSpeedClasses[] = {
    CellClass::free,  CellClass::forest, CellClass::scrub, CellClass::grass, CellClass::wetland,
    CellClass::loose, CellClass::rock,   CellClass::built, CellClass::trail, CellClass::road,
};
constexpr const char* kSpeedKeyList =
    "open (or free), forest, scrub, grass, wetland, loose, rock, built, trail, road";

/// What the errors name: the source (file) and the key path ("grade.min_factor").
struct Where {
    std::string_view what;
    std::string key;

    Where at(std::string_view sub) const {
        return {what, key.empty() ? std::string(sub) : key + "." + std::string(sub)};
    }
    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(std::string(what) + ": " + (key.empty() ? "" : key + ": ") + problem);
    }
};

std::string num_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string speed_key(CellClass c) {
    return c == CellClass::free ? "open" : std::string(map::to_string(c));
}

double number_in(const Json& j, const Where& where, double lo, double hi) {
    if (!j.is_number())
        where.fail(std::string("must be a number, not ") +
                   (j.is_string() ? "a string" : j.type_name()));
    const double v = j.get<double>();
    if (!(v >= lo && v <= hi))
        where.fail(num_text(v) + " is out of range " + num_text(lo) + ".." + num_text(hi));
    return v;
}

std::string string_of(const Json& j, const Where& where) {
    if (!j.is_string()) where.fail(std::string("must be a string, not ") + j.type_name());
    return j.get<std::string>();
}

void require_object(const Json& j, const Where& where) {
    if (!j.is_object()) where.fail(std::string("must be a JSON object, not ") + j.type_name());
}

/// Throws for a key of `j` that is not in `allowed`, naming the allowed keys.
void check_keys(const Json& j, const Where& where, const std::vector<std::string_view>& allowed) {
    for (const auto& [key, value] : j.items()) {
        bool known = false;
        for (const std::string_view a : allowed) known = known || a == key;
        if (known) continue;
        std::string list;
        for (const std::string_view a : allowed)
            list += (list.empty() ? "" : ", ") + std::string(a);
        where.at(key).fail("unknown key (allowed: " + list + ")");
    }
}

/// The class a speed_kmh key names; throws for blocked and unknown classes.
CellClass speed_class(const std::string& key, const Where& where) {
    if (key == "open") return CellClass::free;
    const auto c = map::cell_class_from_string(key);
    if (c == CellClass::ford)
        where.fail("not allowed: the speed through a ford is the profile's ford_kmh (allowed: " +
                   std::string(kSpeedKeyList) + ")");
    if (c && map::is_traversable(*c)) return *c;
    if (c)
        where.fail("not allowed: " + key +
                   " cells are always impassable (allowed: " + kSpeedKeyList + ")");
    where.fail(std::string("unknown class (allowed: ") + kSpeedKeyList + ")");
}

void read_speeds(const Json& j, const Where& where, VehicleProfile& p) {
    require_object(j, where);
    if (j.contains("open") && j.contains("free"))
        where.at("free").fail("the same class as open (open ground): give only one of them");
    for (const auto& [key, value] : j.items()) {
        const Where at = where.at(key);
        const CellClass c = speed_class(key, at);
        p.speed_kmh[static_cast<std::size_t>(c)] = number_in(value, at, 0.0, 200.0);
    }
}

void read_grade(const Json& j, const Where& where, GradeSpeed& g) {
    require_object(j, where);
    check_keys(j, where, {"critical_grade_pct", "downhill_weight", "min_factor"});
    if (j.contains("critical_grade_pct")) {
        const Where at = where.at("critical_grade_pct");
        const double v = number_in(j.at("critical_grade_pct"), at, 0.0, 200.0);
        if (v != 0.0 && v < 1.0)
            at.fail(num_text(v) + " is out of range: 0 (from max_slope_deg) or 1..200");
        g.critical_grade_pct = v;
    }
    if (j.contains("downhill_weight"))
        g.downhill_weight =
            number_in(j.at("downhill_weight"), where.at("downhill_weight"), 0.0, 1.0);
    if (j.contains("min_factor"))
        g.min_factor = number_in(j.at("min_factor"), where.at("min_factor"), 0.05, 1.0);
}

/// A list of non-empty strings, each once (closed_highways, access_values).
std::vector<std::string> string_list(const Json& j, const Where& where) {
    if (!j.is_array()) where.fail(std::string("must be a list of strings, not ") + j.type_name());
    std::vector<std::string> out;
    for (const auto& v : j) {
        if (!v.is_string())
            where.fail(std::string("must be a list of strings, not of ") + v.type_name());
        const auto s = v.get<std::string>();
        if (s.empty()) where.fail("an empty string is not a tag value");
        if (std::find(out.begin(), out.end(), s) != out.end())
            where.fail("\"" + s + "\" is given twice");
        out.push_back(s);
    }
    return out;
}

/// Parses JSON text; a key given twice in one object is an error (nlohmann would keep the last).
Json parse_json(std::string_view text, std::string_view what) {
    struct Frame {
        std::set<std::string> keys;
        std::string path;
        std::string last_key;
    };
    std::vector<Frame> frames;
    const auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
        if (event == Json::parse_event_t::object_start) {
            std::string path;
            if (!frames.empty())
                path = frames.back().path.empty()
                           ? frames.back().last_key
                           : frames.back().path + "." + frames.back().last_key;
            frames.push_back({{}, path, {}});
        } else if (event == Json::parse_event_t::object_end && !frames.empty()) {
            frames.pop_back();
        } else if (event == Json::parse_event_t::key && !frames.empty()) {
            Frame& f = frames.back();
            f.last_key = parsed.get<std::string>();
            if (!f.keys.insert(f.last_key).second)
                Where{what, f.path}.at(f.last_key).fail("given twice");
        }
        return true;
    };
    try {
        return Json::parse(text.begin(), text.end(), callback);
    } catch (const Json::exception& e) {
        std::string why = e.what();  // "[json.exception.parse_error.101] parse error at line ..."
        if (const auto close = why.find("] "); close != std::string::npos) why.erase(0, close + 2);
        throw InputError(std::string(what) + ": not valid JSON (" + why + ")");
    }
}

}  // namespace

VehicleProfile parse_profile(std::string_view json_text, std::string_view what) {
    const Json j = parse_json(json_text, what);
    const Where top{what, ""};
    require_object(j, Where{what, "profile"});
    check_keys(j, top,
               {"name", "base", "speed_kmh", "max_slope_deg", "grade", "ford_kmh",
                "closed_highways", "access_values", "limited_access_roads"});

    std::string base = "car4x4";
    if (j.contains("base")) base = string_of(j.at("base"), top.at("base"));
    VehicleProfile p;
    try {
        p = preset(base);
    } catch (const InputError&) {
        top.at("base").fail("unknown preset \"" + base + "\" (car4x4, tracked, atv)");
    }
    if (j.contains("name")) {
        p.name = string_of(j.at("name"), top.at("name"));
        if (p.name.empty()) top.at("name").fail("must not be empty");
    }
    if (j.contains("speed_kmh")) read_speeds(j.at("speed_kmh"), top.at("speed_kmh"), p);
    if (j.contains("max_slope_deg"))
        p.max_slope_deg = number_in(j.at("max_slope_deg"), top.at("max_slope_deg"), 1.0, 60.0);
    if (j.contains("grade")) read_grade(j.at("grade"), top.at("grade"), p.grade);
    if (j.contains("ford_kmh"))
        p.access.ford_kmh = number_in(j.at("ford_kmh"), top.at("ford_kmh"), 0.0, 50.0);
    if (j.contains("closed_highways"))
        p.access.closed_highways = string_list(j.at("closed_highways"), top.at("closed_highways"));
    if (j.contains("access_values"))
        p.access.access_values = string_list(j.at("access_values"), top.at("access_values"));
    if (j.contains("limited_access_roads")) {
        const Json& v = j.at("limited_access_roads");
        if (!v.is_boolean())
            top.at("limited_access_roads")
                .fail("must be true or false, not " + std::string(v.type_name()));
        p.access.limited_access_roads = v.get<bool>();
    }
    bool any = false;  // a ford alone goes nowhere: some ground or way class needs a speed
    for (const CellClass c : kSpeedClasses) any = any || p.speed_kmh_of(c) > 0.0;
    if (!any) top.at("speed_kmh").fail("every class is impassable (0 km/h)");
    return p;
}

VehicleProfile load_profile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError(path + ": no such file");
    if (fs::is_directory(status)) throw InputError(path + ": is a directory, not a profile file");
    if (const auto problem = common::input_file_problem(path))
        throw InputError(path + ": " + *problem + ", not a profile file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot be read (" + std::strerror(errno) + ")");
    return parse_profile(text.str(), path);
}

std::string to_json(const VehicleProfile& profile) {
    nlohmann::ordered_json j;
    j["name"] = profile.name;
    nlohmann::ordered_json speeds = nlohmann::ordered_json::object();
    for (const CellClass c : kSpeedClasses) speeds[speed_key(c)] = profile.speed_kmh_of(c);
    j["speed_kmh"] = speeds;
    j["max_slope_deg"] = profile.max_slope_deg;
    j["grade"] = {{"critical_grade_pct", profile.grade.critical_grade_pct},
                  {"downhill_weight", profile.grade.downhill_weight},
                  {"min_factor", profile.grade.min_factor}};
    j["ford_kmh"] = profile.access.ford_kmh;
    j["closed_highways"] = profile.access.closed_highways;
    j["access_values"] = profile.access.access_values;
    j["limited_access_roads"] = profile.access.limited_access_roads;
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace offroad::terrain
