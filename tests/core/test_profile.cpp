// Vehicle profiles: presets, the grade function, JSON parsing (every bad-input error names the
// file and the key), to_json round trips.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "offroad/common/error.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/terrain/profile.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::InputError;
using offroad::map::CellClass;
using offroad::terrain::GradeSpeed;
using offroad::terrain::VehicleProfile;
namespace terrain = offroad::terrain;

constexpr CellClass kBlocked[] = {CellClass::obstacle,   CellClass::water,   CellClass::tree,
                                  CellClass::restricted, CellClass::outside, CellClass::steep,
                                  CellClass::barrier};

/// The InputError message of parse_profile(text, "p.json"); "" when it does not throw.
std::string parse_error(const std::string& text) {
    try {
        terrain::parse_profile(text, "p.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// Expects parse_profile(text) to fail with a one-line message starting "p.json: PREFIX" and
/// containing every one of `parts`.
void expect_error(const std::string& text, const std::string& prefix,
                  const std::vector<std::string>& parts = {}) {
    const std::string what = parse_error(text);
    ASSERT_FALSE(what.empty()) << "no error for " << text;
    EXPECT_EQ(what.rfind("p.json: " + prefix, 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    for (const std::string& part : parts) EXPECT_NE(what.find(part), std::string::npos) << what;
}

TEST(Profile, PresetsAreSensible) {
    const auto names = terrain::preset_names();
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names[0], "car4x4");
    EXPECT_EQ(terrain::default_profile(), terrain::preset("car4x4"));
    for (const std::string_view name : names) {
        const VehicleProfile p = terrain::preset(name);
        EXPECT_EQ(p.name, name);
        for (const CellClass c : kBlocked) EXPECT_EQ(p.speed_kmh_of(c), 0.0) << name;
        for (int i = 0; i < offroad::map::kCellClassCount; ++i) {
            const auto c = static_cast<CellClass>(i);
            if (!offroad::map::is_traversable(c)) continue;
            EXPECT_GT(p.speed_kmh_of(c), 0.0) << name << " " << offroad::map::to_string(c);
            EXPECT_LE(p.speed_kmh_of(c), p.speed_kmh_of(CellClass::road)) << name;
        }
        // Trails beat open ground, open ground beats forest and wetland.
        EXPECT_GT(p.speed_kmh_of(CellClass::trail), p.speed_kmh_of(CellClass::free)) << name;
        EXPECT_GT(p.speed_kmh_of(CellClass::free), p.speed_kmh_of(CellClass::forest)) << name;
        EXPECT_GT(p.speed_kmh_of(CellClass::free), p.speed_kmh_of(CellClass::wetland)) << name;
        EXPECT_EQ(p.max_speed_kmh(), p.speed_kmh_of(CellClass::road)) << name;
    }
    const VehicleProfile car = terrain::preset("car4x4");
    const VehicleProfile tracked = terrain::preset("tracked");
    const VehicleProfile atv = terrain::preset("atv");
    EXPECT_EQ(car.max_slope_deg, 20.0);
    EXPECT_GT(tracked.max_slope_deg, car.max_slope_deg);
    EXPECT_GT(tracked.speed_kmh_of(CellClass::wetland), car.speed_kmh_of(CellClass::wetland));
    EXPECT_LT(tracked.speed_kmh_of(CellClass::road), car.speed_kmh_of(CellClass::road));
    EXPECT_GT(atv.speed_kmh_of(CellClass::free), car.speed_kmh_of(CellClass::free));
}

TEST(Profile, UnknownPresetListsTheNames) {
    try {
        terrain::preset("tank");
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("tank"), std::string::npos) << what;
        EXPECT_NE(what.find("car4x4, tracked, atv"), std::string::npos) << what;
    }
}

TEST(Profile, GradeFunction) {
    VehicleProfile p = terrain::preset("car4x4");  // g_c = tan 20 deg, weight 0.5, floor 0.2
    const double gc = std::tan(20.0 * std::numbers::pi / 180.0);
    EXPECT_NEAR(p.critical_grade(), gc, 1e-12);
    EXPECT_DOUBLE_EQ(p.grade_factor(0.0), 1.0);
    const double r = 0.1 / gc;
    EXPECT_NEAR(p.grade_factor(0.1), 1.0 - r * r, 1e-12);
    EXPECT_NEAR(p.grade_factor(-0.1), 1.0 - 0.5 * r * r, 1e-12);
    for (const double g : {0.05, 0.1, 0.2, 0.3}) {
        EXPECT_LT(p.grade_factor(g), p.grade_factor(-g)) << g;  // uphill slower
        EXPECT_LT(p.grade_factor(g), 1.0) << g;
    }
    EXPECT_LT(p.grade_factor(0.2), p.grade_factor(0.1));  // steeper is slower
    EXPECT_DOUBLE_EQ(p.grade_factor(gc), 0.2);            // the floor
    EXPECT_DOUBLE_EQ(p.grade_factor(5.0), 0.2);
    EXPECT_NEAR(p.grade_factor(-gc), 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(p.grade_factor(std::nan("")), 1.0);

    p.grade.critical_grade_pct = 50.0;  // explicit g_c
    EXPECT_DOUBLE_EQ(p.critical_grade(), 0.5);
    EXPECT_NEAR(p.grade_factor(0.25), 0.75, 1e-12);
    p.grade.downhill_weight = 0.0;  // descents do not slow
    EXPECT_DOUBLE_EQ(p.grade_factor(-0.4), 1.0);
    p.grade.min_factor = 1.0;  // grade never slows
    EXPECT_DOUBLE_EQ(p.grade_factor(0.4), 1.0);
}

TEST(Profile, EmptyObjectIsTheDefault) {
    EXPECT_EQ(terrain::parse_profile("{}", "p.json"), terrain::default_profile());
    EXPECT_EQ(terrain::parse_profile(R"({"base": "atv"})", "p.json"), terrain::preset("atv"));
}

TEST(Profile, KeysModifyTheBase) {
    const VehicleProfile p = terrain::parse_profile(R"({
        "name": "my tracked",
        "base": "tracked",
        "speed_kmh": {"free": 11.5, "wetland": 0, "road": 60},
        "max_slope_deg": 35,
        "grade": {"critical_grade_pct": 80, "downhill_weight": 0.25, "min_factor": 0.1}
    })",
                                                    "p.json");
    VehicleProfile expected = terrain::preset("tracked");
    expected.name = "my tracked";
    expected.speed_kmh[static_cast<std::size_t>(CellClass::free)] = 11.5;
    expected.speed_kmh[static_cast<std::size_t>(CellClass::wetland)] = 0.0;
    expected.speed_kmh[static_cast<std::size_t>(CellClass::road)] = 60.0;
    expected.max_slope_deg = 35.0;
    expected.grade = GradeSpeed{80.0, 0.25, 0.1};
    EXPECT_EQ(p, expected);
    EXPECT_FALSE(p == terrain::preset("tracked"));
    // "open" is the same key as "free".
    EXPECT_EQ(terrain::parse_profile(R"({"speed_kmh": {"open": 7}})", "p.json")
                  .speed_kmh_of(CellClass::free),
              7.0);
}

TEST(Profile, ToJsonRoundTripsExactly) {
    std::vector<VehicleProfile> profiles;
    for (const std::string_view name : terrain::preset_names())
        profiles.push_back(terrain::preset(name));
    VehicleProfile odd = terrain::preset("atv");
    odd.name = "odd \"quoted\" name";
    odd.speed_kmh[static_cast<std::size_t>(CellClass::forest)] = 0.1 + 0.2;  // not short in binary
    odd.speed_kmh[static_cast<std::size_t>(CellClass::rock)] = 0.0;
    odd.max_slope_deg = 1.0 / 3.0 * 60.0;
    odd.grade = GradeSpeed{std::sqrt(2.0), 1.0 / 7.0, 0.05};
    profiles.push_back(odd);
    for (const VehicleProfile& p : profiles) {
        const std::string text = terrain::to_json(p);
        const VehicleProfile back = terrain::parse_profile(text, "round-trip");
        EXPECT_EQ(back, p) << text;
        const auto j = nlohmann::json::parse(text);
        EXPECT_TRUE(j.at("speed_kmh").contains("open")) << text;
        EXPECT_EQ(j.at("speed_kmh").size(), 10u) << text;
        EXPECT_FALSE(j.at("speed_kmh").contains("water")) << text;
    }
}

TEST(Profile, LoadsAFile) {
    const offroad::test::TempDir dir("profile");
    const std::string path = dir.file("slow.json");
    offroad::test::write_text(path, R"({"name": "slow", "speed_kmh": {"trail": 10}})");
    const VehicleProfile p = terrain::load_profile(path);
    EXPECT_EQ(p.name, "slow");
    EXPECT_EQ(p.speed_kmh_of(CellClass::trail), 10.0);
    EXPECT_EQ(p.speed_kmh_of(CellClass::road),
              terrain::preset("car4x4").speed_kmh_of(CellClass::road));

    const std::string saved = dir.file("saved.json");
    offroad::test::write_text(saved, terrain::to_json(terrain::preset("tracked")));
    EXPECT_EQ(terrain::load_profile(saved), terrain::preset("tracked"));
}

TEST(Profile, FileErrorsNameTheFile) {
    const offroad::test::TempDir dir("profile-errors");
    const auto message = [](const std::string& path) -> std::string {
        try {
            terrain::load_profile(path);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    const std::string missing = dir.file("missing.json");
    EXPECT_EQ(message(missing), missing + ": no such file");
    EXPECT_EQ(message(dir.path().string()).rfind(dir.path().string() + ": is a directory", 0), 0u);
    const std::string bad = dir.file("bad.json");
    offroad::test::write_text(bad, "{\n  \"name\": \"x\",\n  \"speed_kmh\": {\"trail\": 10,}\n}\n");
    const std::string what = message(bad);
    EXPECT_EQ(what.rfind(bad + ": not valid JSON (", 0), 0u) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;  // nlohmann's position
    const std::string key = dir.file("key.json");
    offroad::test::write_text(key, R"({"max_slope_deg": "steep"})");
    EXPECT_EQ(message(key).rfind(key + ": max_slope_deg: must be a number", 0), 0u) << message(key);
}

TEST(Profile, BadJsonSaysWhere) {
    expect_error("", "not valid JSON (", {"line 1"});
    expect_error("{\"name\": \"a\"", "not valid JSON (", {"line 1, column"});
    expect_error("[1, 2]", "profile: must be a JSON object, not array");
    expect_error("\"car4x4\"", "profile: must be a JSON object, not string");
}

TEST(Profile, UnknownKeysListTheAllowedOnes) {
    expect_error(R"({"speed": {}})", "speed: unknown key (allowed: ",
                 {"name", "base", "speed_kmh", "max_slope_deg", "grade"});
    expect_error(R"({"grade": {"critical_grade": 10}})", "grade.critical_grade: unknown key",
                 {"critical_grade_pct", "downhill_weight", "min_factor"});
    expect_error(R"({"speed_kmh": {"swamp": 3}})",
                 "speed_kmh.swamp: unknown class (allowed: ", {"open", "wetland", "trail", "road"});
    expect_error(R"({"name": "a", "name": "b"})", "name: given twice");
    expect_error(R"({"grade": {"min_factor": 0.5, "min_factor": 0.6}})",
                 "grade.min_factor: given twice");
    expect_error(R"({"speed_kmh": {"open": 5, "free": 6}})",
                 "speed_kmh.free: ", {"open ground", "only one"});
}

TEST(Profile, BlockedClassesAreNotKeys) {
    for (const CellClass c : kBlocked) {
        const std::string word(offroad::map::to_string(c));
        expect_error(R"({"speed_kmh": {")" + word + R"(": 5}})",
                     "speed_kmh." + word + ": not allowed", {"impassable"});
    }
    // A ford's speed is ford_kmh, not a speed_kmh key; ford_kmh sets what speed_kmh_of reports.
    expect_error(R"({"speed_kmh": {"ford": 5}})", "speed_kmh.ford: not allowed", {"ford_kmh"});
    const VehicleProfile p = terrain::parse_profile(R"({"ford_kmh": 3})", "p.json");
    EXPECT_EQ(p.speed_kmh_of(CellClass::ford), 3.0);
    EXPECT_EQ(terrain::parse_profile(terrain::to_json(p), "again").speed_kmh_of(CellClass::ford),
              3.0);
}

TEST(Profile, WrongTypes) {
    expect_error(R"({"name": 4})", "name: must be a string, not number");
    expect_error(R"({"name": ""})", "name: must not be empty");
    expect_error(R"({"base": null})", "base: must be a string, not null");
    expect_error(R"({"speed_kmh": [1, 2]})", "speed_kmh: must be a JSON object, not array");
    expect_error(R"({"speed_kmh": {"trail": "fast"}})",
                 "speed_kmh.trail: must be a number, not a string");
    expect_error(R"({"speed_kmh": {"trail": true}})",
                 "speed_kmh.trail: must be a number, not boolean");
    expect_error(R"({"max_slope_deg": [20]})", "max_slope_deg: must be a number, not array");
    expect_error(R"({"grade": 0.5})", "grade: must be a JSON object, not number");
    expect_error(R"({"grade": {"downhill_weight": "half"}})",
                 "grade.downhill_weight: must be a number");
}

TEST(Profile, OutOfRangeValues) {
    expect_error(R"({"speed_kmh": {"road": 250}})", "speed_kmh.road: 250 is out of range 0..200");
    expect_error(R"({"speed_kmh": {"grass": -1}})", "speed_kmh.grass: -1 is out of range 0..200");
    expect_error(R"({"max_slope_deg": 0.5})", "max_slope_deg: 0.5 is out of range 1..60");
    expect_error(R"({"max_slope_deg": 61})", "max_slope_deg: 61 is out of range 1..60");
    expect_error(R"({"grade": {"critical_grade_pct": 0.5}})",
                 "grade.critical_grade_pct: 0.5 is out of range",
                 {"0 (from max_slope_deg) or 1..200"});
    expect_error(R"({"grade": {"critical_grade_pct": 201}})",
                 "grade.critical_grade_pct: 201 is out of range");
    expect_error(R"({"grade": {"downhill_weight": 1.5}})",
                 "grade.downhill_weight: 1.5 is out of range 0..1");
    expect_error(R"({"grade": {"min_factor": 0.01}})",
                 "grade.min_factor: 0.01 is out of range 0.05..1");
    expect_error(R"({"base": "tank"})", "base: unknown preset \"tank\" (car4x4, tracked, atv)");
    expect_error(R"({"speed_kmh": {"open": 0, "forest": 0, "scrub": 0, "grass": 0, "wetland": 0,
                                   "loose": 0, "rock": 0, "built": 0, "trail": 0, "road": 0}})",
                 "speed_kmh: every class is impassable");
    // The limits themselves are accepted.
    EXPECT_NO_THROW(terrain::parse_profile(
        R"({"speed_kmh": {"road": 200, "grass": 0}, "max_slope_deg": 60,
            "grade": {"critical_grade_pct": 1, "downhill_weight": 0, "min_factor": 1}})",
        "p.json"));
    EXPECT_NO_THROW(terrain::parse_profile(
        R"({"max_slope_deg": 1, "grade": {"critical_grade_pct": 200, "min_factor": 0.05}})",
        "p.json"));
}

}  // namespace
