// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The muckpile profile of a blast in elevation: the rock's upper surface y(x) before and after,
/// and how far the rock was thrown beyond the face.
#include <array>
#include <cstdint>
#include <vector>

namespace brisance::analysis {

/// The upper surface of a set of triangles: at each column x[k] the highest point of any triangle
/// that the vertical line x = x[k] crosses [m], NaN where it crosses none.
struct SurfaceProfile {
  std::vector<double> x, top;
};

/// The surface of triangles (corner indices into x, y) at `columns` evenly spaced verticals from
/// x_min to x_max (both included; columns ≥ 2).
SurfaceProfile rock_surface(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<std::array<std::int32_t, 3>>& triangles, double x_min, double x_max,
                            std::size_t columns);

/// The largest displacement of a point along the unit direction n, max_i (p_i − p0_i) · n [m]:
/// how far the rock was thrown towards the face (n its outward normal).
double largest_throw(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& x0,
                     const std::vector<double>& y0, double normal_x, double normal_y);

}  // namespace brisance::analysis
