// SPDX-License-Identifier: GPL-3.0-or-later
// Seed 000 Fig. 1 (Minchinton and Lynch, section 2): the axisymmetric elements against an
// independent solution. A half space of rock (ρ 2500 kg/m³, c_p 2500 m/s, ν 0.25) with a 0.1 m
// borehole from its surface to 5 m depth; the pressure P(t) = P_pk (b t/n)ⁿ e^(n − b t), n = 6,
// b = 5000 1/s, travels down the wall (0.1, 0)–(0.1, 5) at 5500 m/s. The radial displacement at
// (4.96, 5.04) m from Brisance's axisymmetric triangles (rock.plane = "axisymmetric") is compared
// with a staggered-grid finite-difference solution in cylindrical coordinates written for this
// test (cylindrical_fd.hpp), until the waves reflected from the model's far sides (r = 10 m,
// z = 14 m) could reach the point (5.5 ms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fdem/solver.hpp"
#include "mesh/mesh_generator.hpp"
#include "verification/axisymmetric_borehole/cylindrical_fd.hpp"

namespace brisance::verification {
namespace {

constexpr double density = 2500.0, p_wave = 2500.0, poisson = 0.25;
constexpr double hole_radius = 0.1, hole_depth = 5.0, detonation = 5500.0;
constexpr double peak = 10e6, exponent = 6.0, decay = 5000.0;  // P_pk [Pa], n, b [1/s]
constexpr double probe_r = 4.96, probe_z = 5.04;
constexpr double end_time = 5.5e-3;
constexpr double model_radius = 10.0, model_height = 14.0;

double pulse(double t) {
  return t > 0.0 ? peak * std::pow(decay * t / exponent, exponent) * std::exp(exponent - decay * t) : 0.0;
}

struct Elastic {
  double mu, lambda;
};
Elastic moduli() {
  const double modulus = density * p_wave * p_wave;  // λ + 2μ
  const double mu = modulus * (1.0 - 2.0 * poisson) / (2.0 * (1.0 - poisson));
  return {mu, modulus - 2.0 * mu};
}

/// u_r(t) at the probe from the finite-difference solution, sampled every `interval`.
std::vector<double> finite_difference_record(double spacing, double interval) {
  const Elastic e = moduli();
  CylindricalFiniteDifference fd(spacing, model_radius, model_height, hole_radius, hole_depth, density, e.lambda, e.mu,
                                 [](double t, double z) { return pulse(t - z / detonation); });
  const double dt = std::min(0.5 * fd.stable_step() / 0.9, interval);
  std::vector<double> record{0.0};
  double next = interval;
  while (fd.time() < end_time - 1e-12) {
    const double step = std::min(dt, next - fd.time());
    fd.step(step);
    if (fd.time() >= next - 1e-15) {
      record.push_back(fd.radial_displacement(probe_r, probe_z));
      next += interval;
    }
  }
  return record;
}

/// u_r(t) at the probe from Brisance's axisymmetric triangles of `size`, sampled every `interval`
/// (linear between steps).
std::vector<double> finite_element_record(double size, double interval) {
  fdem::ModelSetup setup;
  mesh::DomainShape domain;
  domain.kind = mesh::DomainShape::Kind::polygon;
  domain.points = {{hole_radius, 0.0},  {model_radius, 0.0}, {model_radius, model_height},
                   {0.0, model_height}, {0.0, hole_depth},   {hole_radius, hole_depth}};
  domain.side_names = {"surface", "far_radius", "far_depth", "axis", "toe", "wall"};
  setup.mesh = mesh::generate_mesh(domain, {}, {size, size});
  const Elastic e = moduli();
  const double youngs = e.mu * (3.0 * e.lambda + 2.0 * e.mu) / (e.lambda + e.mu);
  setup.rock = {density, youngs, poisson, material::PlaneAssumption::axisymmetric};
  setup.boundaries = {{"far_radius", core::BoundaryKind::fixed}, {"far_depth", core::BoundaryKind::fixed}};
  fdem::PressureLoad load{"wall", explosive::PowerExponentialPulse{peak, exponent, decay}, 0.0, false};
  load.column = fdem::ChargeColumn{hole_radius, 0.0, 0.0, 1.0, hole_depth, detonation};
  setup.loads.push_back(load);
  fdem::Solver solver(std::move(setup));
  EXPECT_TRUE(solver.axisymmetric());

  // The triangle holding the probe, and its barycentric weights (in the reference configuration).
  const mesh::TriangleMesh& mesh = solver.setup().mesh;
  std::array<double, 3> weight{};
  std::array<std::int32_t, 3> corner{};
  for (const auto& n : mesh.triangles) {
    const double x0 = mesh.x[n[0]], y0 = mesh.y[n[0]];
    const double det = (mesh.x[n[1]] - x0) * (mesh.y[n[2]] - y0) - (mesh.x[n[2]] - x0) * (mesh.y[n[1]] - y0);
    const double l1 = ((probe_r - x0) * (mesh.y[n[2]] - y0) - (mesh.x[n[2]] - x0) * (probe_z - y0)) / det;
    const double l2 = ((mesh.x[n[1]] - x0) * (probe_z - y0) - (probe_r - x0) * (mesh.y[n[1]] - y0)) / det;
    if (l1 >= -1e-12 && l2 >= -1e-12 && l1 + l2 <= 1.0 + 1e-12) {
      weight = {1.0 - l1 - l2, l1, l2};
      corner = n;
      break;
    }
  }
  const auto displacement = [&] {
    double u = 0.0;
    for (int k = 0; k < 3; ++k) u += weight[k] * (solver.nodes().x[corner[k]] - solver.nodes().x0[corner[k]]);
    return u;
  };
  std::vector<double> record{0.0};
  double next = interval, previous_time = 0.0, previous = 0.0;
  while (solver.time() < end_time - 1e-12) {
    solver.step();
    const double now = displacement();
    while (next <= solver.time() + 1e-15 && next <= end_time + 1e-12) {
      const double share = (next - previous_time) / (solver.time() - previous_time);
      record.push_back(previous + share * (now - previous));
      next += interval;
    }
    previous_time = solver.time(), previous = now;
  }
  return record;
}

/// Largest |a − b| over the common samples, as a fraction of the largest |b|.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
    largest = std::max(largest, std::abs(b[i]));
  }
  return worst / largest;
}

TEST(AxisymmetricBorehole, RadialDisplacementMatchesTheFiniteDifferenceSolution) {
  const double interval = 20e-6;
  const std::vector<double> reference = finite_difference_record(0.025, interval);
  const std::vector<double> coarse_reference = finite_difference_record(0.05, interval);
  const std::vector<double> triangles = finite_element_record(0.05, interval);
  const std::vector<double> coarse_triangles = finite_element_record(0.1, interval);
  const auto peak_of = [](const std::vector<double>& record) {
    const auto it = std::max_element(record.begin(), record.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    return std::pair(*it, static_cast<double>(it - record.begin()));
  };
  const auto [fd_peak, fd_at] = peak_of(reference);
  const auto [fe_peak, fe_at] = peak_of(triangles);
  const double fd_own = relative_difference(coarse_reference, reference);
  const double fe_coarse = relative_difference(coarse_triangles, reference);
  const double fe_fine = relative_difference(triangles, reference);
  std::printf(
      "u_r at (4.96, 5.04) m: peak %.4g um at %.3f ms (finite differences, 25 mm), %.4g um at %.3f ms (triangles, "
      "50 mm)\nlargest difference over 5.5 ms, of the peak: finite differences 50 vs 25 mm %.2f %%; triangles "
      "100 mm %.2f %%, 50 mm %.2f %%\n",
      fd_peak * 1e6, fd_at * interval * 1e3, fe_peak * 1e6, fe_at * interval * 1e3, 100 * fd_own, 100 * fe_coarse, 100 * fe_fine);
  // Measured: finite differences 50 vs 25 mm 0.25 %, so the reference is good to about 0.1 %
  // (second order); triangles 2.0 % at 100 mm and 0.56 % at 50 mm (second order too). 1.5 % leaves
  // room for Gmsh's mesh to shift, and the triangles must converge.
  EXPECT_GT(std::abs(fd_peak), 1e-6) << "a displacement of micrometres (P_pk 10 MPa)";
  EXPECT_LT(fd_own, 0.005);
  EXPECT_LT(fe_fine, 0.015);
  EXPECT_LT(fe_fine, fe_coarse) << "the triangles converge towards the finite differences";
  EXPECT_NEAR(fe_at, fd_at, 2.0) << "the peak within two samples (40 us)";
}

}  // namespace
}  // namespace brisance::verification
