// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// summary.json of a run, the part every engine shares: what ran, how it ended and what the user
/// should be warned of; and the warnings a scenario earns before it runs (`check` prints them too).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace brisance::app {

/// Energy-balance error, as a fraction of the energy put in (initial + external work), above which
/// the summary warns: the explicit integrator, the dashpots and the joint/contact ledgers close to well
/// under 1 % in the verification cases (tests/verification/energy_conservation), so 5 % means a
/// term is missing or the time step is too coarse for the loads.
inline constexpr double energy_balance_tolerance = 0.05;

/// Output volume above which `check` warns [bytes].
inline constexpr double output_size_warning = 2e9;

/// Warnings a scenario earns before it runs: a hole whose delay is at or after end_time never fires;
/// a wall pulse the mesh does not resolve (pulse_resolution_warning).
std::vector<std::string> scenario_warnings(const scenario::Scenario& scenario);

/// Elements per rise length c_p t_r of seed 001's wall pulse below which its peaks are not
/// resolved: at 13 per rise the peaks at 10 hole radii are 9 % high, at 19 and 26 per rise 3 % and
/// 2 % (tests/verification/dynamic_cavity, DispersionTable).
inline constexpr double minimum_elements_per_rise = 20.0;

/// The warning for an FDEM gmsh mesh whose hole-wall elements do not resolve the shortest eq. 6
/// wall pulse (fewer than minimum_elements_per_rise per c_p t_r), if any.
std::optional<std::string> pulse_resolution_warning(const scenario::Scenario& scenario);

/// The warning for a balance error `error` against the energy put in, `input` [J/m or J], if it
/// exceeds energy_balance_tolerance.
std::optional<std::string> energy_balance_warning(double error, double input);

/// summary.json under construction: the entries every engine writes first (version, scenario,
/// method), the warnings (printed on stderr as they come), and the closing entries.
class RunSummary {
public:
  RunSummary(const scenario::Scenario& scenario, std::string_view method);
  nlohmann::json& json() { return json_; }
  /// Adds a warning to the summary's "warnings" list and prints it on stderr.
  void warn(const std::string& message);
  /// Writes summary.json into `folder` with exit_status = `status` and, when given, the error
  /// message. Written to a temporary file and renamed, so a summary is never half written.
  void write(const std::filesystem::path& folder, const std::string& status, const std::string& message);
  /// The summary so far with its warnings, as a checkpoint keeps it for restore().
  nlohmann::json saved() const;
  /// Continues the summary of an earlier part of the run (a resumed run): its entries and warnings.
  void restore(const nlohmann::json& saved);

private:
  nlohmann::json json_;
  std::vector<std::string> warnings_;
};

}  // namespace brisance::app
