// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Fracture-reach outputs (analysis/fracture_reach.hpp): the summary's `holes.<name>` (equivalent
/// radius, reach along ±x and ±y, crushed radius, main cracks) and `free_surfaces.<side>`
/// (damage depth), and holes.csv.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/fracture_reach.hpp"
#include "fdem/solver.hpp"
#include "scenario/scenario.hpp"

namespace brisance::output {

/// The joints and the scenario's holes in the reference configuration, as the reach metrics take them.
struct ReachInputs {
  analysis::JointLayout layout;
  std::vector<analysis::HoleOutline> holes;  ///< in the order of scenario.holes
};
ReachInputs reach_inputs(const scenario::Scenario& scenario, const fdem::Solver& solver);

/// Measures the reach of every hole of the scenario and the damage depth below every side
/// declared `free` in [boundary]; writes holes.csv and returns {"holes": …, "free_surfaces": …}.
nlohmann::json write_reach(const scenario::Scenario& scenario, const fdem::Solver& solver, const std::filesystem::path& folder);

}  // namespace brisance::output
