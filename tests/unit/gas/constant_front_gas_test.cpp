// SPDX-License-Identifier: GPL-3.0-or-later
// The constant-front detonation-gas model (seed 001 eq. 7): with prescribed volumes the pressure
// follows p_gm (V₀/V)^γ exactly; the front reaches cracks at c_f along the crack path; groups that
// join share their gas and conserve its content; the products only expand (p <= p_gm); a liner keeps the gas out of the cracks.
#include "gas/constant_front_gas.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace brisance::gas {
namespace {

constexpr double fill = 180.2e6;  // seed 001's p_gm [Pa]
constexpr double hole_area = M_PI * 0.05 * 0.05;

/// Vertices 0–3 on hole 0's wall, 10–13 on hole 1's; a crack of unit-length joints runs from
/// vertex 0 along 0 → 4 → 5 → 6, another from hole 1 along 10 → 14 → 15, and joint 5 (6 → 15)
/// links the two networks.
CrackTopology two_holes() {
  CrackTopology topology;
  topology.vertex_count = 20;
  topology.joint_vertices = {{0, 4}, {4, 5}, {5, 6}, {10, 14}, {14, 15}, {6, 15}, {1, 2}};
  topology.joint_length = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.1};
  topology.hole_vertices = {{0, 1, 2, 3}, {10, 11, 12, 13}};
  return topology;
}

struct Rock {
  std::vector<double> hole_volume{hole_area, hole_area};
  std::vector<double> joint_volume = std::vector<double>(7, 0.0);
  std::vector<std::uint8_t> broken = std::vector<std::uint8_t>(7, 0);
  GasGeometry geometry() const { return {hole_volume, joint_volume, broken}; }
};

ConstantFrontGas make_gas(std::vector<HoleCharge> holes) {
  return ConstantFrontGas(two_holes(), std::move(holes), {}, {hole_area, hole_area});
}

TEST(ConstantFrontGas, PressureFollowsTheAdiabatForAPrescribedVolume) {
  ConstantFrontGas gas = make_gas({{fill, 0.0, false}, {fill, 1.0, false}});
  Rock rock;
  for (int n = 0; n <= 20; ++n) {
    rock.hole_volume[0] = hole_area * (1.0 + 0.1 * n);
    gas.update(rock.geometry(), 1e-3 * n);
    EXPECT_NEAR(gas.hole_pressure()[0], fill * std::pow(hole_area / rock.hole_volume[0], 3.0), 1e-12 * fill);
    EXPECT_EQ(gas.hole_pressure()[1], 0.0) << "hole 1 starts at 1 s";
  }
}

TEST(ConstantFrontGas, ProductsOnlyExpandSoThePressureStaysAtMostTheFillPressure) {
  // A hole whose area falls below V0 (wall fragments thrown in) keeps p_gm: eq. 7 describes the
  // products' expansion from the filled hole, and recompression would feed a runaway (the gas pushes
  // the fragments' wall faces further in). Above V0 the adiabat holds as before.
  ConstantFrontGas gas = make_gas({{fill, 0.0, false}, {0.5 * fill, 0.0, false}});
  Rock rock;
  rock.hole_volume = {0.5 * hole_area, 0.25 * hole_area};
  gas.update(rock.geometry(), 0.0);
  EXPECT_DOUBLE_EQ(gas.hole_pressure()[0], fill);
  EXPECT_DOUBLE_EQ(gas.hole_pressure()[1], 0.5 * fill) << "each hole's own cap while apart";
  rock.hole_volume = {2.0 * hole_area, hole_area};
  gas.update(rock.geometry(), 0.0);
  EXPECT_NEAR(gas.hole_pressure()[0], fill / 8.0, 1e-12 * fill);
  EXPECT_NEAR(gas.hole_pressure()[1], 0.5 * fill, 1e-12 * fill);
}

TEST(ConstantFrontGas, FrontAdvancesAlongTheCracksAtItsSpeed) {
  ConstantFrontGas gas = make_gas({{fill, 0.0, false}, {fill, 1.0, false}});
  Rock rock;
  rock.broken = {1, 1, 1, 0, 0, 0, 0};
  rock.joint_volume = {0.01, 0.02, 0.03, 0, 0, 0, 0};
  // Midpoints at 0.5, 1.5 and 2.5 m from the wall: reached at 2.5, 7.5 and 12.5 ms at 200 m/s.
  const double expected[3] = {2.5e-3, 7.5e-3, 12.5e-3};
  gas.update(rock.geometry(), 0.0);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(gas.joint_arrival()[j], expected[j], 1e-15);
  for (const double time : {1e-3, 5e-3, 10e-3, 20e-3}) {
    gas.update(rock.geometry(), time);
    double volume = hole_area;
    for (int j = 0; j < 3; ++j) {
      const bool reached = time >= expected[j];
      if (reached) volume += rock.joint_volume[j];
      EXPECT_EQ(gas.joint_pressure()[j] > 0.0, reached) << "joint " << j << " at " << time;
    }
    const double p = fill * std::pow(hole_area / volume, 3.0);
    EXPECT_NEAR(gas.hole_pressure()[0], p, 1e-12 * fill);
    for (int j = 0; j < 3; ++j)
      if (time >= expected[j]) {
        EXPECT_NEAR(gas.joint_pressure()[j], p, 1e-12 * fill);
      }
  }
  // A crack that breaks later joins the paths: joint 6 lies on the wall (1 → 2, 0.1 m), its
  // midpoint 0.05 m from the hole, so the gas (long past 0.25 ms) is in it at once.
  rock.broken[6] = 1;
  rock.joint_volume[6] = 0.005;
  gas.update(rock.geometry(), 20e-3);
  EXPECT_NEAR(gas.joint_arrival()[6], 0.05 / 200.0, 1e-15);
  EXPECT_GT(gas.joint_pressure()[6], 0.0);
}

TEST(ConstantFrontGas, JoiningNetworksShareAndConserveTheirGas) {
  ConstantFrontGas gas = make_gas({{fill, 0.0, false}, {0.5 * fill, 0.0, false}});
  Rock rock;
  rock.broken = {1, 1, 1, 1, 1, 0, 0};
  rock.joint_volume = {0.002, 0.002, 0.002, 0.004, 0.004, 0.003, 0.0};
  rock.hole_volume = {1.2 * hole_area, 1.1 * hole_area};
  gas.update(rock.geometry(), 1.0);  // every crack reached, two separate groups
  ASSERT_NE(gas.hole_group()[0], gas.hole_group()[1]);
  const double volume_0 = rock.hole_volume[0] + 0.006, volume_1 = rock.hole_volume[1] + 0.008;
  const double p0 = gas.hole_pressure()[0], p1 = gas.hole_pressure()[1];
  EXPECT_NEAR(p0, fill * std::pow(hole_area / volume_0, 3.0), 1e-12 * fill);
  EXPECT_NEAR(p1, 0.5 * fill * std::pow(hole_area / volume_1, 3.0), 1e-12 * fill);
  // Joint 5 links them: one group, one pressure, the same gas content Σ p^{1/γ} V.
  rock.broken[5] = 1;
  gas.update(rock.geometry(), 1.0);
  EXPECT_EQ(gas.hole_group()[0], gas.hole_group()[1]);
  const double merged = gas.hole_pressure()[0];
  EXPECT_DOUBLE_EQ(gas.hole_pressure()[1], merged);
  const double content_before = std::cbrt(p0) * volume_0 + std::cbrt(p1) * volume_1;
  const double content_after = std::cbrt(merged) * (volume_0 + volume_1 + 0.003);
  EXPECT_NEAR(content_after, content_before, 1e-12 * content_before);
  EXPECT_NEAR(gas.gas_content(), content_before, 1e-12 * content_before);
  for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(gas.joint_pressure()[j], merged);
}

TEST(ConstantFrontGas, GasFlowsThroughAHoleIntoItsOtherCracks) {
  // Hole 1 is not charged (a relief hole): hole 0's gas reaches it along 0 → 4 → 5 → 6 → 15 → 14
  // → 10 and fills it; the wall of hole 1 is pressurised, and one pressure holds throughout.
  ConstantFrontGas gas = make_gas({{fill, 0.0, false}, {0.0, 0.0, false}});
  Rock rock;
  rock.broken = {1, 1, 1, 1, 1, 1, 0};
  rock.joint_volume = {0.001, 0.001, 0.001, 0.001, 0.001, 0.001, 0.0};
  gas.update(rock.geometry(), 1.0);
  const double volume = 2.0 * hole_area + 0.006;
  EXPECT_NEAR(gas.hole_pressure()[1], fill * std::pow(hole_area / volume, 3.0), 1e-12 * fill);
  EXPECT_DOUBLE_EQ(gas.hole_pressure()[0], gas.hole_pressure()[1]);
  EXPECT_DOUBLE_EQ(gas.joint_pressure()[3], gas.hole_pressure()[0]);
  // Joint 3 (10 → 14): its nearer end 14 is 5 m along the cracks from hole 0, its midpoint 5.5 m.
  EXPECT_NEAR(gas.joint_arrival()[3], 5.5 / 200.0, 1e-15);
  // Before the front arrives there (27.5 ms), hole 1 holds no gas.
  gas.update(rock.geometry(), 20e-3);
  EXPECT_EQ(gas.hole_pressure()[1], 0.0);
}

TEST(ConstantFrontGas, LinerKeepsTheGasOutOfTheCracks) {
  ConstantFrontGas gas = make_gas({{fill, 0.0, true}, {fill, 0.0, true}});
  Rock rock;
  rock.broken = {1, 1, 1, 1, 1, 1, 1};
  rock.joint_volume = std::vector<double>(7, 0.001);
  gas.update(rock.geometry(), 1.0);
  for (const double p : gas.hole_pressure()) EXPECT_EQ(p, 0.0);
  for (const double p : gas.joint_pressure()) EXPECT_EQ(p, 0.0);
  EXPECT_EQ(gas.gas_content(), 0.0);
}

TEST(ConstantFrontGas, RejectsInconsistentInput) {
  EXPECT_THROW(ConstantFrontGas(two_holes(), {{fill, 0.0, false}}, {}, {hole_area}), std::invalid_argument);
  EXPECT_THROW(ConstantFrontGas(two_holes(), {{fill, 0.0, false}, {fill, 0.0, false}}, {}, {hole_area, 0.0}),
               std::invalid_argument);
  ConstantFrontGas gas = make_gas({{fill, 0.0, false}, {fill, 0.0, false}});
  Rock rock;
  rock.broken.pop_back();
  EXPECT_THROW(gas.update(rock.geometry(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace brisance::gas

namespace brisance::gas {
namespace {

// The list of broken joints (what the solver passes so that the model need not scan every joint
// each step) gives exactly the pressures, arrivals and groups of the flags alone, as the cracks
// grow and the two networks join.
TEST(ConstantFrontGas, BrokenListGivesTheSameStateAsTheFlags) {
  ConstantFrontGas from_flags = make_gas({{fill, 0.0, false}, {fill, 0.5e-3, false}});
  ConstantFrontGas from_list = make_gas({{fill, 0.0, false}, {fill, 0.5e-3, false}});
  Rock rock;
  const std::vector<std::vector<std::int32_t>> broken_by_step = {{}, {0}, {0, 1, 3}, {0, 1, 3, 4}, {0, 1, 2, 3, 4, 5}};
  for (std::size_t step = 0; step < broken_by_step.size(); ++step) {
    std::fill(rock.broken.begin(), rock.broken.end(), 0);
    for (const std::int32_t j : broken_by_step[step]) rock.broken[j] = 1, rock.joint_volume[j] = 0.001 * (j + 1);
    const double time = 4e-3 * static_cast<double>(step);
    from_flags.update(rock.geometry(), time);
    GasGeometry listed = rock.geometry();
    listed.broken_list = broken_by_step[step];
    from_list.update(listed, time);
    for (std::size_t h = 0; h < 2; ++h) EXPECT_EQ(from_flags.hole_pressure()[h], from_list.hole_pressure()[h]) << step;
    for (std::size_t j = 0; j < rock.broken.size(); ++j) {
      EXPECT_EQ(from_flags.joint_pressure()[j], from_list.joint_pressure()[j]) << "step " << step << ", joint " << j;
      EXPECT_EQ(from_flags.joint_arrival()[j], from_list.joint_arrival()[j]) << "step " << step << ", joint " << j;
    }
  }
  EXPECT_GT(from_list.hole_pressure()[0], 0.0);
  EXPECT_GT(from_list.joint_pressure()[5], 0.0) << "the linking joint holds the joined networks' gas at the end";
}

}  // namespace
}  // namespace brisance::gas
