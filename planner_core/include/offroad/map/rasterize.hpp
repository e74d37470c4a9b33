#pragma once
// Scan conversion of polygons (winding-number rule), buffered segments (capsules) and segment
// supercovers onto a window of the grid, as horizontal spans of cells.
//
// All geometry is in continuous grid coordinates (u = column, v = row; cell (c, r) is the unit
// square [c, c+1) x [r, r+1) with centre (c+0.5, r+0.5)). Results depend only on the geometry and
// the cell, never on the window, so re-rasterising a window reproduces a full rasterisation there.

#include <functional>
#include <vector>

#include "offroad/geo/frame.hpp"

namespace offroad::map {

/// Half-open rectangle of cells [c0, c1) x [r0, r1).
struct CellWindow {
    int c0 = 0;
    int r0 = 0;
    int c1 = 0;
    int r1 = 0;

    bool empty() const { return c0 >= c1 || r0 >= r1; }
    CellWindow intersect(const CellWindow& o) const;
    CellWindow unite(const CellWindow& o) const;
};

/// Receives the cells [c_begin, c_end) of row `row`. Spans of one call may overlap each other.
using SpanSink = std::function<void(int row, int c_begin, int c_end)>;

/// Cells whose centres are inside the polygon: winding number of the first (outer) ring != 0
/// and of every other ring (hole) == 0. Ring orientation does not matter; self-crossing rings
/// follow the non-zero winding rule, and overlapping holes cut out their union.
void fill_polygon(const std::vector<std::vector<geo::XY>>& rings, const CellWindow& window,
                  const SpanSink& sink);

/// Cells wholly inside the polygon: those of fill_polygon that no ring's supercover touches
/// (conservative: a cell inside but touching the outline is left out).
void fill_polygon_inside(const std::vector<std::vector<geo::XY>>& rings, const CellWindow& window,
                         const SpanSink& sink);

/// Cells whose centres lie within `radius` (grid units) of segment a-b (a disk when a == b).
void fill_capsule(geo::XY a, geo::XY b, double radius, const CellWindow& window,
                  const SpanSink& sink);

/// Cells whose squares the closed segment a-b touches (a 4-connected chain of cells).
void fill_supercover(geo::XY a, geo::XY b, const CellWindow& window, const SpanSink& sink);

/// Winding number of point p with respect to one closed ring (reference implementation, tests).
int winding_number(const std::vector<geo::XY>& ring, geo::XY p);

/// Signed area of a ring (positive when counter-clockwise in a y-up frame).
double signed_area(const std::vector<geo::XY>& ring);

/// The point halfway along a polyline (by length) and the unit direction of the segment it lies
/// on ({1, 0} and the first point for a line of no length).
struct LineMiddle {
    geo::XY at;
    geo::XY dir;
};
LineMiddle line_middle(const std::vector<geo::XY>& line);

}  // namespace offroad::map
