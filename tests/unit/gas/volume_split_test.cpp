// SPDX-License-Identifier: GPL-3.0-or-later
// Where each hole's gas is (gas/volume_split.hpp): the parts hole + crushed zone + cracks add up to
// the volume the gas model fills, cracks the front has not reached count nowhere, and holes whose
// gas has joined report the same shared parts.
#include "gas/volume_split.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gas/constant_front_gas.hpp"

namespace brisance::gas {
namespace {

constexpr double fill = 180.2e6, hole_area = M_PI * 0.05 * 0.05;

/// Hole 0's crack 0 → 4 → 5 → 6 and hole 1's 10 → 14 → 15, linked by joint 5 (6 → 15); unit joints.
CrackTopology two_holes() {
  CrackTopology topology;
  topology.vertex_count = 20;
  topology.joint_vertices = {{0, 4}, {4, 5}, {5, 6}, {10, 14}, {14, 15}, {6, 15}};
  topology.joint_length = std::vector<double>(6, 1.0);
  topology.hole_vertices = {{0, 1, 2, 3}, {10, 11, 12, 13}};
  return topology;
}

TEST(GasVolumeSplit, PartsAddUpToTheFilledVolume) {
  ConstantFrontGas gas(two_holes(), {{fill, 0.0, false}, {fill, 0.0, false}}, {}, {hole_area, hole_area});
  std::vector<double> hole_volume{1.1 * hole_area, 1.2 * hole_area};
  std::vector<double> joint_volume{0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
  std::vector<std::uint8_t> broken{1, 1, 1, 1, 1, 0};
  const std::vector<std::uint8_t> crushed{1, 0, 0, 1, 0, 0};  // the first joint out of each hole
  // At 5 ms the fronts (200 m/s) have passed the midpoints at 0.5 m, not those at 1.5 m.
  gas.update({hole_volume, joint_volume, broken}, 5e-3);
  auto parts = split_gas_volume(gas, hole_volume, joint_volume, crushed);
  EXPECT_DOUBLE_EQ(parts[0].hole, 1.1 * hole_area);
  EXPECT_DOUBLE_EQ(parts[0].crushed_zone, 0.01);
  EXPECT_DOUBLE_EQ(parts[0].cracks, 0.0) << "joints 1 and 2 are broken but not reached";
  EXPECT_DOUBLE_EQ(parts[1].crushed_zone, 0.04);
  for (int h = 0; h < 2; ++h)
    EXPECT_NEAR(parts[h].hole + parts[h].crushed_zone + parts[h].cracks, gas.hole_gas_volume()[h], 1e-15);

  // Later, with the link broken and reached, the two holes share one gas and one set of parts.
  broken[5] = 1;
  gas.update({hole_volume, joint_volume, broken}, 20e-3);
  parts = split_gas_volume(gas, hole_volume, joint_volume, crushed);
  EXPECT_NEAR(parts[0].hole, 2.3 * hole_area, 1e-15);
  EXPECT_NEAR(parts[0].crushed_zone, 0.05, 1e-15);
  EXPECT_NEAR(parts[0].cracks, 0.02 + 0.03 + 0.05 + 0.06, 1e-15);
  EXPECT_DOUBLE_EQ(parts[1].cracks, parts[0].cracks);
  for (int h = 0; h < 2; ++h)
    EXPECT_NEAR(parts[h].hole + parts[h].crushed_zone + parts[h].cracks, gas.hole_gas_volume()[h], 1e-15);
}

TEST(GasVolumeSplit, LinedAndUnstartedHolesHoldNoGas) {
  ConstantFrontGas gas(two_holes(), {{fill, 0.0, true}, {fill, 1.0, false}}, {}, {hole_area, hole_area});
  const std::vector<double> hole_volume{hole_area, hole_area}, joint_volume(6, 0.01);
  const std::vector<std::uint8_t> broken(6, 1), crushed(6, 0);
  gas.update({hole_volume, joint_volume, broken}, 0.5);
  for (const GasVolumeParts& part : split_gas_volume(gas, hole_volume, joint_volume, crushed))
    EXPECT_EQ(part.hole + part.crushed_zone + part.cracks, 0.0);
  EXPECT_THROW(split_gas_volume(gas, hole_volume, std::vector<double>(5, 0.0), crushed), std::invalid_argument);
}

}  // namespace
}  // namespace brisance::gas
