// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The constant-strain triangle: nodal forces, strain energy and Cauchy stress of one triangle
/// from its current node positions, as a St Venant–Kirchhoff solid (Munjiza 2004, section 4.5).
///
/// F = [x1 − x0, x2 − x0] · [X1 − X0, X2 − X0]⁻¹ (deformation gradient), E = ½(FᵀF − I),
/// S = λ tr(E) I + 2μE (second Piola–Kirchhoff), P = F S (first Piola–Kirchhoff), and the force on
/// node a is f_a = −A₀ P ∇N_a, with ∇N_a the reference shape-function gradients (rows of the
/// inverse edge matrix). For small strains this is linear elasticity; it stays objective under
/// the finite rotations of fragments.

namespace brisance::fdem {

/// Reference geometry of one triangle: inverse of the initial edge matrix and initial area.
struct TriangleReference {
  double inverse00, inverse01, inverse10, inverse11;  ///< [1/m]
  double area;                                        ///< A₀ [m^2]
};

/// Deformation gradient F (row-major) of a triangle from its current node positions.
struct DeformationGradient {
  double f00, f01, f10, f11;
};

[[gnu::always_inline]] inline DeformationGradient deformation_gradient(double x0, double y0, double x1, double y1, double x2,
                                                                       double y2, const TriangleReference& r) {
  const double e1x = x1 - x0, e1y = y1 - y0, e2x = x2 - x0, e2y = y2 - y0;
  return {e1x * r.inverse00 + e2x * r.inverse10, e1x * r.inverse01 + e2x * r.inverse11, e1y * r.inverse00 + e2y * r.inverse10,
          e1y * r.inverse01 + e2y * r.inverse11};
}

/// Second Piola–Kirchhoff stress and strain-energy density of St Venant–Kirchhoff at F.
struct PiolaStress {
  double s00, s01, s11;   ///< S [Pa]
  double energy_density;  ///< W = λ/2 tr(E)² + μ E:E [J/m^3]
};

[[gnu::always_inline]] inline PiolaStress st_venant_kirchhoff(const DeformationGradient& f, double lambda, double mu) {
  const double e00 = 0.5 * (f.f00 * f.f00 + f.f10 * f.f10 - 1.0);
  const double e11 = 0.5 * (f.f01 * f.f01 + f.f11 * f.f11 - 1.0);
  const double e01 = 0.5 * (f.f00 * f.f01 + f.f10 * f.f11);
  const double trace = e00 + e11;
  return {lambda * trace + 2.0 * mu * e00, 2.0 * mu * e01, lambda * trace + 2.0 * mu * e11,
          0.5 * lambda * trace * trace + mu * (e00 * e00 + e11 * e11 + 2.0 * e01 * e01)};
}

/// First Piola–Kirchhoff stress P = F S (row-major) [Pa].
struct FirstPiola {
  double p00, p01, p10, p11;
};

[[gnu::always_inline]] inline FirstPiola first_piola(const DeformationGradient& f, const PiolaStress& s) {
  return {f.f00 * s.s00 + f.f01 * s.s01, f.f00 * s.s01 + f.f01 * s.s11, f.f10 * s.s00 + f.f11 * s.s01,
          f.f10 * s.s01 + f.f11 * s.s11};
}

/// The three nodes' positions [m] (or velocities [m/s]) of a triangle.
struct CornerVectors {
  double x0, y0, x1, y1, x2, y2;
};

/// What a triangle gives its nodes: internal forces [N per m thickness], its strain energy [J/m]
/// and the power of its viscous forces [W/m] (zero without damping). Returned by value, not
/// written through pointers, so that a vectorised loop over triangles keeps them in registers.
struct TriangleForces {
  double fx0, fy0, fx1, fy1, fx2, fy2;
  double energy;
  double viscous_power;
};

/// Nodal forces f_a = −A₀ P ∇N_a of a triangle with stress P [N per m thickness], with the given
/// energy and viscous power.
[[gnu::always_inline]] inline TriangleForces piola_forces(const FirstPiola& p, const TriangleReference& r, double energy,
                                                          double viscous_power) {
  const double a = -r.area;
  const double fx1 = a * (p.p00 * r.inverse00 + p.p01 * r.inverse01);
  const double fy1 = a * (p.p10 * r.inverse00 + p.p11 * r.inverse01);
  const double fx2 = a * (p.p00 * r.inverse10 + p.p01 * r.inverse11);
  const double fy2 = a * (p.p10 * r.inverse10 + p.p11 * r.inverse11);
  return {-(fx1 + fx2), -(fy1 + fy2), fx1, fy1, fx2, fy2, energy, viscous_power};
}

/// Internal nodal forces and strain energy of one triangle at node positions `x`.
[[gnu::always_inline]] inline TriangleForces triangle_forces(const CornerVectors& x, const TriangleReference& r, double lambda,
                                                             double mu) {
  const DeformationGradient f = deformation_gradient(x.x0, x.y0, x.x1, x.y1, x.x2, x.y2, r);
  const PiolaStress s = st_venant_kirchhoff(f, lambda, mu);
  return piola_forces(first_piola(f, s), r, r.area * s.energy_density, 0.0);
}

/// Internal forces with element viscous damping added, at node positions `x` and velocities `v`:
/// a Kelvin–Voigt viscous stress on the Green strain rate, S_v = η Ė with Ė = sym(FᵀḞ) (objective
/// under rigid spin), so P_v = F S_v.
/// At small strain this is Munjiza's (2004, section 4.6) viscous Cauchy stress η sym(Ḟ F⁻¹); unlike
/// that form it carries no 1/det F, so a triangle crushed towards zero area does not stiffen its
/// damping without bound and break the explicit step's stability (it did, in failing UCS samples,
/// pumping kinetic energy into crushed corners). The energy is the elastic strain energy; the
/// viscous power is that of the viscous forces on the nodes, −A₀ P_v : Ḟ = −A₀ η Ė : Ė (≤ 0) [W/m].
/// add_viscous_stress adds η Ė to S (at F, with Ḟ = `rate`) and returns that power for area A₀.
[[gnu::always_inline]] inline double add_viscous_stress(const DeformationGradient& f, const DeformationGradient& rate,
                                                        double viscosity, double area, PiolaStress& s) {
  // Ė = ½ (ḞᵀF + FᵀḞ).
  const double rate00 = f.f00 * rate.f00 + f.f10 * rate.f10;
  const double rate11 = f.f01 * rate.f01 + f.f11 * rate.f11;
  const double rate01 = 0.5 * (rate.f00 * f.f01 + rate.f10 * f.f11 + f.f00 * rate.f01 + f.f10 * rate.f11);
  s.s00 += viscosity * rate00;
  s.s11 += viscosity * rate11;
  s.s01 += viscosity * rate01;
  return -area * viscosity * (rate00 * rate00 + rate11 * rate11 + 2.0 * rate01 * rate01);
}

[[gnu::always_inline]] inline TriangleForces damped_triangle_forces(const CornerVectors& x, const CornerVectors& v,
                                                                    const TriangleReference& r, double lambda, double mu,
                                                                    double viscosity) {
  const DeformationGradient f = deformation_gradient(x.x0, x.y0, x.x1, x.y1, x.x2, x.y2, r);
  const DeformationGradient rate = deformation_gradient(v.x0, v.y0, v.x1, v.y1, v.x2, v.y2, r);
  PiolaStress s = st_venant_kirchhoff(f, lambda, mu);
  const double energy = r.area * s.energy_density;
  const double viscous_power = add_viscous_stress(f, rate, viscosity, r.area, s);
  return piola_forces(first_piola(f, s), r, energy, viscous_power);
}

/// In-plane Cauchy stress [Pa], tension positive.
struct CauchyStress {
  double xx, yy, xy;
};

/// Cauchy stress σ = F S Fᵀ / det F of second Piola–Kirchhoff stress S at F.
inline CauchyStress cauchy_stress(const DeformationGradient& f, const PiolaStress& s) {
  const FirstPiola p = first_piola(f, s);
  const double inverse_jacobian = 1.0 / (f.f00 * f.f11 - f.f01 * f.f10);
  return {(p.p00 * f.f00 + p.p01 * f.f01) * inverse_jacobian, (p.p10 * f.f10 + p.p11 * f.f11) * inverse_jacobian,
          (p.p00 * f.f10 + p.p01 * f.f11) * inverse_jacobian};
}

/// Cauchy stress σ = P Fᵀ / det F of a triangle.
inline CauchyStress triangle_cauchy_stress(double x0, double y0, double x1, double y1, double x2, double y2,
                                           const TriangleReference& r, double lambda, double mu) {
  const DeformationGradient f = deformation_gradient(x0, y0, x1, y1, x2, y2, r);
  return cauchy_stress(f, st_venant_kirchhoff(f, lambda, mu));
}

/// Reference data of a triangle from its initial node positions (counter-clockwise).
inline TriangleReference make_triangle_reference(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double dx1 = x1 - x0, dy1 = y1 - y0, dx2 = x2 - x0, dy2 = y2 - y0;
  const double determinant = dx1 * dy2 - dx2 * dy1;  // twice the signed area
  const double inverse = 1.0 / determinant;
  return {dy2 * inverse, -dx2 * inverse, -dy1 * inverse, dx1 * inverse, 0.5 * determinant};
}

}  // namespace brisance::fdem
