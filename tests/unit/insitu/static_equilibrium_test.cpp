// SPDX-License-Identifier: GPL-3.0-or-later
// The in-situ state by a static solve (insitu/static_equilibrium.hpp): a uniform stress held by
// rollers is exact, a graded jointed mesh with a hole reaches the state dynamic relaxation
// reaches, the strain energy is half the work of the loads (Clapeyron's theorem), the solver then
// stays at rest, and a mesh with broken joints is left to the relaxation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "insitu/relaxation.hpp"
#include "insitu/static_equilibrium.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::insitu {
namespace {

const material::ElasticMaterial sandstone{2825.0, 18e9, 0.17, material::PlaneAssumption::strain};
const std::vector<std::string> sides{"left", "right", "top", "bottom"};

fracture::FractureParameters strong_joints() {
  fracture::FractureParameters fracture;
  fracture.strength = {6e6, 19e6, 0.84};
  fracture.constants = {540e9, 540e9, 200.0, 600.0, fracture::SofteningCurve::linear, 0.5};
  return fracture;
}

/// A 1 m square with a 100 mm hole, graded from 8 mm at the wall to 80 mm, jointed, all sides non-reflecting.
fdem::ModelSetup holed_square() {
  fdem::ModelSetup setup;
  setup.mesh = mesh::generate_mesh({mesh::DomainShape::Kind::rectangle, 1.0, 1.0, 0.0}, {{"hole", 0.0, 0.0, 0.1}}, {0.008, 0.08});
  setup.rock = sandstone;
  setup.fracture = strong_joints();
  for (const std::string& side : sides) setup.boundaries.emplace_back(side, core::BoundaryKind::non_reflecting);
  return setup;
}

TEST(StaticEquilibrium, UniformStressHeldByRollersIsExact) {
  // A continuum mesh: a jointed one carries a uniform stress only approximately, its penalty
  // jumps σ·n h/p around a vertex do not close (an error of order E/p = 3 % here).
  fdem::ModelSetup setup;
  setup.mesh = mesh::structured_rectangle(1.0, 0.8, 10, 8, mesh::Diagonal::crossed_union_jack);
  setup.rock = sandstone;
  setup.boundaries = {{"left", core::BoundaryKind::roller},
                      {"bottom", core::BoundaryKind::roller},
                      {"right", core::BoundaryKind::non_reflecting},
                      {"top", core::BoundaryKind::non_reflecting}};
  fdem::Solver solver(std::move(setup));
  const FarFieldStress stress{10e6, 30e6, 0.0, 0.0, 0.4};
  solver.set_static_forces(far_field_forces(solver, stress, {"right", "top"}));
  const StaticResult result = solve_static_equilibrium(solver);
  ASSERT_TRUE(result.applicable) << result.reason;
  ASSERT_TRUE(result.converged) << "residual " << result.residual_ratio;
  std::printf("%lld unknowns, %d iterations, residual %.3g, largest displacement %.4g mm\n",
              static_cast<long long>(result.unknowns), result.iterations, result.residual_ratio,
              result.largest_displacement * 1e3);
  // Modified Newton with the reference stiffness gains a factor of about the strain (1e-3) per iteration.
  EXPECT_LE(result.iterations, 4);
  for (std::size_t t = 0; t < solver.triangles().size(); ++t) {
    const fdem::CauchyStress s = solver.triangle_stress(static_cast<std::int32_t>(t));
    // The Cauchy stress on the deformed area differs from the load per reference length by the
    // strain (about 1e-3): that is the bound, not the solver's accuracy.
    ASSERT_NEAR(s.xx, -10e6, 2e-3 * 10e6) << "triangle " << t;
    ASSERT_NEAR(s.yy, -30e6, 2e-3 * 30e6) << "triangle " << t;
    ASSERT_NEAR(s.xy, 0.0, 1e-4 * 30e6) << "triangle " << t;
  }
  // The rollers hold their normal components exactly.
  const fdem::NodeArrays& nodes = solver.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.x0[i] < -0.5 + 1e-9) {
      ASSERT_EQ(nodes.x[i], nodes.x0[i]) << "node " << i;
    }
    if (nodes.y0[i] < -0.4 + 1e-9) {
      ASSERT_EQ(nodes.y[i], nodes.y0[i]) << "node " << i;
    }
  }
  // Plane strain: ε_xx = ((1 − ν²) σ_xx − ν (1 + ν) σ_yy)/E, over the 1 m width.
  const double nu = sandstone.poisson_ratio;
  const double strain_x = ((1 - nu * nu) * -10e6 - nu * (1 + nu) * -30e6) / sandstone.youngs_modulus;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.x0[i] > 0.5 - 1e-9) {
      ASSERT_NEAR(nodes.x[i] - nodes.x0[i], strain_x, 2e-3 * std::abs(strain_x)) << "node " << i;
    }
  }
}

TEST(StaticEquilibrium, JointedMeshWithAHoleIsTheLimitOfTheRelaxation) {
  const FarFieldStress stress{10e6, 30e6, 0.0, 0.0, 0.5};
  fdem::Solver solved(holed_square());
  solved.set_time_step(0.5 * solved.stable_time_step().critical);
  solved.set_static_forces(far_field_forces(solved, stress, sides));
  const StaticResult result = solve_static_equilibrium(solved);
  ASSERT_TRUE(result.applicable) << result.reason;
  ASSERT_TRUE(result.converged) << "residual " << result.residual_ratio;
  std::printf("%zu triangles, %zu joints: static solve %d iterations, residual %.3g, %.3g s\n", solved.triangles().size(),
              solved.joints().size(), result.iterations, result.residual_ratio,
              result.assembly_seconds + result.factor_seconds + result.iteration_seconds);

  // Dynamic relaxation stops once every speed stays below v_cr = ψ σ_min/(ρ c_p), which leaves a
  // dynamic residue of order ρ c_p v_cr = ψ σ_min: its state converges to the static one as ψ falls.
  const double transit = 1.0 / sandstone.p_wave_speed();
  auto difference_after_relaxation = [&](double velocity_ratio) {
    RelaxationSettings settings;
    settings.ramp_time = 4.0 * transit;
    settings.max_time = 600.0 * transit;
    settings.hold_time = transit;
    settings.critical_speed = critical_speed(stress, 0.0, velocity_ratio, sandstone);
    settings.damping_rate = damping_rate(1.0, 1.0, sandstone);
    settings.remove_rigid_motion = true;
    settings.scale_masses = true;
    fdem::Solver relaxed(holed_square());
    relaxed.set_time_step(0.5 * relaxed.stable_time_step().critical);
    relaxed.set_static_forces(far_field_forces(relaxed, stress, sides));
    const RelaxationResult relaxation = relax(relaxed, settings);
    EXPECT_TRUE(relaxation.converged);
    double difference = 0.0;
    for (std::size_t t = 0; t < solved.triangles().size(); ++t) {
      const fdem::CauchyStress a = solved.triangle_stress(static_cast<std::int32_t>(t));
      const fdem::CauchyStress b = relaxed.triangle_stress(static_cast<std::int32_t>(t));
      difference = std::max({difference, std::abs(a.xx - b.xx), std::abs(a.yy - b.yy), std::abs(a.xy - b.xy)});
    }
    std::printf(
        "psi = %g: relaxation %lld steps, largest stress difference to the static state %.4g MPa (psi sigma_min %.4g MPa)\n",
        velocity_ratio, static_cast<long long>(relaxation.steps), difference * 1e-6, velocity_ratio * stress.horizontal * 1e-6);
    return difference;
  };
  const double coarse = difference_after_relaxation(1e-3), fine = difference_after_relaxation(1e-4);
  // Of order ψ σ_min at the seed's ψ (the wall's stress concentration, 8 times σ_min, allows a
  // little more locally: 1.3 ψ σ_min was measured), and falling with ψ as a limit does (tenfold
  // for tenfold ψ was measured; at least fivefold asserted).
  EXPECT_LT(coarse, 2.0 * 1e-3 * stress.horizontal);
  EXPECT_LT(fine, coarse / 5.0);
  // Nothing moves the centre of mass (the dead tractions balance), as in the relaxation.
  const fdem::NodeArrays& nodes = solved.nodes();
  double mass = 0.0, shift_x = 0.0, shift_y = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    mass += nodes.mass[i], shift_x += nodes.mass[i] * (nodes.x[i] - nodes.x0[i]),
        shift_y += nodes.mass[i] * (nodes.y[i] - nodes.y0[i]);
  EXPECT_LT(std::hypot(shift_x, shift_y) / mass, 1e-6 * result.largest_displacement);
}

TEST(StaticEquilibrium, StrainEnergyIsHalfTheLoadsWorkAndTheStateStaysAtRest) {
  fdem::Solver solver(holed_square());
  solver.set_time_step(0.5 * solver.stable_time_step().critical);
  const FarFieldStress stress{10e6, 20e6, 3e6, 0.0, 0.5};
  solver.set_static_forces(far_field_forces(solver, stress, sides));
  const StaticResult result = solve_static_equilibrium(solver);
  ASSERT_TRUE(result.converged);
  solver.request_energy();
  solver.step();
  const fdem::Energies& e = solver.energies();
  const double stored = e.strain + e.joint_stored;
  std::printf("work %.6g J/m, stored %.6g J/m (ratio %.5f), balance error %.3g J/m\n", e.external_work, stored,
              stored / e.external_work, e.balance_error());
  // Clapeyron: a linear elastic body loaded by dead forces to equilibrium stores half their work;
  // the St Venant-Kirchhoff triangles and rotating joint frames differ from linear by the strain (1e-3).
  EXPECT_NEAR(stored, 0.5 * e.external_work, 2e-3 * e.external_work);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-9 * e.external_work);
  // With no damping but the dashpots, the state does not move: speeds stay far below v_cr.
  const double speed_limit = critical_speed(stress, 0.0, 0.001, sandstone);
  double largest = 0.0;
  for (int n = 0; n < 300; ++n) {
    solver.step();
    largest = std::max(largest, solver.max_speed());
  }
  std::printf("largest speed over 300 steps %.3g m/s (v_cr %.3g m/s)\n", largest, speed_limit);
  EXPECT_LT(largest, 0.01 * speed_limit);
  EXPECT_TRUE(solver.joints().breaks.empty());
}

TEST(StaticEquilibrium, BrokenJointsLeaveTheStateToTheRelaxation) {
  fdem::Solver solver(holed_square());
  solver.pre_break_joints({0, 1, 2});
  solver.set_static_forces(far_field_forces(solver, {10e6, 10e6, 0.0, 0.0, 0.5}, sides));
  const std::vector<double> before = solver.nodes().x;
  const StaticResult result = solve_static_equilibrium(solver);
  EXPECT_FALSE(result.applicable);
  EXPECT_NE(result.reason.find("broken joints"), std::string::npos) << result.reason;
  EXPECT_EQ(solver.nodes().x, before);
}

}  // namespace
}  // namespace brisance::insitu
