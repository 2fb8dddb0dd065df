// SPDX-License-Identifier: GPL-3.0-or-later
// Blast metrics of an FDEM state (analysis/fdem_blast_metrics.hpp, on the engine-neutral
// analysis/blast_metrics.hpp) on a structured mesh with hand-broken joints: the back-break of a
// crack of known depth below a hole, and the powder, oversize and passing curve of a block and a
// single triangle cut out in front of it, against closed forms; and the neutral metrics' checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/fdem_blast_metrics.hpp"
#include "core/error.hpp"
#include "fracture/trace_joints.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::analysis {
namespace {

constexpr double cell = 0.02;  // 1 m square in 50 x 50 cells
constexpr double density = 2500.0;

/// A jointed structured mesh of the unit square centred on the origin, no loads.
fdem::Solver jointed_square() {
  fdem::ModelSetup setup;
  setup.mesh = mesh::structured_rectangle(1.0, 1.0, 50, 50, mesh::Diagonal::right);
  setup.rock = {density, 50e9, 0.25, material::PlaneAssumption::strain};
  fracture::FractureParameters fracture;
  fracture.strength = {6e6, 19e6, std::tan(40.0 * std::numbers::pi / 180.0)};
  fracture.constants = {540e9,
                        540e9,
                        200.0,
                        600.0,
                        fracture::SofteningCurve::linear,
                        fracture::softening_integral(fracture::SofteningCurve::linear)};
  setup.fracture = fracture;
  return fdem::Solver(std::move(setup));
}

/// The joints along the segment (x0, y0) -> (x1, y1), which runs along mesh lines here.
std::vector<std::int32_t> along(const fdem::Solver& solver, double x0, double y0, double x1, double y1) {
  return fracture::joints_along_trace(solver.joints().nodes, solver.joints().triangles, solver.original_triangles(),
                                      solver.nodes().x0, solver.nodes().y0, {x0, y0, x1, y1, 0});
}

/// The hole row of one hole at (0, 0.2) under the free top: B = 0.3 m.
const std::vector<BlastHole> holes = {{0.0, 0.2, 0.01}};
BlastGeometry top_face() { return blast_geometry(BlastDomain::box(-0.5, -0.5, 0.5, 0.5), holes, {false, false, true, false}); }

TEST(FdemBlastMetrics, BackBreakIsTheDepthOfTheCrackBelowTheHole) {
  fdem::Solver solver = jointed_square();
  // A vertical crack from the hole down by D = 0.1 m, and a stray one far below, not linked.
  solver.pre_break_joints(along(solver, 0.0, 0.2, 0.0, 0.1));
  solver.pre_break_joints(along(solver, -0.2, -0.3, 0.2, -0.3));
  const FragmentSet fragments = find_fragments(solver);
  const BlastGeometry geometry = top_face();
  ASSERT_TRUE(geometry.valid()) << geometry.problem;
  EXPECT_NEAR(geometry.burden, 0.3, 1e-15);
  const BlastMetrics metrics = fdem_blast_metrics(solver, fragments, holes, geometry);
  EXPECT_EQ(metrics.broken_links, 5 + 20);
  EXPECT_EQ(metrics.connected_cracks, 5);
  // The deepest broken joint's midpoint, half an element above the crack's end.
  ASSERT_TRUE(metrics.back_break);
  EXPECT_NEAR(*metrics.back_break, 0.1 - 0.5 * cell, 1e-12);
  // h = 1.5 times the longest joint of the crack zone (the vertical edges).
  EXPECT_NEAR(metrics.cell_size, 1.5 * cell, 1e-12);
  // No fragment is cut free: the one body is oversize, and the zone is the rock in front of the
  // back-break line within B of the hole along the row.
  EXPECT_EQ(*metrics.oversize_fraction, 1.0);
  EXPECT_EQ(metrics.powdered_area, 0.0);
  EXPECT_EQ(metrics.items_left_out, 0);
  // The zone: every triangle whose centroid lies at y >= 0.2 - 0.09 and |x| <= B = 0.3.
  std::int64_t in_zone = 0;
  const auto& nodes = solver.nodes();
  for (const auto& n : solver.triangles()) {
    const double x = (nodes.x0[n[0]] + nodes.x0[n[1]] + nodes.x0[n[2]]) / 3.0;
    const double y = (nodes.y0[n[0]] + nodes.y0[n[1]] + nodes.y0[n[2]]) / 3.0;
    in_zone += y - 0.2 >= -*metrics.back_break && std::abs(x) <= 0.3 ? 1 : 0;
  }
  EXPECT_EQ(metrics.zone_items, in_zone);
  EXPECT_NEAR(metrics.zone_mass, static_cast<double>(in_zone) * density * 0.5 * cell * cell, 1e-9);
}

TEST(FdemBlastMetrics, PowderOversizeAndPassingOfKnownFragments) {
  fdem::Solver solver = jointed_square();
  // A 0.2 m block in front of the hole, and one triangle cut out beside it.
  for (const auto& [x0, y0, x1, y1] : {std::array{-0.1, 0.24, 0.1, 0.24}, std::array{0.1, 0.24, 0.1, 0.44},
                                       std::array{0.1, 0.44, -0.1, 0.44}, std::array{-0.1, 0.44, -0.1, 0.24}})
    solver.pre_break_joints(along(solver, x0, y0, x1, y1));
  const auto& nodes = solver.nodes();
  std::int32_t single = -1;
  for (std::size_t t = 0; t < solver.triangles().size(); ++t) {
    const auto& n = solver.triangles()[t];
    const double x = (nodes.x0[n[0]] + nodes.x0[n[1]] + nodes.x0[n[2]]) / 3.0;
    const double y = (nodes.y0[n[0]] + nodes.y0[n[1]] + nodes.y0[n[2]]) / 3.0;
    if (x > 0.2 && x < 0.22 && y > 0.3 && y < 0.32 && x - 0.2 > y - 0.3) single = static_cast<std::int32_t>(t);
  }
  ASSERT_GE(single, 0);
  std::vector<std::int32_t> around;
  for (std::size_t j = 0; j < solver.joints().size(); ++j)
    if (solver.joints().triangles[j][0] == single || solver.joints().triangles[j][1] == single)
      around.push_back(static_cast<std::int32_t>(j));
  ASSERT_EQ(around.size(), 3u);
  solver.pre_break_joints(around);
  const FragmentSet fragments = find_fragments(solver);
  ASSERT_EQ(fragments.fragments.size(), 3u);

  const BlastMetrics metrics = fdem_blast_metrics(solver, fragments, holes, top_face());
  const double triangle = 0.5 * cell * cell;
  auto size = [](double area) { return 2.0 * std::sqrt(area / std::numbers::pi); };
  // Nothing behind the row is broken: the zone is y >= 0.2, |x| <= B = 0.3: 15 rows of 30 cells.
  EXPECT_EQ(*metrics.back_break, 0.0);
  EXPECT_EQ(metrics.zone_items, 900);
  EXPECT_NEAR(metrics.zone_mass, 900 * density * triangle, 1e-9);
  // Powder below 3 mean triangle sizes: the single triangle.
  EXPECT_NEAR(metrics.powder_size, 3.0 * size(triangle), 1e-12);
  EXPECT_NEAR(metrics.powdered_area, triangle, 1e-15);
  // Oversize above B/2 = 0.15 m: the block (d = 0.226 m) and the rest of the rock in the zone.
  EXPECT_NEAR(metrics.oversize_size, 0.15, 1e-15);
  EXPECT_NEAR(*metrics.oversize_fraction, 899.0 / 900.0, 1e-12);
  ASSERT_EQ(metrics.passing.size(), 3u);
  const double expected_size[] = {size(triangle), size(0.04), size(1.0 - 0.04 - triangle)};
  const double expected_passing[] = {1.0 / 900, 201.0 / 900, 1.0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(metrics.passing[k].size, expected_size[k], 1e-12) << k;
    EXPECT_NEAR(metrics.passing[k].passing, expected_passing[k], 1e-12) << k;
  }
  EXPECT_NEAR(*passing_size(metrics.passing, 0.5), expected_size[2], 1e-12);

  // Without a free face the zone figures are empty and say why; the powder stays.
  const BlastGeometry closed = blast_geometry(BlastDomain::box(-0.5, -0.5, 0.5, 0.5), holes, {false, false, false, false});
  const BlastMetrics undefined = fdem_blast_metrics(solver, fragments, holes, closed);
  EXPECT_FALSE(undefined.back_break);
  EXPECT_TRUE(undefined.passing.empty());
  EXPECT_NE(undefined.problem.find("no side"), std::string::npos);
  EXPECT_NEAR(undefined.powdered_area, triangle, 1e-15);
  EXPECT_THROW(fdem_blast_metrics(solver, fragments, holes, top_face(), {-1.0, 0.0, 0.0}), InputError);
}

TEST(FdemBlastMetrics, HeaveIsTheZonesMeanVelocityTowardsTheFreeFace) {
  // The block in front of the hole moving up (towards the free top) at 2 m/s and sideways at 1 m/s,
  // the rest at rest: heave = 2 m/s × the block's share of the zone's mass, and the zone's
  // kinetic energy ½ m (2² + 1²) of the block.
  fdem::Solver solver = jointed_square();
  for (const auto& [x0, y0, x1, y1] : {std::array{-0.1, 0.24, 0.1, 0.24}, std::array{0.1, 0.24, 0.1, 0.44},
                                       std::array{0.1, 0.44, -0.1, 0.44}, std::array{-0.1, 0.44, -0.1, 0.24}})
    solver.pre_break_joints(along(solver, x0, y0, x1, y1));
  fdem::NodeArrays& nodes = solver.nodes();
  for (std::size_t t = 0; t < solver.triangles().size(); ++t) {
    const auto& n = solver.triangles()[t];
    const double x = (nodes.x0[n[0]] + nodes.x0[n[1]] + nodes.x0[n[2]]) / 3.0;
    const double y = (nodes.y0[n[0]] + nodes.y0[n[1]] + nodes.y0[n[2]]) / 3.0;
    if (std::abs(x) < 0.1 && y > 0.24 && y < 0.44)
      for (const std::int32_t i : n) nodes.vx[i] = 1.0, nodes.vy[i] = 2.0;
  }
  const BlastMetrics metrics = fdem_blast_metrics(solver, find_fragments(solver), holes, top_face());
  const double block_mass = density * 0.04, zone_mass = 900 * density * 0.5 * cell * cell;
  ASSERT_TRUE(metrics.heave_velocity.has_value());
  EXPECT_NEAR(*metrics.heave_velocity, 2.0 * block_mass / zone_mass, 1e-12);
  EXPECT_NEAR(*metrics.zone_kinetic_energy, 0.5 * block_mass * 5.0, 1e-9);
}

TEST(BlastMetrics, NeutralChecksAndItemsLeftOut) {
  // Two items of one fragment and one of another, the second not counted.
  const std::vector<double> x = {0.0, 0.1, 0.2}, y = {0.1, 0.1, 0.1}, mass = {1.0, 1.0, 2.0}, area = {1.0, 1.0, 2.0};
  const std::vector<std::int32_t> fragment = {0, 0, 1};
  const std::vector<std::uint8_t> counted = {1, 0, 1};
  const std::vector<double> size = {0.5, 0.1}, none;
  BlastState state;
  state.x = x, state.y = y, state.mass = mass, state.rock_area = area, state.fragment = fragment;
  state.counted = counted, state.fragment_size = size, state.broken_x = none, state.broken_y = none;
  state.bounds = {-1.0, -1.0, 1.0, 1.0};
  const BlastGeometry geometry =
      blast_geometry(BlastDomain::box(-1.0, -1.0, 1.0, 1.0), {{0.0, 0.0, 0.01}}, {false, false, true, false});
  const BlastMetrics metrics = blast_metrics(state, {{0.0, 0.0, 0.01}}, geometry, {0.2, 0.0, 0.05});
  EXPECT_EQ(metrics.items_left_out, 1);
  EXPECT_EQ(metrics.zone_items, 2);
  EXPECT_NEAR(metrics.powdered_area, 2.0, 1e-15);  // the counted item of the small fragment
  EXPECT_NEAR(metrics.passing.front().passing, 2.0 / 3.0, 1e-15);
  BlastThresholds bad{0.0, 0.0, 0.05};
  EXPECT_THROW(blast_metrics(state, {}, geometry, bad), InputError);
  const std::vector<std::int32_t> outside = {0, 0, 2};
  state.fragment = outside;
  EXPECT_THROW(blast_metrics(state, {}, geometry, {0.2, 0.0, 0.05}), InputError);
}

}  // namespace
}  // namespace brisance::analysis
