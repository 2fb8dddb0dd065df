// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/bonded_particle_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "app/run_loop.hpp"
#include "app/run_summary.hpp"
#include "core/error.hpp"
#include "dem/bonded_particle_model.hpp"
#include "dem/boundary_layer.hpp"
#include "dem/fragments.hpp"
#include "dem/hole_carving.hpp"
#include "dem/hole_pressure.hpp"
#include "output/blast_output.hpp"
#include "output/joint_output.hpp"
#include "output/packing_cache.hpp"
#include "output/particle_output.hpp"
#include "output/progress.hpp"
#include "output/run_files.hpp"
#include "scenario/scenario_joints.hpp"

namespace brisance::app {
namespace {

/// The packing's vessel-wall index of a scenario side name (rectangle: bottom 0, right 1, top 2,
/// left 3; disc: outer 0).
std::int32_t side_index(const std::string& side) {
  if (side == "bottom" || side == "outer") return 0;
  if (side == "right") return 1;
  if (side == "top") return 2;
  return 3;
}

/// A charged hole: the disks lining it and its pressure history from its delay.
struct HoleLoad {
  dem::HoleLining lining;
  explosive::PressureHistory history;
  double delay = 0.0;
  double adiabatic_gamma = 0.0;  ///< > 0: the pressure follows the products' adiabat as the hole widens
};

/// The disks a dashpot layer acts on, each once. The engine's ledger books the work of every load
/// from outside the pair loop (dem/energy_ledger.hpp) as external work, except the dashpots', which
/// the hook books as absorbed.
struct AppliedForces {
  std::vector<dem::ParticleIndex> particles;

  void add(const std::vector<dem::ParticleIndex>& disks) {
    for (const dem::ParticleIndex i : disks)
      if (std::find(particles.begin(), particles.end(), i) == particles.end()) particles.push_back(i);
  }
};

/// Throws NumericalError when a disk has a non-finite state or moves more than half its radius in
/// a step (the contact springs then miss each other: the run has blown up).
void check_motion(const dem::BondedParticleModel& model) {
  const dem::ParticleSet& p = model.particles();
  const double dt = model.time_step();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = std::hypot(p.velocity_x[i], p.velocity_y[i]);
    const bool finite =
        std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(speed) && std::isfinite(p.angular_velocity[i]);
    if (finite && speed * dt <= 0.5 * p.radius[i]) continue;
    throw NumericalError(fmt::format(
        "bonded particles: blow-up at step {} (t = {:.6g} s): particle {} at ({:.6g}, {:.6g}) m {} "
        "(|v| = {:.4g} m/s, time step {:.4g} s); lower run.time_step_safety or check the loads",
        model.step_count(), model.time(), i, p.x[i], p.y[i],
        finite ? fmt::format("moves {:.3g} of its radius in one step", speed * dt / p.radius[i]) : "has a non-finite state",
        speed, dt));
  }
}

/// A bonded-particle run for the run loop (app/run_loop.hpp): the model with its snapshots and
/// energy rows, sampled at the start of a step (the state the previous step left).
template <class WriteEnergy>
struct ParticleRun {
  dem::BondedParticleModel& model;
  output::ParticleOutput& snapshots;
  output::CsvFile& energy_csv;
  WriteEnergy& write_energy;
  const dem::ParticleSet& reference;
  double porosity;
  const std::filesystem::path& out;
  RunSummary& summary;

  /// checkpoint/state.bin: the loop's state, energy.csv's size, the snapshots, the summary so far,
  /// then the model's state (its ledger and the hook's last forces with it).
  void save_checkpoint(const LoopState& state) {
    RunCheckpoint run;
    run.engine = scenario::solver_method_names[static_cast<int>(scenario::SolverMethod::bonded_particles)];
    run.loop = state;
    run.summary = summary.saved();
    run.energy_bytes = energy_csv.size();
    run.snapshots = snapshots.entries();
    write_checkpoint(out, run, [&](core::CheckpointWriter& writer) { model.save_state(writer); });
  }

  double time() const { return model.time(); }
  std::int64_t step_count() const { return model.step_count(); }
  void step(bool sample_energy) {
    if (sample_energy) write_energy();
    model.step();
  }
  void sample_probes(bool) {}  // probes are FDEM's (analysis/probes.hpp): scenario reading refuses them here
  void write_snapshot() { snapshots.write(model, reference, porosity); }
  void check_state() { check_motion(model); }
  void flush() { energy_csv.flush(); }
};

/// A packing from the cache (dem::read_packing) when it holds this one, else made and cached.
struct CachedPacking {
  dem::Packing packing;
  std::filesystem::path file;  ///< the cache file (output::packing_cache_file)
  bool from_cache = false;
  std::string note;      ///< why the cache was not used or not written, if so
  double seconds = 0.0;  ///< wall time to read or make it
};

CachedPacking cached_packing(const dem::PackingParameters& genesis_input, const std::filesystem::path& out, bool show_progress) {
  using clock = std::chrono::steady_clock;
  CachedPacking result;
  const std::filesystem::path cache = output::packing_cache_file(out, genesis_input);
  result.file = cache;
  std::optional<dem::Packing> packing;
  std::string cache_note;
  const auto packing_start = clock::now();
  try {
    packing = dem::read_packing(cache, genesis_input);
  } catch (const InputError& error) {
    cache_note = fmt::format("unreadable cache file replaced ({})", error.what());
  }
  const bool from_cache = packing.has_value();
  if (!packing) {
    if (show_progress)
      fmt::print(stderr, "brisance: making a packing of about {} disks (cached as {})\n",
                 dem::expected_particle_count(genesis_input), cache.string());
    packing = dem::generate_packing(genesis_input);
    try {
      std::filesystem::create_directories(cache.parent_path());
      dem::write_packing(cache, *packing);
    } catch (const std::exception& error) {
      cache_note = fmt::format("not cached: {}", error.what());
    }
  }
  result.seconds = std::chrono::duration<double>(clock::now() - packing_start).count();
  result.packing = std::move(*packing);
  result.from_cache = from_cache;
  result.note = cache_note;
  return result;
}

/// The charged holes' loads on their lining disks (appended to `loads`); returns summary.json's "holes".
nlohmann::json charge_holes(const scenario::Scenario& scenario, const dem::Packing& packing, const dem::PackingShape& shape,
                            std::vector<HoleLoad>& hole_loads) {
  nlohmann::json holes = nlohmann::json::object();
  for (std::size_t h = 0; h < scenario.holes.size(); ++h) {
    const scenario::HoleSpec& hole = scenario.holes[h];
    nlohmann::json entry = {{"x", hole.geometry.x},
                            {"y", hole.geometry.y},
                            {"diameter", hole.geometry.diameter},
                            {"charge", hole.charge},
                            {"delay", hole.delay}};
    entry["lining_particles"] = packing.touching(dem::hole_boundary(shape, h)).size();
    if (!hole.charge.empty()) {
      const dem::HoleLining lining = dem::hole_lining(packing, h);
      HoleLoad load{lining, explosive::StepPressure{0.0, 0.0}, hole.delay};
      if (const auto charge = scenario::resolve_charge(scenario, hole)) {
        load.history = charge->wall_pulse();
        if (charge->adiabatic_expansion) load.adiabatic_gamma = charge->gamma;
        entry["adiabatic_expansion"] = charge->adiabatic_expansion;
        entry["detonation_pressure"] = charge->detonation_pressure();
        entry["borehole_pressure"] = charge->borehole_pressure();
        entry["peak_pressure"] = charge->peak_pressure();
        entry["pulse"] = explosive::wall_pulse_names[static_cast<int>(charge->pulse)];
      } else {
        load.history = scenario.pressures.at(hole.charge);
      }
      hole_loads.push_back(std::move(load));
    }
    holes[hole.geometry.name] = entry;
  }
  return holes;
}

/// Boundaries: kinematic conditions on the disks within one radius of a side, dashpot layers
/// (appended to `layers`, their disks to `dashpots`) on a non-reflecting one; returns summary.json's "boundaries".
nlohmann::json apply_boundaries(const scenario::Scenario& scenario, const dem::Packing& packing, const dem::PackingShape& shape,
                                dem::ParticleSet& particles, std::vector<dem::BoundaryLayer>& layers, AppliedForces& dashpots) {
  nlohmann::json boundaries = nlohmann::json::object();
  for (const auto& [side, kind] : scenario.boundaries) {
    const std::int32_t index = side_index(side);
    nlohmann::json entry = {{"condition", core::boundary_kind_names[static_cast<int>(kind)]}};
    if (kind == core::BoundaryKind::non_reflecting) {
      layers.push_back(dem::boundary_layer(packing, index));
      dashpots.add(layers.back().particles);
      entry["particles"] = layers.back().particles.size();
    } else if (kind != core::BoundaryKind::free) {
      std::uint8_t bits = dem::fixed_all;
      if (kind == core::BoundaryKind::fixed_x) bits = dem::fixed_x;
      if (kind == core::BoundaryKind::fixed_y) bits = dem::fixed_y;
      if (kind == core::BoundaryKind::roller) bits = index % 2 == 1 ? dem::fixed_x : dem::fixed_y;
      const std::vector<dem::ParticleIndex> held = dem::disks_near_side(particles, shape, index);
      for (const dem::ParticleIndex i : held) {
        particles.fixed[i] |= bits;
        if (bits & dem::fixed_x) particles.velocity_x[i] = 0.0;
        if (bits & dem::fixed_y) particles.velocity_y[i] = 0.0;
        if (bits & dem::fixed_rotation) particles.angular_velocity[i] = 0.0;
      }
      entry["particles"] = held.size();
    }
    boundaries[side] = entry;
  }
  return boundaries;
}

/// summary.json's "particles" and "packing": the assembly's disks and bonds, and how its packing was made.
void describe_packing(const dem::BondedParticleModel& model, const dem::Packing& packing, const CachedPacking& cached,
                      bool carved, nlohmann::json& summary) {
  const dem::ParticleSet& particles = model.particles();
  double total_mass = 0.0;
  for (const double m : particles.mass) total_mass += m;
  double smallest = 0.0, largest = 0.0;
  if (particles.size() > 0) {
    smallest = *std::min_element(particles.radius.begin(), particles.radius.end());
    largest = particles.largest_radius();
  }
  summary["particles"] = {{"count", particles.size()},
                          {"bonds", model.bonds().size()},
                          {"unbonded", dem::unbonded_particles(particles, model.bonds()).size()},
                          {"mass", total_mass},
                          {"area", packing.area},
                          {"porosity", packing.porosity},
                          {"radius_min", smallest},
                          {"radius_max", largest}};
  summary["packing"] = {{"cache_file", cached.file.string()},
                        {"from_cache", cached.from_cache},
                        {"seconds", cached.seconds},
                        {"genesis_steps", packing.steps},
                        {"locked_in_stress", packing.locked_in_stress},
                        {"force_ratio", packing.force_ratio},
                        {"rattlers", packing.rattlers},
                        {"holes", carved ? "carved" : "walls"}};
  if (!cached.note.empty()) summary["packing"]["note"] = cached.note;
}

/// The outputs of the state a run ended in: fragments.csv, the blast metrics and passing.csv
/// (output/blast_output.hpp), particles.vtu, bonds.vtu and cracks.png, with their parts of summary.json.
void write_final_outputs(const scenario::Scenario& scenario, const dem::BondedParticleModel& model,
                         const dem::ParticleSet& reference, const dem::PackingParameters& packing_input, double porosity,
                         const std::vector<dfn::JointTrace>& traces, const std::filesystem::path& out, nlohmann::json& summary) {
  const dem::ParticleSet& particles = model.particles();
  const dem::PackingShape& shape = packing_input.shape;
  const dem::ParticleFragments fragments = dem::bonded_fragments(particles, model.bonds());
  summary["fragments"] = {{"count", fragments.fragments.size()},
                          {"largest_mass_fraction", fragments.largest_mass_fraction()},
                          {"total_mass", fragments.total_mass}};
  output::write_particle_fragments_csv(fragments, out / "fragments.csv");
  summary["blast"] = output::write_blast_metrics(scenario, shape, reference, model.bonds(), fragments, porosity, out);
  // The size distribution of passing.csv (the blasted zone's, dem/blast_metrics.hpp) in the same
  // place as an FDEM run's.
  for (const char* key : {"passing", "swebrec", "rosin_rammler"})
    if (summary["blast"].contains(key)) summary["fragments"][key] = summary["blast"][key];
  summary["fracture"] = output::bond_fracture_summary(model.bonds());
  output::write_particles_vtu(model, reference, porosity, out / "particles.vtu");
  output::write_bonds_vtu(model, reference, out / "bonds.vtu");
  output::write_bond_cracks_png(model, reference, packing_input,
                                fmt::format("{} - t = {:.3f} ms", scenario.name, model.time() * 1e3), out / "cracks.png", traces);
}

/// The dashpots' impedance of the assembly (dem::dashpot_impedance) and summary.json's "dashpots", when there are layers.
dem::DashpotImpedance layer_impedance(const dem::BondedParticleModel& model, double area,
                                      const std::vector<dem::BoundaryLayer>& layers, nlohmann::json& summary) {
  dem::DashpotImpedance impedance;
  if (!layers.empty()) {
    impedance = dem::dashpot_impedance(model.particles(), model.bonds(), model.parameters(), area);
    summary["dashpots"] = {{"normal_impedance", impedance.normal},
                           {"shear_impedance", impedance.shear},
                           {"density", impedance.density},
                           {"youngs_modulus", impedance.youngs_modulus},
                           {"poisson_ratio", impedance.poisson_ratio},
                           {"p_wave_speed", impedance.normal / impedance.density},
                           {"s_wave_speed", impedance.shear / impedance.density}};
  }
  return impedance;
}

/// The forces from outside the pair loop: hole pressures on the lining disks and the dashpots of
/// the absorbing layers. The engine's ledger books the hole pressures' work as external and, through
/// absorb, the dashpots' as absorbed. The loads, layers and impedance must outlive the model's steps.
void set_blast_loads(dem::BondedParticleModel& model, const std::vector<HoleLoad>& hole_loads,
                     const std::vector<dem::BoundaryLayer>& layers, const dem::DashpotImpedance& impedance,
                     const AppliedForces& dashpots) {
  const std::size_t absorbing = model.ledger().add_absorbing_load(dashpots.particles);
  // `absorbing` by value: the hook runs after this function has returned.
  model.set_external_forces(
      [&model, &hole_loads, &layers, &impedance, absorbing](dem::ParticleSet& disks, double, std::int64_t, double time) {
        for (const HoleLoad& load : hole_loads) {
          double pressure = explosive::evaluate(load.history, time - load.delay);
          if (load.adiabatic_gamma > 0.0) pressure *= dem::adiabatic_factor(load.lining, disks, load.adiabatic_gamma);
          dem::apply_hole_pressure(load.lining, disks, pressure);
        }
        model.ledger().absorb(absorbing, disks, [&](dem::ParticleSet& target) {
          for (const dem::BoundaryLayer& layer : layers) dem::apply_dashpots(layer, impedance, target);
        });
      });
}

/// One row of energy.csv: the engine's ledger (dem/energy_ledger.hpp), initial + external_work =
/// kinetic + strain + boundary_absorbed + damping + friction + bond_break + balance_error.
std::string energy_row(double time, const dem::Energies& energies) {
  return fmt::format("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", time,
                     energies.kinetic, energies.strain.total(), energies.external_work, energies.boundary_absorbed,
                     energies.damping, energies.strain.bond, energies.strain.contact, energies.strain.joint, energies.friction,
                     energies.bond_break, energies.balance_error());
}

/// summary.json's "energy": the ledger at `time`.
nlohmann::json energy_json(double time, const dem::Energies& energies) {
  return {{"time", time},
          {"initial", energies.initial},
          {"kinetic", energies.kinetic},
          {"strain", energies.strain.total()},
          {"bond_strain", energies.strain.bond},
          {"contact_strain", energies.strain.contact},
          {"joint_strain", energies.strain.joint},
          {"external_work", energies.external_work},
          {"boundary_absorbed", energies.boundary_absorbed},
          {"damping", energies.damping},
          {"friction", energies.friction},
          {"bond_break", energies.bond_break},
          {"balance_error", energies.balance_error()}};
}

}  // namespace

void run_bonded_particles(const scenario::Scenario& scenario, const RunOptions& options, core::CheckpointReader* resume,
                          const RunCheckpoint* checkpoint) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  const int threads = omp_get_max_threads();
  const std::filesystem::path& out = options.output_folder;
  if (!resume) output::write_text(out / "scenario.toml", scenario.toml_text);
  const scenario::BondedParticleSpec& spec = scenario.bonded_particles.value();
  const dem::PackingParameters packing_input = scenario::packing_parameters(scenario, spec);
  // With carved holes the packing is made, and cached, without them (dem/hole_carving.hpp).
  dem::PackingParameters genesis_input = packing_input;
  if (spec.carve_holes) genesis_input.holes.clear();

  const CachedPacking cached = cached_packing(genesis_input, out, options.progress);
  std::optional<dem::Packing> packing = cached.packing;
  if (spec.carve_holes) packing = dem::carve_holes(*packing, packing_input.holes);

  dem::BondedParticleModel model(packing->particles, spec.parameters);
  // Joint sets: bonds across a trace are not installed, and pairs across one are smooth joints.
  const dfn::JointNetwork joints =
      dfn::generate_joints(scenario.joint_sets, output::joint_domain(packing_input.shape), scenario::joint_network_seed);
  if (!joints.sets.empty()) {
    model.set_joints(joints);
    output::write_joints_csv(joints, out / "joints.csv");
  }
  model.install_bonds(dem::bond_gap_tolerance(model.particles()));
  const dem::ParticleSet reference = model.particles();
  dem::ParticleSet& particles = model.particles();

  RunSummary run_summary(scenario, scenario::solver_method_names[static_cast<int>(scenario::SolverMethod::bonded_particles)]);
  nlohmann::json& summary = run_summary.json();
  describe_packing(model, *packing, cached, spec.carve_holes, summary);

  // Hole charges on the lining disks.
  std::vector<HoleLoad> hole_loads;
  summary["holes"] = charge_holes(scenario, *packing, packing_input.shape, hole_loads);

  // Boundaries: kinematic conditions on the disks within one radius of a side, dashpots on its lining.
  const dem::PackingShape& shape = packing_input.shape;
  std::vector<dem::BoundaryLayer> layers;
  AppliedForces dashpots;
  const nlohmann::json boundaries = apply_boundaries(scenario, *packing, shape, particles, layers, dashpots);
  const dem::DashpotImpedance impedance = layer_impedance(model, packing->area, layers, summary);
  summary["boundaries"] = boundaries;

  // The ledger keeps the damping, friction and bond-break accounts itself.
  set_blast_loads(model, hole_loads, layers, impedance, dashpots);

  const dem::CriticalTimeStep critical = model.critical_time_step();  // searches: the pairs are classified
  if (!joints.sets.empty())
    summary["joints"] = output::joint_summary(joints, model.bonds_skipped_by_joints(), model.smooth_joint_pairs());
  if (!std::isfinite(critical.value))
    throw InputError(
        fmt::format("{}: no two disks interact, so no time step follows", scenario.locations.at("bonded_particles")));
  model.set_time_step(scenario.run.time_step_safety * critical.value);
  const double dt = model.time_step();
  model.start();

  output::ParticleOutput snapshots(out);
  output::CsvFile energy_csv =
      resume ? output::CsvFile(out / "energy.csv", checkpoint->energy_bytes) : output::CsvFile(out / "energy.csv");
  if (resume) {
    model.load_state(*resume);
    resume->finish();
    run_summary.restore(checkpoint->summary);
    snapshots.restore(checkpoint->snapshots);
  } else {
    energy_csv.row(
        "time,kinetic,strain,external_work,boundary_absorbed,damping,bond_strain,contact_strain,joint_strain,"
        "friction,bond_break,balance_error\n");
  }
  nlohmann::json energy_summary;
  // The engine's ledger (dem/energy_ledger.hpp): initial + external_work = kinetic + strain +
  // boundary_absorbed + damping + friction + bond_break + balance_error.
  auto write_energy = [&] {
    const dem::Energies energies = model.energy_balance();
    energy_csv.row(energy_row(model.time(), energies));
    energy_summary = energy_json(model.time(), energies);
  };

  const double end_time = scenario.run.end_time;
  output::ProgressLine progress(options.progress, end_time);
  const auto loop_start = clock::now();
  auto finish = [&](const std::string& status, const std::string& message) {
    const auto now = clock::now();
    const double wall = std::chrono::duration<double>(now - wall_start).count();
    const double loop = std::chrono::duration<double>(now - loop_start).count();
    const double particle_steps = static_cast<double>(model.step_count()) * static_cast<double>(particles.size());
    summary["run"] = {
        {"steps", model.step_count()},
        {"time_step", dt},
        {"critical_time_step", critical.value},
        {"time_step_limited_by", fmt::format("particle {}{}", critical.particle, critical.rotational ? " (rotation)" : "")},
        {"end_time", model.time()},
        {"requested_end_time", end_time},
        {"wall_seconds", wall},
        {"loop_seconds", loop},
        {"threads", threads},
        {"snapshots", snapshots.snapshots()},
        {"particle_steps_per_second", loop > 0.0 ? particle_steps / loop : 0.0}};
    write_energy();
    summary["energy"] = energy_summary;
    if (const auto warning =
            energy_balance_warning(energy_summary["balance_error"].get<double>(),
                                   energy_summary["initial"].get<double>() + energy_summary["external_work"].get<double>()))
      run_summary.warn(*warning);
    write_final_outputs(scenario, model, reference, packing_input, packing->porosity, joints.traces, out, summary);
    run_summary.write(out, status, message);
  };

  ParticleRun run{model, snapshots, energy_csv, write_energy, reference, packing->porosity, out, run_summary};
  const RunSchedule schedule{end_time, dt, scenario.run.output_interval, scenario.run.energy_interval,
                             scenario.run.probe_interval};
  run_time_loop(run, schedule, progress, finish, checkpoint ? checkpoint->loop : LoopState{},
                CheckpointPolicy{options.checkpoint_interval, true});
  std::filesystem::remove_all(checkpoint_file(out).parent_path());  // the run is complete: nothing to resume
}

}  // namespace brisance::app
