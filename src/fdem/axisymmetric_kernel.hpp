// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The constant-strain triangle of an axisymmetric solid (x the radius r, y the axial z): the
/// triangle_kernel.hpp element with the hoop stretch λ_θ = r/R at its centroid, per radian of
/// revolution (e.g. Zienkiewicz & Taylor, "The Finite Element Method", vol. 1, 6th ed., ch. 9, with
/// one-point quadrature at the centroid).
///
/// The 3D deformation gradient is diag-block(F, λ_θ), F the in-plane 2×2 of triangle_kernel.hpp and
/// λ_θ = x̄/R̄ the ratio of the current to the reference centroid radius; E_θθ = ½(λ_θ² − 1) joins the
/// Green strain, so S = λ tr(E) I + 2μE has the trace over all three normal strains and a hoop part
/// S_θθ = λ tr(E) + 2μ E_θθ. With the reference volume per radian V₀ = A₀ R̄, the in-plane forces are
/// −V₀ P ∇N_a, and the hoop stress adds −V₀ P_θθ ∂λ_θ/∂x_a = −A₀ λ_θ S_θθ / 3 to each node's radial
/// force (P_θθ = λ_θ S_θθ, ∂λ_θ/∂x_a = 1/(3R̄)). Energy V₀ W, forces in N per radian.
#include "fdem/triangle_kernel.hpp"

namespace brisance::fdem {

/// Green strain of the in-plane F and the hoop stretch, its St Venant–Kirchhoff stress, and the
/// hoop second Piola–Kirchhoff stress S_θθ [Pa].
struct AxisymmetricStress {
  PiolaStress in_plane;  ///< S_rr, S_rz, S_zz and W (over all four strains)
  double hoop = 0.0;     ///< S_θθ [Pa]
};

[[gnu::always_inline]] inline AxisymmetricStress axisymmetric_st_venant_kirchhoff(const DeformationGradient& f, double stretch,
                                                                                  double lambda, double mu) {
  const double e00 = 0.5 * (f.f00 * f.f00 + f.f10 * f.f10 - 1.0);
  const double e11 = 0.5 * (f.f01 * f.f01 + f.f11 * f.f11 - 1.0);
  const double e01 = 0.5 * (f.f00 * f.f01 + f.f10 * f.f11);
  const double hoop = 0.5 * (stretch * stretch - 1.0);
  const double trace = e00 + e11 + hoop;
  return {{lambda * trace + 2.0 * mu * e00, 2.0 * mu * e01, lambda * trace + 2.0 * mu * e11,
           0.5 * lambda * trace * trace + mu * (e00 * e00 + e11 * e11 + hoop * hoop + 2.0 * e01 * e01)},
          lambda * trace + 2.0 * mu * hoop};
}

/// Internal forces [N per radian], strain energy [J per radian] and viscous power [W per radian]
/// of one axisymmetric triangle of reference centroid radius `radius` (R̄ > 0) at node positions
/// `x` (radius along x); with `viscosity` > 0 and velocities `v`, the Kelvin–Voigt stress η Ė of
/// add_viscous_stress joins S, with the hoop rate Ė_θθ = λ_θ λ̇_θ.
[[gnu::always_inline]] inline TriangleForces axisymmetric_triangle_forces(const CornerVectors& x, const CornerVectors& v,
                                                                          const TriangleReference& r, double radius,
                                                                          double lambda, double mu, double viscosity) {
  const DeformationGradient f = deformation_gradient(x.x0, x.y0, x.x1, x.y1, x.x2, x.y2, r);
  const double stretch = (x.x0 + x.x1 + x.x2) / (3.0 * radius);
  AxisymmetricStress s = axisymmetric_st_venant_kirchhoff(f, stretch, lambda, mu);
  const double volume = r.area * radius;
  const double energy = volume * s.in_plane.energy_density;
  double viscous_power = 0.0;
  if (viscosity > 0.0) {
    const DeformationGradient rate = deformation_gradient(v.x0, v.y0, v.x1, v.y1, v.x2, v.y2, r);
    viscous_power = add_viscous_stress(f, rate, viscosity, volume, s.in_plane);
    const double hoop_rate = stretch * (v.x0 + v.x1 + v.x2) / (3.0 * radius);
    s.hoop += viscosity * hoop_rate;
    viscous_power -= volume * viscosity * hoop_rate * hoop_rate;
  }
  const TriangleReference per_radian{r.inverse00, r.inverse01, r.inverse10, r.inverse11, volume};
  TriangleForces forces = piola_forces(first_piola(f, s.in_plane), per_radian, energy, viscous_power);
  const double hoop_force = -r.area * stretch * s.hoop / 3.0;
  forces.fx0 += hoop_force, forces.fx1 += hoop_force, forces.fx2 += hoop_force;
  return forces;
}

/// Hoop Cauchy stress σ_θθ = λ_θ² S_θθ / J₃ with J₃ = det F λ_θ [Pa].
inline double axisymmetric_hoop_stress(const CornerVectors& x, const TriangleReference& r, double radius, double lambda,
                                       double mu) {
  const DeformationGradient f = deformation_gradient(x.x0, x.y0, x.x1, x.y1, x.x2, x.y2, r);
  const double stretch = (x.x0 + x.x1 + x.x2) / (3.0 * radius);
  const double hoop = axisymmetric_st_venant_kirchhoff(f, stretch, lambda, mu).hoop;
  return stretch * hoop / (f.f00 * f.f11 - f.f01 * f.f10);
}

/// In-plane Cauchy stress of an axisymmetric triangle (the hoop strain enters through the trace).
inline CauchyStress axisymmetric_cauchy_stress(const CornerVectors& x, const TriangleReference& r, double radius, double lambda,
                                               double mu) {
  const DeformationGradient f = deformation_gradient(x.x0, x.y0, x.x1, x.y1, x.x2, x.y2, r);
  const double stretch = (x.x0 + x.x1 + x.x2) / (3.0 * radius);
  const AxisymmetricStress s = axisymmetric_st_venant_kirchhoff(f, stretch, lambda, mu);
  const CauchyStress in_plane = cauchy_stress(f, s.in_plane);
  // cauchy_stress divides by det F; the 3D Jacobian also has λ_θ.
  return {in_plane.xx / stretch, in_plane.yy / stretch, in_plane.xy / stretch};
}

}  // namespace brisance::fdem
