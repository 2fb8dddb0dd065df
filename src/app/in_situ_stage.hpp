// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The in-situ stage of a run: the scenario's [in_situ] stress brought into the solver before the
/// blast, by a static solve confirmed by dynamic relaxation or by dynamic relaxation alone, with its
/// outputs (insitu.vtu, insitu.png, summary block).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "insitu/relaxation.hpp"
#include "insitu/static_equilibrium.hpp"
#include "scenario/scenario.hpp"

namespace brisance::app {

/// The far-field forces and relaxation settings of a scenario's [in_situ] table for its solver.
struct InSituPlan {
  insitu::FarFieldStress stress;               ///< with `top` from the mesh
  std::vector<fdem::StaticNodalForce> forces;  ///< on the sides that are not free (+ body force)
  insitu::RelaxationSettings settings;
  bool relax = false;         ///< false when the stress is zero: nothing to do
  bool static_solve = false;  ///< solve K u = f first (`in_situ.method = "static"`)
};

/// What the stage did: the static solve (when tried) and the relaxation that followed it.
struct InSituOutcome {
  std::optional<insitu::StaticResult> static_solve;  ///< empty with `method = "relaxation"`
  insitu::RelaxationResult relaxation;
  double ramp_time = 0.0, max_time = 0.0, hold_time = 0.0;  ///< of the relaxation as it ran [s]
};

/// Builds the plan: tractions on every outer side whose condition is not `free` (constraints take up
/// the components they fix), defaults ramp_time = 4 L/c_p, max_time = ramp_time + 200 L/c_p and
/// hold_time = L/c_p (L the largest extent of the mesh), v_cr at the mid-height of the mesh, and
/// rigid-body motion removed when no fixed or roller side holds the domain.
/// Throws InputError when no side can carry the tractions or when they are unbalanced and no
/// fixed or roller side holds the domain.
InSituPlan plan_in_situ(const scenario::Scenario& scenario, const fdem::Solver& solver);

/// Puts the plan's static forces into the solver and brings it to equilibrium (no outputs, no
/// throw on non-convergence): with `static_solve`, the static solve and then a relaxation with the
/// forces on from the start (no ramp), which ends a tenth of a transit later if the solve converged
/// and the state stays at rest (hold_transits_after_static_solve), and finishes the job with the
/// full hold time if the solve did not converge or was not applicable; otherwise the
/// relaxation alone. The solver's clock is back at 0 afterwards.
InSituOutcome apply_in_situ(const InSituPlan& plan, fdem::Solver& solver);

/// The whole stage for a run: plan, relax, write `insitu.vtu` and `insitu.png` into the output
/// folder, and set summary["in_situ"]. Throws NumericalError (exit 3) when the speeds are still
/// above v_cr at max_time, after writing those outputs.
void run_in_situ_stage(const scenario::Scenario& scenario, fdem::Solver& solver, const std::filesystem::path& output_folder,
                       nlohmann::json& summary);

}  // namespace brisance::app
