// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/mesh_request.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "core/error.hpp"

namespace brisance::mesh {
namespace {

/// Estimated triangle count above which a request is taken for a unit mistake, not a mesh.
constexpr double max_estimated_triangles = 5.0e7;

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

/// Largest coordinate magnitude of a polygon [m], the scale of its round-off.
double extent(const std::vector<Point>& points) {
  double largest = 0.0;
  for (const Point& p : points) largest = std::max({largest, std::abs(p[0]), std::abs(p[1])});
  return largest;
}

/// Distance of rock between two holes [m], negative when they overlap.
double separation(const Hole& a, const Hole& b) {
  const bool a_circle = a.shape == Hole::Shape::circle, b_circle = b.shape == Hole::Shape::circle;
  if (a_circle && b_circle) return std::hypot(a.x - b.x, a.y - b.y) - 0.5 * (a.diameter + b.diameter);
  if (a_circle || b_circle) {
    const Hole& circle = a_circle ? a : b;
    const std::vector<Point> slot = slot_outline(a_circle ? b : a);
    const Point centre{circle.x, circle.y};
    if (point_in_polygon(centre, slot)) return -1.0;
    return distance_to_boundary(centre, slot) - 0.5 * circle.diameter;
  }
  const std::vector<Point> first = slot_outline(a), second = slot_outline(b);
  if (point_in_polygon(first[0], second) || point_in_polygon(second[0], first)) return -1.0;
  const double distance = boundary_distance(first, second);
  return distance > 0.0 ? distance : -1.0;
}

/// Distance from a closed slot to the outer boundary [m], negative when not inside.
double slot_clearance(const DomainShape& domain, const Hole& hole) {
  const std::vector<Point> corners = slot_outline(hole);
  if (domain.kind == DomainShape::Kind::disc) {
    double farthest = 0.0;  // a convex outline is farthest from the disc's centre at a corner
    for (const Point& c : corners) farthest = std::max(farthest, std::hypot(c[0], c[1]));
    return 0.5 * domain.diameter - farthest;
  }
  const OuterPolygon outer = outer_polygon(domain);
  for (const Point& c : corners)
    if (!point_in_polygon(c, outer.points)) return -1.0;
  return boundary_distance(corners, outer.points);
}

void validate_polygon(const DomainShape& domain) {
  const std::size_t n = domain.points.size();
  if (n < 3) throw InputError(fmt::format("mesh: a polygon needs at least 3 points, got {}", n));
  if (domain.side_names.size() != n)
    throw InputError(fmt::format("mesh: a polygon of {} points has {} sides and needs one side name per side, got {}", n, n,
                                 domain.side_names.size()));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(domain.points[i][0]) || !std::isfinite(domain.points[i][1]))
      throw InputError(fmt::format("mesh: polygon point {} is not finite", i + 1));
    if (domain.side_names[i].empty()) throw InputError(fmt::format("mesh: polygon side {} has an empty name", i + 1));
    const Point& next = domain.points[(i + 1) % n];
    if (domain.points[i] == next)
      throw InputError(fmt::format("mesh: polygon points {} and {} are the same point", i + 1, (i + 1) % n + 1));
  }
  if (const auto [i, j] = self_intersection(domain.points); i >= 0)
    throw InputError(fmt::format("mesh: the polygon crosses itself: side {} ({}) meets side {} ({})", i + 1,
                                 domain.side_names[static_cast<std::size_t>(i)], j + 1,
                                 domain.side_names[static_cast<std::size_t>(j)]));
}

}  // namespace

OuterPolygon outer_polygon(const DomainShape& domain) {
  OuterPolygon outer;
  if (domain.kind == DomainShape::Kind::rectangle) {
    const double w = 0.5 * domain.width, h = 0.5 * domain.height;
    outer.points = {{-w, -h}, {w, -h}, {w, h}, {-w, h}};
    outer.side_names = {"bottom", "right", "top", "left"};
    return outer;
  }
  outer.points = domain.points;
  outer.side_names = domain.side_names;
  if (signed_area(outer.points) < 0.0) {
    // Reversed, side k runs from old point n−1−k to old point n−2−k: the old side n−2−k.
    const std::size_t n = outer.points.size();
    std::reverse(outer.points.begin(), outer.points.end());
    for (std::size_t k = 0; k < n; ++k) outer.side_names[k] = domain.side_names[(2 * n - 2 - k) % n];
  }
  return outer;
}

void cut_open_slots(OuterPolygon& outer, const std::vector<Hole>& holes, double gap) {
  const std::vector<Point> original = outer.points;
  for (const Hole& hole : holes) {
    if (hole.shape != Hole::Shape::slot || !hole.open) continue;
    const double tolerance = 1e-9 * std::max(1.0, extent(outer.points));
    const Point collar{hole.x, hole.top};
    const std::size_t n = outer.points.size();
    std::size_t side = n;
    for (std::size_t i = 0; i < n && side == n; ++i)
      if (point_segment_distance(collar, outer.points[i], outer.points[(i + 1) % n]) <= tolerance) side = i;
    if (side == n)
      throw InputError(fmt::format("mesh: slot '{}' is open but its top ({:g}, {:g}) m lies on no side of the outer boundary",
                                   hole.name, hole.x, hole.top));
    const Point a = outer.points[side], b = outer.points[(side + 1) % n];
    const double run = b[0] - a[0];
    const double length = std::hypot(run, b[1] - a[1]);
    const double half = 0.5 * hole.diameter;
    // Where each wall meets the side, as the fraction along it; both strictly inside with a gap.
    const auto along = [&](double x) { return std::abs(run) > tolerance ? (x - a[0]) / run : -1.0; };
    double first = along(hole.x - half), second = along(hole.x + half);
    if (first > second) std::swap(first, second);
    const double margin = gap / length;
    if (!(first >= margin && second <= 1.0 - margin))
      throw InputError(
          fmt::format("mesh: the open top of slot '{}' must lie inside side {} ({}) with size_at_holes = {:g} m "
                      "to its ends",
                      hole.name, side + 1, outer.side_names[side], gap));
    const auto point_at = [&](double s) { return Point{a[0] + s * run, a[1] + s * (b[1] - a[1])}; };
    const Point top_first = point_at(first), top_second = point_at(second);
    const Point bottom_first{top_first[0], hole.bottom}, bottom_second{top_second[0], hole.bottom};
    if (!(hole.bottom < std::min(top_first[1], top_second[1]) - gap))
      throw InputError(
          fmt::format("mesh: slot '{}' must reach at least size_at_holes = {:g} m below its open top", hole.name, gap));
    // The walls may meet only the side they cut.
    for (std::size_t j = 0; j < n; ++j) {
      if (j == side) continue;
      const Point& c = outer.points[j];
      const Point& d = outer.points[(j + 1) % n];
      if (std::min({segment_distance(top_first, bottom_first, c, d), segment_distance(bottom_first, bottom_second, c, d),
                    segment_distance(bottom_second, top_second, c, d)}) < gap)
        throw InputError(fmt::format("mesh: slot '{}' comes closer than size_at_holes = {:g} m to side {} ({})", hole.name, gap,
                                     j + 1, outer.side_names[j]));
    }
    const std::string side_name = outer.side_names[side];
    const auto at = static_cast<std::ptrdiff_t>(side + 1);
    outer.points.insert(outer.points.begin() + at, {top_first, bottom_first, bottom_second, top_second});
    outer.side_names.insert(outer.side_names.begin() + at, {hole.name, hole.name, hole.name, side_name});
  }
  if (outer.points.size() != original.size())
    if (const auto [i, j] = self_intersection(outer.points); i >= 0)
      throw InputError(
          fmt::format("mesh: the open slots' notches cross the boundary or each other (sides {} and {})", i + 1, j + 1));
}

double clearance_to_outer(const DomainShape& domain, double x, double y, double radius) {
  switch (domain.kind) {
    case DomainShape::Kind::rectangle:
      return std::min(0.5 * domain.width - std::abs(x), 0.5 * domain.height - std::abs(y)) - radius;
    case DomainShape::Kind::disc: return 0.5 * domain.diameter - std::hypot(x, y) - radius;
    case DomainShape::Kind::polygon: {
      if (!point_in_polygon({x, y}, domain.points)) return -radius;
      return distance_to_boundary({x, y}, domain.points) - radius;
    }
  }
  return -radius;
}

void validate_request(const DomainShape& domain, const std::vector<Hole>& holes, const MeshSizing& sizing) {
  if (sizing.algorithm != 1 && sizing.algorithm != 5 && sizing.algorithm != 6)
    throw InputError(fmt::format("mesh algorithm {} is not one of Gmsh's 1 (MeshAdapt), 5 (Delaunay), 6 (frontal-Delaunay)",
                                 sizing.algorithm));
  double domain_area = 0.0;
  std::vector<std::string> outer_names;
  if (domain.kind == DomainShape::Kind::rectangle) {
    if (!positive(domain.width) || !positive(domain.height))
      throw InputError(
          fmt::format("mesh: the rectangle's width and height must be positive, got {:g} × {:g} m", domain.width, domain.height));
    domain_area = domain.width * domain.height;
    outer_names = {"left", "right", "bottom", "top"};
  } else if (domain.kind == DomainShape::Kind::disc) {
    if (!positive(domain.diameter))
      throw InputError(fmt::format("mesh: the disc's diameter must be positive, got {:g} m", domain.diameter));
    domain_area = 0.25 * std::numbers::pi * domain.diameter * domain.diameter;
    outer_names = {"outer"};
  } else {
    validate_polygon(domain);
    domain_area = std::abs(signed_area(domain.points));
    outer_names = domain.side_names;
  }
  if (!positive(sizing.size_max)) throw InputError(fmt::format("mesh: size_max must be positive, got {:g} m", sizing.size_max));
  if (!holes.empty() && (!positive(sizing.size_at_holes) || sizing.size_at_holes > sizing.size_max))
    throw InputError(fmt::format("mesh: size_at_holes must be positive and at most size_max ({:g} m), got {:g} m",
                                 sizing.size_max, sizing.size_at_holes));
  if (sizing.size_far != 0.0 && (!(sizing.size_far >= sizing.size_max) || !(sizing.refined_distance >= 0.0)))
    throw InputError(
        fmt::format("mesh: size_far must be at least size_max ({:g} m), got {:g} m, and refined_distance "
                    "not negative, got {:g} m",
                    sizing.size_max, sizing.size_far, sizing.refined_distance));
  if (domain_area / (0.433 * sizing.size_max * sizing.size_max) > max_estimated_triangles)
    throw InputError(
        fmt::format("mesh: size_max {:g} m would need over {:g} triangles for a {:g} m^2 domain; check "
                    "the units (sizes are in metres)",
                    sizing.size_max, max_estimated_triangles, domain_area));

  // A gap of one wall element keeps at least one row of triangles between neighbouring curves.
  const double gap = sizing.size_at_holes;
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const Hole& hole = holes[i];
    if (hole.name.empty()) throw InputError(fmt::format("mesh: hole {} has no name", i + 1));
    if (std::find(outer_names.begin(), outer_names.end(), hole.name) != outer_names.end())
      throw InputError(fmt::format("mesh: hole '{}' has the name of an outer boundary group", hole.name));
    if (!positive(hole.diameter))
      throw InputError(fmt::format("mesh: hole '{}' must have a positive {}, got {:g} m", hole.name,
                                   hole.shape == Hole::Shape::slot ? "width" : "diameter", hole.diameter));
    if (!std::isfinite(hole.x) || !std::isfinite(hole.y))
      throw InputError(fmt::format("mesh: hole '{}' has a non-finite centre", hole.name));
    if (hole.shape == Hole::Shape::slot) {
      if (!(std::isfinite(hole.bottom) && std::isfinite(hole.top) && hole.top - hole.bottom >= gap))
        throw InputError(
            fmt::format("mesh: slot '{}' must have its top at least size_at_holes = {:g} m above its bottom, "
                        "got bottom {:g} m, top {:g} m",
                        hole.name, gap, hole.bottom, hole.top));
      if (hole.open && domain.kind == DomainShape::Kind::disc)
        throw InputError(fmt::format("mesh: slot '{}' is open, which needs a rectangle or polygon domain", hole.name));
      if (!hole.open) {
        const double clearance = slot_clearance(domain, hole);
        if (clearance < gap)
          throw InputError(
              fmt::format("mesh: slot '{}' (x {:g} m, from y {:g} to {:g} m, width {:g} m) is not inside the domain "
                          "with a gap of at least size_at_holes = {:g} m to its outer boundary",
                          hole.name, hole.x, hole.bottom, hole.top, hole.diameter, gap));
      }
    } else {
      const double clearance = clearance_to_outer(domain, hole.x, hole.y, 0.5 * hole.diameter);
      if (clearance < gap)
        throw InputError(
            fmt::format("mesh: hole '{}' (centre ({:g}, {:g}) m, diameter {:g} m) is not inside the domain "
                        "with a gap of at least size_at_holes = {:g} m to its outer boundary (gap {:g} m)",
                        hole.name, hole.x, hole.y, hole.diameter, gap, clearance));
    }
    for (std::size_t j = 0; j < i; ++j) {
      const Hole& other = holes[j];
      if (other.name == hole.name) throw InputError(fmt::format("mesh: two holes are named '{}'", hole.name));
      const double rock = separation(hole, other);
      if (rock < 0.0) throw InputError(fmt::format("mesh: holes '{}' and '{}' overlap", other.name, hole.name));
      if (rock < gap)
        throw InputError(fmt::format("mesh: holes '{}' and '{}' are {:g} m apart, closer than size_at_holes = {:g} m", other.name,
                                     hole.name, rock, gap));
    }
  }
  // The open slots' notches are checked as they are cut.
  if (domain.kind != DomainShape::Kind::disc) {
    OuterPolygon outer = outer_polygon(domain);
    cut_open_slots(outer, holes, gap);
  }
}

}  // namespace brisance::mesh
