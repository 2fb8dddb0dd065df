// SPDX-License-Identifier: GPL-3.0-or-later
// Seed 000's Rankine softening at one material point, against closed forms: the uniaxial-strain
// and equibiaxial (corner) softening curves, the work to full softening G_f/l_c, invariance under
// a rotation of the frame, and the strength reduction of elements too large to soften.
#include <gtest/gtest.h>

#include <cmath>

#include "fracture/rankine.hpp"

namespace brisance::fracture {
namespace {

// A rock of E = 10 GPa, ν = 0.2: λ = 2.78 GPa, μ = 4.17 GPa, M = λ + 2μ = 11.1 GPa.
constexpr double youngs = 10e9, poisson = 0.2;
constexpr double lambda = youngs * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
constexpr double mu = youngs / (2.0 * (1.0 + poisson));
constexpr double constrained = lambda + 2.0 * mu;
constexpr double strength = 1e6, fracture_energy = 100.0, length = 0.01;

/// A material point driven by total strain increments (small strain: S = C (E − E_p)).
struct Point {
  double plastic00 = 0.0, plastic01 = 0.0, plastic11 = 0.0, kappa = 0.0, work = 0.0;
  SofteningBranch branch = softening_branch(strength, fracture_energy, length, constrained);
  /// Stress at total strain (e00, e01, e11), updating the history.
  std::array<double, 3> at(double e00, double e01, double e11) {
    const double a = e00 - plastic00, b = e01 - plastic01, c = e11 - plastic11;
    double s00 = lambda * (a + c) + 2.0 * mu * a, s01 = 2.0 * mu * b, s11 = lambda * (a + c) + 2.0 * mu * c;
    if (principal(s00, s01, s11).first > branch.yield(kappa)) {
      const RankineReturn r = rankine_return(s00, s01, s11, kappa, branch, lambda, mu);
      work += branch.work(kappa + r.kappa_increment) - branch.work(kappa);
      plastic00 += r.plastic00, plastic01 += r.plastic01, plastic11 += r.plastic11;
      kappa += r.kappa_increment;
      s00 = r.s00, s01 = r.s01, s11 = r.s11;
    }
    return {s00, s01, s11};
  }
};

TEST(Rankine, BranchGivesTheFractureEnergyPerCharacteristicLength) {
  const SofteningBranch b = softening_branch(strength, fracture_energy, length, constrained);
  EXPECT_DOUBLE_EQ(b.strength, strength);
  EXPECT_DOUBLE_EQ(b.softening_modulus, strength * strength * length / (2.0 * fracture_energy));
  EXPECT_DOUBLE_EQ(b.ultimate, 2.0 * fracture_energy / (strength * length));  // seed 000 eq. 2.1
  EXPECT_NEAR(b.work(10.0 * b.ultimate), fracture_energy / length, 1e-9 * fracture_energy / length);
  EXPECT_EQ(b.yield(b.ultimate), 0.0);
}

TEST(Rankine, PrincipalStressesAndDirection) {
  // σ = R diag(5, −2) Rᵀ with R the rotation by 30°.
  const double angle = M_PI / 6.0, c = std::cos(angle), s = std::sin(angle);
  const double s00 = 5.0 * c * c - 2.0 * s * s, s11 = 5.0 * s * s - 2.0 * c * c, s01 = 7.0 * c * s;
  const Principal p = principal(s00, s01, s11);
  EXPECT_NEAR(p.first, 5.0, 1e-12);
  EXPECT_NEAR(p.second, -2.0, 1e-12);
  EXPECT_NEAR(std::abs(p.cosine * c + p.sine * s), 1.0, 1e-12);
  // Both signs of the shear and the degenerate (isotropic) state.
  const Principal q = principal(s00, -s01, s11);
  EXPECT_NEAR(std::abs(q.cosine * c - q.sine * s), 1.0, 1e-12);
  EXPECT_EQ(principal(3.0, 0.0, 3.0).first, 3.0);
}

TEST(Rankine, UniaxialStrainFollowsTheClosedFormSofteningCurve) {
  // Strain ε along x, none across: elastic S_xx = M ε up to f_t; on the branch the plastic strain
  // κ (along x) solves M (ε − κ) = f_t − H κ, so S_xx = M (ε − κ) with κ = (M ε − f_t)/(M − H);
  // past κ_u, S_xx = 0 and κ = ε. S_yy = λ (ε − κ) throughout.
  Point point;
  const SofteningBranch& b = point.branch;
  const double peak = strength / constrained;
  const double end = b.ultimate + 2.0 * peak;
  double largest_error = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    const double strain = end * i / 2000.0;
    const auto s = point.at(strain, 0.0, 0.0);
    double kappa = 0.0;
    if (strain > peak) kappa = std::min((constrained * strain - strength) / (constrained - b.softening_modulus), strain);
    if (kappa > b.ultimate) kappa = strain;
    const double expected = constrained * (strain - kappa);
    largest_error = std::max({largest_error, std::abs(s[0] - expected), std::abs(s[2] - lambda * (strain - kappa))});
    EXPECT_NEAR(point.kappa, kappa, 1e-12 * end) << "at strain " << strain;
  }
  EXPECT_LT(largest_error, 1e-6 * strength);
  EXPECT_NEAR(point.work, fracture_energy / length, 1e-9 * fracture_energy / length);
}

TEST(Rankine, OneLargeIncrementPastTheUltimateStrainLandsOnTheOpenCrack) {
  // The branch change at κ_u is solved exactly: one step from rest to well beyond it leaves no
  // tension and books exactly the whole work of the branch.
  Point point;
  const double strain = 3.0 * point.branch.ultimate;
  const auto s = point.at(strain, 0.0, 0.0);
  EXPECT_NEAR(s[0], 0.0, 1e-9 * strength);
  EXPECT_NEAR(point.kappa, strain, 1e-15);
  EXPECT_NEAR(point.work, fracture_energy / length, 1e-9 * fracture_energy / length);
}

TEST(Rankine, EquibiaxialTensionReturnsToTheCorner) {
  // Equal strains ε in x and y: both principal stresses reach f_t together; the corner return
  // gives S = 2(λ + μ)(ε − κ/2) = f_t − H κ in both directions, κ = (2(λ+μ) ε − f_t)/((λ + μ) − H).
  Point point;
  const SofteningBranch& b = point.branch;
  const double bulk2 = 2.0 * (lambda + mu);
  const double peak = strength / bulk2;
  for (int i = 1; i <= 400; ++i) {
    const double strain = 0.4 * b.ultimate * i / 400.0;  // κ ≈ 2ε: to 0.8 κ_u
    const auto s = point.at(strain, 0.0, strain);
    const double kappa = strain > peak ? (bulk2 * strain - strength) / (0.5 * bulk2 - b.softening_modulus) : 0.0;
    ASSERT_LT(kappa, b.ultimate);
    EXPECT_NEAR(point.kappa, kappa, 1e-12 * b.ultimate) << "at strain " << strain;
    EXPECT_NEAR(s[0], b.yield(kappa) * (strain > peak) + bulk2 * strain * (strain <= peak), 1e-6 * strength);
    EXPECT_NEAR(s[0], s[2], 1e-6 * strength);
    EXPECT_NEAR(point.plastic00, point.plastic11, 1e-15);
  }
}

TEST(Rankine, ReturnIsTheSameInARotatedFrame) {
  // A biaxial path with shear, in the x–y frame and rotated by 37°: the same principal stresses,
  // κ and work (the model is isotropic).
  Point a, b;
  const double angle = 37.0 * M_PI / 180.0, c = std::cos(angle), s = std::sin(angle);
  for (int i = 1; i <= 300; ++i) {
    const double e00 = 1.5e-6 * i, e11 = -0.4e-6 * i, e01 = 0.3e-6 * i;
    const auto sa = a.at(e00, e01, e11);
    // E' = R E Rᵀ.
    const double r00 = c * c * e00 - 2.0 * c * s * e01 + s * s * e11;
    const double r11 = s * s * e00 + 2.0 * c * s * e01 + c * c * e11;
    const double r01 = c * s * (e00 - e11) + (c * c - s * s) * e01;
    const auto sb = b.at(r00, r01, r11);
    const Principal pa = principal(sa[0], sa[1], sa[2]), pb = principal(sb[0], sb[1], sb[2]);
    EXPECT_NEAR(pa.first, pb.first, 1e-6 * strength);
    EXPECT_NEAR(pa.second, pb.second, 1e-6 * strength);
    EXPECT_NEAR(a.kappa, b.kappa, 1e-12);
  }
  EXPECT_GT(a.kappa, 0.0);
  EXPECT_NEAR(a.work, b.work, 1e-9 * a.work);
}

TEST(Rankine, LargeElementsGetTheReducedStrengthThatAvoidsSnapBack) {
  // Beyond l_c = G_f M / f_t² the strength falls to √(G_f M / l_c), where H = M/2: the branch still
  // holds G_f / l_c per unit volume.
  const double limit = fracture_energy * constrained / (strength * strength);
  const SofteningBranch below = softening_branch(strength, fracture_energy, 0.5 * limit, constrained);
  EXPECT_DOUBLE_EQ(below.strength, strength);
  const SofteningBranch above = softening_branch(strength, fracture_energy, 4.0 * limit, constrained);
  EXPECT_NEAR(above.strength, 0.5 * strength, 1e-12 * strength);
  EXPECT_NEAR(above.softening_modulus, 0.5 * constrained, 1e-9 * constrained);
  EXPECT_NEAR(above.work(above.ultimate), fracture_energy / (4.0 * limit), 1e-9 * fracture_energy / limit);
}

TEST(Rankine, ElementStrengthsVaryReproduciblyAndTakeTheirFactors) {
  RankineParameters parameters{strength, fracture_energy, CharacteristicLength::projected, {}};
  const RankineSet a = make_rankine_set(1000, parameters, 0.2, 7), b = make_rankine_set(1000, parameters, 0.2, 7);
  EXPECT_EQ(a.strength, b.strength);
  double mean = 0.0;
  for (const double f : a.strength) mean += f / 1000.0;
  EXPECT_NEAR(mean, strength, 0.03 * strength);  // 3 standard errors of the mean
  parameters.element_strength_factor.assign(3, 1.0);
  parameters.element_strength_factor[1] = 0.5;
  const RankineSet c = make_rankine_set(3, parameters, 0.0, 1);
  EXPECT_EQ(c.strength[1], 0.5 * strength);
  EXPECT_EQ(c.branch[1].strength, 0.5 * strength);
  EXPECT_EQ(c.damage(1), 0.0);
  EXPECT_THROW(make_rankine_set(4, parameters, 0.0, 1), std::exception);
}

TEST(Rankine, ProjectedExtent) {
  const double x[3] = {0.0, 1.0, 0.0}, y[3] = {0.0, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(projected_extent(x, y, 1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(projected_extent(x, y, 0.0, 1.0), 2.0);
  EXPECT_NEAR(projected_extent(x, y, std::sqrt(0.5), std::sqrt(0.5)), std::sqrt(2.0), 1e-15);
}

}  // namespace
}  // namespace brisance::fracture
