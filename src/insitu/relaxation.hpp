// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Dynamic relaxation of the in-situ stress before a blast (seed 001, section 2.3, Fig. 3).
#include <cstdint>
#include <functional>
#include <span>

#include "fdem/solver.hpp"
#include "insitu/far_field.hpp"

namespace brisance::insitu {

/// How the relaxation runs.
struct RelaxationSettings {
  double ramp_time = 0.0;       ///< the static forces rise linearly over this time, then stay [s]
  double max_time = 0.0;        ///< relaxation gives up at this time [s]
  double critical_speed = 0.0;  ///< v_cr: converged once every nodal speed stays below it [m/s]
  double hold_time = 0.0;       ///< ... for this long (so a turning point of an oscillation does not count) [s]
  double damping_rate = 0.0;    ///< mass-proportional damping c [1/s]
  int check_interval = 10;      ///< steps between checks of the largest speed
  /// Remove the rigid-body part of the velocity at every check: for a domain that no fixed or roller
  /// side holds (dashpots and dead tractions only), which is free to drift, and which an anisotropic
  /// stress even drives to rotate (the dead tractions' moment grows with the angle φ, M ≈ (σ_xx − σ_yy) A φ).
  bool remove_rigid_motion = false;
  /// Relax with selectively scaled masses (fdem::Solver::begin_relaxation): the same static state in
  /// fewer steps on a graded mesh.
  bool scale_masses = false;
  /// Called at every check with the relaxation time [s], the steps so far and the largest nodal
  /// speed [m/s] (a progress report); may be empty.
  std::function<void(double time, std::int64_t steps, double max_speed)> on_check;
};

/// Defaults of the relaxation's times, in P-wave transits of the model (its largest extent over
/// c_p): the static forces rise over 4 transits, slowly enough to excite little ringing, and the
/// relaxation gives up 200 transits after the ramp; a speed must stay below v_cr for one transit.
inline constexpr double default_ramp_transits = 4.0;
inline constexpr double default_relaxation_transits = 200.0;
inline constexpr double hold_transits = 1.0;
/// After a converged static solve the relaxation only confirms that the state stays at rest: no
/// mode rings, so no turning point can pass for convergence, and a local residual shows as speed
/// within a few periods of its elements. A tenth of a transit spans the periods of every element
/// and of every zone up to a tenth of the model.
inline constexpr double hold_transits_after_static_solve = 0.1;

/// What the relaxation did.
struct RelaxationResult {
  std::int64_t steps = 0;
  double time = 0.0;       ///< relaxation time used [s]
  double max_speed = 0.0;  ///< largest nodal speed at the end [m/s]
  double time_step = 0.0;  ///< relaxation time step [s]
  double largest_mass_scale = 1.0;
  bool converged = false;
  bool interrupted = false;  ///< stopped early by SIGINT/SIGTERM (core/interrupt.hpp)
};

/// Critical nodal speed v_cr = ψ min(|σ_1|, |σ_2|)/(ρ c_p) (seed 001, eq. 9) at height y [m/s], with the
/// smaller NON-ZERO principal magnitude (a uniaxial state would otherwise never converge); 0 when
/// the stress is zero there.
double critical_speed(const FarFieldStress& stress, double y, double velocity_ratio, const material::ElasticMaterial& rock);

/// Mass-proportional damping rate c = 2 ξ ω₁ [1/s] with the lowest-mode estimate ω₁ = π c_s / (2 L)
/// (quarter shear wave over the domain's largest extent L, a lower bound for a domain held on one
/// side or more). Every underdamped mode of M ü + c M u̇ + K u = f then decays as e^(−c t/2) = e^(−ξ ω₁ t),
/// and ξ = 1 damps the lowest one critically: the fastest uniform decay (P. Underwood 1983, "Dynamic
/// relaxation", in Belytschko & Hughes (eds.), Computational Methods for Transient Analysis, pp. 245–265).
/// Damping proportional to mass leaves the static equilibrium K u = f unchanged.
double damping_rate(double damping_ratio, double largest_extent, const material::ElasticMaterial& rock);

/// Subtracts from a nodal vector field v (components vx[i·stride], vy[i·stride]) its rigid-body part
/// with the node weights w: the weighted mean Σ w v/Σ w and the rotation ω = Σ w r × v / Σ w |r|²
/// about the weighted centre (r from it; x, y the positions). With w = 1 this is the orthogonal
/// projection onto the complement of the rigid modes; with the masses, see remove_rigid_motion.
void remove_rigid_part(std::span<const double> weight, std::span<const double> x, std::span<const double> y, double* vx,
                       double* vy, std::size_t stride);
/// Subtracts from the nodal velocities their rigid-body part: the centre-of-mass velocity P/M and the
/// rotation ω = H/I about the centre of mass (H the angular momentum, I the polar moment of inertia).
void remove_rigid_motion(fdem::NodeArrays& nodes);

/// Ramps the solver's static forces up over `ramp_time` and holds them, with pressure loads off,
/// joints elastic and mass-proportional damping, until the largest nodal speed stays below v_cr for
/// `hold_time` or `max_time` is reached. Leaves the solver at the relaxed state with its clock at 0
/// and the static forces fully on (they stay on for the blast); does not throw on non-convergence.
RelaxationResult relax(fdem::Solver& solver, const RelaxationSettings& settings);

}  // namespace brisance::insitu
