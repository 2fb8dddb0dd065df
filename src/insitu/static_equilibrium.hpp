// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The in-situ state by a static solve: the equilibrium K u = f of the intact (jointed) mesh under
/// the far-field forces, found directly instead of by dynamic relaxation.
#include <cstdint>
#include <string>

#include "fdem/solver.hpp"

namespace brisance::insitu {

/// How the static solve runs.
struct StaticSettings {
  /// Converged once the largest nodal residual |f_ext + f_int| is below this fraction of the largest
  /// static nodal force. The residual of a tenth of a ppm of the loads is far below what the
  /// relaxation's criterion admits (ψ = 10⁻³ of the stress, seed 001 eq. 9), and well above the
  /// round-off of the joint penalties (their openings are differences of absolute positions).
  double tolerance = 1e-7;
  int max_iterations = 30;
};

/// What the static solve did.
struct StaticResult {
  bool applicable = true;  ///< false: not solved (see `reason`); the caller relaxes dynamically instead
  std::string reason;
  bool converged = false;
  int iterations = 0;                 ///< Newton iterations (one factorisation, one back-substitution each)
  double residual_ratio = 0.0;        ///< largest nodal residual / largest static nodal force, at the end
  double largest_displacement = 0.0;  ///< largest |x − x_before| [m]
  std::int64_t unknowns = 0;          ///< 2 per node
  std::int64_t factor_nonzeros = 0;
  double assembly_seconds = 0.0, factor_seconds = 0.0, iteration_seconds = 0.0;
};

/// Static equilibrium of the solver's mesh under its static forces (fully on), with every intact
/// joint a linear penalty spring and no pressure loads, the state a converged dynamic relaxation
/// reaches (Underwood 1983: its damping and masses do not change K u = f). Modified Newton:
/// K Δx = f_ext + f_int(x), x ← x + Δx, with K the stiffness of the undeformed mesh (constant
/// strain triangles with the solver's λ, μ; per joint end the spring (L/2)(p_n/h n nᵀ + p_s/h t tᵀ),
/// Lobatto points as in fracture/joint_set.hpp) factorised once by CHOLMOD's supernodal Cholesky
/// (Chen, Davis, Hager & Rajamanickam 2008, ACM TOMS 35(3):22), and f_int the solver's own
/// nonlinear kernels (St Venant–Kirchhoff triangles, joints on their current frames), so the state
/// found is the solver's equilibrium, not a linearised one. Fixed and roller nodes and the nodes of
/// kinematic bodies keep their constrained components (the reactions take those of the residual);
/// a domain that nothing holds (dashpots and dead tractions only) has its rigid-body modes removed
/// from the residual and the update, as the relaxation removes them from the velocities.
/// On success the solver is placed at rest at the solution (fdem::Solver::place_at_rest).
/// Not applicable, and nothing changes, when a joint is already broken (its faces act by contact,
/// which this linear model lacks).
StaticResult solve_static_equilibrium(fdem::Solver& solver, const StaticSettings& settings = {});

}  // namespace brisance::insitu
