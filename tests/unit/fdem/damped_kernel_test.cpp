// SPDX-License-Identifier: GPL-3.0-or-later
// The viscous part of the triangle kernel, S_v = η Ė with Ė = sym(FᵀḞ) (triangle_kernel.hpp),
// against closed forms: a rigid spin dissipates nothing, at any orientation; a uniform stretch
// rate ε̇ at F = I gives the stress η ε̇ and the power −A₀ η ε̇²; the nodal forces' power equals
// the reported one; and a triangle crushed to a hundredth of its size gets a smaller viscous
// force, not an unbounded one (the Cauchy form η sym(Ḟ F⁻¹) grows as 1/det F).
#include <gtest/gtest.h>

#include <cmath>

#include "fdem/triangle_kernel.hpp"

namespace brisance::fdem {
namespace {

constexpr double lambda = 7.0e9, mu = 7.7e9, viscosity = 3.0e5;
const double reference_x[3] = {0.0, 0.01, 0.003}, reference_y[3] = {0.0, 0.001, 0.008};

struct Viscous {
  double fx[3], fy[3];
  double power;
};

/// The viscous forces alone: damped minus undamped kernel, at positions x, y and velocities vx, vy.
Viscous viscous_forces(const double* x, const double* y, const double* vx, const double* vy) {
  const TriangleReference r =
      make_triangle_reference(reference_x[0], reference_y[0], reference_x[1], reference_y[1], reference_x[2], reference_y[2]);
  const CornerVectors position{x[0], y[0], x[1], y[1], x[2], y[2]}, velocity{vx[0], vy[0], vx[1], vy[1], vx[2], vy[2]};
  const TriangleForces damped = damped_triangle_forces(position, velocity, r, lambda, mu, viscosity);
  const TriangleForces elastic = triangle_forces(position, r, lambda, mu);
  return {{damped.fx0 - elastic.fx0, damped.fx1 - elastic.fx1, damped.fx2 - elastic.fx2},
          {damped.fy0 - elastic.fy0, damped.fy1 - elastic.fy1, damped.fy2 - elastic.fy2},
          damped.viscous_power};
}

double largest(const Viscous& v) {
  double m = 0.0;
  for (int k = 0; k < 3; ++k) m = std::max({m, std::abs(v.fx[k]), std::abs(v.fy[k])});
  return m;
}

TEST(DampedKernel, RigidSpinDissipatesNothingAtAnyOrientation) {
  for (const double angle : {0.0, 0.7, 2.5}) {
    const double c = std::cos(angle), s = std::sin(angle), spin = 40.0;  // [rad/s]
    double x[3], y[3], vx[3], vy[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = c * reference_x[k] - s * reference_y[k];
      y[k] = s * reference_x[k] + c * reference_y[k];
      vx[k] = -spin * y[k];
      vy[k] = spin * x[k];
    }
    const Viscous v = viscous_forces(x, y, vx, vy);
    EXPECT_NEAR(v.power, 0.0, 1e-12 * viscosity * spin * spin * 1e-5);
    EXPECT_LT(largest(v), 1e-9 * viscosity * spin * 0.01);
  }
}

TEST(DampedKernel, StretchRateGivesTheViscousStressAndPower) {
  const double rate = 25.0;  // ε̇_xx [1/s]
  double vx[3], vy[3];
  for (int k = 0; k < 3; ++k) vx[k] = rate * reference_x[k], vy[k] = 0.0;
  const Viscous v = viscous_forces(reference_x, reference_y, vx, vy);
  const double area = 0.5 * ((reference_x[1] - reference_x[0]) * (reference_y[2] - reference_y[0]) -
                             (reference_x[2] - reference_x[0]) * (reference_y[1] - reference_y[0]));
  EXPECT_NEAR(v.power, -area * viscosity * rate * rate, 1e-12 * area * viscosity * rate * rate);
  // Forces of a uniform stress σ_xx = η ε̇: f_a = −A₀ σ ∇N_a, with the shape gradients of the triangle.
  const TriangleReference r =
      make_triangle_reference(reference_x[0], reference_y[0], reference_x[1], reference_y[1], reference_x[2], reference_y[2]);
  const double stress = viscosity * rate;
  EXPECT_NEAR(v.fx[1], -area * stress * r.inverse00, 1e-9 * std::abs(area * stress * r.inverse00));
  EXPECT_NEAR(v.fx[2], -area * stress * r.inverse10, 1e-9 * std::abs(area * stress * r.inverse10));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v.fy[k], 0.0, 1e-9 * largest(v));
}

TEST(DampedKernel, NodalPowerEqualsTheReportedDissipation) {
  const double x[3] = {0.0005, 0.0102, 0.0027}, y[3] = {-0.0002, 0.0013, 0.0079};
  const double vx[3] = {1.0, -2.0, 0.5}, vy[3] = {0.3, 1.1, -1.7};
  const Viscous v = viscous_forces(x, y, vx, vy);
  double nodal = 0.0;
  for (int k = 0; k < 3; ++k) nodal += v.fx[k] * vx[k] + v.fy[k] * vy[k];
  EXPECT_LT(v.power, 0.0);
  EXPECT_NEAR(nodal, v.power, 1e-10 * std::abs(v.power));
}

TEST(DampedKernel, CrushedTriangleDoesNotStiffenItsDamping) {
  // The same velocity field on the triangle at full size and crushed to 1 % about its first node.
  const double vx[3] = {0.0, -1.0, 0.2}, vy[3] = {0.0, 0.4, -0.8};
  double x[3], y[3];
  for (int k = 0; k < 3; ++k) x[k] = 0.01 * reference_x[k], y[k] = 0.01 * reference_y[k];
  const double crushed = largest(viscous_forces(x, y, vx, vy));
  const double intact = largest(viscous_forces(reference_x, reference_y, vx, vy));
  EXPECT_GT(intact, 0.0);
  // Green-rate viscosity scales with F (here 0.01); the Cauchy form would grow a hundredfold.
  EXPECT_LT(crushed, 0.02 * intact);
}

}  // namespace
}  // namespace brisance::fdem
