// SPDX-License-Identifier: GPL-3.0-or-later
// A P-wave through a bonded bar (a chain of disks) crossing one joint.
//
// Closed form (Pyrak-Nolte et al. 1990, displacement discontinuity): a joint of stiffness K_e
// between two media of impedance Z transmits a harmonic wave with T = 1 / sqrt(1 + (omega Z /
// (2 K_e))^2). In the time domain that is the first-order filter tau dv_T/dt = v_I - v_T with
// tau = Z / (2 K_e) (force continuity Z (I - R) = Z T and the joint law dF/dt = K_e (v_L - v_R)).
// For the chain Z = sqrt(K m) (K = kn_bar A the bond's axial spring, m the disk mass). The joint
// spring K_j replaces one bond, whose compliance is the rock's, so the joint's own (extra)
// compliance is 1/K_e = 1/K_j - 1/K; the test picks K_j = K / 61, K_e = K / 60, tau = 30 L/c.
//
// The disk at one end is driven with a compressive velocity pulse v_0 sin^2(pi t / T_p),
// T_p = 100 L/c (a long wave: the chain's dispersion is of order (L / (c T_p))^2). Compression
// keeps the joint closed, so it stays linear. The incident signal is recorded a quarter along the
// chain, the transmitted one three quarters along, both before any reflection reaches them.
//   - open joint (aperture larger than any closure): nothing is transmitted, exactly;
//   - closed joint with the default stiffness (K_j = K): the chain is uniform, T = 1;
//   - closed joint with K_j = K / 61: the transmitted peak is that of the filtered incident signal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/parallel_bond.hpp"
#include "dem_test_support.hpp"

namespace brisance::dem {
namespace {

constexpr double radius = 1e-3;
constexpr double gap = 1e-6;  // between neighbours: the contacts never close, the bonds alone act
constexpr double spacing = 2.0 * radius + gap;
constexpr int count = 800;
constexpr int incident_disk = 200, transmitted_disk = 600;

struct Records {
  std::vector<double> time, incident, transmitted;
  double bar_stiffness = 0.0, mass = 0.0, time_step = 0.0;
};

/// Runs the chain with a joint between disks count/2 - 1 and count/2.
Records run_chain(double aperture, double joint_stiffness_fraction) {
  DemParameters parameters = testing::table3_parameters();
  BondedParticleModel model(testing::chain(count, radius, spacing), parameters);
  const BondSection section = bond_section(parameters.bond, radius, radius);
  SmoothJointSet set;
  set.normal_x = 1.0;  // a vertical trace
  set.normal_y = 0.0;
  set.aperture = aperture;
  if (joint_stiffness_fraction > 0.0) {
    set.normal_stiffness = joint_stiffness_fraction * section.normal_stiffness;
    set.shear_stiffness = joint_stiffness_fraction * section.shear_stiffness;
  }
  const double joint_x = (count / 2 - 0.5) * spacing;
  model.set_joints({set}, {{{joint_x, -10.0 * radius, joint_x, 10.0 * radius}, 0}});
  EXPECT_EQ(model.install_bonds(2.0 * gap), static_cast<std::size_t>(count - 2));
  Records records;
  records.bar_stiffness = section.normal_stiffness * section.area;
  records.mass = model.particles().mass[0];
  const double wave_time = std::sqrt(records.mass / records.bar_stiffness);  // L / c, c = L sqrt(K / m)
  const double pulse = 100.0 * wave_time, speed = 1e-3;
  ParticleSet& particles = model.particles();
  particles.fixed[0] = fixed_all;
  model.start();
  EXPECT_EQ(model.smooth_joint_pairs(), 1u);
  records.time_step = model.time_step();
  // The incident disk sees the pulse over [200, 300] L/c and the joint's reflection from 600 L/c
  // on; the transmitted disk sees the pulse from 600 L/c on (with the joint's tail of a few tau),
  // and the free end's reflection from 998 L/c on.
  const double incident_end = (2.0 * (count / 2) - incident_disk) * wave_time, end = 900.0 * wave_time;
  while (model.time() < end) {
    const double t = model.time() + 0.5 * records.time_step;  // the half step the velocity drives
    particles.velocity_x[0] = t < pulse ? speed * std::pow(std::sin(std::numbers::pi * t / pulse), 2) : 0.0;
    model.step();
    records.time.push_back(model.time());
    records.incident.push_back(model.time() < incident_end ? particles.velocity_x[incident_disk] : 0.0);
    records.transmitted.push_back(particles.velocity_x[transmitted_disk]);
  }
  return records;
}

double peak(const std::vector<double>& signal) {
  double largest = 0.0;
  for (const double value : signal) largest = std::max(largest, std::abs(value));
  return largest;
}

TEST(JointWave, AnOpenJointTransmitsNothing) {
  const Records records = run_chain(1e-6, 0.0);  // the pulse closes the joint by < 1e-9 m
  EXPECT_GT(peak(records.incident), 0.9e-3);
  EXPECT_EQ(peak(records.transmitted), 0.0);
}

TEST(JointWave, AClosedJointWithTheDefaultStiffnessTransmitsAll) {
  const Records records = run_chain(0.0, 0.0);
  const double ratio = peak(records.transmitted) / peak(records.incident);
  EXPECT_NEAR(ratio, 1.0, 0.002) << "transmitted " << ratio;
}

TEST(JointWave, ACompliantJointFiltersAsThePyrakNolteClosedForm) {
  const double fraction = 1.0 / 61.0;  // K_j = K / 61, so K_e = K / 60
  const Records records = run_chain(0.0, fraction);
  const double extra = 1.0 / (1.0 / (fraction * records.bar_stiffness) - 1.0 / records.bar_stiffness);
  const double impedance = std::sqrt(records.bar_stiffness * records.mass);
  const double tau = impedance / (2.0 * extra);
  // tau dv/dt = v_I - v, integrated exactly for the incident samples held over each step.
  std::vector<double> filtered(records.incident.size(), 0.0);
  const double decay = std::exp(-records.time_step / tau);
  for (std::size_t k = 1; k < filtered.size(); ++k)
    filtered[k] = filtered[k - 1] * decay + (1.0 - decay) * records.incident[k - 1];
  const double predicted = peak(filtered) / peak(records.incident);
  const double measured = peak(records.transmitted) / peak(records.incident);
  EXPECT_LT(predicted, 0.8);  // the joint matters
  EXPECT_NEAR(measured, predicted, 0.005 * predicted) << "measured T = " << measured << ", closed form " << predicted;
}

}  // namespace
}  // namespace brisance::dem
