// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "analysis/fragments.hpp"
#include "app/bonded_particle_run.hpp"
#include "app/crack_arrest.hpp"
#include "app/fdem_joint_sets.hpp"
#include "app/gas_summary.hpp"
#include "app/in_situ_stage.hpp"
#include "app/run_checkpoint.hpp"
#include "app/run_loop.hpp"
#include "app/run_summary.hpp"
#include "core/error.hpp"
#include "fdem/element_check.hpp"
#include "gas/gas_model.hpp"
#include "gas/volume_split.hpp"
#include "mesh/mesh_jitter.hpp"
#include "output/fdem_blast_output.hpp"
#include "output/field_output.hpp"
#include "output/fracture_output.hpp"
#include "output/muckpile_output.hpp"
#include "output/output_folder.hpp"
#include "output/passing_output.hpp"
#include "output/progress.hpp"
#include "output/reach_output.hpp"
#include "output/run_files.hpp"

namespace brisance::app {
namespace {

nlohmann::json energy_json(const fdem::Energies& e, double time) {
  return {{"time", time},
          {"kinetic", e.kinetic},
          {"strain", e.strain},
          {"external_work", e.external_work},
          {"boundary_absorbed", e.boundary_absorbed},
          {"joint_stored", e.joint_stored},
          {"fracture", e.fracture},
          {"damping", e.damping},
          {"contact_elastic", e.contact_elastic},
          {"friction", e.friction},
          {"balance_error", e.balance_error()}};
}

const char* energy_header =
    "time,kinetic,strain,external_work,boundary_absorbed,joint_stored,fracture,damping,contact_elastic,friction\n";

std::string energy_row(double time, const fdem::Energies& e) {
  return fmt::format("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", time, e.kinetic, e.strain,
                     e.external_work, e.boundary_absorbed, e.joint_stored, e.fracture, e.damping, e.contact_elastic, e.friction);
}

/// The probes located in the mesh; a probe outside it is reported at its line in the scenario.
analysis::ProbeSet locate_probes(const scenario::Scenario& scenario, const fdem::Solver& solver) {
  for (std::size_t p = 0; p < scenario.probes.size(); ++p) {
    try {
      analysis::ProbeSet single({scenario.probes[p]}, solver);
    } catch (const InputError& error) {
      throw InputError(fmt::format("{}: {}", scenario.locations.at(fmt::format("probe[{}]", p)), error.what()));
    }
  }
  return analysis::ProbeSet(scenario.probes, solver);
}

}  // namespace

SetupSummary check_setup(const scenario::Scenario& scenario) {
  SetupSummary summary;
  summary.warnings = scenario_warnings(scenario);
  if (scenario.method == scenario::SolverMethod::bonded_particles) {
    // The packing is not made here (it takes the longest): its inputs were checked on reading.
    summary.particles = dem::expected_particle_count(scenario::packing_parameters(scenario, *scenario.bonded_particles));
    return summary;
  }
  fdem::Solver solver(scenario::build_model(scenario, scenario::build_mesh(scenario)));
  locate_probes(scenario, solver);
  if (!scenario.joint_sets.empty()) scenario::fdem_joint_network(scenario, solver);  // the joint network, as the run makes it
  std::optional<InSituPlan> in_situ;
  if (scenario.in_situ) in_situ = plan_in_situ(scenario, solver);
  summary.triangles = solver.triangles().size();
  summary.nodes = solver.nodes().size();
  summary.joints = solver.joints().size();
  summary.time_step = scenario.run.time_step_safety * solver.stable_time_step().critical;
  const RunSchedule schedule{scenario.run.end_time, summary.time_step, scenario.run.output_interval, scenario.run.energy_interval,
                             scenario.run.probe_interval};
  summary.steps = schedule.total_steps();

  // One snapshot's size, written to a scratch file, times the snapshots; CSV rows at about 16
  // characters a number.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / fmt::format("brisance_check_{}.vtu", static_cast<long>(getpid()));
  output::write_state_vtu(solver, scratch);
  const double snapshot_bytes = static_cast<double>(std::filesystem::file_size(scratch));
  std::filesystem::remove(scratch);
  constexpr double bytes_per_number = 16.0;
  const double end = scenario.run.end_time;
  const double snapshots = std::floor(end / scenario.run.output_interval) + 2.0;
  const double probe_rows = std::floor(end / scenario.run.probe_interval) + 2.0;
  const double energy_rows = std::floor(end / scenario.run.energy_interval) + 2.0;
  const double probe_columns = 1.0 + 5.0 * static_cast<double>(scenario.probes.size());
  const double energy_columns = 10.0 + (solver.gas() ? 1.0 + 3.0 * static_cast<double>(scenario.holes.size()) : 0.0);
  summary.output_bytes =
      snapshots * snapshot_bytes +
      bytes_per_number * (probe_rows * probe_columns * (scenario.probes.empty() ? 0.0 : 1.0) + energy_rows * energy_columns);
  if (summary.output_bytes > output_size_warning)
    summary.warnings.push_back(
        fmt::format("the run would write about {:.3g} GB; raise run.output_interval, "
                    "run.probe_interval or run.energy_interval, or check run.end_time",
                    summary.output_bytes / 1e9));

  // Timed steps of the intact rock at t = 0 (no gas, no contact yet): a lower bound on the step cost.
  solver.set_time_step(summary.time_step);
  const std::int64_t timed_steps = std::min<std::int64_t>(summary.steps, 20);
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t n = 0; n < timed_steps; ++n) solver.step();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (timed_steps > 0)
    summary.estimated_seconds = seconds / static_cast<double>(timed_steps) * static_cast<double>(summary.steps);

  // The relaxation's steps with its scaled masses, timed the same way. Its length is not known
  // before it converges: the seed 001 cases converged at the ramp plus 4.8 transits L/c_p (the
  // hold time is one transit), so ramp + 5 transits is the estimate; after a static solve, it is
  // a tenth of the hold time (the solve itself is not timed here).
  if (in_situ && in_situ->relax) {
    const insitu::RelaxationSettings& settings = in_situ->settings;
    solver.set_static_forces(in_situ->forces);
    solver.begin_relaxation(settings.damping_rate, settings.scale_masses);
    summary.relaxation_time_step = solver.time_step();
    const double relaxation_time = in_situ->static_solve
                                       ? settings.hold_time * insitu::hold_transits_after_static_solve / insitu::hold_transits
                                       : settings.ramp_time + 5.0 * settings.hold_time;
    summary.relaxation_steps = static_cast<std::int64_t>(std::ceil(relaxation_time / summary.relaxation_time_step));
    const auto relax_start = std::chrono::steady_clock::now();
    for (int n = 0; n < 20; ++n) solver.step();
    const double relax_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - relax_start).count();
    summary.relaxation_seconds = relax_seconds / 20.0 * static_cast<double>(summary.relaxation_steps);
    solver.end_relaxation();
  }
  return summary;
}

void write_mesh_only(const scenario::Scenario& scenario, const std::filesystem::path& output_folder) {
  if (scenario.method == scenario::SolverMethod::bonded_particles)
    throw InputError(fmt::format("{}: [solver] method = \"bonded_particles\" has no mesh; run it to get particles.vtu",
                                 scenario.locations.at("solver.method")));
  output::write_mesh_vtu(scenario::build_mesh(scenario), output_folder);
}

namespace {

/// An FDEM run for the run loop (app/run_loop.hpp): the solver with its probes, CSV files and snapshots.
class FdemRun {
public:
  /// A new run; or, with `resume`, the continuation of the run whose checkpoint that is (its files
  /// are cut back to the checkpoint, and the caller loads the solver's state).
  FdemRun(const scenario::Scenario& scenario, const std::filesystem::path& out, RunSummary& summary,
          const RunCheckpoint* resume = nullptr)
      : scenario_(scenario),
        out_(out),
        summary_(summary),
        solver_(scenario::build_model(scenario, scenario::build_mesh(scenario))),
        arrest_(arrest_criterion(scenario, solver_)),
        probes_(locate_probes(scenario, solver_)),
        fields_(out),
        energy_csv_(resume ? output::CsvFile(out / "energy.csv", resume->energy_bytes) : output::CsvFile(out / "energy.csv")),
        probe_csv_(resume ? output::CsvFile(out / "probes.csv", resume->probe_bytes) : output::CsvFile(out / "probes.csv")) {
    solver_.set_time_step(scenario.run.time_step_safety * solver_.stable_time_step().critical);
    peak_velocity_.assign(probes_.probes().size(), 0.0);
    peak_time_.assign(probes_.probes().size(), 0.0);
    if (resume) {
      if (resume->peak_velocity.size() != peak_velocity_.size() || resume->peak_time.size() != peak_time_.size() ||
          (resume->gas_bytes >= 0) != (solver_.gas() != nullptr))
        throw InputError(
            fmt::format("{}: the checkpoint does not match the scenario (probes or gas differ)", checkpoint_file(out).string()));
      peak_velocity_ = resume->peak_velocity;
      peak_time_ = resume->peak_time;
      energy_time_ = resume->energy_time;
      fields_.restore(resume->snapshots);
      if (solver_.gas()) open_gas_csv(resume->gas_bytes);
      return;
    }
    energy_csv_.row(energy_header);
    std::string header = "time";
    for (const auto& probe : probes_.probes())
      for (const char* column : {"vx", "vy", "sxx", "syy", "sxy"}) header += fmt::format(",{}_{}", probe.name, column);
    probe_csv_.row(header + "\n");
    if (solver_.gas()) {
      // gas.csv: each hole's gas pressure, the volume it fills and the cracks it has reached, and
      // where that volume is (gas/volume_split.hpp).
      open_gas_csv(-1);
      std::string gas_header = "time";
      for (const scenario::HoleSpec& hole : scenario.holes)
        for (const char* column : {"pressure", "volume", "wetted_cracks", "volume_hole", "volume_crushed_zone", "volume_cracks"})
          gas_header += fmt::format(",{}_{}", hole.geometry.name, column);
      gas_csv_->row(gas_header + "\n");
    }
  }

  /// checkpoint/state.bin: the loop's state, the files' sizes, the summary so far, then the solver's.
  void save_checkpoint(const LoopState& state) {
    RunCheckpoint run;
    run.engine = scenario::solver_method_names[static_cast<int>(scenario::SolverMethod::fdem)];
    run.loop = state;
    run.summary = summary_.saved();
    run.energy_bytes = energy_csv_.size();
    run.probe_bytes = probe_csv_.size();
    run.gas_bytes = gas_csv_ ? gas_csv_->size() : -1;
    run.snapshots = fields_.entries();
    run.peak_velocity = peak_velocity_;
    run.peak_time = peak_time_;
    run.energy_time = energy_time_;
    write_checkpoint(out_, run, [&](core::CheckpointWriter& writer) { solver_.save_state(writer); });
  }

  fdem::Solver& solver() { return solver_; }
  double time() const { return solver_.time(); }
  std::int64_t step_count() const { return solver_.step_count(); }
  int snapshots() const { return fields_.snapshots(); }
  /// Time of the last energy sample (the start of its step) [s].
  double energy_time() const { return energy_time_; }

  void step(bool sample_energy) {
    if (sample_energy) solver_.request_energy();
    solver_.step();
    if (!sample_energy) return;
    energy_time_ = solver_.time() - solver_.time_step();
    energy_csv_.row(energy_row(energy_time_, solver_.energies()));
    write_gas(energy_time_);
  }
  void sample_probes(bool write_row) {
    if (probes_.probes().empty()) return;
    probes_.sample(solver_, samples_);
    for (std::size_t p = 0; p < samples_.size(); ++p) {
      const double speed = std::hypot(samples_[p].vx, samples_[p].vy);
      if (speed > peak_velocity_[p]) peak_velocity_[p] = speed, peak_time_[p] = solver_.time();
    }
    if (!write_row) return;
    std::string row = fmt::format("{:.9e}", solver_.time());
    for (const auto& s : samples_) row += fmt::format(",{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}", s.vx, s.vy, s.sxx, s.syy, s.sxy);
    probe_csv_.row(row + "\n");
  }
  void write_snapshot() {
    fields_.write(solver_);
    // With run.crack_frames, the crack map of every snapshot too: frames for an animation.
    if (scenario_.run.crack_frames && solver_.has_joints()) {
      std::filesystem::create_directories(out_ / "frames");
      output::write_cracks_png(solver_, fmt::format("{} - t = {:.3f} ms", scenario_.name, solver_.time() * 1e3),
                               out_ / "frames" / fmt::format("cracks_{:04d}.png", fields_.snapshots() - 1));
    }
    fdem::check_triangles(solver_);  // a snapshot of inverted elements is written, then the run stops
  }
  void check_state() {
    if (solver_.step_count() % fdem::element_check_interval == 0) fdem::check_triangles(solver_);
  }
  /// Whether the cracks have arrested (app/crack_arrest.hpp), for run.stop_at_arrest.
  bool arrested() const { return cracks_arrested(arrest_, solver_); }
  void stopped_by(const char* reason) { stopped_by_ = reason; }
  /// "arrest" or "end_time" once the loop has ended the run; null before (or when it failed).
  const char* stop_reason() const { return stopped_by_; }
  void flush() {
    energy_csv_.flush();
    probe_csv_.flush();
    if (gas_csv_) gas_csv_->flush();
  }
  /// Peak particle velocity of each probe, max over the steps of |v| [m/s], and when it occurred.
  nlohmann::json probe_summary() const {
    nlohmann::json entries = nlohmann::json::object();
    for (std::size_t p = 0; p < probes_.probes().size(); ++p) {
      const analysis::Probe& probe = probes_.probes()[p];
      entries[probe.name] = {{"x", probe.x}, {"y", probe.y}, {"ppv", peak_velocity_[p]}, {"ppv_time", peak_time_[p]}};
    }
    return entries;
  }

private:
  /// The pressures the gas model set at the start of the step.
  void write_gas(double time) {
    if (!gas_csv_) return;
    const gas::GasModel& gas = *solver_.gas();
    // The crushed zones as they are now: hole_reach on the current broken flags.
    const std::vector<std::uint8_t>& broken = solver_.joints().broken;
    const std::vector<analysis::HoleReach> reach = analysis::hole_reach(gas_reach_.layout, broken, gas_reach_.holes);
    const std::vector<gas::GasVolumeParts> parts =
        gas::split_gas_volume(gas, solver_.gas_hole_volume(), solver_.gas_joint_volume(),
                              analysis::in_crushed_zone(gas_reach_.layout, gas_reach_.holes, reach));
    std::string row = fmt::format("{:.9e}", time);
    for (std::size_t h = 0; h < scenario_.holes.size(); ++h)
      row += fmt::format(",{:.9e},{:.9e},{},{:.9e},{:.9e},{:.9e}", gas.hole_pressure()[h], gas.hole_gas_volume()[h],
                         gas.hole_wetted_joints()[h], parts[h].hole, parts[h].crushed_zone, parts[h].cracks);
    gas_csv_->row(row + "\n");
  }

  /// gas.csv, new (`bytes` < 0) or cut back to `bytes`, and the joint layout its volume split uses.
  void open_gas_csv(std::int64_t bytes) {
    gas_csv_ = bytes < 0 ? std::make_unique<output::CsvFile>(out_ / "gas.csv")
                         : std::make_unique<output::CsvFile>(out_ / "gas.csv", bytes);
    gas_reach_ = output::reach_inputs(scenario_, solver_);
  }

  const scenario::Scenario& scenario_;
  std::filesystem::path out_;
  RunSummary& summary_;
  fdem::Solver solver_;
  ArrestCriterion arrest_;
  const char* stopped_by_ = nullptr;
  analysis::ProbeSet probes_;
  output::FieldOutput fields_;
  output::CsvFile energy_csv_, probe_csv_;
  std::unique_ptr<output::CsvFile> gas_csv_;
  output::ReachInputs gas_reach_;  ///< the joints and holes for gas.csv's crushed-zone volume
  std::vector<analysis::ProbeSample> samples_;
  std::vector<double> peak_velocity_, peak_time_;
  double energy_time_ = 0.0;
};

nlohmann::json holes_summary(const scenario::Scenario& scenario) {
  nlohmann::json holes = nlohmann::json::object();
  for (const scenario::HoleSpec& hole : scenario.holes) {
    nlohmann::json entry = {{"x", hole.geometry.x},  {"y", hole.geometry.y}, {"diameter", hole.geometry.diameter},
                            {"charge", hole.charge}, {"delay", hole.delay},  {"liner", hole.liner}};
    if (hole.geometry.shape == mesh::Hole::Shape::slot) {
      entry.erase("diameter");
      entry["shape"] = "slot";
      entry["width"] = hole.geometry.diameter;
      entry["bottom"] = hole.geometry.bottom;
      entry["collar"] = hole.collar;
      entry["stemming_length"] = hole.collar - hole.geometry.top;
      entry["column_length"] = hole.column_length;
      entry["stemmed"] = hole.stemmed;
      entry["initiation"] = scenario::initiation_names[static_cast<int>(hole.initiation)];
      if (hole.detonation_velocity > 0.0) entry["detonation_velocity"] = hole.detonation_velocity;
    }
    if (auto charge = scenario::resolve_charge(scenario, hole)) {
      entry["detonation_pressure"] = charge->detonation_pressure();
      entry["borehole_pressure"] = charge->borehole_pressure();
      entry["peak_pressure"] = charge->peak_pressure();
    }
    holes[hole.geometry.name] = entry;
  }
  return holes;
}

/// Runs an FDEM scenario (see run_simulation), or resumes it from `resume` (the reader after the
/// run's part of the checkpoint, `checkpoint`).
void run_fdem(const scenario::Scenario& scenario, const RunOptions& options, core::CheckpointReader* resume = nullptr,
              const RunCheckpoint* checkpoint = nullptr) {
  const auto wall_start = std::chrono::steady_clock::now();
  const int threads = omp_get_max_threads();
  const std::filesystem::path& out = options.output_folder;
  RunSummary summary(scenario, scenario::solver_method_names[static_cast<int>(scenario::SolverMethod::fdem)]);
  if (!resume) output::write_text(out / "scenario.toml", scenario.toml_text);

  FdemRun run(scenario, out, summary, checkpoint);
  fdem::Solver& solver = run.solver();
  if (resume) {
    solver.load_state(*resume);
    resume->finish();
    summary.restore(checkpoint->summary);
  } else {
    summary.json()["mesh"] = {{"triangles", solver.triangles().size()},
                              {"nodes", solver.nodes().size()},
                              {"min_angle", mesh::minimum_angle(solver.setup().mesh) * 180.0 / std::numbers::pi},
                              {"jitter", scenario.mesh.jitter},
                              {"seed", scenario.mesh.seed}};
    summary.json()["holes"] = holes_summary(scenario);
    // DFN joint sets: the open joints along the traces break before anything moves.
    if (nlohmann::json joints = apply_fdem_joint_sets(scenario, solver, out); !joints.is_null())
      summary.json()["joints"] = joints;
  }
  const double dt = solver.time_step();

  auto finish = [&](const std::string& status, const std::string& message) {
    nlohmann::json& json = summary.json();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    json["run"] = {
        {"steps", solver.step_count()},
        {"time_step", dt},
        {"critical_time_step", solver.stable_time_step().critical},
        {"time_step_limited_by", solver.stable_time_step().limited_by},
        {"end_time", solver.time()},
        {"requested_end_time", scenario.run.end_time},
        {"wall_seconds", wall},
        {"threads", threads},
        {"snapshots", run.snapshots()},
        {"triangle_steps_per_second",
         wall > 0.0 ? static_cast<double>(solver.step_count()) * static_cast<double>(solver.triangles().size()) / wall : 0.0}};
    // Where this process's wall time went (a resumed run counts from its resumption).
    const fdem::Solver::PhaseTimes& phases = solver.phase_times();
    json["run"]["phase_seconds"] = {{"gas", phases.gas},
                                    {"triangles", phases.triangles},
                                    {"joints", phases.joints},
                                    {"contact_search", phases.contact_search},
                                    {"contact_forces", phases.contact_forces},
                                    {"integrate", phases.integrate},
                                    {"other", phases.other},
                                    {"wait", phases.wait}};
    if (run.stop_reason()) json["run"]["stopped_by"] = run.stop_reason();
    json["run"]["stop_at_arrest"] = scenario.run.stop_at_arrest;
    const fdem::Energies& energies = solver.energies();
    json["energy"] = energy_json(energies, run.energy_time());
    if (const auto warning = energy_balance_warning(energies.balance_error(), energies.initial + energies.external_work))
      summary.warn(*warning);
    if (!scenario.probes.empty()) json["probes"] = run.probe_summary();
    const analysis::FragmentSet fragments = analysis::find_fragments(solver);
    json["fragments"] = {{"count", fragments.fragments.size()}, {"largest_mass_fraction", fragments.largest_mass_fraction()}};
    output::write_fragments_csv(fragments, out / "fragments.csv");
    // Size distribution of every fragment, by equivalent circle diameter (passing.csv, passing.png).
    std::vector<analysis::SizedMass> sized;
    for (const analysis::Fragment& fragment : fragments.fragments) sized.push_back({fragment.equivalent_diameter, fragment.mass});
    json["fragments"].update(
        output::write_passing(sized, fmt::format("{} - fragments at t = {:.3f} ms", scenario.name, solver.time() * 1e3), out));
    if (solver.has_joints()) {
      json["blast"] = output::fdem_blast_metrics(scenario, solver, fragments, out);
      json["fracture"] = output::fracture_summary(solver);
      const nlohmann::json reach = output::write_reach(scenario, solver, out);
      for (const auto& [name, entry] : reach["holes"].items()) json["holes"][name].update(entry);
      json["free_surfaces"] = reach["free_surfaces"];
      if (solver.gas()) {
        json["gas"] = gas_summary(scenario, solver);
        if (run.stop_reason() && std::string_view(run.stop_reason()) == "end_time")
          for (const std::string& warning : gas_front_warnings(scenario, json)) summary.warn(warning);
      }
      if (output::writes_muckpile(scenario)) json["muckpile"] = output::write_muckpile(scenario, solver, out);
      output::write_cracks_vtu(solver, out / "cracks.vtu");
      output::write_cracks_png(solver, fmt::format("{} - t = {:.3f} ms", scenario.name, solver.time() * 1e3), out / "cracks.png");
    }
    summary.write(out, status, message);
  };

  // In-situ stress first: the blast starts at t = 0 from the relaxed state (a checkpoint holds it).
  if (scenario.in_situ && !resume) {
    try {
      run_in_situ_stage(scenario, solver, out, summary.json());
    } catch (const NumericalError& error) {
      finish(status_numerical_failure, error.what());
      throw;
    } catch (const InterruptedError& error) {
      finish(status_interrupted, error.what());
      throw;
    }
  }
  const RunSchedule schedule{scenario.run.end_time,        dt,
                             scenario.run.output_interval, scenario.run.energy_interval,
                             scenario.run.probe_interval,  scenario.run.stop_at_arrest};
  output::ProgressLine progress(options.progress, scenario.run.end_time);
  run_time_loop(run, schedule, progress, finish, checkpoint ? checkpoint->loop : LoopState{},
                CheckpointPolicy{options.checkpoint_interval, true});
  std::filesystem::remove_all(checkpoint_file(out).parent_path());  // the run is complete: nothing to resume
}

}  // namespace

void run_simulation(const scenario::Scenario& scenario, const RunOptions& options) {
  // Held before --overwrite removes anything: a live run's files are never deleted under it.
  const output::FolderLock lock(options.output_folder);
  output::prepare_output_folder(options.output_folder, options.overwrite);
  if (options.threads > 0) omp_set_num_threads(options.threads);
  if (scenario.method == scenario::SolverMethod::bonded_particles)
    run_bonded_particles(scenario, options);
  else
    run_fdem(scenario, options);
}

void resume_simulation(const RunOptions& options) {
  const std::filesystem::path& out = options.output_folder;
  const std::filesystem::path file = checkpoint_file(out);
  if (!std::filesystem::is_directory(out)) throw InputError(fmt::format("{}: no such run folder to resume", out.string()));
  const output::FolderLock lock(out);  // a run still writing there is not resumed beside itself
  if (!std::filesystem::exists(file))
    throw InputError(
        fmt::format("{}: no checkpoint to resume from (a run writes one when SIGINT or SIGTERM stops it, "
                    "and every --checkpoint-interval; a complete run removes it)",
                    file.string()));
  // The scenario as run, with its overrides, is the one the checkpoint belongs to.
  const scenario::Scenario scenario = scenario::load_scenario(out / "scenario.toml");
  if (options.threads > 0) omp_set_num_threads(options.threads);
  std::ifstream stream(file, std::ios::binary);
  core::CheckpointReader reader(stream, file.string());
  const RunCheckpoint checkpoint = read_run_checkpoint(reader);
  const std::string_view method = scenario::solver_method_names[static_cast<int>(scenario.method)];
  if (checkpoint.engine != method)
    throw InputError(fmt::format("{}: a checkpoint of a {} run, but {} runs {}", file.string(), checkpoint.engine,
                                 (out / "scenario.toml").string(), method));
  if (scenario.method == scenario::SolverMethod::bonded_particles)
    run_bonded_particles(scenario, options, &reader, &checkpoint);
  else
    run_fdem(scenario, options, &reader, &checkpoint);
}

}  // namespace brisance::app
