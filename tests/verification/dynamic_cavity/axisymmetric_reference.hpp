// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reference solution of catalogue W4 by an independent method: a 1D axisymmetric plane-strain
// elastodynamic finite-difference solution on a staggered grid (velocity–stress form), fine
// enough (Δr = 0.1 mm) to be exact for the comparison. Tension positive.
//   ρ ∂v/∂t = ∂σ_r/∂r + (σ_r − σ_θ)/r
//   ∂σ_r/∂t = (λ+2μ) ∂v/∂r + λ v/r,    ∂σ_θ/∂t = λ ∂v/∂r + (λ+2μ) v/r
// with σ_r(a, t) = −p(t) on the cavity wall. Stresses live at r_i = a + i Δr, velocities at
// r_{i+1/2}; σ_θ at the wall follows from σ_r and u/a (plane strain, Hooke):
//   σ_θ = λ/(λ+2μ) σ_r + 4μ(λ+μ)/(λ+2μ) · u/r.
// The outer end is far enough that its reflection never reaches the probes within the record.
#include <cmath>
#include <functional>
#include <vector>

namespace brisance::verification {

/// Histories of v_r, σ_r and σ_θ at chosen radii around a pressurised cylindrical cavity.
struct CavityHistory {
  std::vector<double> time;                                 ///< [s]
  std::vector<std::vector<double>> velocity, radial, hoop;  ///< per probe radius [m/s], [Pa]
};

/// Integrates the 1D axisymmetric problem to `end_time`, sampling every `sample_interval`.
inline CavityHistory axisymmetric_cavity(double density, double lame_lambda, double shear_modulus, double cavity_radius,
                                         const std::function<double(double)>& wall_pressure, const std::vector<double>& radii,
                                         double end_time, double sample_interval, double spacing = 1e-4) {
  const double modulus = lame_lambda + 2.0 * shear_modulus;
  const double wave_speed = std::sqrt(modulus / density);
  // Outer end beyond the distance a wave travels to the farthest probe and back within end_time.
  double farthest = cavity_radius;
  for (double r : radii) farthest = std::max(farthest, r);
  const double outer = farthest + 0.5 * wave_speed * end_time + 10.0 * spacing;
  const int cells = static_cast<int>(std::ceil((outer - cavity_radius) / spacing));
  std::vector<double> sigma_r(cells + 1, 0.0), sigma_t(cells + 1, 0.0), v(cells, 0.0), u(cells, 0.0);
  const double dt = 0.5 * spacing / wave_speed;
  auto node_r = [&](int i) { return cavity_radius + i * spacing; };
  auto half_r = [&](int i) { return cavity_radius + (i + 0.5) * spacing; };

  CavityHistory history;
  history.velocity.resize(radii.size());
  history.radial.resize(radii.size());
  history.hoop.resize(radii.size());
  auto sample = [&](double t) {
    history.time.push_back(t);
    for (std::size_t k = 0; k < radii.size(); ++k) {
      // Linear interpolation: stresses on the node grid, velocity on the half grid.
      const double s = (radii[k] - cavity_radius) / spacing;
      const int i = std::min(static_cast<int>(s), cells - 1);
      const double w = s - i;
      history.radial[k].push_back((1 - w) * sigma_r[i] + w * sigma_r[i + 1]);
      history.hoop[k].push_back((1 - w) * sigma_t[i] + w * sigma_t[i + 1]);
      const double sh = std::clamp(s - 0.5, 0.0, cells - 1.0);
      const int j = std::min(static_cast<int>(sh), cells - 2);
      const double wh = sh - j;
      history.velocity[k].push_back((1 - wh) * v[j] + wh * v[j + 1]);
    }
  };

  double t = 0.0, next_sample = 0.0;
  sample(0.0);
  next_sample += sample_interval;
  const double hoop_factor = lame_lambda / modulus;
  const double hoop_stiffness = 4.0 * shear_modulus * (lame_lambda + shear_modulus) / modulus;
  while (t < end_time) {
    // Velocities (and displacements) from the stresses at t.
    for (int i = 0; i < cells; ++i) {
      const double r = half_r(i);
      const double divergence =
          (sigma_r[i + 1] - sigma_r[i]) / spacing + 0.5 * ((sigma_r[i] - sigma_t[i]) + (sigma_r[i + 1] - sigma_t[i + 1])) / r;
      v[i] += dt * divergence / density;
      u[i] += dt * v[i];
    }
    t += dt;
    // Stresses at the interior nodes from the new velocities.
    for (int i = 1; i < cells; ++i) {
      const double r = node_r(i);
      const double strain_rate_r = (v[i] - v[i - 1]) / spacing;
      const double strain_rate_t = 0.5 * (v[i] + v[i - 1]) / r;
      sigma_r[i] += dt * (modulus * strain_rate_r + lame_lambda * strain_rate_t);
      sigma_t[i] += dt * (lame_lambda * strain_rate_r + modulus * strain_rate_t);
    }
    // The wall: σ_r prescribed, σ_θ from Hooke with u extrapolated to r = a.
    sigma_r[0] = -wall_pressure(t);
    const double u_wall = 1.5 * u[0] - 0.5 * u[1];
    sigma_t[0] = hoop_factor * sigma_r[0] + hoop_stiffness * u_wall / cavity_radius;
    if (t >= next_sample - 1e-15) {
      sample(t);
      next_sample += sample_interval;
    }
  }
  return history;
}

}  // namespace brisance::verification
