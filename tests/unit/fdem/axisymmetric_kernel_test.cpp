// SPDX-License-Identifier: GPL-3.0-or-later
/// The axisymmetric triangle (fdem/axisymmetric_kernel.hpp): patch tests on a ring of rock, where
/// uniform strains must give zero force at every interior node and the boundary forces of the
/// uniform stress, and the hoop stress of the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdem/axisymmetric_kernel.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::fdem {
namespace {

constexpr double lambda = 20e9, mu = 15e9;  // [Pa]

/// A ring r ∈ [1, 2] m, z ∈ [0, 1] m of right triangles, its nodes moved by u_r = a r, u_z = b z;
/// the assembled internal forces per radian.
struct Patch {
  mesh::TriangleMesh mesh;
  std::vector<double> fx, fy;
  double energy = 0.0;

  Patch(double radial_strain, double axial_strain)
      : mesh(mesh::structured_rectangle(1.0, 1.0, 8, 8, mesh::Diagonal::alternating)) {
    for (double& x : mesh.x) x += 1.5;
    for (double& y : mesh.y) y += 0.5;
    fx.assign(mesh.node_count(), 0.0), fy.assign(mesh.node_count(), 0.0);
    for (const auto& n : mesh.triangles) {
      const TriangleReference r =
          make_triangle_reference(mesh.x[n[0]], mesh.y[n[0]], mesh.x[n[1]], mesh.y[n[1]], mesh.x[n[2]], mesh.y[n[2]]);
      const double radius = (mesh.x[n[0]] + mesh.x[n[1]] + mesh.x[n[2]]) / 3.0;
      const auto moved = [&](int k, bool along_x) {
        const std::size_t i = static_cast<std::size_t>(n[k]);
        return along_x ? mesh.x[i] * (1.0 + radial_strain) : mesh.y[i] * (1.0 + axial_strain);
      };
      const CornerVectors position{moved(0, true),  moved(0, false), moved(1, true),
                                   moved(1, false), moved(2, true),  moved(2, false)};
      const TriangleForces f = axisymmetric_triangle_forces(position, {}, r, radius, lambda, mu, 0.0);
      const double forces_x[3] = {f.fx0, f.fx1, f.fx2}, forces_y[3] = {f.fy0, f.fy1, f.fy2};
      for (int k = 0; k < 3; ++k) fx[n[k]] += forces_x[k], fy[n[k]] += forces_y[k];
      energy += f.energy;
    }
  }
  bool interior(std::size_t i) const {
    return mesh.x[i] > 1.0 + 1e-9 && mesh.x[i] < 2.0 - 1e-9 && mesh.y[i] > 1e-9 && mesh.y[i] < 1.0 - 1e-9;
  }
};

TEST(AxisymmetricTriangle, UniformRadialExpansionIsInEquilibrium) {
  // u_r = a r: ε_rr = ε_θθ = a, so σ_rr = σ_θθ and the hoop term balances r's divergence exactly.
  const double a = 1e-4;
  const Patch patch(a, 0.0);
  double largest = 0.0, outer = 0.0, inner = 0.0;
  for (std::size_t i = 0; i < patch.mesh.node_count(); ++i) {
    if (patch.interior(i)) largest = std::max({largest, std::abs(patch.fx[i]), std::abs(patch.fy[i])});
    if (patch.mesh.x[i] > 2.0 - 1e-9) outer += patch.fx[i];
    if (patch.mesh.x[i] < 1.0 + 1e-9) inner += patch.fx[i];
  }
  // Green strain of the stretch 1 + a, and S_rr over the three normal strains (small: ≈ 2(λ + μ) a).
  const double e = 0.5 * ((1.0 + a) * (1.0 + a) - 1.0);
  const double stress_rr = (1.0 + a) * (2.0 * lambda * e + 2.0 * mu * e);  // P_rr = F S
  // The ring's outer face (r = 2, height 1, per radian) holds the force r h P_rr (reference area).
  EXPECT_NEAR(outer, -2.0 * 1.0 * stress_rr, 1e-10 * 2.0 * stress_rr);
  EXPECT_NEAR(inner, 1.0 * 1.0 * stress_rr, 1e-10 * stress_rr);
  EXPECT_LT(largest, 1e-9 * stress_rr) << "interior nodes carry no force";
  // Energy W V with V = ∫ r dA = 1.5 m³ per radian.
  const double trace = 2.0 * e;
  EXPECT_NEAR(patch.energy, 1.5 * (0.5 * lambda * trace * trace + mu * 2.0 * e * e), 1e-9 * patch.energy);
}

TEST(AxisymmetricTriangle, UniformAxialStrainLoadsOnlyTheEnds) {
  const double b = 2e-4;
  const Patch patch(0.0, b);
  const double e = 0.5 * ((1.0 + b) * (1.0 + b) - 1.0);
  const double stress_zz = (1.0 + b) * (lambda + 2.0 * mu) * e;
  double largest = 0.0, top = 0.0;
  for (std::size_t i = 0; i < patch.mesh.node_count(); ++i) {
    if (patch.interior(i)) largest = std::max({largest, std::abs(patch.fx[i]), std::abs(patch.fy[i])});
    if (patch.mesh.y[i] > 1.0 - 1e-9) top += patch.fy[i];
  }
  // The top face, ∫ r dr = (2² − 1²)/2 = 1.5 m² per radian.
  EXPECT_NEAR(top, -1.5 * stress_zz, 1e-10 * stress_zz);
  EXPECT_LT(largest, 1e-9 * stress_zz);
}

TEST(AxisymmetricTriangle, HoopStressOfTheClosedForm) {
  // A triangle at r ≈ 1.5 m stretched radially by u_r = a r: σ_θθ = λ tr ε + 2μ a (small strain).
  const double a = 1e-5;
  const TriangleReference r = make_triangle_reference(1.0, 0.0, 2.0, 0.0, 1.5, 1.0);
  const double radius = 1.5;
  const CornerVectors moved{1.0 * (1 + a), 0.0, 2.0 * (1 + a), 0.0, 1.5 * (1 + a), 1.0};
  const double expected = lambda * 2.0 * a + 2.0 * mu * a;
  EXPECT_NEAR(axisymmetric_hoop_stress(moved, r, radius, lambda, mu), expected, 2e-4 * expected);
  const CauchyStress in_plane = axisymmetric_cauchy_stress(moved, r, radius, lambda, mu);
  EXPECT_NEAR(in_plane.xx, expected, 2e-4 * expected);
  EXPECT_NEAR(in_plane.yy, lambda * 2.0 * a, 2e-4 * expected);
}

}  // namespace
}  // namespace brisance::fdem
