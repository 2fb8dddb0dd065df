// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Plane geometry of polygons and segments for checking domains and holes before meshing.
#include <array>
#include <vector>

namespace brisance::mesh {

using Point = std::array<double, 2>;  ///< (x, y) [m]

/// Signed area of a closed polygon [m²], ½ Σ (x_i y_{i+1} − x_{i+1} y_i): positive when counter-clockwise.
double signed_area(const std::vector<Point>& polygon);

/// Distance from point p to the segment a–b [m].
double point_segment_distance(const Point& p, const Point& a, const Point& b);

/// True when the closed segments a–b and c–d share a point.
bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d);

/// Distance between the segments a–b and c–d [m] (0 when they intersect).
double segment_distance(const Point& a, const Point& b, const Point& c, const Point& d);

/// True when p lies inside the closed polygon (even–odd rule; a point on the boundary may go either way).
bool point_in_polygon(const Point& p, const std::vector<Point>& polygon);

/// Distance from p to the polygon's boundary [m].
double distance_to_boundary(const Point& p, const std::vector<Point>& polygon);

/// Smallest distance between the boundaries of two closed polygons [m] (0 when they cross).
double boundary_distance(const std::vector<Point>& first, const std::vector<Point>& second);

/// Index of the first pair of non-adjacent sides of the closed polygon that touch or cross, as
/// {i, j} (sides i: p_i → p_{i+1}), or {−1, −1} for a simple polygon.
std::array<int, 2> self_intersection(const std::vector<Point>& polygon);

}  // namespace brisance::mesh
