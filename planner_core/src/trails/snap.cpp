#include "offroad/trails/snap.hpp"

#include <cmath>
#include <limits>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

namespace offroad::trails {

using geo::XY;

std::vector<XY> snap_polygon(const XY& pose, const XY& toward, double main_cells, double side_cells,
                             double behind_fraction) {
    double ux = toward.x - pose.x;
    double uy = toward.y - pose.y;
    const double len = std::hypot(ux, uy);
    if (len < 1e-9) {
        ux = 1.0;
        uy = 0.0;
    } else {
        ux /= len;
        uy /= len;
    }
    const double vx = -uy;
    const double vy = ux;
    const double back = behind_fraction * main_cells;
    const double ahead = main_cells - back;
    const double half = side_cells / 2.0;
    auto at = [&](double a, double b) { return XY{pose.x + a * ux + b * vx, pose.y + a * uy + b * vy}; };
    return {at(-back, -half), at(ahead, -half), at(ahead, half), at(-back, half)};
}

std::vector<int> dbscan(const std::vector<XY>& points, double eps, int min_points) {
    namespace bg = boost::geometry;
    namespace bgi = boost::geometry::index;
    using P = bg::model::d2::point_xy<double>;
    std::vector<std::pair<P, std::size_t>> values;
    values.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) values.push_back({P(points[i].x, points[i].y), i});
    const bgi::rtree<std::pair<P, std::size_t>, bgi::quadratic<16>> tree(values);
    auto neighbours = [&](std::size_t i) {
        std::vector<std::size_t> out;
        const P c(points[i].x, points[i].y);
        const bg::model::box<P> box(P(c.x() - eps, c.y() - eps), P(c.x() + eps, c.y() + eps));
        tree.query(bgi::intersects(box), boost::make_function_output_iterator(
                                             [&](const std::pair<P, std::size_t>& v) {
                                                 if (bg::distance(v.first, c) <= eps) out.push_back(v.second);
                                             }));
        return out;
    };
    constexpr int kUnvisited = -2;
    constexpr int kNoise = -1;
    std::vector<int> label(points.size(), kUnvisited);
    int cluster = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (label[i] != kUnvisited) continue;
        auto seeds = neighbours(i);
        if (static_cast<int>(seeds.size()) < min_points) {
            label[i] = kNoise;
            continue;
        }
        label[i] = cluster;
        for (std::size_t k = 0; k < seeds.size(); ++k) {
            const std::size_t j = seeds[k];
            if (label[j] == kNoise) label[j] = cluster;  // border point
            if (label[j] != kUnvisited) continue;
            label[j] = cluster;
            auto more = neighbours(j);
            if (static_cast<int>(more.size()) >= min_points) seeds.insert(seeds.end(), more.begin(), more.end());
        }
        ++cluster;
    }
    return label;
}

SnapResult snap_to_network(const TrailNetwork& network, const XY& pose, const XY& toward,
                           const SnapParams& params) {
    const double cell = network.cell_size_m();
    SnapResult result;
    auto grow = [&](auto&& attempt) {
        double md = params.initial_main_m;
        double sd = params.initial_side_m;
        while (md <= params.max_main_m + 1e-9 && sd <= params.max_side_m + 1e-9) {
            const auto poly = snap_polygon(pose, toward, md / cell, sd / cell, params.behind_fraction);
            if (attempt(poly)) {
                result.main_m = md;
                result.side_m = sd;
                result.polygon = poly;
                return true;
            }
            md += params.step_main_m;
            sd += params.step_side_m;
        }
        return false;
    };
    // Covered points, clustered.
    std::vector<std::uint32_t> covered;
    if (grow([&](const std::vector<XY>& poly) {
            covered = network.nodes_covered_by(poly);
            return !covered.empty();
        })) {
        std::vector<XY> pts;
        pts.reserve(covered.size());
        for (const auto n : covered) pts.push_back(network.node(n));
        const auto labels = dbscan(pts, params.dbscan_eps_m / cell, params.dbscan_min_points);
        int clusters = 0;
        for (const int l : labels) clusters = std::max(clusters, l + 1);
        std::vector<std::size_t> best(static_cast<std::size_t>(clusters), SIZE_MAX);
        std::vector<double> best_d(static_cast<std::size_t>(clusters), std::numeric_limits<double>::max());
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (labels[i] < 0) continue;
            const double d = std::hypot(pts[i].x - pose.x, pts[i].y - pose.y);
            const auto l = static_cast<std::size_t>(labels[i]);
            if (d < best_d[l]) {
                best_d[l] = d;
                best[l] = i;
            }
        }
        for (const std::size_t i : best) {
            if (i == SIZE_MAX) continue;
            result.points.push_back(pts[i]);
            result.nodes.push_back(covered[i]);
        }
        if (!result.points.empty()) {
            result.source = SnapSource::covered;
            result.clusters = clusters;
            return result;
        }
    }
    // Fallback: where the network crosses the polygon's boundary.
    std::vector<TrailNetwork::Crossing> crossings;
    if (grow([&](const std::vector<XY>& poly) {
            crossings = network.boundary_crossings(poly);
            return !crossings.empty();
        })) {
        for (const auto& c : crossings) {
            result.points.push_back(network.node(c.node));
            result.nodes.push_back(c.node);
        }
        result.source = SnapSource::intersected;
        return result;
    }
    result = SnapResult{};
    result.points.push_back(pose);
    result.nodes.push_back(UINT32_MAX);
    return result;
}

}  // namespace offroad::trails
