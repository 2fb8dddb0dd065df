// SPDX-License-Identifier: GPL-3.0-or-later
// Checkpoints of the solver (fdem/solver_checkpoint.cpp): a blasthole disc saved mid-blast, with
// joints breaking, contact pairs forming and detonation gas in the cracks, and restored into a
// solver freshly built from the same set-up, goes on to the last bit as the run that never
// stopped: positions, velocities, joint states, break records, contact history, gas pressures and
// every energy; so does a solver that had been stepped before it loaded the checkpoint. So does a
// plate saved in the middle of a dynamic relaxation with scaled masses.
// A truncated, corrupted or foreign archive, or one of another scenario, is an InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/checkpoint_archive.hpp"
#include "fdem/solver.hpp"
#include "fdem_test_support.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::fdem {
namespace {

using testing::blast_disc;

/// A small jointed plate with contact, pulled apart on its right side (fast; for the failure cases).
ModelSetup small_plate(int columns, std::uint64_t seed = 1) {
  ModelSetup setup;
  setup.mesh = mesh::structured_rectangle(0.1, 0.1, columns, 4, mesh::Diagonal::alternating);
  setup.rock = {2825.0, 18e9, 0.17, material::PlaneAssumption::strain};
  setup.boundaries = {{"left", core::BoundaryKind::fixed}};
  setup.loads.push_back({"right", explosive::StepPressure{-5e6, 1e-3}, 0.0, false});
  fracture::FractureParameters fracture;
  fracture.strength = {6e6, 19e6, std::tan(40.0 * M_PI / 180.0)};
  fracture.constants = {540e9,
                        540e9,
                        200.0,
                        600.0,
                        fracture::SofteningCurve::munjiza,
                        fracture::softening_integral(fracture::SofteningCurve::munjiza)};
  fracture.strength_variation = 0.2;
  fracture.seed = seed;
  setup.fracture = fracture;
  setup.contact = contact::ContactParameters{78.2e9, 40.0 * M_PI / 180.0, 0.0};
  return setup;
}

/// Everything a run leaves behind that a checkpoint must carry over.
struct RunState {
  double time = 0.0;
  std::int64_t step_count = 0;
  std::vector<double> x, y, vx, vy, mass;
  std::vector<fracture::CohesiveState> joint_state;
  std::vector<std::uint8_t> broken, damaged;
  std::vector<double> rankine_kappa, rankine_plastic;  ///< κ and E_p (xx, xy, yy) of Rankine triangles
  double rankine_work = 0.0;
  std::vector<std::int32_t> break_joints;
  std::vector<std::int64_t> break_steps;
  std::vector<double> break_times;
  std::vector<contact::TrianglePair> pairs;
  std::vector<double> tangential_force, energy_offset;
  std::int64_t searches = 0;
  std::vector<double> joint_gas_pressure, hole_gas_pressure;
  std::vector<Energies> energies;  ///< sampled every 10 steps of the continuation
  std::vector<contact::ContactEnergies> contact_energies;
};

/// Steps `steps` times, sampling the energies on every tenth step count.
void advance(Solver& solver, int steps, RunState* samples = nullptr) {
  for (int s = 0; s < steps; ++s) {
    const bool sample = solver.step_count() % 10 == 0;
    if (sample) solver.request_energy();
    solver.step();
    if (sample && samples) {
      samples->energies.push_back(solver.energies());
      samples->contact_energies.push_back(solver.contact_energies());
    }
  }
}

void record(const Solver& solver, RunState& state) {
  state.time = solver.time();
  state.step_count = solver.step_count();
  const NodeArrays& nodes = solver.nodes();
  state.x = nodes.x, state.y = nodes.y, state.vx = nodes.vx, state.vy = nodes.vy, state.mass = nodes.mass;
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
    state.break_times.push_back(record.time);
  }
  if (const contact::ContactSearch* search = solver.contact_search()) {
    const contact::ContactPairList& list = search->pair_list();
    state.pairs = list.pairs, state.tangential_force = list.tangential_force, state.energy_offset = list.energy_offset;
    state.searches = search->search_count();
  }
  if (const gas::GasModel* gas = solver.gas()) {
    state.joint_gas_pressure.assign(gas->joint_pressure().begin(), gas->joint_pressure().end());
    state.hole_gas_pressure.assign(gas->hole_pressure().begin(), gas->hole_pressure().end());
  }
}

/// Bitwise equality of two arrays (EXPECT_EQ on doubles would let 0.0 equal −0.0).
template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_identical(const RunState& one, const RunState& other) {
  EXPECT_EQ(std::memcmp(&one.time, &other.time, sizeof(double)), 0);
  EXPECT_EQ(one.step_count, other.step_count);
  EXPECT_TRUE(same_bits(one.x, other.x));
  EXPECT_TRUE(same_bits(one.y, other.y));
  EXPECT_TRUE(same_bits(one.vx, other.vx));
  EXPECT_TRUE(same_bits(one.vy, other.vy));
  EXPECT_TRUE(same_bits(one.mass, other.mass));
  EXPECT_TRUE(same_bits(one.joint_state, other.joint_state));
  EXPECT_EQ(one.broken, other.broken);
  EXPECT_EQ(one.damaged, other.damaged);
  EXPECT_TRUE(same_bits(one.rankine_kappa, other.rankine_kappa));
  EXPECT_TRUE(same_bits(one.rankine_plastic, other.rankine_plastic));
  EXPECT_EQ(std::memcmp(&one.rankine_work, &other.rankine_work, sizeof(double)), 0);
  EXPECT_EQ(one.break_joints, other.break_joints);
  EXPECT_EQ(one.break_steps, other.break_steps);
  EXPECT_TRUE(same_bits(one.break_times, other.break_times));
  EXPECT_EQ(one.pairs, other.pairs);
  EXPECT_TRUE(same_bits(one.tangential_force, other.tangential_force));
  EXPECT_TRUE(same_bits(one.energy_offset, other.energy_offset));
  EXPECT_EQ(one.searches, other.searches);
  EXPECT_TRUE(same_bits(one.joint_gas_pressure, other.joint_gas_pressure));
  EXPECT_TRUE(same_bits(one.hole_gas_pressure, other.hole_gas_pressure));
  ASSERT_EQ(one.energies.size(), other.energies.size());
  ASSERT_EQ(one.contact_energies.size(), one.energies.size());
  ASSERT_EQ(other.contact_energies.size(), other.energies.size());
  for (std::size_t s = 0; s < one.energies.size(); ++s) {
    SCOPED_TRACE(::testing::Message() << "energy sample " << s);
    const Energies& a = one.energies[s];
    const Energies& b = other.energies[s];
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

std::string save(const Solver& solver, const std::string& name = "test.ckpt") {
  std::ostringstream out;
  core::CheckpointWriter writer(out, name);
  solver.save_state(writer);
  writer.finish();
  return out.str();
}

void load(Solver& solver, const std::string& bytes, const std::string& name = "test.ckpt") {
  std::istringstream in(bytes);
  core::CheckpointReader reader(in, name);
  solver.load_state(reader);
  reader.finish();
}

/// The InputError message of loading `bytes` into a fresh `setup` ("" when none is thrown).
std::string load_error(const ModelSetup& setup, const std::string& bytes) {
  Solver solver(setup);
  try {
    load(solver, bytes, "broken.ckpt");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(Checkpoint, BlastDiscResumesBitIdentically) {
  constexpr int saved_at = 300, more = 200;
  Solver reference(blast_disc());
  reference.set_time_step(0.5 * reference.stable_time_step().critical);
  advance(reference, saved_at);
  const std::size_t breaks_at_save = reference.joints().breaks.size();
  const std::size_t searches_at_save = static_cast<std::size_t>(reference.contact_search()->search_count());
  ASSERT_GT(breaks_at_save, 20u) << "joints should have broken before the checkpoint";
  ASSERT_GT(reference.contact_search()->pair_list().pairs.size(), 1000u);
  reference.request_energy();  // a pending request travels with the checkpoint
  const std::string bytes = save(reference);

  RunState expected;
  advance(reference, more, &expected);
  record(reference, expected);
  std::printf("blast disc: %zu breaks at the checkpoint, %zu after %d more steps; %zu contact pairs, %lld searches\n",
              breaks_at_save, expected.break_joints.size(), more, expected.pairs.size(),
              static_cast<long long>(expected.searches));
  EXPECT_GT(expected.break_joints.size(), breaks_at_save + 20) << "joints should go on breaking after the checkpoint";
  EXPECT_GT(static_cast<std::size_t>(expected.searches), searches_at_save) << "the pair list should be searched again";
  EXPECT_GT(expected.energies.back().friction, 0.0);
  EXPECT_TRUE(std::any_of(expected.joint_gas_pressure.begin(), expected.joint_gas_pressure.end(), [](double p) {
    return p > 0.0;
  })) << "the gas should be in the cracks";

  // A solver built afresh from the same set-up (its own time step, never stepped) takes the state.
  Solver restored(blast_disc());
  load(restored, bytes);
  EXPECT_TRUE(save(restored) == bytes) << "saving a restored solver gives the same bytes";
  RunState resumed;
  advance(restored, more, &resumed);
  record(restored, resumed);
  {
    SCOPED_TRACE("restored into a fresh solver");
    expect_identical(expected, resumed);
  }

  // Loading overwrites everything: a solver already stepped, with another time step, resumes alike.
  Solver stepped(blast_disc());
  stepped.set_time_step(0.3 * stepped.stable_time_step().critical);
  advance(stepped, 40);
  load(stepped, bytes);
  RunState resumed_stepped;
  advance(stepped, more, &resumed_stepped);
  record(stepped, resumed_stepped);
  {
    SCOPED_TRACE("restored into a stepped solver");
    expect_identical(expected, resumed_stepped);
  }
}

TEST(Checkpoint, RankineBlastDiscResumesBitIdentically) {
  // Seed 000's softening triangles carry their plastic strains, κ, branches and separation flags.
  constexpr int saved_at = 300, more = 200;
  Solver reference(blast_disc(true));
  reference.set_time_step(0.5 * reference.stable_time_step().critical);
  advance(reference, saved_at);
  ASSERT_GT(reference.rankine_work(), 0.0) << "triangles should have softened before the checkpoint";
  const std::size_t breaks_at_save = reference.joints().breaks.size();
  const std::string bytes = save(reference);
  RunState expected;
  advance(reference, more, &expected);
  record(reference, expected);
  EXPECT_GT(expected.break_joints.size(), breaks_at_save) << "joints should go on being released after the checkpoint";
  Solver restored(blast_disc(true));
  load(restored, bytes);
  EXPECT_TRUE(save(restored) == bytes);
  RunState resumed;
  advance(restored, more, &resumed);
  record(restored, resumed);
  expect_identical(expected, resumed);
}

TEST(Checkpoint, RelaxationWithScaledMassesResumesBitIdentically) {
  auto plate = [] {
    ModelSetup setup;
    // Graded towards the hole, so that the mass scaling has small elements to scale.
    setup.mesh =
        mesh::generate_mesh({mesh::DomainShape::Kind::rectangle, 1.0, 1.0, 0.0}, {{"hole", 0.0, 0.0, 0.1}}, {0.015, 0.08});
    setup.rock = {2825.0, 18e9, 0.17, material::PlaneAssumption::strain};
    setup.boundaries = {{"left", core::BoundaryKind::fixed}};
    setup.damping_ratio = 0.5;
    return setup;
  };
  auto static_forces = [](const Solver& solver) {
    std::vector<StaticNodalForce> forces;
    const NodeArrays& nodes = solver.nodes();
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (nodes.x0[i] > 0.5 - 1e-9) forces.push_back({static_cast<std::int32_t>(i), 1e5, 2e4 * nodes.y0[i]});
    EXPECT_GT(forces.size(), 5u) << "the right side should be pulled";
    return forces;
  };
  // The relaxation ramp, then the dynamic phase with the true masses; the scale is the caller's.
  auto run = [](Solver& solver, int from, int to, RunState& state) {
    for (int step = from; step < to; ++step) {
      if (step == 120) solver.end_relaxation();
      if (step < 120) solver.set_static_force_scale(std::min(1.0, step / 60.0));
      solver.request_energy();
      solver.step();
      state.energies.push_back(solver.energies());
      state.contact_energies.push_back(solver.contact_energies());
    }
  };
  constexpr int saved_at = 70, end = 180;
  Solver reference(plate());
  reference.set_static_forces(static_forces(reference));
  reference.begin_relaxation(2e4, true);
  ASSERT_GT(reference.largest_mass_scale(), 2.0);
  RunState before, expected;
  run(reference, 0, saved_at, before);
  const double mass_scale = reference.largest_mass_scale();
  const std::string bytes = save(reference);
  run(reference, saved_at, end, expected);
  record(reference, expected);

  // The fresh solver has neither the static forces nor the relaxation: both come from the checkpoint.
  Solver restored(plate());
  load(restored, bytes);
  EXPECT_TRUE(restored.relaxing());
  EXPECT_EQ(restored.largest_mass_scale(), mass_scale);
  RunState resumed;
  run(restored, saved_at, end, resumed);
  record(restored, resumed);
  expect_identical(expected, resumed);
  const double reference_step = reference.time_step(), restored_step = restored.time_step();
  EXPECT_EQ(std::memcmp(&reference_step, &restored_step, sizeof(double)), 0) << "end_relaxation gives the same time step";
}

TEST(Checkpoint, TruncatedCorruptedOrForeignArchivesAreInputErrors) {
  Solver solver(small_plate(6));
  advance(solver, 20);
  const std::string bytes = save(solver);
  ASSERT_EQ(load_error(small_plate(6), bytes), "");

  for (const std::size_t length : {std::size_t{0}, std::size_t{5}, std::size_t{16}, bytes.size() / 2, bytes.size() - 1}) {
    SCOPED_TRACE(::testing::Message() << "cut to " << length << " bytes");
    const std::string message = load_error(small_plate(6), bytes.substr(0, length));
    EXPECT_NE(message.find("broken.ckpt"), std::string::npos) << message;
    EXPECT_TRUE(message.find("truncated") != std::string::npos || message.find("not a Brisance checkpoint") != std::string::npos)
        << message;
  }
  std::string flipped = bytes;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  EXPECT_NE(load_error(small_plate(6), flipped).find("corrupted"), std::string::npos);
  std::string foreign = bytes;
  foreign[0] = 'X';
  EXPECT_NE(load_error(small_plate(6), foreign).find("not a Brisance checkpoint"), std::string::npos);
  std::string newer = bytes;
  newer[8] = static_cast<char>(newer[8] + 1);  // the format version's low byte (little endian)
  EXPECT_NE(load_error(small_plate(6), newer).find("format version"), std::string::npos);

  // A well-formed archive of another engine's state.
  std::ostringstream out;
  core::CheckpointWriter writer(out, "dem.ckpt");
  writer.begin_section("dem.model");
  writer.write(std::int64_t{42});
  writer.end_section();
  writer.finish();
  EXPECT_NE(load_error(small_plate(6), out.str()).find("expected section 'fdem.solver', found 'dem.model'"), std::string::npos);
}

TEST(Checkpoint, ArchivesOfAnotherScenarioAreInputErrors) {
  Solver solver(small_plate(6));
  advance(solver, 5);
  const std::string bytes = save(solver);
  const std::string other_mesh = load_error(small_plate(7), bytes);
  EXPECT_NE(other_mesh.find("does not match this scenario"), std::string::npos) << other_mesh;
  EXPECT_NE(other_mesh.find("nodes"), std::string::npos) << other_mesh;
  const std::string other_strengths = load_error(small_plate(6, 2), bytes);
  EXPECT_NE(other_strengths.find("does not match this scenario"), std::string::npos) << other_strengths;
  ModelSetup without_contact = small_plate(6);
  without_contact.contact.reset();
  EXPECT_NE(load_error(without_contact, bytes).find("does not match this scenario"), std::string::npos);
}

}  // namespace
}  // namespace brisance::fdem
