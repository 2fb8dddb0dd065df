// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The in-situ (far-field) stress and the boundary forces that carry it into the model.
#include <string>
#include <utility>
#include <vector>

#include "fdem/solver.hpp"
#include "fdem/triangle_kernel.hpp"

namespace brisance::insitu {

/// The in-situ stress as rock mechanics writes it, COMPRESSIVE POSITIVE [Pa]. Brisance works in
/// tension positive, so the tensor is negated at this boundary: σ = −S (`tension_positive`).
struct FarFieldStress {
  double horizontal = 0.0;         ///< S_xx = σ_h, compression positive [Pa]
  double vertical = 0.0;           ///< S_yy = σ_v at the top of the domain, compression positive [Pa]
  double shear = 0.0;              ///< S_xy in the same convention (σ_xy = −S_xy) [Pa]
  double vertical_gradient = 0.0;  ///< dσ_v/d(depth) below the top [Pa/m]; balanced by a body force
  double top = 0.0;                ///< y of the top of the domain [m]

  /// Tension-positive Cauchy stress at height y: σ_xx = −σ_h, σ_yy = −(σ_v + g (top − y)), σ_xy = −S_xy.
  fdem::CauchyStress tension_positive(double y) const;
  /// Principal magnitudes (|S₁| ≥ |S₂|) of the compression-positive tensor at height y [Pa].
  std::pair<double, double> principal_magnitudes(double y) const;
  bool zero() const { return horizontal == 0.0 && vertical == 0.0 && shear == 0.0 && vertical_gradient == 0.0; }
};

/// Static nodal forces that hold the far-field stress: the tractions t = σ·n (n the outward normal)
/// on the boundary groups `sides`, lumped exactly for a traction linear along each edge a–b of
/// length L: f_a = L (2 t_a + t_b)/6, f_b = L (t_a + 2 t_b)/6; and, with a vertical gradient g, the
/// body force b = −g ŷ that balances it (∂σ_yy/∂y + b_y = 0), A₀/3 of it to each triangle corner.
/// Positions are the solver's reference ones. Throws InputError for a side the mesh lacks.
std::vector<fdem::StaticNodalForce> far_field_forces(const fdem::Solver& solver, const FarFieldStress& stress,
                                                     const std::vector<std::string>& sides);

/// Net force Σ f of a set of nodal forces [N/m]: zero when the far-field tractions are balanced.
std::pair<double, double> net_force(const std::vector<fdem::StaticNodalForce>& forces);

}  // namespace brisance::insitu
