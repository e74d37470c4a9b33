// TravelCost: cost per metre per class under both objectives, when JPS may be used
// (uniform_offroad), and the grade effect of step() on a ramp DEM.

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "offroad/map/classes.hpp"
#include "offroad/terrain/profile.hpp"
#include "offroad/terrain/terrain.hpp"
#include "offroad/terrain/travel_cost.hpp"

namespace {

using offroad::geo::XY;
using offroad::map::CellClass;
using offroad::terrain::Objective;
using offroad::terrain::Terrain;
using offroad::terrain::TravelCost;
using offroad::terrain::VehicleProfile;
namespace terrain = offroad::terrain;

constexpr double kInf = std::numeric_limits<double>::infinity();

void set_speed(VehicleProfile& p, CellClass c, double v_kmh) {
    p.speed_kmh[static_cast<std::size_t>(c)] = v_kmh;
}

/// 100 x 100 m at 1 m pixels, west 0, north 100: z = slope * x (a ramp rising to the east).
Terrain ramp(double slope) {
    std::vector<float> z(100 * 100);
    for (int r = 0; r < 100; ++r)
        for (int c = 0; c < 100; ++c)
            z[static_cast<std::size_t>(r * 100 + c)] = static_cast<float>(slope * (c + 0.5));
    return Terrain::from_elevation(std::move(z), 100, 100, 0.0, 100.0, 1.0);
}

/// A profile whose off-road classes all have the same speed.
VehicleProfile uniform_profile() {
    VehicleProfile p = terrain::preset("car4x4");
    for (int i = 0; i < offroad::map::kCellClassCount; ++i) {
        const auto c = static_cast<CellClass>(i);
        if (offroad::map::ground_of(c)) set_speed(p, c, 12.0);
    }
    return p;
}

TEST(TravelCost, TimePerMetreIsTheInverseSpeed) {
    const VehicleProfile p = terrain::preset("car4x4");
    const TravelCost cost(p, Objective::time, nullptr);
    EXPECT_EQ(cost.objective(), Objective::time);
    for (int i = 0; i < offroad::map::kCellClassCount; ++i) {
        const auto c = static_cast<CellClass>(i);
        if (offroad::map::is_traversable(c))
            EXPECT_DOUBLE_EQ(cost.per_m(c), 3.6 / p.speed_kmh_of(c)) << offroad::map::to_string(c);
        else
            EXPECT_EQ(cost.per_m(c), kInf) << offroad::map::to_string(c);
    }
    EXPECT_DOUBLE_EQ(cost.per_m(CellClass::trail), 3.6 / 30.0);  // 30 km/h: 0.12 s per metre
    EXPECT_DOUBLE_EQ(cost.min_per_m(), 3.6 / p.max_speed_kmh());
    EXPECT_EQ(terrain::to_string(Objective::time), "time");
    EXPECT_EQ(terrain::to_string(Objective::length), "length");
}

TEST(TravelCost, LengthPerMetreKeepsTheOldRule) {
    const TravelCost cost(terrain::preset("car4x4"), Objective::length, nullptr, 1.5);
    EXPECT_EQ(cost.per_m(CellClass::trail), 1.0);
    EXPECT_EQ(cost.per_m(CellClass::road), 1.0);
    for (const CellClass c :
         {CellClass::free, CellClass::forest, CellClass::wetland, CellClass::built})
        EXPECT_EQ(cost.per_m(c), 1.5) << offroad::map::to_string(c);
    for (const CellClass c : {CellClass::obstacle, CellClass::water, CellClass::tree,
                              CellClass::restricted, CellClass::outside, CellClass::steep})
        EXPECT_EQ(cost.per_m(c), kInf) << offroad::map::to_string(c);
    EXPECT_EQ(cost.min_per_m(), 1.0);
    // A factor below 1 never makes off-road cheaper than the network.
    const TravelCost low(terrain::preset("car4x4"), Objective::length, nullptr, 0.5);
    EXPECT_EQ(low.per_m(CellClass::free), 1.0);
}

TEST(TravelCost, ZeroSpeedIsImpassableUnderBothObjectives) {
    VehicleProfile p = terrain::preset("car4x4");
    set_speed(p, CellClass::wetland, 0.0);
    set_speed(p, CellClass::road, 0.0);
    for (const Objective o : {Objective::time, Objective::length}) {
        const TravelCost cost(p, o, nullptr);
        EXPECT_EQ(cost.per_m(CellClass::wetland), kInf) << terrain::to_string(o);
        EXPECT_EQ(cost.per_m(CellClass::road), kInf) << terrain::to_string(o);
        EXPECT_TRUE(std::isfinite(cost.per_m(CellClass::free))) << terrain::to_string(o);
        EXPECT_EQ(cost.step(CellClass::wetland, {0, 0}, {3, 4}), kInf) << terrain::to_string(o);
        EXPECT_EQ(cost.step(CellClass::water, {0, 0}, {3, 4}), kInf) << terrain::to_string(o);
        EXPECT_EQ(cost.step(CellClass::water, {1, 1}, {1, 1}), kInf) << terrain::to_string(o);
        EXPECT_FALSE(cost.uniform_offroad()) << terrain::to_string(o);  // wetland is not free
    }
    // min_per_m skips impassable classes: road is gone, trail (30 km/h) is the fastest.
    EXPECT_DOUBLE_EQ(TravelCost(p, Objective::time, nullptr).min_per_m(), 3.6 / 30.0);
}

TEST(TravelCost, UniformOffroad) {
    const Terrain dem = ramp(0.1);
    // Length: every off-road class costs offroad_factor, with or without terrain.
    EXPECT_TRUE(
        TravelCost(terrain::preset("car4x4"), Objective::length, nullptr).uniform_offroad());
    EXPECT_TRUE(TravelCost(terrain::preset("car4x4"), Objective::length, &dem).uniform_offroad());
    // Time: the presets' ground speeds differ.
    EXPECT_FALSE(TravelCost(terrain::preset("car4x4"), Objective::time, nullptr).uniform_offroad());
    // Equal ground speeds (trail and road may differ) and no grade.
    const VehicleProfile u = uniform_profile();
    EXPECT_TRUE(TravelCost(u, Objective::time, nullptr).uniform_offroad());
    // With terrain the grade makes costs differ ...
    EXPECT_FALSE(TravelCost(u, Objective::time, &dem).uniform_offroad());
    // ... unless the grade function is flat.
    VehicleProfile flat = u;
    flat.grade.min_factor = 1.0;
    EXPECT_TRUE(TravelCost(flat, Objective::time, &dem).uniform_offroad());
    // One different ground speed is enough.
    VehicleProfile one = u;
    set_speed(one, CellClass::rock, 11.0);
    EXPECT_FALSE(TravelCost(one, Objective::time, nullptr).uniform_offroad());
}

TEST(TravelCost, LevelStepIsPerMetreTimesLength) {
    const VehicleProfile p = terrain::preset("car4x4");
    const TravelCost cost(p, Objective::time, nullptr);
    EXPECT_DOUBLE_EQ(cost.step(CellClass::forest, {10, 10}, {13, 14}), 5.0 * 3.6 / 6.0);
    EXPECT_EQ(cost.step(CellClass::forest, {10, 10}, {10, 10}), 0.0);
    // On the ramp, a step across the slope (north-south) is level.
    const Terrain dem = ramp(0.2);
    const TravelCost on_ramp(p, Objective::time, &dem);
    EXPECT_NEAR(on_ramp.step(CellClass::free, {50, 20}, {50, 80}), 60.0 * 3.6 / 20.0, 1e-9);
}

TEST(TravelCost, UphillCostsMoreThanDownhill) {
    const VehicleProfile p = terrain::preset("car4x4");
    const Terrain dem = ramp(0.2);  // 20 % grade eastwards
    ASSERT_TRUE(dem.elevation_m({30, 50}).has_value());
    ASSERT_NEAR(*dem.elevation_m({70, 50}) - *dem.elevation_m({30, 50}), 8.0, 1e-4);
    const TravelCost cost(p, Objective::time, &dem);
    const XY west{30, 50};
    const XY east{70, 50};
    const double level = 40.0 * cost.per_m(CellClass::grass);
    const double up = cost.step(CellClass::grass, west, east);
    const double down = cost.step(CellClass::grass, east, west);
    EXPECT_GT(up, down);
    EXPECT_GT(down, level);  // a descent at 20 % slows too (downhill_weight 0.5)
    EXPECT_NEAR(up, level / p.grade_factor(0.2), 1e-6 * level);
    EXPECT_NEAR(down, level / p.grade_factor(-0.2), 1e-6 * level);
    // The length objective ignores the grade.
    const TravelCost length(p, Objective::length, &dem);
    EXPECT_DOUBLE_EQ(length.step(CellClass::grass, west, east), 40.0 * 1.5);
    EXPECT_DOUBLE_EQ(length.step(CellClass::grass, east, west), 40.0 * 1.5);
    // A grade at or beyond g_c costs 1 / min_factor times the level cost.
    const Terrain cliff = ramp(2.0);
    const TravelCost steep(p, Objective::time, &cliff);
    EXPECT_NEAR(steep.step(CellClass::grass, west, east), level / 0.2, 1e-6 * level);
}

TEST(TravelCost, NoDataMeansNoGrade) {
    std::vector<float> z(10 * 10, std::numeric_limits<float>::quiet_NaN());
    const Terrain holes = Terrain::from_elevation(std::move(z), 10, 10, 0.0, 10.0, 1.0);
    const TravelCost cost(terrain::preset("car4x4"), Objective::time, &holes);
    EXPECT_DOUBLE_EQ(cost.step(CellClass::free, {2, 5}, {8, 5}), 6.0 * 3.6 / 20.0);
    // Off the DEM as well.
    const Terrain dem = ramp(0.2);
    const TravelCost outside(terrain::preset("car4x4"), Objective::time, &dem);
    EXPECT_DOUBLE_EQ(outside.step(CellClass::free, {500, 50}, {540, 50}), 40.0 * 3.6 / 20.0);
}

}  // namespace
