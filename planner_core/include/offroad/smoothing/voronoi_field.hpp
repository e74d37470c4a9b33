#pragma once
// VoronoiField: the Voronoi potential V_f of paper §3.7 eq. 5 on a LocalGrid (obstacle distance d_o,
// distance d_v to the generalised Voronoi diagram of the obstacle components), with interpolation.

#include <cstdint>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/local/local_grid.hpp"

namespace offroad::smoothing {

/// Per-cell Voronoi field of one LocalGrid (same cells, same local metric frame).
///
/// Construction (build_voronoi_field):
///  - obstacles = 8-connected components of blocked cells, labelled 1..obstacle_count();
///  - the region border is NOT an obstacle: LocalGrid::distance_m ignores it too, the rectangle
///    edges are arbitrary cuts, and cut_local_grid already marks outside-the-map cells blocked;
///  - every cell gets the label of its nearest blocked cell centre (exact Euclidean feature
///    transform: a column scan then a Felzenszwalb–Huttenlocher lower envelope that keeps the
///    argmin; ties are broken by the envelope order, i.e. arbitrarily but deterministically);
///  - Voronoi edge cells = free cells with a 4-neighbour (inside the grid) whose nearest-obstacle
///    label differs (a blocked neighbour carries its own label);
///  - d_v = exact distance (search::squared_edt) to the nearest edge cell centre, +inf when there is
///    no edge (a single obstacle component, or none);
///  - V_f = (alpha / (alpha + d_o)) * (d_v / (d_o + d_v)) * (d_o - d_max)^2 / d_max^2 for d_o < d_max,
///    0 beyond; d_v = +inf makes the middle factor 1; blocked cells get V_f = 1.
/// Memory: 13 bytes per cell.
class VoronoiField {
public:
    VoronoiField() = default;

    int width() const { return width_; }
    int height() const { return height_; }
    double cell_m() const { return cell_m_; }
    int obstacle_count() const { return obstacle_count_; }

    /// V_f bilinearly interpolated between cell centres (clamped to the border cells outside).
    double value(double x_m, double y_m) const;
    /// Gradient (1/m) of the same bilinear interpolant (piecewise linear, exact for value()).
    geo::XY gradient(double x_m, double y_m) const;
    /// value() and gradient() in one lookup.
    double value_and_gradient(double x_m, double y_m, geo::XY& grad) const;

    /// Per-cell data, index j * width + i.
    float cell_value(int i, int j) const { return vf_[index(i, j)]; }
    /// Distance in metres from the cell centre to the nearest Voronoi edge cell centre (+inf: none).
    float voronoi_distance_m(int i, int j) const { return dv_m_[index(i, j)]; }
    bool is_voronoi_edge(int i, int j) const { return edge_[index(i, j)] != 0; }
    /// Label (1..obstacle_count) of the obstacle component nearest to the cell (0: no obstacle).
    std::int32_t nearest_obstacle(int i, int j) const { return label_[index(i, j)]; }

    std::size_t memory_bytes() const {
        return vf_.size() * sizeof(float) + dv_m_.size() * sizeof(float) + edge_.size() +
               label_.size() * sizeof(std::int32_t);
    }

private:
    friend VoronoiField build_voronoi_field(const local::LocalGrid& grid, double alpha, double d_max_m);
    std::size_t index(int i, int j) const {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i);
    }

    int width_ = 0;
    int height_ = 0;
    double cell_m_ = 0.5;
    int obstacle_count_ = 0;
    std::vector<float> vf_;
    std::vector<float> dv_m_;
    std::vector<std::uint8_t> edge_;
    std::vector<std::int32_t> label_;
};

/// Builds the Voronoi field of `grid` (its `blocked` cells and `distance_m` = d_o).
/// alpha (m, > 0; default in SmootherParams 1.0, useful 0.2–5): fall-off of the field with d_o.
/// d_max_m (m, > 0; default 5.0, useful 1–20): beyond this obstacle distance V_f = 0.
/// Time O(cells) (two distance transforms and a labelling); throws std::invalid_argument on
/// alpha <= 0, d_max_m <= 0 or a grid whose vectors do not match its size.
VoronoiField build_voronoi_field(const local::LocalGrid& grid, double alpha, double d_max_m);

}  // namespace offroad::smoothing
