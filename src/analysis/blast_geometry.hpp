// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Geometry of a bench blast in the plane (seed 004, Fig. 6), shared by both engines: the free
/// face, the row of charged holes, the burden B and the spacing S, which the blast metrics
/// (analysis/blast_metrics.hpp) measure against. It knows neither engine: the domain is a box or a
/// disc, the holes are circles.
///
/// - The free face is a side of the rectangular domain whose boundary is free (traction-free, so
///   the compressive wave reflects there as tension). With one free side it is that side; with
///   several, the one nearest the charged holes' centroid (the seed's burden is "the smallest
///   distance between the hole row and the free surface"); a scenario may name it.
/// - The hole row is the total-least-squares line through the charged holes' centres (the principal
///   axis of their scatter, which minimises the sum of squared perpendicular distances); a single
///   hole, or holes with no principal direction, gives the line through their centroid parallel to
///   the free face.
/// - `normal` is the row's unit normal on the free face's side: a point p lies at the signed
///   distance s = (p - p0) . normal in front of the row (s > 0 towards the face, s < 0 behind it,
///   into the rock left standing), and at u = (p - p0) . direction along it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace brisance::analysis {

/// Side indices of a rectangle, as the packing's vessel walls number them (a disc's outer side is 0).
enum RectangleSide : std::int32_t { side_bottom = 0, side_right = 1, side_top = 2, side_left = 3 };

/// Scenario names of the rectangle's sides, indexed by RectangleSide.
inline constexpr const char* rectangle_side_names[] = {"bottom", "right", "top", "left"};

/// A charged hole: centre and radius [m].
struct BlastHole {
  double x = 0.0, y = 0.0;
  double radius = 0.0;
};

/// A named plane free face: the line p . normal = offset, normal the outward unit normal.
struct FacePlane {
  std::string name;
  double normal_x = 0.0, normal_y = 0.0, offset = 0.0;
};

/// The rock domain as the geometry reads it: the box [x_min, x_max] x [y_min, y_max] of a
/// rectangle, or a disc (no plane free face), or a polygon with its free face named (a bench
/// section's face), `box` then bounding it.
struct BlastDomain {
  bool rectangle = true;
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;  ///< [m]
  std::optional<FacePlane> face{};                            ///< a polygon's named free face
  bool polygon = false;                                       ///< a polygon (without `face`: none named)

  static BlastDomain box(double x_min, double y_min, double x_max, double y_max) { return {true, x_min, y_min, x_max, y_max}; }
  static BlastDomain disc() { return {false, 0.0, 0.0, 0.0, 0.0}; }
};

/// A straight line through a point with a unit direction.
struct Line {
  double point_x = 0.0, point_y = 0.0;          ///< p0 [m]
  double direction_x = 1.0, direction_y = 0.0;  ///< unit
};

/// The total-least-squares line through the points: through their centroid along the principal
/// eigenvector of the scatter matrix S = sum (p - c)(p - c)^T, at the angle
/// theta = atan2(2 S_xy, S_xx - S_yy) / 2 (Pearson 1901). With one point, or a scatter with equal
/// eigenvalues (no principal direction), the direction is `fallback` (normalised). Needs >= 1 point.
Line least_squares_line(const std::vector<BlastHole>& holes, double fallback_x, double fallback_y);

/// The blast's geometry, or why it has none.
struct BlastGeometry {
  std::int32_t free_side = -1;            ///< RectangleSide of the free face; -1 when there is none (or a polygon's)
  std::string free_face;                  ///< its name
  std::string free_face_rule;             ///< how it was chosen, for summary.json
  Line row;                               ///< the hole row, p0 at the charged holes' centroid
  double normal_x = 0.0, normal_y = 0.0;  ///< unit normal of the row towards the free face
  double burden = 0.0;                    ///< B: the smallest distance from a charged hole's centre to the free face [m]
  double spacing = 0.0;                   ///< S: mean gap between neighbouring holes along the row (0 for one hole) [m]
  double row_start = 0.0, row_end = 0.0;  ///< extent of the hole centres along the row, u [m]
  std::string problem;                    ///< non-empty: why the free face or the row is undefined (the rest is unset)

  bool valid() const { return problem.empty(); }
  /// s = (p - p0) . normal: in front of the row (towards the free face) when positive [m].
  double ahead(double x, double y) const { return (x - row.point_x) * normal_x + (y - row.point_y) * normal_y; }
  /// u = (p - p0) . direction: position along the row [m].
  double along(double x, double y) const { return (x - row.point_x) * row.direction_x + (y - row.point_y) * row.direction_y; }
};

/// Largest angle between the hole row and the free face for which "behind the row, away from the
/// face" still has a meaning (a row at more than 45 degrees to the face runs towards it) [rad].
inline constexpr double largest_row_angle = 0.7853981633974483;

/// The geometry of a blast in `domain` with charged `holes`: `free_sides[k]` tells whether side k
/// (RectangleSide) is free; `requested` (a RectangleSide, or -1 for automatic) picks the free face.
/// Undefined (problem set) for a disc, without a charged hole, without a free side, or when the row
/// makes more than largest_row_angle with the free face. Throws InputError if `requested` names a
/// side that is not free (the scenario checks this first, at the key).
BlastGeometry blast_geometry(const BlastDomain& domain, const std::vector<BlastHole>& holes, const std::vector<bool>& free_sides,
                             std::int32_t requested = -1);

}  // namespace brisance::analysis
