// The cost searches' view of a TravelCost on the grid: per-class per-metre costs and the price of
// one cell step (internal to planner_core's cost searches).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "offroad/search/cost_search.hpp"

namespace offroad::search::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Per-metre cost per cell class (the byte of map::IntermediateMap::cells()).
using PerM = std::array<double, map::kCellClassCount>;

/// Per-metre cost a leg pays on each cell class (infinity where it may not go).
inline PerM leg_costs(const terrain::TravelCost& cost) {
    PerM per{};
    for (int i = 0; i < map::kCellClassCount; ++i) {
        const auto c = static_cast<map::CellClass>(i);
        per[static_cast<std::size_t>(i)] = map::is_traversable(c) ? cost.per_m(leg_class(c)) : kInf;
    }
    return per;
}

/// Every cell class's bit: mask_min(kAllClasses, per) is the least per-metre cost of any class.
inline constexpr std::uint32_t kAllClasses = (std::uint32_t{1} << map::kCellClassCount) - 1;

/// The least per-metre cost of the classes whose bits are set in mask (infinity: none).
inline double mask_min(std::uint32_t mask, const PerM& per) {
    double m = kInf;
    for (unsigned b = mask; b != 0; b &= b - 1)
        m = std::min(m, per[static_cast<std::size_t>(std::countr_zero(b))]);
    return m;
}

/// Elevation at a cell centre (NaN when unknown or without a terrain), metres.
inline float cell_elevation(const terrain::Terrain* t, const geo::GridSpec& g, int x, int y) {
    if (t == nullptr) return std::numeric_limits<float>::quiet_NaN();
    const auto z = t->elevation_m(g.grid_to_planning(x + 0.5, y + 0.5));
    return z ? static_cast<float>(*z) : std::numeric_limits<float>::quiet_NaN();
}

/// What one search needs to price a step: the per-class costs of the TravelCost and its one step
/// pricer (TravelCost::step_between) on cell centres.
struct Pricing {
    const map::IntermediateMap& map;
    const terrain::TravelCost& cost;
    PerM per;
    const terrain::Terrain* terrain;  ///< null unless the time objective has a terrain
    double cell_m;

    Pricing(const map::IntermediateMap& m, const terrain::TravelCost& c)
        : map(m),
          cost(c),
          per(leg_costs(c)),
          terrain(c.objective() == terrain::Objective::time ? c.terrain() : nullptr),
          cell_m(m.cell_size_m()) {}

    double per_at(std::uint32_t cell) const { return per[map.cells()[cell]]; }
    /// Step of length len_m from a cell (class cost pa, elevation za) to one of (pb, zb).
    double step(double len_m, double pa, double pb, float za, float zb) const {
        return cost.step_between(pa, pb, len_m, za, zb);
    }
    /// The step between two 8-neighbouring cells (centre to centre).
    double cell_step(Cell a, Cell b) const {
        const double len = (a.x != b.x && a.y != b.y) ? cell_m * std::numbers::sqrt2 : cell_m;
        return step(len, per[map.cells()[map.index(a.x, a.y)]],
                    per[map.cells()[map.index(b.x, b.y)]],
                    cell_elevation(terrain, map.grid(), a.x, a.y),
                    cell_elevation(terrain, map.grid(), b.x, b.y));
    }
};

/// Sum of the cell steps' costs along a cell path.
double priced(const Pricing& pr, const std::vector<Cell>& path);

/// Octile length of a cell path, cells.
double octile_length(const std::vector<Cell>& path);

/// Fewer turns for the string pulling downstream: a path that follows a smooth heuristic is a
/// staircase of single turns. Greedily replaces stretches of up to window_steps steps (halved
/// down to 4) by the canonical octile path between their ends (same length when the stretch is
/// monotone) wherever that is legal on grid and not costlier (relative slack 1e-12, summation
/// order). Returns the new path's cost.
double straighten(const OccupancyGrid& grid, const Pricing& pr, std::vector<Cell>& path,
                  std::size_t window_steps);

}  // namespace offroad::search::detail
