// SPDX-License-Identifier: GPL-3.0-or-later
/// A detonation travelling along a slot's charge column (fdem::ChargeColumn): each wall point is
/// loaded from s/D, and the hole above the column carries no pulse.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "fdem/solver.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::fdem {
namespace {

constexpr double wall_size = 0.02;      // [m]
constexpr double bottom = -1.5;         // the slot's bottom [m]
constexpr double column_length = 2.0;   // [m]
constexpr double slot_height = 2.5;     // the column and 0.5 m of empty hole above it [m]
constexpr double detonation = 20000.0;  // faster than the rock's waves, so a wall node first moves under its own load

/// A 0.1 m slot in a 3 m × 4 m block, loaded by a 100 MPa step along its column.
Solver slot_solver(ChargeColumn column) {
  ModelSetup setup;
  mesh::DomainShape block;
  block.width = 3.0, block.height = 4.0;
  setup.mesh =
      mesh::generate_mesh(block, {mesh::slot_hole("hole", 0.0, 0.1, bottom, bottom + slot_height, false)}, {wall_size, 0.2});
  setup.rock = {2600.0, 50e9, 0.25, material::PlaneAssumption::strain};
  PressureLoad load{"hole", explosive::StepPressure{100e6, 0.0}, 0.0, false};
  load.column = column;
  setup.loads.push_back(load);
  return Solver(std::move(setup));
}

/// Speed above which a node counts as moving [m/s]: the step's first velocity is p Δt/(ρ h) ≈ 2 m/s
/// here, the unloaded rock's round-off 1e-13 m/s.
constexpr double moving = 1e-3;

/// A wall node's height above the slot's bottom [m], the earliest height of the midpoints of its
/// wall edges [m] (the pulse loads a whole edge from its midpoint's arrival), and the time it first moves [s].
struct WallNode {
  double height = 0.0, nearest_midpoint = std::numeric_limits<double>::infinity();
  double moved = std::numeric_limits<double>::infinity();
};

std::map<std::int32_t, WallNode> first_motion(Solver& solver, double end_time) {
  const mesh::TriangleMesh& mesh = solver.setup().mesh;
  const std::int32_t group = mesh.find_boundary("hole");
  std::map<std::int32_t, WallNode> wall;
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
    if (mesh.boundary_edge_group[e] != group) continue;
    const auto [a, b] = mesh.boundary_edges[e];
    const double middle = 0.5 * (mesh.y[static_cast<std::size_t>(a)] + mesh.y[static_cast<std::size_t>(b)]) - bottom;
    for (const std::int32_t n : {a, b}) {
      wall[n].height = mesh.y[static_cast<std::size_t>(n)] - bottom;
      wall[n].nearest_midpoint = std::min(wall[n].nearest_midpoint, middle);
    }
  }
  while (solver.time() < end_time) {
    solver.step();
    for (auto& [node, record] : wall)
      if (std::isinf(record.moved) && std::hypot(solver.nodes().vx[node], solver.nodes().vy[node]) > moving)
        record.moved = solver.time();
  }
  return wall;
}

TEST(ChargeColumn, PulseTravelsAtTheDetonationVelocityAndStopsAtTheColumnTop) {
  Solver solver = slot_solver({0.0, bottom, 0.0, 1.0, column_length, detonation});
  const double end_time = 1.2 * column_length / detonation;
  const auto wall = first_motion(solver, end_time);
  double worst_lag = 0.0, worst_delay = 0.0;
  int in_column = 0;
  for (const auto& [node, record] : wall) {
    if (record.height > column_length + 2.0 * wall_size) {
      // Beyond the column only the rock's own waves arrive, slower than the detonation (c_p ≈ 4800 m/s).
      if (std::isfinite(record.moved)) {
        EXPECT_GT(record.moved, (record.height - column_length) / 6000.0) << "node at " << record.height << " m";
      }
      continue;
    }
    if (record.height > column_length - 2.0 * wall_size) continue;  // the column's top corner
    ++in_column;
    ASSERT_TRUE(std::isfinite(record.moved)) << "wall node at " << record.height << " m never moved";
    // The step from t_n applies the load at t_n: an edge reached within (t_n, t_n+1] pushes from
    // t_n+1, and its nodes move by t_n+2, at most two steps after the arrival.
    const double lag = record.moved - std::max(record.nearest_midpoint, 0.0) / detonation;
    EXPECT_GT(lag, 0.0) << "node at " << record.height << " m";
    worst_lag = std::max(worst_lag, lag);
    worst_delay = std::max(worst_delay, std::abs(record.moved - record.height / detonation));
  }
  std::printf(
      "wall nodes in the column %d: moved within %.3g us of their edge's arrival (step %.3g us); largest "
      "|t_first - s/D| = %.3g us of a %.3g us column\n",
      in_column, worst_lag * 1e6, solver.time_step() * 1e6, worst_delay * 1e6, column_length / detonation * 1e6);
  EXPECT_GT(in_column, 2 * 80);
  EXPECT_LE(worst_lag, 2.0 * solver.time_step() * (1.0 + 1e-9));
  // Half of the longest wall edge (Gmsh's edges reach about 1.3 h) over D, plus two steps.
  EXPECT_LE(worst_delay, 0.75 * wall_size / detonation + 2.0 * solver.time_step());
}

TEST(ChargeColumn, SimultaneousLoadsTheWholeColumnAtOnce) {
  Solver solver = slot_solver({0.0, bottom, 0.0, 1.0, column_length, 0.0});
  const auto wall = first_motion(solver, 0.5 * solver.time_step());
  for (const auto& [node, record] : wall)
    if (record.height < column_length - 2.0 * wall_size) {
      EXPECT_TRUE(std::isfinite(record.moved)) << "wall node at " << record.height << " m";
    } else if (record.height > column_length + 2.0 * wall_size) {
      EXPECT_FALSE(std::isfinite(record.moved)) << "empty hole at " << record.height << " m";
    }
}

}  // namespace
}  // namespace brisance::fdem
