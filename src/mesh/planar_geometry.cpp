// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/planar_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brisance::mesh {
namespace {

/// (b − a) × (c − a): positive when a, b, c turn counter-clockwise.
double cross(const Point& a, const Point& b, const Point& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// True when q, known to be collinear with a–b, lies within the segment's bounding box.
bool on_segment(const Point& a, const Point& b, const Point& q) {
  return std::min(a[0], b[0]) <= q[0] && q[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= q[1] &&
         q[1] <= std::max(a[1], b[1]);
}

}  // namespace

double signed_area(const std::vector<Point>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twice;
}

double point_segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length_squared = dx * dx + dy * dy;
  const double s = length_squared > 0.0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length_squared, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy);
}

bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}

double segment_distance(const Point& a, const Point& b, const Point& c, const Point& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  // Two segments that do not cross are closest at an end point of one of them.
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

bool point_in_polygon(const Point& p, const std::vector<Point>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]) inside = !inside;
  }
  return inside;
}

double distance_to_boundary(const Point& p, const std::vector<Point>& polygon) {
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    distance = std::min(distance, point_segment_distance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return distance;
}

double boundary_distance(const std::vector<Point>& first, const std::vector<Point>& second) {
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < first.size(); ++i)
    for (std::size_t j = 0; j < second.size(); ++j)
      distance = std::min(distance,
                          segment_distance(first[i], first[(i + 1) % first.size()], second[j], second[(j + 1) % second.size()]));
  return distance;
}

std::array<int, 2> self_intersection(const std::vector<Point>& polygon) {
  const int n = static_cast<int>(polygon.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      // Neighbouring sides share their common vertex; they only fail if they fold back onto each other.
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const Point &a = polygon[i], &b = polygon[(i + 1) % n], &c = polygon[j], &d = polygon[(j + 1) % n];
      if (adjacent) {
        const Point& shared = j == i + 1 ? b : a;
        const Point& end_i = j == i + 1 ? a : b;
        const Point& end_j = j == i + 1 ? d : c;
        // Collinear and pointing the same way from the shared vertex: they overlap.
        const double turn = cross(shared, end_i, end_j);
        const double dot = (end_i[0] - shared[0]) * (end_j[0] - shared[0]) + (end_i[1] - shared[1]) * (end_j[1] - shared[1]);
        if (turn == 0.0 && dot > 0.0) return {i, j};
        continue;
      }
      if (segments_intersect(a, b, c, d)) return {i, j};
    }
  return {-1, -1};
}

}  // namespace brisance::mesh
