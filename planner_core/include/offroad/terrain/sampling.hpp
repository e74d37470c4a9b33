#pragma once
// Row-wise sampling of terrain slope and land cover at the cell centres of a planning grid (what
// MapBuilder needs for 85 M cells): the same values as Terrain::slope_deg / LandCover::class_at at
// each cell centre, without a call and a coordinate transform per cell.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "offroad/geo/frame.hpp"
#include "offroad/map/classes.hpp"
#include "offroad/terrain/landcover.hpp"
#include "offroad/terrain/terrain.hpp"

namespace offroad::terrain {

/// Bilinear Horn slope at the cell centres of one grid row at a time, from the terrain's public
/// rasters (slope_raster, width, height, west_m, north_m, pixel_m), computed exactly as
/// Terrain::slope_deg does (same arithmetic, so the same doubles): NaN where slope_deg is
/// nullopt — outside the DEM's extent or when one of the four pixels is no-data; the value is
/// clamped to [0, 90] (the half pixel at the DEM's edge is extrapolated). The terrain must
/// outlive the sampler.
class SlopeSampler {
  public:
    SlopeSampler(const Terrain& terrain, const geo::GridSpec& grid);

    /// Prepares row r (cell centres at v = r + 0.5): which two DEM rows, and their weight.
    void set_row(int r);
    /// Slope in degrees at the centre of cell (c, current row); NaN when unknown.
    double at(int c) const {
        if (upper_ == nullptr) return kUnknown;
        const double px = px_of(c);
        if (!(px >= 0.0 && px <= width_)) return kUnknown;
        const double fx = px - 0.5;
        return value(stretch_of(fx), fx);
    }

    /// Calls over(c) for every cell c in [c_begin, c_end) of the current row with at(c) >
    /// limit_deg, in increasing c — the same cells, but fast: a stretch of cells between two DEM
    /// pixel centres is decided at once when the slope at both of its ends is clearly on one side
    /// of the limit (the bilinear values lie between them); only stretches that cross the limit,
    /// or lie in the extrapolated half pixel at the DEM's edge, are evaluated cell by cell.
    template <class Over>
    void cells_over(int c_begin, int c_end, double limit_deg, Over&& over) const;

  private:
    /// Cells between two DEM pixel centres, in fx = px - 0.5: [lo, hi) uses pixels c0, c1.
    struct Stretch {
        int c0 = 0;
        int c1 = 0;
        double lo = 0.0;
        double hi = 0.0;
    };
    enum class Span { under, over, mixed };

    /// DEM pixel x coordinate of the centre of cell c (as Terrain::slope_deg computes it).
    double px_of(int c) const {
        const double x = grid_.origin_x + (c + 0.5) * grid_.cell_size_m;
        return (x - west_m_) / pixel_m_;
    }
    Stretch stretch_of(double fx) const;
    Span span_of(const Stretch& s, double limit_deg) const;
    /// About the cell (fractional) whose centre has DEM pixel x coordinate px.
    double guess_of(double px) const {
        return (px * pixel_m_ + west_m_ - grid_.origin_x) / grid_.cell_size_m - 0.5;
    }
    /// The first c in [c_from, c_to) where the monotone pred (false ... true) holds, c_to when
    /// none; guess: about where it turns.
    template <class Pred>
    int first_cell(int c_from, int c_to, double guess, Pred pred) const;
    double value(const Stretch& s, double fx) const {
        const double tx = s.c1 == s.c0 ? 0.0 : fx - s.c0;
        const double v00 = upper_[s.c0], v10 = upper_[s.c1], v01 = lower_[s.c0], v11 = lower_[s.c1];
        if (std::isnan(v00) || std::isnan(v10) || std::isnan(v01) || std::isnan(v11))
            return kUnknown;
        const double top = v00 + (v10 - v00) * tx;
        const double bottom = v01 + (v11 - v01) * tx;
        return std::clamp(top + (bottom - top) * ty_, 0.0, 90.0);
    }

    static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
    const std::vector<float>& slope_;
    geo::GridSpec grid_;
    int width_ = 0;
    int height_ = 0;
    double west_m_ = 0.0;
    double north_m_ = 0.0;
    double pixel_m_ = 1.0;
    const float* upper_ = nullptr;  ///< DEM row above the current grid row; null: row unknown
    const float* lower_ = nullptr;  ///< DEM row below (the same row for a one-row DEM)
    double ty_ = 0.0;               ///< weight of the lower row
};

template <class Pred>
int SlopeSampler::first_cell(int c_from, int c_to, double guess, Pred pred) const {
    if (c_from >= c_to) return c_to;
    int c = c_to;
    if (std::isfinite(guess))
        c = static_cast<int>(
            std::clamp(std::ceil(guess), static_cast<double>(c_from), static_cast<double>(c_to)));
    while (c > c_from && pred(c - 1)) --c;
    while (c < c_to && !pred(c)) ++c;
    return c;
}

template <class Over>
void SlopeSampler::cells_over(int c_begin, int c_end, double limit_deg, Over&& over) const {
    if (upper_ == nullptr) return;
    // The cells with px in [0, width] (px_of is monotone in c: correctly rounded operations
    // are), then stretch by stretch, each found from its end's fx as at() computes it.
    int c = first_cell(c_begin, c_end, guess_of(0.0), [this](int k) { return px_of(k) >= 0.0; });
    const int last =
        first_cell(c, c_end, guess_of(width_), [this](int k) { return !(px_of(k) <= width_); });
    while (c < last) {
        const Stretch s = stretch_of(px_of(c) - 0.5);
        const int stop = first_cell(c + 1, last, guess_of(s.hi + 0.5),
                                    [this, &s](int k) { return !(px_of(k) - 0.5 < s.hi); });
        switch (span_of(s, limit_deg)) {
            case Span::under:
                break;
            case Span::over:
                for (int k = c; k < stop; ++k) over(k);
                break;
            case Span::mixed:
                for (int k = c; k < stop; ++k)
                    if (value(s, px_of(k) - 0.5) > limit_deg) over(k);
                break;
        }
        c = stop;
    }
}

/// Land-cover classes at the cell centres of a grid row (LandCover::class_at at each centre).
/// The land cover must outlive the sampler.
class LandCoverSampler {
  public:
    LandCoverSampler(const LandCover& landcover, const geo::GridSpec& grid)
        : landcover_(landcover), grid_(grid) {}
    /// The mapped class at the centre of cell (c, r); nullopt where class_at is.
    std::optional<map::CellClass> at(int c, int r) const;

  private:
    const LandCover& landcover_;
    geo::GridSpec grid_;
};

}  // namespace offroad::terrain
