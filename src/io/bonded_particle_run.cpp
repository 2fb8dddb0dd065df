// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/bonded_particle_run.hpp"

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

#include "core/error.hpp"
#include "io/run_files.hpp"
#include "io/blast_output.hpp"
#include "dem/bonded_particle_model.hpp"
#include "dem/boundary_layer.hpp"
#include "dem/fragments.hpp"
#include "dem/hole_carving.hpp"
#include "dem/hole_pressure.hpp"
#include "io/joint_output.hpp"
#include "io/particle_output.hpp"
#include "io/scenario_joints.hpp"
#include "io/progress.hpp"

namespace brisance::io {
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

/// Forces added from outside the pair loop to some disks, kept until the next evaluation so that
/// their work over the step they drive, F . v^{n+1/2} Delta t, can be added up.
struct AppliedForces {
  std::vector<dem::ParticleIndex> particles;
  std::vector<double> force_x, force_y;
  double work = 0.0;  ///< sum over the steps taken [J]

  /// Adds the work of the stored forces over the step just taken at the current (half-step) velocities.
  void account(const dem::ParticleSet& disks, double time_step) {
    for (std::size_t k = 0; k < particles.size(); ++k)
      work += (force_x[k] * disks.velocity_x[particles[k]] + force_y[k] * disks.velocity_y[particles[k]]) * time_step;
  }
  /// Runs `apply(disks)` and stores what it added to the listed disks' forces.
  template <class Apply>
  void record(dem::ParticleSet& disks, Apply&& apply) {
    for (std::size_t k = 0; k < particles.size(); ++k) {
      force_x[k] = -disks.force_x[particles[k]];
      force_y[k] = -disks.force_y[particles[k]];
    }
    apply(disks);
    for (std::size_t k = 0; k < particles.size(); ++k) {
      force_x[k] += disks.force_x[particles[k]];
      force_y[k] += disks.force_y[particles[k]];
    }
  }
  void add(const std::vector<dem::ParticleIndex>& disks) {
    for (const dem::ParticleIndex i : disks)
      if (std::find(particles.begin(), particles.end(), i) == particles.end()) particles.push_back(i);
    force_x.assign(particles.size(), 0.0);
    force_y.assign(particles.size(), 0.0);
  }
};

/// Work of PFC local damping: the integrator applies F_d = -alpha |F| sign(v^{n+1/2}) per degree of
/// freedom with the forces of this evaluation; its work is F_d . v^{n+3/2} Delta t over the next step.
struct DampingWork {
  std::vector<double> force_x, force_y, moment;
  double work = 0.0;  ///< dissipated, >= 0 [J]

  void account(const dem::ParticleSet& disks, double time_step) {
    for (std::size_t i = 0; i < force_x.size(); ++i)
      work -= (force_x[i] * disks.velocity_x[i] + force_y[i] * disks.velocity_y[i] +
               moment[i] * disks.angular_velocity[i]) *
              time_step;
  }
  void record(const dem::ParticleSet& disks, double alpha) {
    const std::size_t count = disks.size();
    force_x.resize(count), force_y.resize(count), moment.resize(count);
    auto damping = [alpha](double force, double velocity) {
      return velocity > 0.0 ? -alpha * std::abs(force) : velocity < 0.0 ? alpha * std::abs(force) : 0.0;
    };
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint8_t fixed = disks.fixed[i];
      force_x[i] = fixed & dem::fixed_x ? 0.0 : damping(disks.force_x[i], disks.velocity_x[i]);
      force_y[i] = fixed & dem::fixed_y ? 0.0 : damping(disks.force_y[i], disks.velocity_y[i]);
      moment[i] = fixed & dem::fixed_rotation ? 0.0 : damping(disks.moment[i], disks.angular_velocity[i]);
    }
  }
};

/// Throws NumericalError when a disk has a non-finite state or moves more than half its radius in
/// a step (the contact springs then miss each other: the run has blown up).
void check_motion(const dem::BondedParticleModel& model) {
  const dem::ParticleSet& p = model.particles();
  const double dt = model.time_step();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = std::hypot(p.velocity_x[i], p.velocity_y[i]);
    const bool finite = std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(speed) &&
                        std::isfinite(p.angular_velocity[i]);
    if (finite && speed * dt <= 0.5 * p.radius[i]) continue;
    throw NumericalError(fmt::format(
        "bonded particles: blow-up at step {} (t = {:.6g} s): particle {} at ({:.6g}, {:.6g}) m {} "
        "(|v| = {:.4g} m/s, time step {:.4g} s); lower run.time_step_safety or check the loads",
        model.step_count(), model.time(), i, p.x[i], p.y[i],
        finite ? fmt::format("moves {:.3g} of its radius in one step", speed * dt / p.radius[i]) : "has a non-finite state",
        speed, dt));
  }
}

}  // namespace

std::filesystem::path packing_cache_file(const std::filesystem::path& output_folder,
                                         const dem::PackingParameters& parameters) {
  std::filesystem::path parent = output_folder.lexically_normal().parent_path();
  if (output_folder.lexically_normal().filename().empty()) parent = parent.parent_path();  // "out/" -> beside "out"
  return parent / "packing_cache" / fmt::format("{:016x}.packing", dem::packing_key(parameters));
}

std::size_t expected_particle_count(const dem::PackingParameters& parameters) {
  const double a = parameters.radius_min, b = parameters.radius_max;
  const double mean_square = (a * a + a * b + b * b) / 3.0;
  const double area = dem::region_area(parameters.shape, parameters.holes);
  return static_cast<std::size_t>(std::llround((1.0 - parameters.porosity) * area / (std::numbers::pi * mean_square)));
}

void run_bonded_particles(const Scenario& scenario, const RunOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  const std::filesystem::path& out = options.output_folder;
  std::filesystem::create_directories(out);
  write_text(out / "scenario.toml", scenario.toml_text);
  const BondedParticleSpec& spec = scenario.bonded_particles.value();
  const dem::PackingParameters packing_input = packing_parameters(scenario, spec);
  // With carved holes the packing is made, and cached, without them (dem/hole_carving.hpp).
  dem::PackingParameters genesis_input = packing_input;
  if (spec.carve_holes) genesis_input.holes.clear();

  // The packing: from the cache when it holds this one, else made and cached.
  const std::filesystem::path cache = packing_cache_file(out, genesis_input);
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
    if (options.progress)
      fmt::print(stderr, "brisance: making a packing of about {} disks (cached as {})\n",
                 expected_particle_count(genesis_input), cache.string());
    packing = dem::generate_packing(genesis_input);
    try {
      std::filesystem::create_directories(cache.parent_path());
      dem::write_packing(cache, *packing);
    } catch (const std::exception& error) {
      cache_note = fmt::format("not cached: {}", error.what());
    }
  }
  const double packing_seconds = std::chrono::duration<double>(clock::now() - packing_start).count();
  if (spec.carve_holes) packing = dem::carve_holes(*packing, packing_input.holes);

  dem::BondedParticleModel model(packing->particles, spec.parameters);
  // Joint sets: bonds across a trace are not installed, and pairs across one are smooth joints.
  const dfn::JointNetwork joints =
      dfn::generate_joints(scenario.joint_sets, joint_domain(packing_input.shape), joint_network_seed);
  if (!joints.sets.empty()) {
    model.set_joints(joints);
    write_joints_csv(joints, out / "joints.csv");
  }
  model.install_bonds(dem::bond_gap_tolerance(model.particles()));
  const dem::ParticleSet reference = model.particles();
  dem::ParticleSet& particles = model.particles();
  double total_mass = 0.0;
  for (const double m : particles.mass) total_mass += m;

  nlohmann::json summary;
  summary["brisance_version"] = BRISANCE_VERSION;
  summary["scenario"] = scenario.name;
  summary["method"] = solver_method_names[static_cast<int>(SolverMethod::bonded_particles)];
  if (!scenario.ignored.empty()) summary["ignored"] = scenario.ignored;
  double smallest = 0.0, largest = 0.0;
  if (particles.size() > 0) {
    smallest = *std::min_element(particles.radius.begin(), particles.radius.end());
    largest = particles.largest_radius();
  }
  summary["particles"] = {{"count", particles.size()},
                          {"bonds", model.bonds().size()},
                          {"unbonded", dem::unbonded_particles(particles, model.bonds()).size()},
                          {"mass", total_mass},
                          {"area", packing->area},
                          {"porosity", packing->porosity},
                          {"radius_min", smallest},
                          {"radius_max", largest}};
  summary["packing"] = {{"cache_file", cache.string()},
                        {"from_cache", from_cache},
                        {"seconds", packing_seconds},
                        {"genesis_steps", packing->steps},
                        {"locked_in_stress", packing->locked_in_stress},
                        {"force_ratio", packing->force_ratio},
                        {"rattlers", packing->rattlers},
                        {"holes", spec.carve_holes ? "carved" : "walls"}};
  if (!cache_note.empty()) summary["packing"]["note"] = cache_note;

  // Hole charges on the lining disks.
  std::vector<HoleLoad> hole_loads;
  AppliedForces blast;
  nlohmann::json holes = nlohmann::json::object();
  for (std::size_t h = 0; h < scenario.holes.size(); ++h) {
    const HoleSpec& hole = scenario.holes[h];
    nlohmann::json entry = {{"x", hole.geometry.x}, {"y", hole.geometry.y}, {"diameter", hole.geometry.diameter},
                            {"charge", hole.charge}, {"delay", hole.delay}};
    entry["lining_particles"] = packing->touching(dem::hole_boundary(packing_input.shape, h)).size();
    if (!hole.charge.empty()) {
      const dem::HoleLining lining = dem::hole_lining(*packing, h);
      HoleLoad load{lining, explosive::StepPressure{0.0, 0.0}, hole.delay};
      if (const auto charge = resolve_charge(scenario, hole)) {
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
      blast.add(lining.particles);
      hole_loads.push_back(std::move(load));
    }
    holes[hole.geometry.name] = entry;
  }
  summary["holes"] = holes;

  // Boundaries: kinematic conditions on the disks within one radius of a side, dashpots on its lining.
  std::vector<dem::BoundaryLayer> layers;
  AppliedForces dashpots;
  nlohmann::json boundaries = nlohmann::json::object();
  const dem::PackingShape& shape = packing_input.shape;
  for (const auto& [side, kind] : scenario.boundaries) {
    const std::int32_t index = side_index(side);
    nlohmann::json entry = {{"condition", fdem::boundary_kind_names[static_cast<int>(kind)]}};
    if (kind == fdem::BoundaryKind::non_reflecting) {
      layers.push_back(dem::boundary_layer(*packing, index));
      dashpots.add(layers.back().particles);
      entry["particles"] = layers.back().particles.size();
    } else if (kind != fdem::BoundaryKind::free) {
      std::uint8_t bits = dem::fixed_all;
      if (kind == fdem::BoundaryKind::fixed_x) bits = dem::fixed_x;
      if (kind == fdem::BoundaryKind::fixed_y) bits = dem::fixed_y;
      if (kind == fdem::BoundaryKind::roller) bits = index % 2 == 1 ? dem::fixed_x : dem::fixed_y;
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
  dem::DashpotImpedance impedance;
  if (!layers.empty()) {
    impedance = dem::dashpot_impedance(particles, model.bonds(), model.parameters(), packing->area);
    summary["dashpots"] = {{"normal_impedance", impedance.normal},
                           {"shear_impedance", impedance.shear},
                           {"density", impedance.density},
                           {"youngs_modulus", impedance.youngs_modulus},
                           {"poisson_ratio", impedance.poisson_ratio},
                           {"p_wave_speed", impedance.normal / impedance.density},
                           {"s_wave_speed", impedance.shear / impedance.density}};
  }
  summary["boundaries"] = boundaries;

  const double alpha = spec.parameters.damping;
  DampingWork damping;
  model.set_external_forces([&](dem::ParticleSet& disks, double time_step, std::int64_t, double time) {
    blast.account(disks, time_step);
    dashpots.account(disks, time_step);
    if (alpha > 0.0) damping.account(disks, time_step);
    blast.record(disks, [&](dem::ParticleSet& target) {
      for (const HoleLoad& load : hole_loads) {
        double pressure = explosive::evaluate(load.history, time - load.delay);
        if (load.adiabatic_gamma > 0.0) pressure *= dem::adiabatic_factor(load.lining, target, load.adiabatic_gamma);
        dem::apply_hole_pressure(load.lining, target, pressure);
      }
    });
    dashpots.record(disks, [&](dem::ParticleSet& target) {
      for (const dem::BoundaryLayer& layer : layers) dem::apply_dashpots(layer, impedance, target);
    });
    if (alpha > 0.0) damping.record(disks, alpha);
  });

  const dem::CriticalTimeStep critical = model.critical_time_step();  // searches: the pairs are classified
  if (!joints.sets.empty())
    summary["joints"] = joint_summary(joints, model.bonds_skipped_by_joints(), model.smooth_joint_pairs());
  if (!std::isfinite(critical.value))
    throw InputError(fmt::format("{}: no two disks interact, so no time step follows", scenario.locations.at("bonded_particles")));
  model.set_time_step(scenario.run.time_step_safety * critical.value);
  const double dt = model.time_step();
  model.start();

  ParticleOutput snapshots(out);
  CsvFile energy_csv(out / "energy.csv");
  energy_csv.row("time,kinetic,strain,external_work,boundary_absorbed,damping,bond_strain,contact_strain,joint_strain\n");
  nlohmann::json energy_summary;
  auto write_energy = [&] {
    const dem::EnergyBudget budget = model.energies();
    energy_csv.row(fmt::format("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", model.time(),
                               budget.kinetic.total(), budget.strain.total(), blast.work, -dashpots.work, damping.work,
                               budget.strain.bond, budget.strain.contact, budget.strain.joint));
    energy_summary = {{"time", model.time()},
                      {"kinetic", budget.kinetic.total()},
                      {"strain", budget.strain.total()},
                      {"bond_strain", budget.strain.bond},
                      {"contact_strain", budget.strain.contact},
                      {"joint_strain", budget.strain.joint},
                      {"external_work", blast.work},
                      {"boundary_absorbed", -dashpots.work},
                      {"damping", damping.work}};
  };

  const double end_time = scenario.run.end_time;
  const std::int64_t total_steps = static_cast<std::int64_t>(std::ceil(end_time / dt - 1e-9));
  ProgressLine progress(options.progress, end_time);
  const auto loop_start = clock::now();
  auto finish = [&](const std::string& status, const std::string& message) {
    const auto now = clock::now();
    const double wall = std::chrono::duration<double>(now - wall_start).count();
    const double loop = std::chrono::duration<double>(now - loop_start).count();
    const double particle_steps = static_cast<double>(model.step_count()) * static_cast<double>(particles.size());
    summary["run"] = {{"steps", model.step_count()},
                      {"time_step", dt},
                      {"critical_time_step", critical.value},
                      {"time_step_limited_by", fmt::format("particle {}{}", critical.particle,
                                                           critical.rotational ? " (rotation)" : "")},
                      {"end_time", model.time()},
                      {"requested_end_time", end_time},
                      {"wall_seconds", wall},
                      {"loop_seconds", loop},
                      {"threads", threads},
                      {"snapshots", snapshots.snapshots()},
                      {"particle_steps_per_second", loop > 0.0 ? particle_steps / loop : 0.0}};
    write_energy();
    summary["energy"] = energy_summary;
    const dem::ParticleFragments fragments = dem::bonded_fragments(particles, model.bonds());
    summary["fragments"] = {{"count", fragments.fragments.size()},
                            {"largest_mass_fraction", fragments.largest_mass_fraction()},
                            {"total_mass", fragments.total_mass}};
    write_particle_fragments_csv(fragments, out / "fragments.csv");
    summary["blast"] = write_blast_metrics(scenario, shape, reference, model.bonds(), fragments, packing->porosity, out);
    summary["fracture"] = bond_fracture_summary(model.bonds());
    write_particles_vtu(model, reference, packing->porosity, out / "particles.vtu");
    write_bonds_vtu(model, reference, out / "bonds.vtu");
    write_bond_cracks_png(model, reference, packing_input,
                          fmt::format("{} - t = {:.3f} ms", scenario.name, model.time() * 1e3), out / "cracks.png",
                          joints.traces);
    summary["exit_status"] = status;
    if (!message.empty()) summary["error"] = message;
    write_text(out / "summary.json", summary.dump(2) + "\n");
  };

  const double output_interval = scenario.run.output_interval, energy_interval = scenario.run.energy_interval;
  double next_output = output_interval, next_energy = energy_interval;
  std::int64_t last_snapshot_step = 0;
  try {
    snapshots.write(model, reference, packing->porosity);
    write_energy();
    for (std::int64_t n = 0; n < total_steps; ++n) {
      model.step();
      check_motion(model);
      const bool last = n + 1 == total_steps;
      if (model.time() >= next_energy - 0.5 * dt && !last) {
        write_energy();
        while (next_energy <= model.time() + 0.5 * dt) next_energy += energy_interval;
      }
      if (model.time() >= next_output - 0.5 * dt || (last && model.step_count() != last_snapshot_step)) {
        last_snapshot_step = model.step_count();
        snapshots.write(model, reference, packing->porosity);
        energy_csv.flush();
        while (next_output <= model.time() + 0.5 * dt) next_output += output_interval;
      }
      progress.update(model.time(), model.step_count());
    }
    progress.finish();
  } catch (const NumericalError& error) {
    progress.finish();
    energy_csv.flush();
    finish("numerical_failure", error.what());
    throw;
  }
  finish("success", "");
}

}  // namespace brisance::io
