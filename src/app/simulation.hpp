// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Running a scenario: the time loop with its outputs (fields, probes, energy, summary).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace brisance::app {

/// How a run is carried out.
struct RunOptions {
  std::filesystem::path output_folder;  ///< created if missing
  int threads = 0;                      ///< OpenMP threads; 0 = the OpenMP default
  bool progress = false;                ///< print a progress line on stderr
  bool overwrite = false;               ///< replace an earlier run's results in output_folder (else refuse)
  double checkpoint_interval = 0.0;     ///< wall seconds between checkpoints (0: only when interrupted)
};

/// Runs the scenario (the bonded-particle engine when its method says so, app/bonded_particle_run.hpp)
/// and writes fields.pvd + fields/*.vtu, probes.csv, energy.csv, summary.json
/// and scenario.toml (as run) into the output folder, through the run loop of app/run_loop.hpp.
/// An output folder holding an earlier run's results is refused (InputError) unless
/// `options.overwrite`. On a numerical failure (a blow-up, an inverted triangle) the outputs
/// written so far are kept, summary.json records it, and the NumericalError is rethrown (exit 3);
/// on SIGINT/SIGTERM the outputs of the state reached are written and InterruptedError is thrown.
void run_simulation(const scenario::Scenario& scenario, const RunOptions& options);

/// Continues the run in `options.output_folder` from its checkpoint (checkpoint/state.bin, written
/// when SIGINT/SIGTERM stopped it or every checkpoint_interval), with the scenario as run
/// (its scenario.toml): the outputs are those the uninterrupted run would have written, bit for
/// bit (timings aside). InputError when there is no checkpoint or it does not match.
void resume_simulation(const RunOptions& options);

/// Sizes of a scenario's model and what a run of it costs, from a full set-up and a few timed steps.
struct SetupSummary {
  std::size_t triangles = 0, nodes = 0, joints = 0;
  double time_step = 0.0;        ///< [s]
  std::int64_t steps = 0;        ///< to end_time
  double estimated_seconds = 0;  ///< wall time of the steps, from timed steps of intact rock: a lower bound
                                 ///< (fracture and contact make steps slower); 0 when not estimated
  double output_bytes = 0;       ///< fields, probes.csv, energy.csv, gas.csv together (estimate)
  /// The in-situ relaxation before the blast (0 without one): its time step with scaled masses [s],
  /// the steps to about ramp_time + 5 L/c_p (where the measured cases converged; the criterion
  /// decides in the run) and their wall time from timed relaxation steps [s].
  double relaxation_time_step = 0.0;
  std::int64_t relaxation_steps = 0;
  double relaxation_seconds = 0.0;
  std::size_t particles = 0;          ///< bonded_particles: the expected disk count (the packing is not made)
  std::vector<std::string> warnings;  ///< delays after end_time, an output volume above output_size_warning
};

/// Builds everything a run needs (mesh, solver, probes), times a few steps on a scratch copy and
/// reports the model's size and the run's cost; throws InputError for anything `run` would reject.
SetupSummary check_setup(const scenario::Scenario& scenario);

/// Writes the mesh (mesh.vtu with triangles, boundary.vtu with the boundary groups) only.
void write_mesh_only(const scenario::Scenario& scenario, const std::filesystem::path& output_folder);

}  // namespace brisance::app
