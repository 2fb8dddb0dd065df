// SPDX-License-Identifier: GPL-3.0-or-later
// Seed 000's Rankine softening in the solver (issue 15's two verification cases): a strip pulled
// apart by its end columns, moved as rigid platens, with one column of elements 2 % weaker so
// that the crack forms there.
//  * The force–elongation curve is the closed form of a bar whose band of width h softens
//    linearly: peak f_e W, then δ(σ) = σ/k + h (f_e − σ)/H with k the bar's elastic stiffness per
//    unit stress (measured before the peak: it holds the joints' compliance) and H = f_e² h/(2 G_f).
//  * The energy the crack dissipates is G_f × W on three element sizes (4, 8 and 16 elements
//    across): the regularisation makes fracture independent of the mesh. The band is one column of
//    right triangles, each of extent h along the crack normal, so the projected length
//    (Oliver 1989) gives exactly G_f W; seed 000's √A = h/√2 gives √2 G_f W, which is why
//    `projected` is the default (checked below).
// Tolerances: ±1 % on the peak and ±5 % on the energy (the bound; the discrete curve
// lands well inside it); 3 % on the post-peak elongation (the bar's dynamic response at a strain
// rate of 0.025/s, whose stress rises by 0.25 % of f_t in one transit of the bar, is what is left).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdem/solver.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::verification {
namespace {

constexpr double width = 0.1, length = 0.2;  // W and L [m]
constexpr double strength = 1e6, fracture_energy = 100.0, weak = 0.98;
constexpr double speed = 0.005;  // relative speed of the platens [m/s]

struct StripResult {
  double peak_stress = 0.0;             ///< largest F/W [Pa]
  double elastic_compliance = 0.0;      ///< δ/σ before the peak [m/Pa]
  double half_elongation = 0.0;         ///< δ where σ has fallen to f_e/2 after the peak [m]
  double softening_work = 0.0;          ///< [J/m]
  double final_stress = 0.0;            ///< F/W at the end [Pa]
  std::size_t separated = 0, band = 0;  ///< separated triangles, triangles in the weak column
  double balance = 0.0, external = 0.0;
  double cell = 0.0;  ///< h [m]
};

/// The strip on `strip_mesh` (L × W centred on the origin) of element size h: the platens are the
/// triangles within h of the ends, the weak band those whose centroid lies in (band_low, band_high).
StripResult pull_strip(mesh::TriangleMesh strip_mesh, double h, double band_low, double band_high,
                       fracture::CharacteristicLength characteristic) {
  fdem::ModelSetup setup;
  setup.mesh = std::move(strip_mesh);
  setup.rock = {2500.0, 10e9, 0.2, material::PlaneAssumption::strain};
  fracture::FractureParameters fracture;
  fracture.model = fracture::FractureModel::rankine;
  fracture.rankine = {strength, fracture_energy, characteristic, {}};
  fracture.strength = {strength, strength, 0.0};
  fracture.constants = {100e9, 100e9, fracture_energy, fracture_energy, fracture::SofteningCurve::linear, 0.5};
  fdem::KinematicBody left{"left_platen", {}, -0.5 * speed, 0.0}, right{"right_platen", {}, 0.5 * speed, 0.0};
  const auto& m = setup.mesh;
  std::size_t band = 0;
  fracture.rankine.element_strength_factor.assign(m.triangle_count(), 1.0);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto& n = m.triangles[t];
    const double cx = (m.x[n[0]] + m.x[n[1]] + m.x[n[2]]) / 3.0;
    if (cx < -0.5 * length + h) left.triangles.push_back(static_cast<std::int32_t>(t));
    if (cx > 0.5 * length - h) right.triangles.push_back(static_cast<std::int32_t>(t));
    if (cx > band_low && cx < band_high) fracture.rankine.element_strength_factor[t] = weak, ++band;
  }
  setup.fracture = fracture;
  setup.contact = contact::ContactParameters{10e9, 0.5, 0.0};
  setup.kinematic_bodies = {left, right};
  fdem::Solver solver(setup);
  // The strip starts in its stretching motion (v linear in x between the platens), as the lab
  // tests do: started from rest, the platens would send a wave of ρ c v/2 = 5 % of f_t along it.
  fdem::NodeArrays& nodes = solver.nodes();
  const double inner = 0.5 * length - h;
  for (std::size_t i = 0; i < nodes.size(); ++i) nodes.vx[i] = 0.5 * speed * std::clamp(nodes.x0[i] / inner, -1.0, 1.0);

  StripResult result;
  result.band = band;
  result.cell = h;
  const double full_opening = 2.0 * fracture_energy / (weak * strength);  // κ_u h
  const double end_time = 1.5 * full_opening / speed;
  bool past_peak = false;
  double previous_stress = 0.0, previous_elongation = 0.0;
  // The platens' reaction chatters from step to step (the glue joints' highest modes); its mean
  // over blocks of 100 steps (about half the bar's transit time) is the bar's force.
  constexpr int block = 100;
  while (solver.time() < end_time) {
    double sum = 0.0;
    for (int k = 0; k < block; ++k) {
      solver.step();
      sum += -solver.body_forces()[1][0] / width;
    }
    const double elongation = speed * (solver.time() - 0.5 * block * solver.time_step());
    const double stress = sum / block;
    if (stress > result.peak_stress) {
      result.peak_stress = stress;
      // Secant compliance below half the peak, on the way up (linear there).
      if (stress < 0.5 * weak * strength) result.elastic_compliance = elongation / stress;
    }
    if (!past_peak && stress < 0.9 * result.peak_stress && result.peak_stress > 0.9 * weak * strength) past_peak = true;
    if (past_peak && result.half_elongation == 0.0 && stress <= 0.5 * weak * strength && previous_stress > 0.5 * weak * strength)
      result.half_elongation = previous_elongation + (elongation - previous_elongation) *
                                                         (previous_stress - 0.5 * weak * strength) / (previous_stress - stress);
    previous_stress = stress, previous_elongation = elongation;
  }
  result.final_stress = previous_stress;
  result.softening_work = solver.rankine_work();
  for (const std::uint8_t s : solver.rankine()->separated) result.separated += s;
  solver.request_energy();
  solver.step();
  result.balance = solver.energies().balance_error();
  result.external = solver.energies().external_work;
  return result;
}

/// The structured strip of `across` right-triangle cells across, its weak band one column.
StripResult pull_structured_strip(int across, fracture::CharacteristicLength characteristic) {
  const double h = width / across;
  const int along = static_cast<int>(std::lround(length / h));
  return pull_strip(mesh::structured_rectangle(length, width, along, across, mesh::Diagonal::right), h, 0.0, h, characteristic);
}

class RankineStrip : public ::testing::TestWithParam<int> {};

TEST_P(RankineStrip, CrackDissipatesFractureEnergyTimesWidthAndFollowsTheSofteningCurve) {
  const StripResult r = pull_structured_strip(GetParam(), fracture::CharacteristicLength::projected);
  const double f = weak * strength;
  EXPECT_NEAR(r.peak_stress, f, 0.01 * f);
  EXPECT_NEAR(r.softening_work, fracture_energy * width, 0.05 * fracture_energy * width);
  // δ at σ = f/2 on the softening branch, with H = f² h/(2 G_f) (projected length h).
  const double softening_modulus = f * f * r.cell / (2.0 * fracture_energy);
  const double expected = 0.5 * f * r.elastic_compliance + r.cell * 0.5 * f / softening_modulus;
  EXPECT_NEAR(r.half_elongation, expected, 0.03 * expected);
  // The strip ends in two pieces and carries nothing. The last band elements need not open fully:
  // once the released edges cut the strip, the rest unload (their partial work is in the total).
  EXPECT_LT(std::abs(r.final_stress), 0.01 * f);
  EXPECT_GE(r.separated, r.band / 2);
  EXPECT_LT(std::abs(r.balance), 0.01 * r.external);
  std::printf(
      "[ rankine strip ] %d across (h = %.2f mm): peak %.4f MPa, work %.3f J/m (G_f W %.1f), "
      "delta at f/2 %.2f um (closed form %.2f), separated %zu/%zu, balance %.2e of %.3f J/m\n",
      GetParam(), 1e3 * r.cell, 1e-6 * r.peak_stress, r.softening_work, fracture_energy * width, 1e6 * r.half_elongation,
      1e6 * expected, r.separated, r.band, r.balance, r.external);
}

INSTANTIATE_TEST_SUITE_P(ElementSizes, RankineStrip, ::testing::Values(4, 8, 16));

TEST(RankineStripSqrtArea, SeedsLengthDissipatesRootTwoTimesMoreOnRightTriangles) {
  // √A of a right triangle with legs h is h/√2, while the band is h wide: the seed's choice books
  // √2 G_f per crack length on this mesh (and 1.32 on equilateral triangles) — the reason for the
  // projected default.
  const StripResult r = pull_structured_strip(8, fracture::CharacteristicLength::sqrt_area);
  EXPECT_NEAR(r.softening_work, std::sqrt(2.0) * fracture_energy * width, 0.05 * fracture_energy * width);
}

}  // namespace
}  // namespace brisance::verification
