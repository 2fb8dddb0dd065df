// SPDX-License-Identifier: GPL-3.0-or-later
/// Gravity (ModelSetup::gravity): a free block falls at g, as central difference integrates a
/// constant acceleration, and its potential energy turns into kinetic energy in the balance.
#include <gtest/gtest.h>

#include <cmath>

#include "fdem/solver.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::fdem {
namespace {

TEST(Gravity, FreeBlockFallsAtGAndConservesEnergy) {
  ModelSetup setup;
  setup.mesh = mesh::structured_rectangle(1.0, 0.5, 10, 5, mesh::Diagonal::alternating);
  setup.rock = {2600.0, 50e9, 0.25, material::PlaneAssumption::strain};
  setup.gravity = 9.81;
  Solver solver(std::move(setup));
  const double dt = solver.time_step();
  int steps = 0;
  while (solver.time() < 2e-3) solver.step(), ++steps;
  // The energies at t^n = n Δt, sampled by one more step.
  const double sampled = steps;
  solver.request_energy();
  solver.step(), ++steps;
  const double sampled_drop = 9.81 * dt * dt * sampled * (sampled + 1.0) / 2.0;
  // v^{n+½} = −g (n + 1) Δt, x^n = −g Δt² n (n + 1)/2 for a body starting at rest.
  const double n = steps;
  const double velocity = -9.81 * n * dt, drop = -9.81 * dt * dt * n * (n + 1.0) / 2.0;
  const NodeArrays& nodes = solver.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    // To the round-off of the lattice's internal forces (1e-11 m/s here).
    EXPECT_NEAR(nodes.vy[i], velocity, 1e-8 * std::abs(velocity));
    EXPECT_NEAR(nodes.y[i] - nodes.y0[i], drop, 1e-8 * std::abs(drop));
    EXPECT_NEAR(nodes.vx[i], 0.0, 1e-8 * std::abs(velocity));
  }
  // Gravity's work m g |Δy| is the kinetic energy gained; no strain arises in a uniform fall.
  const Energies& energies = solver.energies();
  const double mass = 2600.0 * 0.5;
  // (The scheme's energies at t^n: the work to x^n, ½ v^{n−½}·M v^{n+½}; they match to O(Δt/t).)
  EXPECT_NEAR(energies.external_work, mass * 9.81 * sampled_drop, 2e-3 * mass * 9.81 * sampled_drop);
  EXPECT_LT(std::abs(energies.balance_error()), 1e-3 * energies.external_work);
  EXPECT_LT(energies.strain, 1e-9 * energies.kinetic);
}

}  // namespace
}  // namespace brisance::fdem
