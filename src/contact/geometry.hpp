// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Small plane-geometry helpers of the contact kernels: points, cross products, convex
/// polygon clipping (Sutherland–Hodgman) and polygon area moments. Header-only so that the
/// narrow-phase loop inlines them.
#include <array>

namespace brisance::contact {

/// A point or vector in the plane [m]. Trivial, so that the polygon buffers of the narrow phase
/// are not zeroed on every construction; write Point{} for the origin.
struct Point {
  double x;
  double y;
};

constexpr Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
constexpr Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
constexpr Point operator*(double scale, Point a) { return {scale * a.x, scale * a.y}; }
constexpr Point& operator+=(Point& a, Point b) {
  a.x += b.x;
  a.y += b.y;
  return a;
}
constexpr Point& operator-=(Point& a, Point b) {
  a.x -= b.x;
  a.y -= b.y;
  return a;
}
/// Scalar cross product a × b = a_x b_y − a_y b_x [m²].
constexpr double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
/// Dot product a · b.
constexpr double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }

/// The three corners of a triangle, counter-clockwise for a positive area.
using TriangleCorners = std::array<Point, 3>;

/// Twice the signed area of a triangle, (p1 − p0) × (p2 − p0) [m²]; positive when counter-clockwise.
constexpr double twice_signed_area(const TriangleCorners& corners) {
  return cross(corners[1] - corners[0], corners[2] - corners[0]);
}

/// A convex polygon of at most eight vertices: each half-plane cut adds at most one vertex, and a
/// triangle is cut by at most five (three target edges, two sub-triangle lines).
struct SmallPolygon {
  std::array<Point, 8> vertex;  // only the first `count` are meaningful
  int count = 0;
};

/// The polygon of a triangle's corners.
constexpr SmallPolygon polygon_of(const TriangleCorners& corners) {
  SmallPolygon polygon;
  polygon.vertex[0] = corners[0];
  polygon.vertex[1] = corners[1];
  polygon.vertex[2] = corners[2];
  polygon.count = 3;
  return polygon;
}

/// The part of a convex polygon left of the directed line through `origin` along `direction`
/// (where direction × (P − origin) ≥ 0): one Sutherland–Hodgman pass.
inline SmallPolygon clip_left(const SmallPolygon& polygon, Point origin, Point direction) {
  SmallPolygon kept;
  if (polygon.count == 0) return kept;
  Point previous = polygon.vertex[polygon.count - 1];
  double previous_side = cross(direction, previous - origin);
  for (int i = 0; i < polygon.count; ++i) {
    const Point current = polygon.vertex[i];
    const double side = cross(direction, current - origin);
    // An edge that crosses the line contributes its crossing point; the interpolation
    // parameter is in [0, 1] because the two sides have opposite signs.
    if ((previous_side >= 0.0) != (side >= 0.0)) {
      const double fraction = previous_side / (previous_side - side);
      kept.vertex[kept.count++] = previous + fraction * (current - previous);
    }
    if (side >= 0.0) kept.vertex[kept.count++] = current;
    previous = current;
    previous_side = side;
  }
  return kept;
}

/// Area A = ∫dA [m²] and first moment M = ∫P dA [m³] of a convex polygon, summed over a fan of
/// triangles from its first vertex (fan differences keep round-off relative to the polygon's size).
struct AreaMoment {
  double area = 0.0;
  Point moment{};
};

inline AreaMoment area_moment(const SmallPolygon& polygon) {
  AreaMoment result;
  if (polygon.count < 3) return result;
  const Point apex = polygon.vertex[0];
  for (int i = 1; i + 1 < polygon.count; ++i) {
    const Point b = polygon.vertex[i], c = polygon.vertex[i + 1];
    const double area = 0.5 * cross(b - apex, c - apex);
    result.area += area;
    result.moment += (area / 3.0) * (apex + b + c);
  }
  return result;
}

/// Barycentric coordinates (λ₀, λ₁, λ₂) of point P in a triangle, Σλ = 1 (linear shape functions).
inline std::array<double, 3> barycentric(const TriangleCorners& corners, Point point) {
  const double inverse = 1.0 / twice_signed_area(corners);
  const double l1 = cross(point - corners[0], corners[2] - corners[0]) * inverse;
  const double l2 = cross(corners[1] - corners[0], point - corners[0]) * inverse;
  return {1.0 - l1 - l2, l1, l2};
}

}  // namespace brisance::contact
