// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/blast_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace brisance::analysis {
namespace {

/// Outward unit normal of side k and its offset: the side is the line p . normal = offset.
struct SidePlane {
  double normal_x, normal_y, offset;
};

SidePlane side_plane(const BlastDomain& domain, std::int32_t side) {
  switch (side) {
    case side_bottom: return {0.0, -1.0, -domain.y_min};
    case side_right: return {1.0, 0.0, domain.x_max};
    case side_top: return {0.0, 1.0, domain.y_max};
    default: return {-1.0, 0.0, -domain.x_min};
  }
}

/// Distance from (x, y) inside the rectangle to side k [m].
double distance_to_side(const SidePlane& plane, double x, double y) {
  return plane.offset - (x * plane.normal_x + y * plane.normal_y);
}

/// The hole row of `geometry` against its free face: the row through the holes, its normal
/// towards the face, the burden and the spacing (or the problem, for a row at more than 45° to the face).
BlastGeometry with_row(BlastGeometry geometry, const SidePlane& face, const std::vector<BlastHole>& holes) {
  // A single hole's row runs parallel to the face: along the face's tangent (-n_y, n_x).
  geometry.row = least_squares_line(holes, -face.normal_y, face.normal_x);
  geometry.normal_x = -geometry.row.direction_y, geometry.normal_y = geometry.row.direction_x;
  double facing = geometry.normal_x * face.normal_x + geometry.normal_y * face.normal_y;
  if (facing < 0.0) geometry.normal_x = -geometry.normal_x, geometry.normal_y = -geometry.normal_y, facing = -facing;
  if (facing < std::cos(largest_row_angle) - 1e-12) {
    geometry.problem = fmt::format(
        "the hole row makes {:.1f} degrees with the free face '{}' (more than 45): no "
        "side of the row faces away from it",
        std::acos(std::min(1.0, facing)) * 180.0 / std::numbers::pi, geometry.free_face);
    return geometry;
  }
  std::vector<double> along;
  geometry.burden = std::numeric_limits<double>::infinity();
  for (const BlastHole& hole : holes) {
    along.push_back(geometry.along(hole.x, hole.y));
    geometry.burden = std::min(geometry.burden, distance_to_side(face, hole.x, hole.y));
  }
  const auto [low, high] = std::minmax_element(along.begin(), along.end());
  geometry.row_start = *low, geometry.row_end = *high;
  geometry.spacing = holes.size() > 1 ? (*high - *low) / static_cast<double>(holes.size() - 1) : 0.0;
  return geometry;
}

/// A polygon's blast geometry against its named face (the rule is always the name).
BlastGeometry polygon_blast_geometry(const FacePlane& face, const std::vector<BlastHole>& holes) {
  BlastGeometry geometry;
  geometry.free_face = face.name;
  geometry.free_face_rule = "named by [blast] free_face";
  return with_row(geometry, {face.normal_x, face.normal_y, face.offset}, holes);
}

}  // namespace

Line least_squares_line(const std::vector<BlastHole>& holes, double fallback_x, double fallback_y) {
  Line line;
  const double count = static_cast<double>(holes.size());
  for (const BlastHole& hole : holes) line.point_x += hole.x / count, line.point_y += hole.y / count;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const BlastHole& hole : holes) {
    const double dx = hole.x - line.point_x, dy = hole.y - line.point_y;
    sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
  }
  // The eigenvalues differ by sqrt((S_xx - S_yy)^2 + 4 S_xy^2); when that is round-off of the trace
  // (one point, or e.g. the corners of a square) no direction is preferred.
  const double split = std::hypot(sxx - syy, 2.0 * sxy);
  if (split > 1e-12 * (sxx + syy) && split > 0.0) {
    const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    line.direction_x = std::cos(angle), line.direction_y = std::sin(angle);
  } else {
    const double length = std::hypot(fallback_x, fallback_y);
    line.direction_x = fallback_x / length, line.direction_y = fallback_y / length;
  }
  return line;
}

BlastGeometry blast_geometry(const BlastDomain& domain, const std::vector<BlastHole>& holes, const std::vector<bool>& free_sides,
                             std::int32_t requested) {
  BlastGeometry geometry;
  if (domain.polygon && !domain.face) {
    geometry.problem = "a polygon's free face must be named by [blast] free_face (the side the burden is measured to)";
    return geometry;
  }
  if (!domain.rectangle) {
    geometry.problem = "a disc has no plane free face to measure the burden and the back-break from";
    return geometry;
  }
  if (holes.empty()) {
    geometry.problem = "no charged hole, so no hole row";
    return geometry;
  }
  double centre_x = 0.0, centre_y = 0.0;
  for (const BlastHole& hole : holes) centre_x += hole.x, centre_y += hole.y;
  centre_x /= static_cast<double>(holes.size()), centre_y /= static_cast<double>(holes.size());
  if (domain.face) return polygon_blast_geometry(*domain.face, holes);
  auto is_free = [&free_sides](std::int32_t side) {
    return side >= 0 && static_cast<std::size_t>(side) < free_sides.size() && free_sides[side];
  };
  if (requested >= 0) {
    if (!is_free(requested))
      throw InputError(fmt::format("blast: the free face '{}' is not a free side", rectangle_side_names[requested]));
    geometry.free_side = requested;
    geometry.free_face_rule = "named by [blast] free_face";
  } else {
    int free_count = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::int32_t side = side_bottom; side <= side_left; ++side) {
      if (!is_free(side)) continue;
      ++free_count;
      const double distance = distance_to_side(side_plane(domain, side), centre_x, centre_y);
      if (distance < nearest) nearest = distance, geometry.free_side = side;  // ties: the first side
    }
    if (free_count == 0) {
      geometry.problem = "no side of the domain is free, so there is no free face";
      return geometry;
    }
    geometry.free_face_rule = free_count == 1 ? "the only free side" : "the free side nearest the charged holes";
  }
  geometry.free_face = rectangle_side_names[geometry.free_side];
  return with_row(geometry, side_plane(domain, geometry.free_side), holes);
}

}  // namespace brisance::analysis
