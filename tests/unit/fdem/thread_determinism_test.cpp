// SPDX-License-Identifier: GPL-3.0-or-later
// The solver gives bit-identical results on any number of OpenMP threads: a blasthole disc with
// joints that break, contact on thousands of pairs (the threaded contact path) and detonation
// gas in the cracks, stepped on one, two and three threads, ends in the same state to the last bit:
// node positions and velocities, joint states and breaks, the contact pair list and its history,
// and every energy. So does a plate in dynamic relaxation (its damping, strain energy, largest speed).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "fdem/solver.hpp"
#include "fdem_test_support.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::fdem {
namespace {

using testing::blast_disc;

/// Everything a run leaves behind that could differ.
struct RunState {
  std::vector<double> x, y, vx, vy;
  std::vector<fracture::CohesiveState> joint_state;
  std::vector<std::uint8_t> broken, damaged;
  std::vector<double> rankine_kappa, rankine_plastic;  ///< κ and E_p (xx, xy, yy) of Rankine triangles
  double rankine_work = 0.0;
  std::vector<std::int32_t> break_joints;
  std::vector<std::int64_t> break_steps;
  std::vector<contact::TrianglePair> pairs;
  std::vector<double> tangential_force, energy_offset;
  std::vector<double> gas_pressure;
  std::vector<Energies> energies;  ///< sampled every 10 steps
  std::vector<contact::ContactEnergies> contact_energies;
  std::int64_t most_pairs = 0;  ///< the longest pair list met
  std::int64_t searches = 0;
};

RunState run(int threads, int steps, bool rankine_triangles = false) {
  omp_set_num_threads(threads);
  Solver solver(blast_disc(rankine_triangles));
  solver.set_time_step(0.5 * solver.stable_time_step().critical);
  RunState state;
  for (int step = 0; step < steps; ++step) {
    const bool sample = step % 10 == 0;
    if (sample) solver.request_energy();
    solver.step();
    if (sample) {
      state.energies.push_back(solver.energies());
      state.contact_energies.push_back(solver.contact_energies());
    }
    state.most_pairs =
        std::max<std::int64_t>(state.most_pairs, static_cast<std::int64_t>(solver.contact_search()->pair_list().pairs.size()));
  }
  const NodeArrays& nodes = solver.nodes();
  state.x = nodes.x, state.y = nodes.y, state.vx = nodes.vx, state.vy = nodes.vy;
  const fracture::JointSet& joints = solver.joints();
  state.joint_state = joints.state, state.broken = joints.broken, state.damaged = joints.damaged;
  if (const fracture::RankineSet* rankine = solver.rankine()) {
    state.rankine_kappa = rankine->kappa;
    for (const auto* part : {&rankine->plastic00, &rankine->plastic01, &rankine->plastic11})
      state.rankine_plastic.insert(state.rankine_plastic.end(), part->begin(), part->end());
    state.rankine_work = solver.rankine_work();
  }
  for (const fracture::BreakRecord& record : joints.breaks) {
    state.break_joints.push_back(record.joint);
    state.break_steps.push_back(record.step);
  }
  const contact::ContactPairList& list = solver.contact_search()->pair_list();
  state.pairs = list.pairs, state.tangential_force = list.tangential_force, state.energy_offset = list.energy_offset;
  state.searches = solver.contact_search()->search_count();
  const auto pressure = solver.gas()->joint_pressure();
  state.gas_pressure.assign(pressure.begin(), pressure.end());
  return state;
}

/// Bitwise equality of two arrays (EXPECT_EQ on doubles would let 0.0 equal −0.0).
template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// Expects `other` to match `one` bit for bit.
void expect_identical(const RunState& one, const RunState& other) {
  EXPECT_TRUE(same_bits(one.x, other.x));
  EXPECT_TRUE(same_bits(one.y, other.y));
  EXPECT_TRUE(same_bits(one.vx, other.vx));
  EXPECT_TRUE(same_bits(one.vy, other.vy));
  EXPECT_TRUE(same_bits(one.joint_state, other.joint_state));
  EXPECT_EQ(one.broken, other.broken);
  EXPECT_EQ(one.damaged, other.damaged);
  EXPECT_TRUE(same_bits(one.rankine_kappa, other.rankine_kappa));
  EXPECT_TRUE(same_bits(one.rankine_plastic, other.rankine_plastic));
  EXPECT_EQ(std::memcmp(&one.rankine_work, &other.rankine_work, sizeof(double)), 0);
  EXPECT_EQ(one.break_joints, other.break_joints) << "breaks recorded in the same order";
  EXPECT_EQ(one.break_steps, other.break_steps);
  EXPECT_EQ(one.pairs, other.pairs);
  EXPECT_TRUE(same_bits(one.tangential_force, other.tangential_force));
  EXPECT_TRUE(same_bits(one.energy_offset, other.energy_offset));
  EXPECT_EQ(one.searches, other.searches);
  EXPECT_TRUE(same_bits(one.gas_pressure, other.gas_pressure));
  ASSERT_EQ(one.energies.size(), other.energies.size());
  for (std::size_t s = 0; s < one.energies.size(); ++s) {
    const Energies& a = one.energies[s];
    const Energies& b = other.energies[s];
    SCOPED_TRACE(::testing::Message() << "energy sample " << s);
    // Field by field, so that a failure names the energy, then every bit.
    EXPECT_EQ(a.kinetic, b.kinetic);
    EXPECT_EQ(a.strain, b.strain);
    EXPECT_EQ(a.external_work, b.external_work);
    EXPECT_EQ(a.boundary_absorbed, b.boundary_absorbed);
    EXPECT_EQ(a.joint_stored, b.joint_stored);
    EXPECT_EQ(a.fracture, b.fracture);
    EXPECT_EQ(a.damping, b.damping);
    EXPECT_EQ(a.contact_elastic, b.contact_elastic);
    EXPECT_EQ(a.friction, b.friction);
    EXPECT_EQ(a.initial, b.initial);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof(Energies)), 0);
    const contact::ContactEnergies& ca = one.contact_energies[s];
    const contact::ContactEnergies& cb = other.contact_energies[s];
    EXPECT_EQ(ca.normal_elastic, cb.normal_elastic);
    EXPECT_EQ(ca.tangential_elastic, cb.tangential_elastic);
    EXPECT_EQ(ca.frictional_dissipation, cb.frictional_dissipation);
    EXPECT_EQ(ca.handed_over, cb.handed_over);
    EXPECT_EQ(ca.active_pairs, cb.active_pairs);
  }
}

TEST(ThreadDeterminism, BlastDiscIsBitIdenticalOnOneTwoAndThreeThreads) {
  const int saved = omp_get_max_threads();
  constexpr int steps = 600;
  const RunState one = run(1, steps);
  const RunState two = run(2, steps);
  const RunState three = run(3, steps);  // blocks of chunks of unequal size
  omp_set_num_threads(saved);
  std::printf("blast disc: %lld contact pairs at most, %zu joints broken, %lld searches\n",
              static_cast<long long>(one.most_pairs), one.break_joints.size(), static_cast<long long>(one.searches));

  // The run must reach the paths that used to depend on the thread count.
  EXPECT_GT(one.most_pairs, 4096) << "the threaded contact path starts at 4,096 pairs";
  EXPECT_GT(one.break_joints.size(), 100u) << "joints should break";
  EXPECT_GT(one.energies.back().friction, 0.0);
  EXPECT_GT(one.energies.back().damping, 0.0);
  EXPECT_TRUE(std::any_of(one.gas_pressure.begin(), one.gas_pressure.end(), [](double p) { return p > 0.0; }))
      << "the gas should have entered the cracks";
  {
    SCOPED_TRACE("two threads");
    expect_identical(one, two);
  }
  {
    SCOPED_TRACE("three threads");
    expect_identical(one, three);
  }
}

/// A 60 × 60 plate (7,200 triangles, 3,721 shared nodes) pulled on its right side by static
/// forces and brought to rest by dynamic relaxation with scaled masses: the relaxation damping's
/// dissipation, the strain energy and the largest speed are sums and maxima over every node or
/// triangle.
struct RelaxedPlate {
  std::vector<double> x, y, vx, vy;
  std::vector<Energies> energies;
  std::vector<double> strain_energy, max_speed;
};

RelaxedPlate relax_plate(int threads) {
  omp_set_num_threads(threads);
  ModelSetup setup;
  setup.mesh = mesh::structured_rectangle(1.0, 1.0, 60, 60, mesh::Diagonal::alternating);
  setup.rock = {2825.0, 18e9, 0.17, material::PlaneAssumption::strain};
  setup.boundaries = {{"left", core::BoundaryKind::fixed}};
  setup.damping_ratio = 0.5;
  Solver solver(std::move(setup));
  std::vector<StaticNodalForce> forces;
  const NodeArrays& nodes = solver.nodes();
  // The right side's nodes (the mesh is centred on the origin) carry the static load.
  const double right = *std::max_element(nodes.x0.begin(), nodes.x0.end());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes.x0[i] > right - 1e-9) forces.push_back({static_cast<std::int32_t>(i), 1e5, 2e4 * nodes.y0[i]});
  EXPECT_EQ(forces.size(), 61u);
  solver.set_static_forces(std::move(forces));
  solver.begin_relaxation(2e4, true);
  RelaxedPlate plate;
  for (int step = 0; step < 200; ++step) {
    solver.set_static_force_scale(std::min(1.0, step / 100.0));
    solver.request_energy();
    solver.step();
    plate.energies.push_back(solver.energies());
    plate.strain_energy.push_back(solver.strain_energy());
    plate.max_speed.push_back(solver.max_speed());
  }
  plate.x = nodes.x, plate.y = nodes.y, plate.vx = nodes.vx, plate.vy = nodes.vy;
  return plate;
}

TEST(ThreadDeterminism, RankineBlastDiscIsBitIdenticalOnOneAndThreeThreads) {
  // Seed 000's softening triangles: the released joints are listed per thread and sorted, the
  // softening work is summed per fixed chunk.
  const int saved = omp_get_max_threads();
  constexpr int steps = 600;
  const RunState one = run(1, steps, true);
  const RunState three = run(3, steps, true);
  omp_set_num_threads(saved);
  ASSERT_GT(one.break_joints.size(), 20u) << "triangles should have softened and released joints";
  ASSERT_GT(one.rankine_work, 0.0);
  expect_identical(one, three);
}

TEST(ThreadDeterminism, RelaxationIsBitIdenticalOnOneAndThreeThreads) {
  const int saved = omp_get_max_threads();
  const RelaxedPlate one = relax_plate(1);
  const RelaxedPlate three = relax_plate(3);
  omp_set_num_threads(saved);
  EXPECT_GT(one.energies.back().damping, 0.0);
  EXPECT_GT(one.energies.back().external_work, 0.0);
  EXPECT_TRUE(same_bits(one.x, three.x));
  EXPECT_TRUE(same_bits(one.y, three.y));
  EXPECT_TRUE(same_bits(one.vx, three.vx));
  EXPECT_TRUE(same_bits(one.vy, three.vy));
  EXPECT_TRUE(same_bits(one.energies, three.energies));
  EXPECT_TRUE(same_bits(one.strain_energy, three.strain_energy));
  EXPECT_TRUE(same_bits(one.max_speed, three.max_speed));
}

}  // namespace
}  // namespace brisance::fdem
