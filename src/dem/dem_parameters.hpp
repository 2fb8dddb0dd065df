// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Micro-parameters of the bonded-particle model (seed 004 Table 3; Potyondy & Cundall 2004,
/// Table 1), in SI units, with the defaults of a PFC2D parallel-bond model.
#include <vector>

namespace brisance::dem {

/// Linear contact (seed 004 eqs. 1-2; the PFC linear model with deformability E_c, kratio):
///     k_n = A E_c / L,  A = 2 r t,  r = min(R_A, R_B),  L = R_A + R_B   [N/m]
///     k_s = k_n / kratio                                               [N/m]
/// no tension (F_n = k_n * overlap, 0 when apart), Coulomb slip |F_s| <= mu F_n.
struct LinearContactParameters {
  double youngs_modulus = 0.0;        ///< effective modulus of the contact E_c [Pa]
  double stiffness_ratio = 1.0;       ///< kratio = k_n / k_s [-] (> 0)
  double friction_coefficient = 0.0;  ///< mu [-] (>= 0)
};

/// Parallel bond (Potyondy & Cundall 2004, eqs. 6-10; seed 004 eqs. 4-5), 2D of thickness t:
///     R_bar = lambda min(R_A, R_B),  A = 2 R_bar t,  I = (2/3) R_bar^3 t
///     kn_bar = E_bar / (R_A + R_B),  ks_bar = kn_bar / kratio_bar        [Pa/m]
/// Strength: tension when sigma_max >= tensile_strength; shear when tau_max >= c + sigma_n tan phi
/// with sigma_n = F_n / A the average compression (friction_angle = 0 gives the plain shear
/// strength c of Potyondy & Cundall 2004; phi > 0 is the PFC 5 variant).
struct ParallelBondParameters {
  double youngs_modulus = 0.0;     ///< bond modulus E_bar [Pa]
  double stiffness_ratio = 1.0;    ///< kratio_bar = kn_bar / ks_bar [-] (> 0)
  double radius_multiplier = 1.0;  ///< lambda [-] (> 0)
  double tensile_strength = 0.0;   ///< sigma_c [Pa] (> 0; infinity: unbreakable)
  double shear_strength = 0.0;     ///< cohesion c [Pa] (> 0; infinity: unbreakable)
  double friction_angle = 0.0;     ///< phi_bar [rad], 0 for the plain shear strength
};

/// One joint set of the smooth-joint contacts (dem/smooth_joint.hpp; Mas Ivars et al. 2011).
struct SmoothJointSet {
  double normal_x = 0.0, normal_y = 1.0;  ///< n_s, the unit normal of the set's traces
  double aperture = 0.0;                  ///< g: closure before the joint carries load [m] (>= 0)
  double tan_friction = 0.0;              ///< tan(phi) [-] (>= 0), phi the joint's friction angle
  double cohesion = 0.0;                  ///< c [Pa] (>= 0)
  double normal_stiffness = 0.0;          ///< k_n [Pa/m]; 0: the pair's parallel-bond kn_bar
  double shear_stiffness = 0.0;           ///< k_s [Pa/m]; 0: the pair's parallel-bond ks_bar
};

/// All parameters of the engine.
struct DemParameters {
  LinearContactParameters contact;
  ParallelBondParameters bond;
  /// PFC local damping alpha [-] in [0, 1): each degree of freedom gets -alpha |F| sign(v).
  /// 0.7 (PFC's default) for quasi-static loading; set 0 for wave propagation and dynamics.
  double damping = 0.7;
  /// Fraction of the critical time step used (dem/time_step.hpp) [-], in (0, 1].
  double time_step_safety = 0.8;
  /// Verlet buffer of the neighbour search [m] (> 0): pairs closer than R_A + R_B + buffer are
  /// listed, and the list is rebuilt once a particle has moved buffer / 2. 0: a tenth of the
  /// smallest radius.
  double search_buffer = 0.0;
  /// Joint sets of the smooth-joint pairs (a pair's PairJoint code indexes them); empty: no joints.
  std::vector<SmoothJointSet> joint_sets;
};

/// Throws InputError naming the first parameter out of range.
void validate(const DemParameters& parameters);

}  // namespace brisance::dem
