// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Isotropic elastic rock and its wave speeds.
#include <cmath>
#include <string_view>

namespace brisance::material {

/// 2D idealisation of the out-of-plane direction.
enum class PlaneAssumption { strain, stress, axisymmetric };
/// Scenario names of the assumptions (rock.plane), indexed by PlaneAssumption.
inline constexpr std::string_view plane_assumption_names[] = {"strain", "stress", "axisymmetric"};

/// Isotropic elastic rock. In the solver it acts as a St Venant–Kirchhoff material
/// (S = λ tr(E) I + 2 μ E on the Green–Lagrange strain E), which is linear elasticity for small
/// strains and stays objective under the large rotations of fragments (Munjiza 2004, ch. 4).
struct ElasticMaterial {
  static constexpr std::string_view key = "elastic";
  double density = 0.0;         ///< ρ [kg/m^3]
  double youngs_modulus = 0.0;  ///< E [Pa]
  double poisson_ratio = 0.0;   ///< ν [-]
  PlaneAssumption plane = PlaneAssumption::strain;

  /// Shear modulus μ = E / (2 (1 + ν)) [Pa].
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  /// First Lamé parameter of the 2D model [Pa]: λ = E ν / ((1 + ν)(1 − 2ν)) in plane strain and
  /// axisymmetry, λ* = E ν / (1 − ν²) in plane stress.
  double lame_lambda() const {
    const double nu = poisson_ratio;
    return plane != PlaneAssumption::stress ? youngs_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
                                            : youngs_modulus * nu / (1.0 - nu * nu);
  }
  /// In-plane P-wave modulus λ + 2μ [Pa].
  double p_wave_modulus() const { return lame_lambda() + 2.0 * shear_modulus(); }
  /// In-plane P-wave speed c_p = √((λ + 2μ)/ρ) [m/s] (plane strain: the bulk speed; plane stress:
  /// the plate speed √(E/(ρ(1 − ν²)))).
  double p_wave_speed() const { return std::sqrt(p_wave_modulus() / density); }
  /// S-wave speed c_s = √(μ/ρ) [m/s].
  double s_wave_speed() const { return std::sqrt(shear_modulus() / density); }
  /// Rayleigh wave speed [m/s]: root x = (c_R/c_s)² in (0, 1) of
  /// (2 − x)² − 4 √(1 − x) √(1 − κ² x) = 0 with κ = c_s/c_p (Achenbach 1973, eq. 5.69).
  double rayleigh_wave_speed() const;
};

/// Checks E > 0, ρ > 0 and −1 < ν < 0.5; returns an empty string or what is wrong.
std::string_view elastic_material_problem(const ElasticMaterial& material);

}  // namespace brisance::material
