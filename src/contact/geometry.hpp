// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Small plane-geometry helpers of the contact kernels: points, cross products, area moments and
/// barycentric coordinates. Header-only so that the narrow-phase loop inlines them.
#include <array>

namespace brisance::contact {

/// A point or vector in the plane [m], of one coordinate type: double, or a vector of lanes
/// (one pair per lane) in the batched narrow phase. Trivial, so that buffers of them are not
/// zeroed on every construction; write Point{} for the origin.
template <typename Real>
struct Vector2 {
  Real x;
  Real y;
};
/// A point or vector in the plane [m].
using Point = Vector2<double>;

template <typename Real>
constexpr Vector2<Real> operator+(Vector2<Real> a, Vector2<Real> b) {
  return {a.x + b.x, a.y + b.y};
}
template <typename Real>
constexpr Vector2<Real> operator-(Vector2<Real> a, Vector2<Real> b) {
  return {a.x - b.x, a.y - b.y};
}
/// Scaling by a double or by a value of the coordinate type.
template <typename Scale, typename Real>
constexpr Vector2<Real> operator*(Scale scale, Vector2<Real> a) {
  return {scale * a.x, scale * a.y};
}
template <typename Real>
constexpr Vector2<Real>& operator+=(Vector2<Real>& a, Vector2<Real> b) {
  a.x += b.x;
  a.y += b.y;
  return a;
}
template <typename Real>
constexpr Vector2<Real>& operator-=(Vector2<Real>& a, Vector2<Real> b) {
  a.x -= b.x;
  a.y -= b.y;
  return a;
}
/// Scalar cross product a × b = a_x b_y − a_y b_x [m²].
template <typename Real>
constexpr Real cross(Vector2<Real> a, Vector2<Real> b) {
  return a.x * b.y - a.y * b.x;
}
/// Dot product a · b.
template <typename Real>
constexpr Real dot(Vector2<Real> a, Vector2<Real> b) {
  return a.x * b.x + a.y * b.y;
}

/// The three corners of a triangle, counter-clockwise for a positive area.
template <typename Real>
using Corners = std::array<Vector2<Real>, 3>;
using TriangleCorners = Corners<double>;

/// Twice the signed area of a triangle, (p1 − p0) × (p2 − p0) [m²]; positive when counter-clockwise.
template <typename Real>
constexpr Real twice_signed_area(const Corners<Real>& corners) {
  return cross(corners[1] - corners[0], corners[2] - corners[0]);
}

/// Area A = ∫dA [m²] and first moment M = ∫P dA [m³] of a plane region.
template <typename Real>
struct BasicAreaMoment {
  Real area{};
  Vector2<Real> moment{};
};
using AreaMoment = BasicAreaMoment<double>;

/// Barycentric coordinates (λ₀, λ₁, λ₂) of point P in a triangle, Σλ = 1 (linear shape functions).
template <typename Real>
inline std::array<Real, 3> barycentric(const Corners<Real>& corners, Vector2<Real> point) {
  const Real inverse = 1.0 / twice_signed_area(corners);
  const Real l1 = cross(point - corners[0], corners[2] - corners[0]) * inverse;
  const Real l2 = cross(corners[1] - corners[0], point - corners[0]) * inverse;
  return {1.0 - l1 - l2, l1, l2};
}

}  // namespace brisance::contact
