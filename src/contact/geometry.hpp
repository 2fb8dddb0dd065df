// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Small plane-geometry helpers of the contact kernels: points, cross products, area moments and
/// barycentric coordinates. Header-only so that the narrow-phase loop inlines them.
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

/// Area A = ∫dA [m²] and first moment M = ∫P dA [m³] of a plane region.
struct AreaMoment {
  double area = 0.0;
  Point moment{};
};

/// Barycentric coordinates (λ₀, λ₁, λ₂) of point P in a triangle, Σλ = 1 (linear shape functions).
inline std::array<double, 3> barycentric(const TriangleCorners& corners, Point point) {
  const double inverse = 1.0 / twice_signed_area(corners);
  const double l1 = cross(point - corners[0], corners[2] - corners[0]) * inverse;
  const double l2 = cross(corners[1] - corners[0], point - corners[0]) * inverse;
  return {1.0 - l1 - l2, l1, l2};
}

}  // namespace brisance::contact
