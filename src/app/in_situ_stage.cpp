// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/in_situ_stage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "output/field_output.hpp"
#include "output/progress.hpp"
#include "report/stress_map.hpp"

namespace brisance::app {

InSituPlan plan_in_situ(const scenario::Scenario& scenario, const fdem::Solver& solver) {
  const scenario::InSituSpec& spec = scenario.in_situ.value();
  const std::string& where = scenario.locations.at("in_situ");
  const fdem::NodeArrays& nodes = solver.nodes();
  const auto [x_min, x_max] = std::minmax_element(nodes.x0.begin(), nodes.x0.end());
  const auto [y_min, y_max] = std::minmax_element(nodes.y0.begin(), nodes.y0.end());
  const double extent = std::max(*x_max - *x_min, *y_max - *y_min);
  const double transit = extent / solver.rock().p_wave_speed();

  InSituPlan plan;
  plan.stress = spec.stress;
  plan.stress.top = *y_max;
  plan.relax = !plan.stress.zero();
  std::vector<std::string> sides, free_sides;
  bool held = false;  // a fixed or roller side reacts to unbalanced tractions
  for (const auto& [side, kind] : solver.setup().boundaries) {
    if (solver.setup().mesh.find_boundary(side) < 0) continue;
    if (kind == core::BoundaryKind::free) {
      free_sides.push_back(side);
      continue;
    }
    sides.push_back(side);
    held |= kind != core::BoundaryKind::non_reflecting;
  }
  if (plan.relax && sides.empty())
    throw InputError(
        fmt::format("{}: [in_situ] applies the far-field tractions on the sides that are not free, and "
                    "every side is free; make them non_reflecting (or roller/fixed)",
                    where));
  plan.forces = insitu::far_field_forces(solver, plan.stress, sides);
  const auto [net_x, net_y] = insitu::net_force(plan.forces);
  const double largest = plan.stress.principal_magnitudes(*y_min).first;
  if (!held && std::hypot(net_x, net_y) > 1e-6 * std::max(largest, 1.0) * extent) {
    std::string names;
    for (const auto& side : free_sides) names += fmt::format("{}'{}'", names.empty() ? "" : ", ", side);
    throw InputError(
        fmt::format("{}: the in-situ tractions are not balanced (net force ({:.4g}, {:.4g}) N/m): the free "
                    "side(s) {} carry none, so nothing holds the rock; make them non_reflecting, or hold "
                    "the domain with a fixed or roller side",
                    where, net_x, net_y, names));
  }

  insitu::RelaxationSettings& settings = plan.settings;
  settings.ramp_time = spec.ramp_time.value_or(insitu::default_ramp_transits * transit);
  settings.max_time = spec.max_time.value_or(settings.ramp_time + insitu::default_relaxation_transits * transit);
  if (settings.max_time <= settings.ramp_time)
    throw InputError(fmt::format("{}: in_situ.max_time ({} s) must exceed the ramp time ({} s)", where, settings.max_time,
                                 settings.ramp_time));
  settings.hold_time = insitu::hold_transits * transit;
  settings.remove_rigid_motion = !held;
  settings.critical_speed = insitu::critical_speed(plan.stress, 0.5 * (*y_min + *y_max), spec.velocity_ratio, solver.rock());
  settings.damping_rate = insitu::damping_rate(spec.damping_ratio, extent, solver.rock());
  settings.scale_masses = spec.mass_scaling;
  plan.static_solve = spec.static_solve;
  return plan;
}

InSituOutcome apply_in_situ(const InSituPlan& plan, fdem::Solver& solver) {
  solver.set_static_forces(plan.forces);
  InSituOutcome outcome;
  if (!plan.relax) {
    outcome.relaxation.converged = true;
    return outcome;
  }
  insitu::RelaxationSettings settings = plan.settings;
  if (plan.static_solve) {
    outcome.static_solve = insitu::solve_static_equilibrium(solver);
    // At (or near) equilibrium already: the forces stay fully on, and the relaxation that confirms
    // the state static (or finishes what the solve could not) needs no ramp.
    const insitu::StaticResult& solve = *outcome.static_solve;
    if (solve.applicable) {
      settings.max_time -= settings.ramp_time, settings.ramp_time = 0.0;
      if (solve.converged) settings.hold_time *= insitu::hold_transits_after_static_solve / insitu::hold_transits;
      fmt::print(stderr,
                 "in-situ static solve: {} unknowns, factor {:.3g} s ({:.3g} M nonzeros), {} iterations, residual {:.2e} "
                 "of the largest load{}\n",
                 solve.unknowns, solve.factor_seconds, static_cast<double>(solve.factor_nonzeros) * 1e-6, solve.iterations,
                 solve.residual_ratio, solve.converged ? "" : " (not converged: the relaxation goes on from there)");
    } else {
      fmt::print(stderr, "in-situ static solve not applicable: {}; relaxing from rest\n", solve.reason);
    }
  }
  // The relaxation has no end time to show a percent of: its progress line gives the speed it
  // has to fall below instead (a fine mesh can relax for many minutes before the blast starts).
  output::ProgressLine progress(true, settings.max_time);
  settings.on_check = [&](double time, std::int64_t steps, double max_speed) {
    progress.update_text(
        fmt::format("in-situ relaxation: t = {:.4e} s (ramp {:.3g} s)  step {}  largest speed {:.3g} m/s, "
                    "converged below {:.3g} m/s",
                    time, settings.ramp_time, steps, max_speed, settings.critical_speed));
  };
  outcome.ramp_time = settings.ramp_time, outcome.max_time = settings.max_time, outcome.hold_time = settings.hold_time;
  outcome.relaxation = insitu::relax(solver, settings);
  progress.finish();
  return outcome;
}

void run_in_situ_stage(const scenario::Scenario& scenario, fdem::Solver& solver, const std::filesystem::path& output_folder,
                       nlohmann::json& summary) {
  const auto start = std::chrono::steady_clock::now();
  const InSituPlan plan = plan_in_situ(scenario, solver);
  const InSituOutcome outcome = apply_in_situ(plan, solver);
  const insitu::RelaxationResult& result = outcome.relaxation;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  output::write_state_vtu(solver, output_folder / "insitu.vtu");
  report::write_stress_map(
      solver,
      fmt::format("{} - in-situ stress after {}{} relaxation steps", scenario.name,
                  outcome.static_solve && outcome.static_solve->applicable ? "a static solve and " : "", result.steps),
      output_folder / "insitu.png");
  const scenario::InSituSpec& spec = *scenario.in_situ;
  summary["in_situ"] = {{"horizontal", spec.stress.horizontal},
                        {"vertical", spec.stress.vertical},
                        {"shear", spec.stress.shear},
                        {"vertical_gradient", spec.stress.vertical_gradient},
                        {"relaxed", plan.relax},
                        {"steps", result.steps},
                        {"time", result.time},
                        {"ramp_time", outcome.ramp_time},
                        {"max_time", outcome.max_time},
                        {"hold_time", outcome.hold_time},
                        {"damping_rate", plan.settings.damping_rate},
                        {"mass_scaling", plan.settings.scale_masses},
                        {"largest_mass_scale", result.largest_mass_scale},
                        {"time_step", result.time_step},
                        {"max_speed", result.max_speed},
                        {"critical_speed", plan.settings.critical_speed},
                        {"converged", result.converged},
                        {"wall_seconds", wall}};
  summary["in_situ"]["method"] = plan.static_solve ? "static" : "relaxation";
  if (outcome.static_solve) {
    const insitu::StaticResult& solve = *outcome.static_solve;
    nlohmann::json& block = summary["in_situ"]["static_solve"];
    block = {{"applicable", solve.applicable}};
    if (!solve.applicable)
      block["reason"] = solve.reason;
    else
      block.update({{"converged", solve.converged},
                    {"iterations", solve.iterations},
                    {"residual_ratio", solve.residual_ratio},
                    {"largest_displacement", solve.largest_displacement},
                    {"unknowns", solve.unknowns},
                    {"factor_nonzeros", solve.factor_nonzeros},
                    {"assembly_seconds", solve.assembly_seconds},
                    {"factor_seconds", solve.factor_seconds},
                    {"iteration_seconds", solve.iteration_seconds}});
  }
  if (result.interrupted) {
    const int signal = pending_interrupt().value_or(0);
    throw InterruptedError(interrupt_exit_code(signal),
                           fmt::format("stopped by {} during the in-situ relaxation, after {} steps (insitu.vtu shows the "
                                       "state reached)",
                                       signal_name(signal), result.steps));
  }
  if (!result.converged)
    throw NumericalError(fmt::format(
        "in-situ relaxation did not converge: after {} steps ({:.4g} s = in_situ.max_time) the largest nodal speed is "
        "{:.4g} m/s, above v_cr = {:.4g} m/s; raise in_situ.max_time or in_situ.velocity_ratio, or check that the "
        "sides hold the domain (insitu.vtu shows the state reached)",
        result.steps, result.time, result.max_speed, plan.settings.critical_speed));
}

}  // namespace brisance::app
