// SPDX-License-Identifier: GPL-3.0-or-later
// Chapman–Jouguet borehole pressures and wall pulses against seed 001 and the validation catalogue (E1, E3).
#include "explosive/chapman_jouguet.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace brisance::explosive {
namespace {

ChapmanJouguetCharge seed001_charge() {
  // Seed 001 section 2.2: ρ_e = 1000 kg/m³, D = 3500 m/s, d_e = 70 mm, d_b = 100 mm, γ = 3, n = 11.
  ChapmanJouguetCharge charge;
  charge.density = 1000.0;
  charge.detonation_velocity = 3500.0;
  charge.gamma = 3.0;
  charge.charge_diameter = 0.07;
  charge.borehole_diameter = 0.1;
  charge.peak_factor = 11.0;
  return charge;
}

TEST(ChapmanJouguet, Seed001PublishedPressures) {
  const ChapmanJouguetCharge charge = seed001_charge();
  // Exact arithmetic: p_e = 1531.25 MPa, p_gm = p_e 0.7^6 = 180.150 MPa, p_m = 1981.65 MPa.
  EXPECT_NEAR(charge.detonation_pressure(), 1531.25e6, 1e-3);
  EXPECT_NEAR(charge.borehole_pressure(), 1531.25e6 * 0.117649, 1e-2);
  EXPECT_NEAR(charge.peak_pressure(), 11.0 * 1531.25e6 * 0.117649, 1e-1);
  // The seed prints them to 0.1 MPa: 180.2 and 1981.7 MPa.
  EXPECT_NEAR(charge.borehole_pressure() / 1e6, 180.2, 0.05);
  EXPECT_NEAR(charge.peak_pressure() / 1e6, 1981.7, 0.05);
}

TEST(ChapmanJouguet, FullyCoupledWhenNoChargeDiameter) {
  ChapmanJouguetCharge charge = seed001_charge();
  charge.charge_diameter = 0.0;
  EXPECT_DOUBLE_EQ(charge.borehole_pressure(), charge.detonation_pressure());
  // The products then fill the hole at the explosive's own density (the porous flow's release;
  // it was 0, so that a fully coupled hole released no gas).
  EXPECT_DOUBLE_EQ(charge.fill_density(), charge.density);
  charge.charge_diameter = 0.5 * charge.borehole_diameter;
  EXPECT_DOUBLE_EQ(charge.fill_density(), 0.25 * charge.density);
}

TEST(ChapmanJouguet, AngooranAnfoMatchesSeed004) {
  // Seed 004: P_max = 0.125 ρ_e D² = 985.0 MPa for ANFO at 820 kg/m³, 3100 m/s (γ = 3 in eq. 3).
  const auto anfo = find_library_explosive("ANFO_Angooran");
  ASSERT_TRUE(anfo.has_value());
  ChapmanJouguetCharge charge;
  charge.density = anfo->density;
  charge.detonation_velocity = anfo->detonation_velocity;
  EXPECT_NEAR(charge.detonation_pressure(), 0.125 * 820.0 * 3100.0 * 3100.0, 1e-3);
  EXPECT_FALSE(find_library_explosive("dynamite").has_value());
}

TEST(PressurePulse, Seed001PulsePeaksAtRiseTime) {
  const ExponentialPulse pulse{1981.7e6, 25e-6};
  EXPECT_NEAR(pulse(25e-6), 1981.7e6, 1e-3);
  // It is the maximum: slightly before and after are lower.
  EXPECT_LT(pulse(24e-6), pulse(25e-6));
  EXPECT_LT(pulse(26e-6), pulse(25e-6));
  // Catalogue E3: 10 % of the peak at 5.2844 t_r.
  EXPECT_NEAR(pulse(5.2844 * 25e-6) / 1981.7e6, 0.1, 1e-4);
  EXPECT_EQ(pulse(-1e-6), 0.0);
  // Impulse 2 p_m t_r / ln 2 (trapezoid sum over 40 t_r).
  double impulse = 0.0;
  const double dt = 1e-8;
  for (double t = 0.0; t < 40 * 25e-6; t += dt) impulse += 0.5 * (pulse(t) + pulse(t + dt)) * dt;
  EXPECT_NEAR(impulse, 2.0 * 1981.7e6 * 25e-6 / std::log(2.0), 1e-4 * impulse);
}

TEST(PressurePulse, PowerExponentialPeakAndHalfWidth) {
  // Seed 000: n = 6, b = 5000 1/s: peak at n/b = 1.2 ms, half maximum at 0.7117 and 1.8727 ms (E3).
  const PowerExponentialPulse pulse{1e6, 6.0, 5000.0};
  EXPECT_NEAR(pulse(1.2e-3), 1e6, 1e-6);
  EXPECT_NEAR(pulse(0.7117e-3) / 1e6, 0.5, 2e-4);
  EXPECT_NEAR(pulse(1.8727e-3) / 1e6, 0.5, 2e-4);
  EXPECT_EQ(pulse(0.0), 0.0);
}

TEST(PressurePulse, StepAndTable) {
  const StepPressure step{10e6, 1e-3};
  EXPECT_DOUBLE_EQ(step(0.5e-3), 5e6);
  EXPECT_DOUBLE_EQ(step(2e-3), 10e6);
  const TablePressure table{{0.0, 1e-3, 2e-3}, {0.0, 4e6, 1e6}};
  EXPECT_DOUBLE_EQ(table(0.5e-3), 2e6);
  EXPECT_DOUBLE_EQ(table(1.5e-3), 2.5e6);
  EXPECT_DOUBLE_EQ(table(5e-3), 1e6);
  EXPECT_DOUBLE_EQ(table(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(evaluate(PressureHistory{step}, 0.25e-3), 2.5e6);
}

}  // namespace
}  // namespace brisance::explosive

namespace brisance::explosive {
namespace {

// When the products start to flow (gas model): the seed 001 pulse p = 4 p_m (2^(−s) − 2^(−2s)),
// s = t/t_r, falls to p_gm = p_m/11 where u = 2^(−s) solves 4(u − u²) = 1/11 on the decaying side:
// u = (1 − √(10/11))/2, t = −t_r log₂ u = 5.4255 t_r.
TEST(PressurePulse, FallsToTheFillPressureAtTheClosedFormTime) {
  const ExponentialPulse pulse{1981.7e6, 25e-6};
  const double expected = -25e-6 * std::log2(0.5 * (1.0 - std::sqrt(10.0 / 11.0)));
  EXPECT_NEAR(time_to_fall_below(pulse, 1981.7e6 / 11.0), expected, 1e-9 * expected);
  EXPECT_TRUE(std::isinf(time_to_fall_below(StepPressure{1e6, 1e-4}, 0.5e6))) << "a step never falls";
}

}  // namespace
}  // namespace brisance::explosive

namespace brisance::explosive {
namespace {

// Seed 004's wall pulse (section 4): P_max = 0.125 rho_e D^2 = 985.025 MPa for the Angooran ANFO
// (820 kg/m^3, 3100 m/s; the seed rounds it to 1 GPa), rising linearly to the peak and falling
// linearly back to zero; the seed 001 peak factor plays no part, a decoupled charge scales by eq. 4.
TEST(ChapmanJouguet, Seed004PulsePeaksAtAnEighthOfRhoDSquared) {
  ChapmanJouguetCharge charge;
  charge.density = 820.0;
  charge.detonation_velocity = 3100.0;
  charge.borehole_diameter = 0.1;
  charge.pulse = WallPulse::seed004;
  charge.peak_factor = 11.0;  // ignored by seed004
  charge.rise_time = 40e-6;
  charge.fall_time = 60e-6;
  EXPECT_NEAR(charge.peak_pressure(), 985.025e6, 1.0);
  const PressureHistory pulse = charge.wall_pulse();
  EXPECT_EQ(evaluate(pulse, -1e-6), 0.0);
  EXPECT_NEAR(evaluate(pulse, 20e-6), 0.5 * 985.025e6, 1.0);
  EXPECT_NEAR(evaluate(pulse, 40e-6), 985.025e6, 1.0);
  EXPECT_NEAR(evaluate(pulse, 70e-6), 0.5 * 985.025e6, 1.0);
  EXPECT_EQ(evaluate(pulse, 100e-6), 0.0);
  EXPECT_EQ(evaluate(pulse, 1.0), 0.0);
  // Without a fall time it falls as fast as it rose.
  charge.fall_time = 0.0;
  EXPECT_NEAR(evaluate(charge.wall_pulse(), 60e-6), 0.5 * 985.025e6, 1.0);
  EXPECT_EQ(evaluate(charge.wall_pulse(), 80e-6), 0.0);
  // Decoupled: (d_e/d_b)^(2 gamma), as for seed 001's p_gm.
  charge.charge_diameter = 0.07;
  EXPECT_NEAR(charge.peak_pressure(), 985.025e6 * std::pow(0.7, 6.0), 1.0);
  // The seed001 pulse of the same charge keeps p_m = n p_gm.
  charge.pulse = WallPulse::seed001;
  EXPECT_NEAR(charge.peak_pressure(), 11.0 * charge.borehole_pressure(), 1e-3);
  EXPECT_NEAR(evaluate(charge.wall_pulse(), 40e-6), charge.peak_pressure(), 1e-3);
}

}  // namespace
}  // namespace brisance::explosive
