// SPDX-License-Identifier: GPL-3.0-or-later
// The actinomorphic zone around a hole (mesh/radial_pattern.hpp): straight rays of radial edges,
// rings whose node count only doubles, the annulus's area exactly, triangles of good shape; and the
// zone inside a Gmsh mesh: conforming (every interior edge shared by two triangles), the wall a
// boundary group of the zone's wall ring, the jitter leaving the zone alone.
#include "mesh/radial_pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "mesh/mesh_jitter.hpp"
#include "mesh_test_support.hpp"

namespace brisance::mesh {
namespace {

const Hole hole{"blasthole", 0.3, -0.2, 0.1};
const MeshSizing sizing{0.01, 0.04, 0.0, 0.0};

/// Area of the regular polygon with `n` corners on a circle of radius r.
double polygon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n); }

TEST(RadialZone, RaysRingsAndArea) {
  const RadialZone zone = radial_zone(hole, sizing, 0.6);
  ASSERT_GE(zone.rings.size(), 3u);
  EXPECT_GE(zone.ring_radius.back(), 0.6);
  EXPECT_EQ(zone.wall().size() % 4, 0u) << "rays along both axes";
  EXPECT_EQ(zone.wall().size(), 32u) << "2π 50 mm / 10 mm = 31.4, rounded up to a multiple of 4";
  for (std::size_t k = 0; k < zone.rings.size(); ++k)
    for (const std::int32_t node : zone.rings[k])
      EXPECT_NEAR(std::hypot(zone.x[node] - hole.x, zone.y[node] - hole.y), zone.ring_radius[k], 1e-12);
  // Every node continues straight outwards: the next ring has a node at the same angle (the ring
  // keeps its count or doubles it), so each ray is a line of radial edges to the outer ring.
  for (std::size_t k = 0; k + 1 < zone.rings.size(); ++k) {
    const auto& inner = zone.rings[k];
    const auto& outer = zone.rings[k + 1];
    ASSERT_TRUE(outer.size() == inner.size() || outer.size() == 2 * inner.size()) << "ring " << k;
    const std::size_t stride = outer.size() / inner.size();
    for (std::size_t i = 0; i < inner.size(); ++i) {
      const double a = std::atan2(zone.y[inner[i]] - hole.y, zone.x[inner[i]] - hole.x);
      const double b = std::atan2(zone.y[outer[stride * i]] - hole.y, zone.x[outer[stride * i]] - hole.x);
      EXPECT_NEAR(std::remainder(a - b, 2.0 * std::numbers::pi), 0.0, 1e-12) << "ring " << k << " node " << i;
    }
  }
  // The triangles tile the annulus between the wall and the outer polygons exactly.
  double area = 0.0, smallest_angle_seen = std::numbers::pi;
  for (const auto& t : zone.triangles) {
    const double doubled = (zone.x[t[1]] - zone.x[t[0]]) * (zone.y[t[2]] - zone.y[t[0]]) -
                           (zone.x[t[2]] - zone.x[t[0]]) * (zone.y[t[1]] - zone.y[t[0]]);
    EXPECT_GT(doubled, 0.0) << "counter-clockwise";
    area += 0.5 * doubled;
    smallest_angle_seen = std::min(
        smallest_angle_seen, smallest_angle(zone.x[t[0]], zone.y[t[0]], zone.x[t[1]], zone.y[t[1]], zone.x[t[2]], zone.y[t[2]]));
  }
  const double expected = polygon_area(static_cast<int>(zone.outer().size()), zone.ring_radius.back()) -
                          polygon_area(static_cast<int>(zone.wall().size()), zone.ring_radius.front());
  EXPECT_NEAR(area, expected, 1e-12 * expected);
  // Square cells split in two (≈ 45°) and the doubling rings' three triangles (≈ 30°).
  EXPECT_GT(smallest_angle_seen * 180.0 / std::numbers::pi, 28.0);
}

TEST(RadialZone, RefusesAZoneInsideTheWall) { EXPECT_THROW(radial_zone(hole, sizing, 0.055), InputError); }

TEST(RadialZone, FillsItsPlaceInAGmshMesh) {
  MeshSizing radial = sizing;
  radial.radial_radius = 0.5;
  const TriangleMesh mesh = generate_mesh({DomainShape::Kind::rectangle, 2.0, 1.6, 0.0}, {hole}, radial);
  testing::expect_counter_clockwise(mesh);
  // Conforming: every edge is shared by two triangles, except the boundary edges (one each).
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  std::size_t single = 0;
  for (const auto& [edge, count] : uses) {
    ASSERT_LE(count, 2);
    single += count == 1;
  }
  EXPECT_EQ(single, mesh.boundary_edges.size());
  // The wall is the zone's wall ring: 32 edges on the circle; no temporary group is left.
  const auto counts = testing::group_edge_counts(mesh);
  EXPECT_EQ(counts.at("blasthole"), 32);
  EXPECT_EQ(mesh.find_boundary(radial_zone_group(hole)), -1);
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) area += 0.5 * testing::doubled_area(mesh, t);
  EXPECT_NEAR(area, 2.0 * 1.6 - polygon_area(32, 0.05), 1e-9);
}

TEST(RadialZone, ZonesMustFitTheDomain) {
  MeshSizing radial = sizing;
  radial.radial_radius = 0.75;  // the rectangle's edge is 0.6 m below the hole
  EXPECT_THROW(generate_mesh({DomainShape::Kind::rectangle, 2.0, 1.6, 0.0}, {hole}, radial), InputError);
}

TEST(RadialZone, JitterLeavesPinnedNodesAlone) {
  MeshSizing radial = sizing;
  radial.radial_radius = 0.4;
  const TriangleMesh before = generate_mesh({DomainShape::Kind::rectangle, 2.0, 1.6, 0.0}, {hole}, radial);
  TriangleMesh after = before;
  const double outer = radial_zone(hole, radial, radial.radial_radius).ring_radius.back();
  std::vector<std::uint8_t> pinned(before.node_count(), 0);
  for (std::size_t n = 0; n < before.node_count(); ++n)
    pinned[n] = std::hypot(before.x[n] - hole.x, before.y[n] - hole.y) <= outer * (1.0 + 1e-9);
  const JitterResult result = jitter_nodes(after, 0.3, 7, default_jitter_angle_floor, pinned);
  EXPECT_GT(result.moved, 100u);
  for (std::size_t n = 0; n < before.node_count(); ++n) {
    if (!pinned[n]) continue;
    EXPECT_EQ(after.x[n], before.x[n]) << "node " << n;
    EXPECT_EQ(after.y[n], before.y[n]) << "node " << n;
  }
}

}  // namespace
}  // namespace brisance::mesh
