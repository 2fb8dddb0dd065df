// SPDX-License-Identifier: GPL-3.0-or-later
// Fracture-reach metrics on a polar layout of joints around a hole, against the closed forms of
// the crack patterns drawn on it: four radial cracks (equivalent radius R √(2/π), the hull being
// a square of half-diagonal R; reach R each way), a broken ring zone (crushed radius), isolated
// cracks (ignored), and the damage depth below a free surface.
#include "analysis/fracture_reach.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace brisance::analysis {
namespace {

constexpr double hole_radius = 0.05, ring_width = 0.01;
constexpr int angles = 16, rings = 40;

/// Vertices on rings r_i = a + iΔ (i = 0 the wall) at 16 angles; radial joints between rings,
/// hoop joints on rings i ≥ 1 (the wall itself is a boundary, not a joint).
struct PolarLayout {
  JointLayout layout;
  HoleOutline hole;
  std::vector<std::uint8_t> broken;
  static std::int32_t vertex(int ring, int angle) { return ring * angles + (angle + angles) % angles; }
  static std::array<double, 2> position(int ring, int angle) {
    const double r = hole_radius + ring * ring_width, theta = 2.0 * M_PI * angle / angles;
    return {r * std::cos(theta), r * std::sin(theta)};
  }
  std::vector<std::int32_t> radial, hoop;  // joint index by (ring, angle), −1 none
  PolarLayout() {
    layout.vertex_count = (rings + 1) * angles;
    radial.assign((rings + 1) * angles, -1);
    hoop.assign((rings + 1) * angles, -1);
    auto add = [&](int r0, int a0, int r1, int a1) {
      const auto p = position(r0, a0), q = position(r1, a1);
      layout.vertices.push_back({vertex(r0, a0), vertex(r1, a1)});
      layout.segment.push_back({p[0], p[1], q[0], q[1]});
      return static_cast<std::int32_t>(layout.vertices.size() - 1);
    };
    for (int r = 0; r < rings; ++r)
      for (int a = 0; a < angles; ++a) radial[r * angles + a] = add(r, a, r + 1, a);
    for (int r = 1; r <= rings; ++r)
      for (int a = 0; a < angles; ++a) hoop[r * angles + a] = add(r, a, r, a + 1);
    for (int a = 0; a < angles; ++a) hole.wall_vertices.push_back(vertex(0, a));
    hole.radius = hole_radius;
    broken.assign(layout.vertices.size(), 0);
  }
  /// Breaks the radial joints at `angle` out to ring `last`.
  void radial_crack(int angle, int first, int last) {
    for (int r = first; r < last; ++r) broken[radial[r * angles + angle]] = 1;
  }
};

TEST(FractureReach, FourRadialCracks) {
  PolarLayout p;
  constexpr int length = 20;  // rings: R = a + 20Δ = 0.25 m
  for (const int angle : {0, 4, 8, 12}) p.radial_crack(angle, 0, length);
  p.radial_crack(2, 30, 38);  // isolated, farther out: not a main crack
  const std::vector<HoleReach> reach = hole_reach(p.layout, p.broken, std::span(&p.hole, 1));
  const double outer = hole_radius + length * ring_width;
  EXPECT_NEAR(reach[0].equivalent_radius, outer * std::sqrt(2.0 / M_PI), 1e-12);
  for (const double r : {reach[0].reach_plus_x, reach[0].reach_minus_x, reach[0].reach_plus_y, reach[0].reach_minus_y})
    EXPECT_NEAR(r, outer, 1e-12);
  EXPECT_EQ(reach[0].main_cracks, 4 * length);
  EXPECT_NEAR(reach[0].main_crack_length, 4 * length * ring_width, 1e-12);
  EXPECT_NEAR(reach[0].crushed_radius, hole_radius, 1e-12) << "four cracks in sixteen directions crush nothing";
  // 90 % of the 80 equal joints is the 18th ring of joints out, midpoint a + 17.5 Δ.
  EXPECT_NEAR(reach[0].radius_90, hole_radius + 17.5 * ring_width, 1e-12);
}

TEST(FractureReach, NoCracksMeasureTheHole) {
  PolarLayout p;
  const std::vector<HoleReach> reach = hole_reach(p.layout, p.broken, std::span(&p.hole, 1));
  // The 64-gon of the hole has area 32 sin(2π/64) a².
  EXPECT_NEAR(reach[0].equivalent_radius, hole_radius * std::sqrt(32.0 * std::sin(2.0 * M_PI / 64.0) / M_PI), 1e-12);
  EXPECT_EQ(reach[0].main_cracks, 0);
  EXPECT_EQ(reach[0].crushed_radius, hole_radius);
  EXPECT_EQ(reach[0].radius_90, hole_radius);
}

TEST(FractureReach, CrushedZoneIsTheBrokenRings) {
  PolarLayout p;
  // Every joint out to ring 3 broken: rings [a, a + 3Δ) are crushed; one crack runs on to ring 10.
  for (int a = 0; a < angles; ++a) {
    p.radial_crack(a, 0, 3);
    for (int r = 1; r <= 3; ++r) p.broken[p.hoop[r * angles + a]] = 1;
  }
  p.radial_crack(0, 3, 10);
  const std::vector<HoleReach> reach = hole_reach(p.layout, p.broken, std::span(&p.hole, 1));
  EXPECT_NEAR(reach[0].crushed_radius, hole_radius + 3 * ring_width, 1e-12);
  EXPECT_NEAR(reach[0].reach_plus_x, hole_radius + 10 * ring_width, 1e-12);
  EXPECT_NEAR(reach[0].reach_minus_x, hole_radius + 3 * ring_width, 1e-12);
}

TEST(FractureReach, DamageDepthBelowAFreeSurface) {
  PolarLayout p;
  // A free surface along y = 0.4 m over the width; the layout's outer ring touches it at the top.
  SurfaceOutline surface;
  surface.edges = {{-1.0, 0.4, 1.0, 0.4}};
  const double top = hole_radius + rings * ring_width;  // 0.45 m: ring 35 lies at 0.40 m
  ASSERT_GT(top, 0.4);
  surface.vertices = {PolarLayout::vertex(35, 4)};  // the vertex at (0, 0.40)
  p.radial_crack(12, 0, 15);                        // downwards from the hole to r = 0.20 m: depth 0.60 m
  p.radial_crack(4, 30, 35);                        // a spall crack from the surface down to r = 0.35 m: depth 0.05 m
  p.radial_crack(8, 20, 30);                        // isolated: not counted
  const std::vector<double> depth = damage_depth(p.layout, p.broken, std::span(&p.hole, 1), std::span(&surface, 1));
  EXPECT_NEAR(depth[0], 0.4 + hole_radius + 15 * ring_width, 1e-12);
  // Without the hole's crack only the spall counts.
  for (int r = 0; r < 15; ++r) p.broken[p.radial[r * angles + 12]] = 0;
  EXPECT_NEAR(damage_depth(p.layout, p.broken, std::span(&p.hole, 1), std::span(&surface, 1))[0],
              0.4 - (hole_radius + 30 * ring_width), 1e-12);
}

/// Cracks drawn as chains of broken joints between given points (one new vertex per point, the
/// first and last on a hole wall when they start or end there).
struct ChainLayout {
  JointLayout layout;
  std::vector<std::uint8_t> broken;
  /// Adds the chain through `points`; returns its first and last vertex.
  std::array<std::int32_t, 2> chain(const std::vector<std::array<double, 2>>& points) {
    const std::int32_t first = layout.vertex_count;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const std::int32_t a = first + static_cast<std::int32_t>(k);
      layout.vertices.push_back({a, a + 1});
      layout.segment.push_back({points[k][0], points[k][1], points[k + 1][0], points[k + 1][1]});
      broken.push_back(1);
    }
    layout.vertex_count += static_cast<std::int32_t>(points.size());
    return {first, layout.vertex_count - 1};
  }
};

std::vector<std::array<double, 2>> line(double x0, double y0, double x1, double y1, int segments) {
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k <= segments; ++k) points.push_back({x0 + (x1 - x0) * k / segments, y0 + (y1 - y0) * k / segments});
  return points;
}

TEST(FractureReach, AxialReachKeepsEachHoleOfARowToItsOwnCracks) {
  // Three holes of radius a on a row along x, 1 m apart. Cracks join the centre hole to both
  // neighbours along the row; the right neighbour has a crack 0.6 m deep along +y, the centre
  // hole one 0.3 m deep. All of it is one network, so every hole's main cracks are all of them.
  constexpr double a = 0.05;
  ChainLayout c;
  std::vector<HoleOutline> holes(3);
  for (int h = 0; h < 3; ++h) holes[h] = {static_cast<double>(h - 1), 0.0, a, {}};
  auto attach = [&](int hole, std::int32_t vertex) { holes[hole].wall_vertices.push_back(vertex); };
  // 19 joints of 47 mm along each gap, so that no crack point lies on the midpoint x = ±0.5.
  constexpr int segments = 19;
  constexpr double joint = (1.0 - 2.0 * a) / segments;
  const auto right_row = c.chain(line(a, 0.0, 1.0 - a, 0.0, segments));
  attach(1, right_row[0]), attach(2, right_row[1]);
  const auto left_row = c.chain(line(-a, 0.0, -1.0 + a, 0.0, segments));
  attach(1, left_row[0]), attach(0, left_row[1]);
  attach(2, c.chain(line(1.0, a, 1.0, 0.6, 11))[0]);
  attach(1, c.chain(line(0.0, a, 0.0, 0.3, 5))[0]);
  const std::vector<HoleReach> reach = hole_reach(c.layout, c.broken, holes);
  const HoleReach& centre = reach[1];
  // The directional reach (±45° cones) runs through the joined row into the neighbour's crack:
  // its tip (1, 0.6) lies in the centre hole's +x cone.
  EXPECT_NEAR(centre.reach_plus_x, std::hypot(1.0, 0.6), 1e-12);
  // The axial reach stops at the last crack point before half-way, where the neighbour's cell begins...
  for (const double axial : {centre.axial_plus_x, centre.axial_minus_x, reach[2].axial_minus_x}) {
    EXPECT_LE(axial, 0.5);
    EXPECT_GT(axial, 0.5 - joint);
  }
  // ...and along +y sees the centre hole's own crack, not the neighbour's deeper one.
  EXPECT_NEAR(centre.axial_plus_y, 0.3, 1e-12);
  EXPECT_EQ(centre.axial_minus_y, a);
  EXPECT_NEAR(reach[2].axial_plus_y, 0.6, 1e-12);
  EXPECT_EQ(reach[2].axial_plus_x, a);
}

TEST(FractureReach, RejectsMismatchedFlags) {
  PolarLayout p;
  p.broken.pop_back();
  EXPECT_THROW(hole_reach(p.layout, p.broken, std::span(&p.hole, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace brisance::analysis

namespace brisance::analysis {
namespace {

TEST(CrackRose, HarmonicsOfRadialCrackSets) {
  constexpr int length = 20;
  auto rose = [](std::initializer_list<int> directions) {
    PolarLayout p;
    for (const int angle : directions) p.radial_crack(angle, 0, length);
    return hole_reach(p.layout, p.broken, std::span(&p.hole, 1))[0];
  };
  // Two opposite cracks along the diagonal 45°/225°: one preferred axis (H_2 = 1, at 45°); six-fold
  // harmonic 1 as well (6 × 180° is a full turn), which is why H_6 needs many cracks to mean much.
  const HoleReach diagonal = rose({2, 10});
  EXPECT_NEAR(diagonal.harmonic_2, 1.0, 1e-12);
  EXPECT_NEAR(diagonal.harmonic_2_direction, M_PI / 4, 1e-12);
  EXPECT_NEAR(diagonal.harmonic_6, 1.0, 1e-12);
  EXPECT_NEAR(diagonal.sector_length[1], length * ring_width, 1e-12) << "45° lies in the 30–60° sector";
  EXPECT_NEAR(diagonal.sector_length[7], length * ring_width, 1e-12) << "225° lies in the 210–240° sector";
  // Four cracks at right angles: no preferred axis and no six-fold pattern.
  const HoleReach cross = rose({0, 4, 8, 12});
  EXPECT_NEAR(cross.harmonic_2, 0.0, 1e-12);
  EXPECT_NEAR(cross.harmonic_6, 0.0, 1e-12);
  double total = 0.0;
  for (const double sector : cross.sector_length) total += sector;
  EXPECT_NEAR(total, cross.main_crack_length, 1e-12) << "no crushed zone: every main crack is in the rose";
}

TEST(CrackRose, LeavesTheCrushedZoneOut) {
  PolarLayout p;
  for (std::size_t j = 0; j < p.broken.size(); ++j) {
    const auto& s = p.layout.segment[j];
    if (std::hypot(0.5 * (s[0] + s[2]), 0.5 * (s[1] + s[3])) < hole_radius + 3 * ring_width) p.broken[j] = 1;
  }
  p.radial_crack(4, 3, 10);  // one crack along +y beyond the crushed rings
  const HoleReach reach = hole_reach(p.layout, p.broken, std::span(&p.hole, 1))[0];
  ASSERT_GT(reach.crushed_radius, hole_radius + 2.5 * ring_width);
  double total = 0.0;
  for (const double sector : reach.sector_length) total += sector;
  EXPECT_NEAR(total, 7 * ring_width, 1e-12);
  EXPECT_NEAR(reach.sector_length[3], 7 * ring_width, 1e-12) << "90° lies in the 90–120° sector";
  EXPECT_NEAR(reach.harmonic_2_direction, M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace brisance::analysis
