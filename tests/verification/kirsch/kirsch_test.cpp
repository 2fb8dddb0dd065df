// SPDX-License-Identifier: GPL-3.0-or-later
// Kirsch (1898): a circular hole of radius a, unloaded, in an infinite plate under the far-field
// principal stresses S_x, S_y (COMPRESSION POSITIVE here, as in rock mechanics). In polar
// coordinates (r, θ from the x axis), with S̄ = (S_x + S_y)/2 and ΔS = (S_x − S_y)/2 (Jaeger, Cook &
// Zimmerman 2007, eqs. 8.95–8.97):
//   σ_rr = S̄ (1 − a²/r²) + ΔS (1 − 4a²/r² + 3a⁴/r⁴) cos 2θ,
//   σ_θθ = S̄ (1 + a²/r²) − ΔS (1 + 3a⁴/r⁴) cos 2θ,
// so the wall's hoop stress is 3S_y − S_x on the x axis and 3S_x − S_y on the y axis.
// Brisance brings S_x = 10 MPa, S_y = 30 MPa (seed 001, section 4.1.2), applied as tractions on the
// non-reflecting sides of a square 40 a wide, into the model by each in-situ method (a static solve
// confirmed by relaxation; dynamic relaxation alone), and the element stresses are compared with
// these closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/in_situ_stage.hpp"
#include "verification/verification_support.hpp"

namespace brisance::verification {
namespace {

constexpr double radius = 0.05;    // a [m]
constexpr double stress_x = 10e6;  // S_x [Pa], compression positive
constexpr double stress_y = 30e6;  // S_y [Pa]

double kirsch_radial(double r, double theta) {
  const double q = radius * radius / (r * r);
  return 0.5 * (stress_x + stress_y) * (1.0 - q) +
         0.5 * (stress_x - stress_y) * (1.0 - 4.0 * q + 3.0 * q * q) * std::cos(2.0 * theta);
}
double kirsch_hoop(double r, double theta) {
  const double q = radius * radius / (r * r);
  return 0.5 * (stress_x + stress_y) * (1.0 + q) - 0.5 * (stress_x - stress_y) * (1.0 + 3.0 * q * q) * std::cos(2.0 * theta);
}

/// One triangle's stress in polar components, compression positive, at its centroid (r, θ).
struct PolarSample {
  double r, theta, radial, hoop;
};

std::vector<PolarSample> polar_samples(const fdem::Solver& solver) {
  std::vector<PolarSample> samples;
  const auto& nodes = solver.nodes();
  for (std::size_t t = 0; t < solver.triangles().size(); ++t) {
    const auto& n = solver.triangles()[t];
    const double cx = (nodes.x0[n[0]] + nodes.x0[n[1]] + nodes.x0[n[2]]) / 3.0;
    const double cy = (nodes.y0[n[0]] + nodes.y0[n[1]] + nodes.y0[n[2]]) / 3.0;
    const double r = std::hypot(cx, cy), c = cx / r, s = cy / r;
    const fdem::CauchyStress stress = solver.triangle_stress(static_cast<std::int32_t>(t));
    // Negated: the solver is tension positive.
    samples.push_back({r, std::atan2(cy, cx), -(stress.xx * c * c + stress.yy * s * s + 2.0 * stress.xy * s * c),
                       -(stress.xx * s * s + stress.yy * c * c - 2.0 * stress.xy * s * c)});
  }
  return samples;
}

/// Smallest angle between θ and the axis direction (folded over the four half-axes of symmetry).
double off_axis(double theta, double axis) {
  const double d = std::remainder(theta - axis, std::numbers::pi);
  return std::abs(d);
}

/// The wall's hoop stress on an axis from a least-squares fit of σ_θθ(r) = c₀ + c₁ a²/r² + c₂ a⁴/r⁴
/// (the closed form's own radial basis, so the fit adds no model error) to the triangles within
/// ±6° of the axis and r < 4a, evaluated at r = a.
double fitted_wall_hoop(const std::vector<PolarSample>& samples, double axis) {
  double normal[3][3] = {}, right[3] = {};
  for (const PolarSample& s : samples) {
    if (off_axis(s.theta, axis) > 6.0 * std::numbers::pi / 180.0 || s.r > 4.0 * radius) continue;
    const double q = radius * radius / (s.r * s.r);
    const double basis[3] = {1.0, q, q * q};
    for (int i = 0; i < 3; ++i) {
      right[i] += basis[i] * s.hoop;
      for (int j = 0; j < 3; ++j) normal[i][j] += basis[i] * basis[j];
    }
  }
  // Cramer's rule on the 3×3 normal equations; the value at r = a is c₀ + c₁ + c₂.
  auto determinant = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double whole = determinant(normal);
  double value = 0.0;
  for (int k = 0; k < 3; ++k) {
    double replaced[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) replaced[i][j] = j == k ? right[i] : normal[i][j];
    value += determinant(replaced) / whole;
  }
  return value;
}

class Kirsch : public ::testing::TestWithParam<const char*> {};

TEST_P(Kirsch, InSituStressAroundAHoleMatchesTheClosedForm) {
  Case c(std::string(sandstone_toml) + R"(
[domain]
width = "2 m"
height = "2 m"
[[hole]]
name = "hole"
diameter = "100 mm"
[mesh]
size_at_holes = "2 mm"
size_max = "40 mm"
[in_situ]
horizontal = "10 MPa"
vertical = "30 MPa"
method = ")" +
         GetParam() + "\"\n" + non_reflecting_sides_toml +
         R"(
[run]
end_time = "1 ms"
)");
  const app::InSituPlan plan = app::plan_in_situ(c.scenario, c.solver);
  const insitu::RelaxationResult result = app::apply_in_situ(plan, c.solver).relaxation;
  ASSERT_TRUE(result.converged) << "max speed " << result.max_speed << " m/s after " << result.steps << " steps";
  std::printf("relaxation: %lld steps, %.3f ms, max speed %.3g m/s (v_cr %.3g m/s), %zu triangles\n",
              static_cast<long long>(result.steps), result.time * 1e3, result.max_speed, plan.settings.critical_speed,
              c.solver.triangles().size());

  const std::vector<PolarSample> samples = polar_samples(c.solver);
  // Wall: 3 S_y − S_x = 80 MPa on the x axis, 3 S_x − S_y = 0 on the y axis.
  const double wall_x = fitted_wall_hoop(samples, 0.0), wall_y = fitted_wall_hoop(samples, 0.5 * std::numbers::pi);
  const double peak = 3.0 * stress_y - stress_x;
  std::printf("wall hoop stress: x axis %.3f MPa (Kirsch %.3f), y axis %.3f MPa (Kirsch %.3f)\n", wall_x * 1e-6, peak * 1e-6,
              wall_y * 1e-6, (3.0 * stress_x - stress_y) * 1e-6);
  EXPECT_NEAR(wall_x, peak, 0.03 * peak);
  // The y-axis value is zero: 3 % of the smaller far-field stress S_x.
  EXPECT_NEAR(wall_y, 3.0 * stress_x - stress_y, 0.03 * stress_x);

  // Decay along both axes: triangles within ±10° of the axis and ±10 % of r, averaged, against the
  // closed form averaged over the same centroids; tolerance 1.5 % of the larger far-field stress S_y
  // (0.45 MPa; the largest error seen is 0.24 MPa, on σ_θθ at r = 1.5 a, where the CST gradient error
  // and the square's finite size, 40 a, add up).
  for (const double axis : {0.0, 0.5 * std::numbers::pi}) {
    for (const double ratio : {1.25, 1.5, 2.0, 3.0, 4.0, 6.0}) {
      double radial = 0.0, hoop = 0.0, exact_radial = 0.0, exact_hoop = 0.0;
      int count = 0;
      for (const PolarSample& s : samples) {
        if (off_axis(s.theta, axis) > 10.0 * std::numbers::pi / 180.0 || std::abs(s.r - ratio * radius) > 0.1 * ratio * radius)
          continue;
        radial += s.radial, hoop += s.hoop;
        exact_radial += kirsch_radial(s.r, s.theta), exact_hoop += kirsch_hoop(s.r, s.theta);
        ++count;
      }
      ASSERT_GT(count, 8) << "r = " << ratio << " a";
      radial /= count, hoop /= count, exact_radial /= count, exact_hoop /= count;
      std::printf(
          "axis %3.0f deg, r = %4.2f a (%3d triangles): sigma_rr %7.3f (Kirsch %7.3f), sigma_tt %7.3f (Kirsch %7.3f) MPa\n",
          axis * 180.0 / std::numbers::pi, ratio, count, radial * 1e-6, exact_radial * 1e-6, hoop * 1e-6, exact_hoop * 1e-6);
      EXPECT_NEAR(radial, exact_radial, 0.015 * stress_y) << "σ_rr, axis " << axis << ", r = " << ratio << " a";
      EXPECT_NEAR(hoop, exact_hoop, 0.015 * stress_y) << "σ_θθ, axis " << axis << ", r = " << ratio << " a";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, Kirsch, ::testing::Values("static", "relaxation"));

}  // namespace
}  // namespace brisance::verification
