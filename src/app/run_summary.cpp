// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/run_summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <variant>

#include "output/run_files.hpp"

namespace brisance::app {

namespace {

/// Rise time [s] of a hole's wall pulse when it is seed 001's eq. 6 pulse (the kinked start whose
/// dispersion tests/verification/dynamic_cavity measures), else nullopt.
std::optional<double> eq6_rise_time(const scenario::Scenario& scenario, const scenario::HoleSpec& hole) {
  explosive::PressureHistory history;
  if (const auto charge = scenario::resolve_charge(scenario, hole)) {
    history = charge->wall_pulse();
  } else if (auto named = scenario.pressures.find(hole.charge); named != scenario.pressures.end()) {
    history = named->second;
  } else {
    return std::nullopt;
  }
  if (const auto* pulse = std::get_if<explosive::ExponentialPulse>(&history)) return pulse->rise_time;
  return std::nullopt;
}

}  // namespace

std::optional<std::string> pulse_resolution_warning(const scenario::Scenario& scenario) {
  if (scenario.method != scenario::SolverMethod::fdem || scenario.mesh.file || scenario.mesh.generator != "gmsh")
    return std::nullopt;
  std::optional<double> shortest;
  for (const scenario::HoleSpec& hole : scenario.holes)
    if (!hole.charge.empty())
      if (const auto rise = eq6_rise_time(scenario, hole)) shortest = std::min(shortest.value_or(*rise), *rise);
  if (!shortest) return std::nullopt;
  const double rise_length = scenario.rock.p_wave_speed() * *shortest;
  const double per_rise = rise_length / scenario.mesh.sizing.size_at_holes;
  if (per_rise >= minimum_elements_per_rise) return std::nullopt;
  return fmt::format(
      "the wall pulse's rise length c_p t_r = {:.3g} m spans {:.1f} elements of mesh.size_at_holes = {:.3g} m (fewer than "
      "{:.0f}): "
      "its peak velocities and stresses away from the wall are not resolved (the lumped-mass triangles' dispersion: "
      "+9 to +12 % at 7-13 elements per rise, smeared low on coarser ones; docs/verification.md, dynamic cavity)",
      rise_length, per_rise, scenario.mesh.sizing.size_at_holes, minimum_elements_per_rise);
}

std::vector<std::string> scenario_warnings(const scenario::Scenario& scenario) {
  std::vector<std::string> warnings;
  for (const scenario::HoleSpec& hole : scenario.holes)
    if (!hole.charge.empty() && hole.delay >= scenario.run.end_time)
      warnings.push_back(fmt::format("hole '{}': its delay {:.6g} s is at or after run.end_time = {:.6g} s, so it never fires",
                                     hole.geometry.name, hole.delay, scenario.run.end_time));
  if (const auto warning = pulse_resolution_warning(scenario)) warnings.push_back(*warning);
  return warnings;
}

std::optional<std::string> energy_balance_warning(double error, double input) {
  if (!(input > 0.0) || !(std::abs(error) > energy_balance_tolerance * input)) return std::nullopt;
  return fmt::format(
      "energy balance error {:.3g} is {:.1f} % of the energy put in ({:.4g}), above the {:.0f} % tolerance: "
      "a smaller run.time_step_safety or a finer mesh near the loads may be needed",
      error, 100.0 * std::abs(error) / input, input, 100.0 * energy_balance_tolerance);
}

RunSummary::RunSummary(const scenario::Scenario& scenario, std::string_view method) {
  json_["brisance_version"] = BRISANCE_VERSION;
  json_["scenario"] = scenario.name;
  if (!scenario.description.empty()) json_["description"] = scenario.description;
  json_["method"] = std::string(method);
  if (!scenario.ignored.empty()) json_["ignored"] = scenario.ignored;
  for (const std::string& warning : scenario_warnings(scenario)) warn(warning);
}

void RunSummary::warn(const std::string& message) {
  warnings_.push_back(message);
  fmt::print(stderr, "brisance: warning: {}\n", message);
}

nlohmann::json RunSummary::saved() const {
  nlohmann::json saved = json_;
  if (!warnings_.empty()) saved["warnings"] = warnings_;
  return saved;
}

void RunSummary::restore(const nlohmann::json& saved) {
  json_ = saved;
  warnings_.clear();
  if (json_.contains("warnings")) warnings_ = json_["warnings"].get<std::vector<std::string>>();
  for (const char* closing : {"warnings", "exit_status", "error"}) json_.erase(closing);
}

void RunSummary::write(const std::filesystem::path& folder, const std::string& status, const std::string& message) {
  json_["exit_status"] = status;
  if (!message.empty()) json_["error"] = message;
  if (!warnings_.empty()) json_["warnings"] = warnings_;
  const std::filesystem::path file = folder / "summary.json", partial = folder / "summary.json.partial";
  output::write_text(partial, json_.dump(2) + "\n");
  std::filesystem::rename(partial, file);
}

}  // namespace brisance::app
