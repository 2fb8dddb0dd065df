// SPDX-License-Identifier: GPL-3.0-or-later
// Throughput of the explicit solver in triangle-steps per second (triangles × steps / wall time),
// on a 20,000-triangle elastic plate and a ~200,000-triangle graded borehole mesh, 1 and 2 threads.
//   build/bench/brisance_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <vector>

#include "contact/potential_contact.hpp"
#include "fdem/solver.hpp"
#include "mesh/mesh_generator.hpp"
#include "narrow_phase.hpp"

namespace {

using namespace brisance;

fdem::ModelSetup sandstone_setup(mesh::TriangleMesh mesh) {
  fdem::ModelSetup setup;
  setup.mesh = std::move(mesh);
  setup.rock = {2825.0, 18e9, 0.17, material::PlaneAssumption::strain};
  return setup;
}

/// A 1 m square plate of 100 × 100 cells (20,000 triangles), fixed on the left, loaded on the right.
fdem::ModelSetup plate_setup() {
  fdem::ModelSetup setup = sandstone_setup(mesh::structured_rectangle(1.0, 1.0, 100, 100, mesh::Diagonal::alternating));
  setup.boundaries = {{"left", core::BoundaryKind::fixed}, {"top", core::BoundaryKind::non_reflecting}};
  setup.loads.push_back({"right", explosive::StepPressure{1e6, 1e-4}, 0.0, false});
  return setup;
}

/// A 4 m square with a 100 mm borehole, 2 mm at the wall grading to 14 mm (about 190,000
/// triangles), non-reflecting sides, loaded by the seed 001 pulse.
fdem::ModelSetup borehole_setup() {
  fdem::ModelSetup setup = sandstone_setup(
      mesh::generate_mesh({mesh::DomainShape::Kind::rectangle, 4.0, 4.0, 0.0}, {{"hole", 0.0, 0.0, 0.1}}, {0.002, 0.014}));
  for (const char* side : {"left", "right", "top", "bottom"})
    setup.boundaries.emplace_back(side, core::BoundaryKind::non_reflecting);
  setup.loads.push_back({"hole", explosive::ExponentialPulse{1981.7e6, 25e-6}, 0.0, false});
  return setup;
}

void run_steps(benchmark::State& state, fdem::Solver& solver) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  solver.set_time_step(0.5 * solver.stable_time_step().critical);
  for (int warm = 0; warm < 5; ++warm) solver.step();
  for (auto _ : state) solver.step();
  const double triangles = static_cast<double>(solver.triangles().size());
  state.counters["triangles"] = triangles;
  state.counters["triangle_steps_per_second"] =
      benchmark::Counter(triangles * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void Plate20k(benchmark::State& state) {
  static fdem::Solver solver(plate_setup());
  run_steps(state, solver);
}
BENCHMARK(Plate20k)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The plate as an axisymmetric ring r ∈ [0.5, 1.5] m (rock.plane = "axisymmetric"): the hoop
/// stretch pass (fdem/axisymmetric_kernel.hpp) instead of the vectorised plane one.
void Plate20kAxisymmetric(benchmark::State& state) {
  static fdem::Solver solver([] {
    fdem::ModelSetup setup = plate_setup();
    for (double& x : setup.mesh.x) x += 1.0;
    setup.rock.plane = material::PlaneAssumption::axisymmetric;
    return setup;
  }());
  run_steps(state, solver);
}
BENCHMARK(Plate20kAxisymmetric)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The plate with seed 001's joints (Table 1) and damping k_μ = 1, before anything breaks.
fdem::ModelSetup jointed_plate_setup() {
  fdem::ModelSetup setup = plate_setup();
  fracture::FractureParameters parameters;
  parameters.strength = {6e6, 19e6, std::tan(40.0 * M_PI / 180.0)};
  parameters.constants = {540e9,
                          540e9,
                          200.0,
                          600.0,
                          fracture::SofteningCurve::munjiza,
                          fracture::softening_integral(fracture::SofteningCurve::munjiza)};
  setup.fracture = parameters;
  setup.damping_ratio = 1.0;
  return setup;
}

void Plate20kJoints(benchmark::State& state) {
  static fdem::Solver solver(jointed_plate_setup());
  run_steps(state, solver);
}
BENCHMARK(Plate20kJoints)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

/// The jointed plate with seed 000's cracking instead: Rankine softening in every triangle
/// (f_t 6 MPa, G_f 200 J/m²) and the joints as elastic glue. Before anything softens this times
/// the Rankine kernel (a principal-stress check per triangle, not vectorised) against the
/// cohesive model's vectorised triangle pass.
void Plate20kRankine(benchmark::State& state) {
  static fdem::Solver solver = [] {
    fdem::ModelSetup setup = jointed_plate_setup();
    setup.fracture->model = fracture::FractureModel::rankine;
    setup.fracture->rankine = {6e6, 200.0, fracture::CharacteristicLength::projected, {}};
    return fdem::Solver(std::move(setup));
  }();
  run_steps(state, solver);
}
BENCHMARK(Plate20kRankine)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

/// A blasthole disc of about 9,000 triangles (0.6 m across, 100 mm hole) with seed 001's joints,
/// contact and damping, stepped through the seed 001 pulse until about 2,700 joints have broken;
/// the benchmark then times steps of the fragmented state, with contact active.
std::unique_ptr<fdem::Solver> blast_disc() {
  fdem::ModelSetup setup = sandstone_setup(
      mesh::generate_mesh({mesh::DomainShape::Kind::disc, 0.0, 0.0, 0.6}, {{"hole", 0.0, 0.0, 0.1}}, {0.003, 0.008}));
  setup.boundaries = {{"outer", core::BoundaryKind::non_reflecting}};
  setup.loads.push_back({"hole", explosive::ExponentialPulse{1981.7e6, 25e-6}, 0.0, false});
  setup.fracture = jointed_plate_setup().fracture;
  setup.damping_ratio = 1.0;
  setup.contact = contact::ContactParameters{78.2e9, 40.0 * M_PI / 180.0, 0.0};
  auto solver = std::make_unique<fdem::Solver>(std::move(setup));
  solver->set_time_step(0.5 * solver->stable_time_step().critical);
  return solver;
}

/// Steps a blast disc until 2,700 joints have broken (or 1 ms); returns the step count.
std::int64_t break_disc(fdem::Solver& solver) {
  std::int64_t steps = 0;
  for (; solver.joints().breaks.size() < 2700 && solver.time() < 1e-3; ++steps) solver.step();
  return steps;
}

/// Where a step's time went between two readings of Solver::phase_times [µs per step].
void report_phases(benchmark::State& state, const fdem::Solver::PhaseTimes& before, const fdem::Solver::PhaseTimes& after,
                   double steps) {
  const double per_step = 1e6 / steps;
  state.counters["us_triangles"] = (after.triangles - before.triangles) * per_step;
  state.counters["us_joints"] = (after.joints - before.joints) * per_step;
  state.counters["us_contact_search"] = (after.contact_search - before.contact_search) * per_step;
  state.counters["us_contact_forces"] = (after.contact_forces - before.contact_forces) * per_step;
  state.counters["us_integrate"] = (after.integrate - before.integrate) * per_step;
  state.counters["us_other"] = (after.other + after.gas - before.other - before.gas) * per_step;
  state.counters["us_wait"] = (after.wait - before.wait) * per_step;
}

/// Steps of the fragmented disc, from the same state in every repetition: the disc is blasted
/// again (untimed) until 2,700 joints have broken, then 200 steps are timed. Timing a state that
/// keeps fragmenting while the benchmark runs would make the figure depend on how long it ran.
void BlastDisc9kFragmented(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const std::unique_ptr<fdem::Solver> solver = blast_disc();
  break_disc(*solver);
  const double broken_before = static_cast<double>(solver->joints().breaks.size());
  const auto searches_before = solver->contact_search()->search_count();
  const fdem::Solver::PhaseTimes before = solver->phase_times();
  for (auto _ : state) solver->step();
  report_phases(state, before, solver->phase_times(), static_cast<double>(state.iterations()));
  state.counters["searches"] = static_cast<double>(solver->contact_search()->search_count() - searches_before);
  const double triangles = static_cast<double>(solver->triangles().size());
  state.counters["triangles"] = triangles;
  state.counters["triangle_steps_per_second"] =
      benchmark::Counter(triangles * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["broken_joints"] = broken_before;
  // Joints past their peak but not broken take the full cohesive law every step.
  std::int64_t softening = 0;
  for (std::size_t j = 0; j < solver->joints().size(); ++j)
    softening += solver->joints().damaged[j] && !solver->joints().broken[j];
  state.counters["softening_joints"] = static_cast<double>(softening);
  state.counters["joints"] = static_cast<double>(solver->joints().size());
  state.counters["contact_pairs"] = static_cast<double>(solver->contact_search()->pair_list().pairs.size());
  state.counters["overlapping_pairs"] = static_cast<double>(solver->contact_energies().active_pairs);
}
BENCHMARK(BlastDisc9kFragmented)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(200);

/// The contact kernel alone (Munjiza's potential both ways with its exact gradient, no friction)
/// on the candidate pairs of the fragmented disc, as the blast left them: crack faces pressed
/// together, corner neighbours, near misses. Each repetition runs the separating-axis test on
/// every pair (prepare_pair) and the batched kernel on those that touch (touching_contacts), as
/// ContactForces does. `time_per_overlapping_pair` is the figure to watch.
void NarrowPhaseBlastPairs(benchmark::State& state) {
  static const std::vector<std::array<contact::TriangleCorners, 2>> pairs = [] {
    omp_set_num_threads(1);
    const std::unique_ptr<fdem::Solver> solver = blast_disc();
    break_disc(*solver);
    const auto& x = solver->nodes().x;
    const auto& y = solver->nodes().y;
    const auto& triangles = solver->triangles();
    std::vector<std::array<contact::TriangleCorners, 2>> corners;
    for (const auto& [a, b] : solver->contact_search()->pair_list().pairs) {
      std::array<contact::TriangleCorners, 2> pair;
      for (int k = 0; k < 3; ++k) {
        pair[0][k] = {x[triangles[a][k]], y[triangles[a][k]]};
        pair[1][k] = {x[triangles[b][k]], y[triangles[b][k]]};
      }
      corners.push_back(pair);
    }
    return corners;
  }();
  std::vector<contact::TouchingPair> touching;
  std::vector<contact::PairContact> contacts;
  std::size_t overlapping = 0;
  for (auto _ : state) {
    overlapping = bench::batched_narrow_phase(pairs, 78.2e9, touching, contacts);
    benchmark::DoNotOptimize(contacts.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs.size());
  state.counters["overlapping_pairs"] = static_cast<double>(overlapping);
  state.counters["pairs_per_second"] = benchmark::Counter(
      static_cast<double>(pairs.size()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["time_per_overlapping_pair"] =
      benchmark::Counter(static_cast<double>(overlapping) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(NarrowPhaseBlastPairs)->UseRealTime()->Unit(benchmark::kMillisecond);

/// The whole blast of the disc, from intact rock until 2,700 joints have broken: the average
/// throughput of a run, as a user sees it.
void BlastDisc9kRun(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  double triangle_steps = 0.0;
  fdem::Solver::PhaseTimes phases;
  double total_steps = 0.0, searches = 0.0, pairs = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto solver = blast_disc();
    state.ResumeTiming();
    const std::int64_t steps = break_disc(*solver);
    triangle_steps += static_cast<double>(steps) * static_cast<double>(solver->triangles().size());
    total_steps += static_cast<double>(steps);
    searches += static_cast<double>(solver->contact_search()->search_count());
    pairs += static_cast<double>(solver->contact_search()->pair_list().pairs.size());
    phases += solver->phase_times();
  }
  report_phases(state, fdem::Solver::PhaseTimes{}, phases, total_steps);
  state.counters["steps"] = total_steps / static_cast<double>(state.iterations());
  state.counters["searches"] = searches / static_cast<double>(state.iterations());
  state.counters["contact_pairs"] = pairs / static_cast<double>(state.iterations());
  state.counters["triangle_steps_per_second"] = benchmark::Counter(triangle_steps, benchmark::Counter::kIsRate);
}
BENCHMARK(BlastDisc9kRun)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(1);

/// The jointed plate with contact on, before anything breaks: intact pairs get no contact work.
void Plate20kJointsContact(benchmark::State& state) {
  static fdem::Solver solver = [] {
    fdem::ModelSetup setup = jointed_plate_setup();
    setup.contact = contact::ContactParameters{78.2e9, 40.0 * M_PI / 180.0, 0.0};
    return fdem::Solver(std::move(setup));
  }();
  run_steps(state, solver);
}
BENCHMARK(Plate20kJointsContact)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

void Borehole200k(benchmark::State& state) {
  static fdem::Solver solver(borehole_setup());
  run_steps(state, solver);
}
BENCHMARK(Borehole200k)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
