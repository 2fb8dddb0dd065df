// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/radial_pattern.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace brisance::mesh {
namespace {

/// A ring's spacing above this multiple of the graded size doubles the next ring's node count.
constexpr double doubling_threshold = 1.4;

}  // namespace

RadialZone radial_zone(const Hole& hole, const MeshSizing& sizing, double radius) {
  const double wall_radius = 0.5 * hole.diameter;
  if (!(radius >= wall_radius + sizing.size_at_holes))
    throw InputError(
        fmt::format("mesh: the radial zone of hole '{}' must reach at least size_at_holes = {:g} m beyond its wall (radius {:g} "
                    "m), got {:g} m",
                    hole.name, sizing.size_at_holes, wall_radius, radius));
  auto graded_size = [&](double r) {
    return std::min(sizing.size_max, sizing.size_at_holes + size_growth_rate * (r - wall_radius));
  };

  RadialZone zone;
  int count = static_cast<int>(std::ceil(2.0 * std::numbers::pi * wall_radius / sizing.size_at_holes / 4.0)) * 4;
  count = std::max(count, 8);
  double r = wall_radius;
  auto add_ring = [&](double ring_radius, int nodes) {
    std::vector<std::int32_t> ring;
    for (int i = 0; i < nodes; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / nodes;
      ring.push_back(static_cast<std::int32_t>(zone.x.size()));
      zone.x.push_back(hole.x + ring_radius * std::cos(angle));
      zone.y.push_back(hole.y + ring_radius * std::sin(angle));
    }
    zone.rings.push_back(std::move(ring));
    zone.ring_radius.push_back(ring_radius);
  };
  add_ring(r, count);
  while (r < radius) {
    const double spacing = 2.0 * std::numbers::pi * r / count;
    const double next = r + spacing;
    const bool doubles = 2.0 * std::numbers::pi * next / count > doubling_threshold * graded_size(next);
    const std::vector<std::int32_t> inner = zone.rings.back();
    const std::size_t ring_index = zone.rings.size();
    add_ring(next, doubles ? 2 * count : count);
    const std::vector<std::int32_t>& outer = zone.rings.back();
    for (int i = 0; i < count; ++i) {
      const std::int32_t a = inner[i], b = inner[(i + 1) % count];
      if (doubles) {
        // Inner segment a–b under outer nodes 2i, 2i+1 (between the rays), 2i+2.
        const std::int32_t p = outer[2 * i], q = outer[2 * i + 1], s = outer[(2 * i + 2) % (2 * count)];
        zone.triangles.push_back({a, p, q});
        zone.triangles.push_back({a, q, b});
        zone.triangles.push_back({b, q, s});
      } else {
        const std::int32_t c = outer[(i + 1) % count], d = outer[i];
        // Chessboard diagonals: a–c on even cells, b–d on odd ones (cells alternate along the ring
        // and from ring to ring; with count a multiple of 4 the ring closes on the pattern).
        // The cell a → d → c → b runs counter-clockwise (a, b inner; d, c outer).
        if ((i + ring_index) % 2 == 0) {
          zone.triangles.push_back({a, d, c});
          zone.triangles.push_back({a, c, b});
        } else {
          zone.triangles.push_back({a, d, b});
          zone.triangles.push_back({b, d, c});
        }
      }
    }
    if (doubles) count *= 2;
    r = next;
  }
  return zone;
}

std::string radial_zone_group(const Hole& hole) { return "radial_zone:" + hole.name; }

void insert_radial_zone(TriangleMesh& mesh, const Hole& hole, const RadialZone& zone) {
  const std::int32_t group = mesh.find_boundary(radial_zone_group(hole));
  if (group < 0)
    throw Error(ExitCode::failure, fmt::format("mesh: the radial zone of hole '{}' has no place in the mesh", hole.name));
  // The outer ring's nodes are Gmsh's points of the polygon: the same coordinates to round-off.
  std::vector<std::int32_t> group_nodes;
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e)
    if (mesh.boundary_edge_group[e] == group)
      group_nodes.insert(group_nodes.end(), mesh.boundary_edges[e].begin(), mesh.boundary_edges[e].end());
  std::vector<std::int32_t> index(zone.x.size(), -1);
  const double tolerance = 1e-9 * zone.ring_radius.back();
  for (const std::int32_t node : zone.outer()) {
    for (const std::int32_t candidate : group_nodes)
      if (std::hypot(mesh.x[candidate] - zone.x[node], mesh.y[candidate] - zone.y[node]) <= tolerance) {
        index[node] = candidate;
        break;
      }
    if (index[node] < 0)
      throw Error(ExitCode::failure,
                  fmt::format("mesh: the radial zone of hole '{}' does not meet the mesh around it at ({:g}, {:g})", hole.name,
                              zone.x[node], zone.y[node]));
  }
  for (std::size_t node = 0; node < zone.x.size(); ++node) {
    if (index[node] >= 0) continue;
    index[node] = static_cast<std::int32_t>(mesh.x.size());
    mesh.x.push_back(zone.x[node]);
    mesh.y.push_back(zone.y[node]);
  }
  for (const auto& t : zone.triangles) mesh.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  // The group becomes the wall: clockwise around the hole, so that the rock lies on the left.
  std::vector<std::array<std::int32_t, 2>> edges;
  std::vector<std::int32_t> edge_groups;
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e)
    if (mesh.boundary_edge_group[e] != group)
      edges.push_back(mesh.boundary_edges[e]), edge_groups.push_back(mesh.boundary_edge_group[e]);
  const std::vector<std::int32_t>& wall = zone.wall();
  for (std::size_t i = 0; i < wall.size(); ++i) {
    edges.push_back({index[wall[(i + 1) % wall.size()]], index[wall[i]]});
    edge_groups.push_back(group);
  }
  mesh.boundary_edges = std::move(edges);
  mesh.boundary_edge_group = std::move(edge_groups);
  mesh.boundary_names[group] = hole.name;
}

}  // namespace brisance::mesh
