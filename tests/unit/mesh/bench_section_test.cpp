// SPDX-License-Identifier: GPL-3.0-or-later
/// Polygon domains (bench sections) and slot holes: the geometry checks and Gmsh meshes of them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/mesh_generator.hpp"
#include "mesh/mesh_request.hpp"
#include "mesh/planar_geometry.hpp"
#include "mesh_test_support.hpp"

namespace brisance::mesh {
namespace {

using testing::doubled_area;
using testing::expect_counter_clockwise;
using testing::expect_outward_normals;
using testing::group_lengths;

double mesh_area(const TriangleMesh& mesh) {
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) total += 0.5 * doubled_area(mesh, t);
  return total;
}

/// A bench in elevation, given clockwise: rock below y = 10 behind the face x = 4, below y = 0 in
/// front of it, 3 m deep under the floor.
DomainShape bench() {
  DomainShape domain;
  domain.kind = DomainShape::Kind::polygon;
  domain.points = {{-6.0, -3.0}, {-6.0, 10.0}, {4.0, 10.0}, {4.0, 0.0}, {9.0, 0.0}, {9.0, -3.0}};
  domain.side_names = {"back", "top", "face", "floor", "front", "bottom"};
  return domain;
}

TEST(PlanarGeometry, AreaDistancesAndCrossings) {
  const std::vector<Point> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signed_area(square), 4.0);
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {0, 2}, {2, 2}, {2, 0}}), -4.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({1, 1}, {0, 0}, {2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({3, 4}, {0, 0}, {-2, 0}), 5.0);  // beyond the end
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {2, 0}, {3, 1}));  // touching at an end
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
  EXPECT_DOUBLE_EQ(segment_distance({0, 0}, {1, 0}, {2, 0}, {3, 0}), 1.0);
  EXPECT_TRUE(point_in_polygon({1, 1}, square));
  EXPECT_FALSE(point_in_polygon({3, 1}, square));
  EXPECT_DOUBLE_EQ(distance_to_boundary({1, 0.5}, square), 0.5);
  EXPECT_DOUBLE_EQ(boundary_distance(square, {{3, 0}, {4, 0}, {4, 1}}), 1.0);
  EXPECT_EQ(self_intersection(square)[0], -1);
  const auto bow_tie = self_intersection({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
  EXPECT_EQ(bow_tie[0], 0);
  EXPECT_EQ(bow_tie[1], 2);
  // A side that folds back onto its neighbour.
  EXPECT_GE(self_intersection({{0, 0}, {2, 0}, {1, 0}, {1, 1}})[0], 0);
}

TEST(OuterPolygon, ClockwiseInputTurnsWithItsSideNames) {
  const OuterPolygon outer = outer_polygon(bench());
  ASSERT_EQ(outer.points.size(), 6u);
  EXPECT_GT(signed_area(outer.points), 0.0);
  // Each side keeps its name: the top still runs between (−6, 10) and (4, 10).
  for (std::size_t i = 0; i < 6; ++i) {
    const Point& a = outer.points[i];
    const Point& b = outer.points[(i + 1) % 6];
    if (outer.side_names[i] == "top") {
      EXPECT_DOUBLE_EQ(a[1], 10.0);
      EXPECT_DOUBLE_EQ(b[1], 10.0);
    }
    if (outer.side_names[i] == "face") {
      EXPECT_DOUBLE_EQ(a[0], 4.0);
      EXPECT_DOUBLE_EQ(b[0], 4.0);
    }
  }
}

TEST(GenerateMesh, BenchSectionWithAClosedSlot) {
  const Hole slot = slot_hole("hole", 0.0, 0.3, 1.0, 7.0, false);
  const TriangleMesh mesh = generate_mesh(bench(), {slot}, {0.1, 0.5});
  expect_counter_clockwise(mesh);
  const std::vector<Point> outline = slot_outline(slot);
  const std::vector<Point> polygon = outer_polygon(bench()).points;
  expect_outward_normals(mesh, [&](double x, double y) {
    return point_in_polygon({x, y}, polygon) && !point_in_polygon({x, y}, outline);
  });
  // Straight sides are meshed exactly: the area and the groups' lengths are the geometry's.
  EXPECT_NEAR(mesh_area(mesh), 15.0 * 3.0 + 10.0 * 10.0 - 0.3 * 6.0, 1e-9);
  const auto lengths = group_lengths(mesh);
  EXPECT_NEAR(lengths.at("top"), 10.0, 1e-9);
  EXPECT_NEAR(lengths.at("face"), 10.0, 1e-9);
  EXPECT_NEAR(lengths.at("floor"), 5.0, 1e-9);
  EXPECT_NEAR(lengths.at("bottom"), 15.0, 1e-9);
  EXPECT_NEAR(lengths.at("hole"), 2.0 * (0.3 + 6.0), 1e-9);
  // Graded from the slot: its walls carry 0.1 m edges, not the far field's 0.5 m.
  const auto counts = testing::group_edge_counts(mesh);
  EXPECT_GE(counts.at("hole"), 2 * 60);
}

TEST(GenerateMesh, OpenSlotIsANotchOfTheTop) {
  const Hole slot = slot_hole("hole", 0.0, 0.3, 2.0, 10.0, true);
  const TriangleMesh mesh = generate_mesh(bench(), {slot}, {0.1, 0.5});
  expect_counter_clockwise(mesh);
  EXPECT_NEAR(mesh_area(mesh), 145.0 - 0.3 * 8.0, 1e-9);
  const auto lengths = group_lengths(mesh);
  EXPECT_NEAR(lengths.at("top"), 10.0 - 0.3, 1e-9);
  EXPECT_NEAR(lengths.at("hole"), 2.0 * 8.0 + 0.3, 1e-9);
  // The collar: the slot's wall nodes reach the top.
  double highest = -1e9;
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e)
    if (mesh.boundary_names[static_cast<std::size_t>(mesh.boundary_edge_group[e])] == "hole")
      for (const std::int32_t n : mesh.boundary_edges[e]) highest = std::max(highest, mesh.y[static_cast<std::size_t>(n)]);
  EXPECT_DOUBLE_EQ(highest, 10.0);
}

TEST(GenerateMesh, OpenSlotUnderAnInclinedSide) {
  DomainShape slope;
  slope.kind = DomainShape::Kind::polygon;
  slope.points = {{-5.0, -5.0}, {5.0, -5.0}, {5.0, 1.0}, {-5.0, -1.0}};
  slope.side_names = {"bottom", "right", "top", "left"};
  const TriangleMesh mesh = generate_mesh(slope, {slot_hole("hole", 0.0, 0.4, -4.0, 0.0, true)}, {0.1, 0.5});
  // The walls end on the inclined top: their heights are 4 ± 0.04 m.
  EXPECT_NEAR(group_lengths(mesh).at("hole"), 8.0 + 0.4, 1e-9);
  EXPECT_NEAR(mesh_area(mesh), 50.0 - 0.4 * 4.0, 1e-9);
}

TEST(GenerateMesh, RejectsBadPolygonsAndSlots) {
  const MeshSizing sizing{0.1, 0.5};
  DomainShape crossed = bench();
  crossed.points = {{0, 0}, {2, 2}, {2, 0}, {0, 2}, {-1, 1}, {-1, 0}};
  EXPECT_THROW(generate_mesh(crossed, {}, sizing), InputError);
  DomainShape unnamed = bench();
  unnamed.side_names.pop_back();
  EXPECT_THROW(generate_mesh(unnamed, {}, sizing), InputError);
  // A hole named like a side, a slot through the face, an open slot whose top is not on a side,
  // an open slot too close to the crest, a slot and a circle that overlap.
  EXPECT_THROW(generate_mesh(bench(), {slot_hole("face", 0.0, 0.3, 1.0, 7.0, false)}, sizing), InputError);
  EXPECT_THROW(generate_mesh(bench(), {slot_hole("hole", 3.9, 0.3, 1.0, 7.0, false)}, sizing), InputError);
  EXPECT_THROW(generate_mesh(bench(), {slot_hole("hole", 0.0, 0.3, 1.0, 9.0, true)}, sizing), InputError);
  EXPECT_THROW(generate_mesh(bench(), {slot_hole("hole", 3.8, 0.3, 1.0, 10.0, true)}, sizing), InputError);
  EXPECT_THROW(
      generate_mesh(bench(), {slot_hole("hole", 0.0, 0.3, 1.0, 7.0, false), circular_hole("relief", 0.2, 4.0, 0.2)}, sizing),
      InputError);
  // Open slots need a straight outer side.
  DomainShape disc;
  disc.kind = DomainShape::Kind::disc;
  disc.diameter = 4.0;
  EXPECT_THROW(generate_mesh(disc, {slot_hole("hole", 0.0, 0.3, 0.0, 2.0, true)}, sizing), InputError);
  try {
    generate_mesh(bench(), {slot_hole("hole", 0.0, 0.3, 1.0, 9.0, true)}, sizing);
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("lies on no side"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace brisance::mesh
