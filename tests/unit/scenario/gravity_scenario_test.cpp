// SPDX-License-Identifier: GPL-3.0-or-later
// [gravity]: g in any unit reaches the model; refused with [in_situ] at the key.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {
namespace {

const std::string block = R"(
[domain]
width = 2
height = 1
[mesh]
size_max = "250 mm"
[rock]
density = 2600
youngs_modulus = "50 GPa"
poisson_ratio = 0.25
[run]
end_time = "1 ms"
)";

TEST(GravityScenario, AccelerationReachesTheModel) {
  EXPECT_EQ(parse_scenario(block, "block.toml").gravity, 0.0);
  const Scenario scenario = parse_scenario(block + "[gravity]\ng = \"9.80665 m/s2\"\n", "block.toml");
  EXPECT_DOUBLE_EQ(scenario.gravity, 9.80665);
  EXPECT_DOUBLE_EQ(build_model(scenario, build_mesh(scenario)).gravity, 9.80665);
  EXPECT_DOUBLE_EQ(parse_scenario(block + "[gravity]\n", "block.toml").gravity, 9.81) << "the default";
}

TEST(GravityScenario, NotWithInSitu) {
  try {
    parse_scenario(block +
                       "[gravity]\ng = 9.81\n[in_situ]\nhorizontal = \"10 MPa\"\nvertical = \"10 MPa\"\n[boundary]\nleft = "
                       "\"non_reflecting\"\n",
                   "block.toml");
    ADD_FAILURE() << "gravity with in-situ accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("gravity.g"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace brisance::scenario
