// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/fracture_reach.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace brisance::analysis {
namespace {

/// Union–find over mesh vertices followed by extra nodes (holes, surfaces).
class Components {
public:
  explicit Components(std::size_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::int32_t find(std::int32_t node) {
    while (parent_[node] != node) node = parent_[node] = parent_[parent_[node]];
    return node;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::int32_t> parent_;
};

struct Point {
  double x, y;
};

double cross(const Point& o, const Point& a, const Point& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Area of the convex hull of the points (Andrew's monotone chain) [m²].
double convex_hull_area(std::vector<Point> points) {
  if (points.size() < 3) return 0.0;
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    const Point& p = points[i];
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  double twice_area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point& a = hull[i];
    const Point& b = hull[(i + 1) % hull.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * std::abs(twice_area);
}

/// Distance from a point to a segment [m].
double segment_distance(const Point& p, const std::array<double, 4>& s) {
  const double dx = s[2] - s[0], dy = s[3] - s[1];
  const double length_squared = dx * dx + dy * dy;
  double u = length_squared > 0.0 ? ((p.x - s[0]) * dx + (p.y - s[1]) * dy) / length_squared : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(p.x - (s[0] + u * dx), p.y - (s[1] + u * dy));
}

void check_sizes(const JointLayout& joints, std::span<const std::uint8_t> broken) {
  if (joints.segment.size() != joints.vertices.size() || broken.size() != joints.vertices.size())
    throw std::invalid_argument("fracture reach: joint layout and broken flags differ in size");
}

/// Components over broken joints, hole walls (node V + h) and, optionally, surfaces (V + H + s).
Components crack_components(const JointLayout& joints, std::span<const std::uint8_t> broken, std::span<const HoleOutline> holes,
                            std::span<const SurfaceOutline> surfaces) {
  const auto hole_base = joints.vertex_count, surface_base = hole_base + static_cast<std::int32_t>(holes.size());
  Components components(static_cast<std::size_t>(surface_base) + surfaces.size());
  for (std::size_t h = 0; h < holes.size(); ++h)
    for (const std::int32_t v : holes[h].wall_vertices) components.unite(hole_base + static_cast<std::int32_t>(h), v);
  for (std::size_t s = 0; s < surfaces.size(); ++s)
    for (const std::int32_t v : surfaces[s].vertices) components.unite(surface_base + static_cast<std::int32_t>(s), v);
  for (std::size_t j = 0; j < broken.size(); ++j)
    if (broken[j]) components.unite(joints.vertices[j][0], joints.vertices[j][1]);
  return components;
}

/// The crack rose and harmonics of a hole's main cracks beyond its crushed zone (HoleReach).
void crack_rose(const JointLayout& joints, std::span<const std::uint8_t> broken, Components& components, std::int32_t root,
                const HoleOutline& hole, HoleReach& reach) {
  double total = 0.0;
  std::complex<double> sum_2{}, sum_6{};
  for (std::size_t j = 0; j < broken.size(); ++j) {
    if (!broken[j] || components.find(joints.vertices[j][0]) != root) continue;
    const auto& s = joints.segment[j];
    const double dx = 0.5 * (s[0] + s[2]) - hole.centre_x, dy = 0.5 * (s[1] + s[3]) - hole.centre_y;
    if (std::hypot(dx, dy) <= reach.crushed_radius) continue;
    const double length = std::hypot(s[2] - s[0], s[3] - s[1]);
    const double angle = std::atan2(dy, dx) + (dy < 0.0 ? 2.0 * M_PI : 0.0);  // [0, 2π)
    const int sector = std::min(HoleReach::sectors - 1, static_cast<int>(angle / (2.0 * M_PI / HoleReach::sectors)));
    reach.sector_length[sector] += length;
    total += length;
    sum_2 += length * std::polar(1.0, 2.0 * angle);
    sum_6 += length * std::polar(1.0, 6.0 * angle);
  }
  if (total <= 0.0) return;
  reach.harmonic_2 = std::abs(sum_2) / total;
  reach.harmonic_2_direction = 0.5 * std::arg(sum_2) + (std::arg(sum_2) < 0.0 ? M_PI : 0.0);
  reach.harmonic_6 = std::abs(sum_6) / total;
}

}  // namespace

std::vector<HoleReach> hole_reach(const JointLayout& joints, std::span<const std::uint8_t> broken,
                                  std::span<const HoleOutline> holes) {
  check_sizes(joints, broken);
  Components components = crack_components(joints, broken, holes, {});
  std::vector<HoleReach> result(holes.size());
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const HoleOutline& hole = holes[h];
    HoleReach& reach = result[h];
    const std::int32_t root = components.find(joints.vertex_count + static_cast<std::int32_t>(h));
    std::vector<std::uint8_t> on_wall(static_cast<std::size_t>(joints.vertex_count), 0);
    for (const std::int32_t v : hole.wall_vertices) on_wall[v] = 1;
    // The hole itself, as a 64-gon, so that a hole without cracks measures its own radius.
    std::vector<Point> points;
    for (int k = 0; k < 64; ++k)
      points.push_back({hole.centre_x + hole.radius * std::cos(2.0 * M_PI * k / 64.0),
                        hole.centre_y + hole.radius * std::sin(2.0 * M_PI * k / 64.0)});
    reach.reach_plus_x = reach.reach_minus_x = reach.reach_plus_y = reach.reach_minus_y = hole.radius;
    reach.axial_plus_x = reach.axial_minus_x = reach.axial_plus_y = reach.axial_minus_y = hole.radius;
    // Half the distance to the nearest other hole: the half-width of the axial bands.
    double band = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < holes.size(); ++k)
      if (k != h) band = std::min(band, 0.5 * std::hypot(holes[k].centre_x - hole.centre_x, holes[k].centre_y - hole.centre_y));
    auto nearest_is_this = [&](const Point p) {
      const double own = std::hypot(p.x - hole.centre_x, p.y - hole.centre_y);
      for (std::size_t k = 0; k < holes.size(); ++k)
        if (k != h && std::hypot(p.x - holes[k].centre_x, p.y - holes[k].centre_y) < own) return false;
      return true;
    };
    double wall_joint_length = 0.0;
    int wall_joints = 0;
    std::vector<std::pair<double, double>> crack_radii;  // (midpoint radius, length) of the main cracks
    for (std::size_t j = 0; j < broken.size(); ++j) {
      const auto& s = joints.segment[j];
      if (on_wall[joints.vertices[j][0]] || on_wall[joints.vertices[j][1]])
        wall_joint_length += std::hypot(s[2] - s[0], s[3] - s[1]), ++wall_joints;
      if (!broken[j] || components.find(joints.vertices[j][0]) != root) continue;
      ++reach.main_cracks;
      reach.main_crack_length += std::hypot(s[2] - s[0], s[3] - s[1]);
      crack_radii.push_back({std::hypot(0.5 * (s[0] + s[2]) - hole.centre_x, 0.5 * (s[1] + s[3]) - hole.centre_y),
                             std::hypot(s[2] - s[0], s[3] - s[1])});
      for (const Point p : {Point{s[0], s[1]}, Point{s[2], s[3]}}) {
        points.push_back(p);
        const double dx = p.x - hole.centre_x, dy = p.y - hole.centre_y, r = std::hypot(dx, dy);
        if (std::abs(dy) <= dx) reach.reach_plus_x = std::max(reach.reach_plus_x, r);
        if (std::abs(dy) <= -dx) reach.reach_minus_x = std::max(reach.reach_minus_x, r);
        if (std::abs(dx) <= dy) reach.reach_plus_y = std::max(reach.reach_plus_y, r);
        if (std::abs(dx) <= -dy) reach.reach_minus_y = std::max(reach.reach_minus_y, r);
        if (!nearest_is_this(p)) continue;
        if (std::abs(dy) <= band) {
          reach.axial_plus_x = std::max(reach.axial_plus_x, dx);
          reach.axial_minus_x = std::max(reach.axial_minus_x, -dx);
        }
        if (std::abs(dx) <= band) {
          reach.axial_plus_y = std::max(reach.axial_plus_y, dy);
          reach.axial_minus_y = std::max(reach.axial_minus_y, -dy);
        }
      }
    }
    reach.equivalent_radius = std::sqrt(convex_hull_area(std::move(points)) / M_PI);
    reach.radius_90 = hole.radius;
    std::sort(crack_radii.begin(), crack_radii.end());
    double cumulative = 0.0;
    for (const auto& [radius, length] : crack_radii) {
      cumulative += length;
      if (cumulative >= 0.9 * reach.main_crack_length * (1.0 - 1e-12)) {
        reach.radius_90 = std::max(hole.radius, radius);
        break;
      }
    }

    // Crushed zone: rings one wall-element size wide, outwards while half the joint length is broken.
    reach.crushed_radius = hole.radius;
    if (wall_joints == 0) continue;
    const double ring = wall_joint_length / wall_joints;
    constexpr int rings = 64;
    std::vector<double> total(rings, 0.0), cracked(rings, 0.0);
    for (std::size_t j = 0; j < broken.size(); ++j) {
      const auto& s = joints.segment[j];
      const double r = std::hypot(0.5 * (s[0] + s[2]) - hole.centre_x, 0.5 * (s[1] + s[3]) - hole.centre_y);
      const double index = std::floor((r - hole.radius) / ring);
      if (index < 0.0 || index >= rings) continue;
      const double length = std::hypot(s[2] - s[0], s[3] - s[1]);
      total[static_cast<std::size_t>(index)] += length;
      if (broken[j]) cracked[static_cast<std::size_t>(index)] += length;
    }
    int crushed = 0;
    while (crushed < rings && total[crushed] > 0.0 && cracked[crushed] >= 0.5 * total[crushed]) ++crushed;
    reach.crushed_radius = hole.radius + crushed * ring;
    crack_rose(joints, broken, components, root, hole, reach);
  }
  return result;
}

std::vector<std::uint8_t> in_crushed_zone(const JointLayout& joints, std::span<const HoleOutline> holes,
                                          std::span<const HoleReach> reach) {
  if (reach.size() != holes.size()) throw std::invalid_argument("in_crushed_zone: holes and reach differ in number");
  std::vector<std::uint8_t> inside(joints.segment.size(), 0);
  for (std::size_t j = 0; j < joints.segment.size(); ++j) {
    const auto& s = joints.segment[j];
    const double x = 0.5 * (s[0] + s[2]), y = 0.5 * (s[1] + s[3]);
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t hole = 0;
    for (std::size_t h = 0; h < holes.size(); ++h)
      if (const double d = std::hypot(x - holes[h].centre_x, y - holes[h].centre_y); d < nearest) nearest = d, hole = h;
    inside[j] = !holes.empty() && nearest <= reach[hole].crushed_radius;
  }
  return inside;
}

std::vector<double> damage_depth(const JointLayout& joints, std::span<const std::uint8_t> broken,
                                 std::span<const HoleOutline> holes, std::span<const SurfaceOutline> surfaces) {
  check_sizes(joints, broken);
  Components components = crack_components(joints, broken, holes, surfaces);
  const std::int32_t hole_base = joints.vertex_count, surface_base = hole_base + static_cast<std::int32_t>(holes.size());
  std::vector<std::int32_t> hole_roots;
  for (std::size_t h = 0; h < holes.size(); ++h) hole_roots.push_back(components.find(hole_base + static_cast<std::int32_t>(h)));
  std::vector<double> depth(surfaces.size(), 0.0);
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const std::int32_t surface_root = components.find(surface_base + static_cast<std::int32_t>(s));
    for (std::size_t j = 0; j < broken.size(); ++j) {
      if (!broken[j]) continue;
      const std::int32_t root = components.find(joints.vertices[j][0]);
      if (root != surface_root && std::find(hole_roots.begin(), hole_roots.end(), root) == hole_roots.end()) continue;
      const auto& segment = joints.segment[j];
      for (const Point p : {Point{segment[0], segment[1]}, Point{segment[2], segment[3]}}) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& edge : surfaces[s].edges) nearest = std::min(nearest, segment_distance(p, edge));
        if (std::isfinite(nearest)) depth[s] = std::max(depth[s], nearest);
      }
    }
  }
  return depth;
}

}  // namespace brisance::analysis
