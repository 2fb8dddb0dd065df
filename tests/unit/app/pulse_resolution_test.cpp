// SPDX-License-Identifier: GPL-3.0-or-later
// The warning for a mesh that does not resolve seed 001's wall pulse: fewer than 20 elements of
// mesh.size_at_holes per rise length c_p t_r (tests/verification/dynamic_cavity measured why).
#include <gtest/gtest.h>

#include "app/run_summary.hpp"
#include "scenario/scenario.hpp"

namespace brisance::app {
namespace {

/// Seed 001's sandstone (c_p = 2617 m/s) and a hole loaded by an eq. 6 pulse of rise time t_r.
std::string scenario_text(const std::string& size_at_holes, const std::string& rise_time,
                          const std::string& shape = "exponential_pulse") {
  return R"(
[domain]
width = "1 m"
height = "1 m"
[rock]
density = "2825 kg/m3"
youngs_modulus = "18 GPa"
poisson_ratio = 0.17
[[hole]]
name = "hole"
diameter = "100 mm"
charge = "pulse"
[[pressure]]
name = "pulse"
shape = ")" +
         shape + R"("
)" +
         (shape == "step" ? std::string("value = \"1 MPa\"\nramp_time = \"") + rise_time + "\"\n"
                          : std::string("peak = \"1 MPa\"\nrise_time = \"") + rise_time + "\"\n") +
         "[mesh]\nsize_max = \"50 mm\"\nsize_at_holes = \"" + size_at_holes + "\"\n[run]\nend_time = \"1 ms\"\n";
}

std::optional<std::string> warning_for(const std::string& text) {
  return pulse_resolution_warning(scenario::parse_scenario(text, "pulse.toml"));
}

TEST(PulseResolution, WarnsBelowTwentyElementsPerRise) {
  // c_p t_r = 2617 × 25e-6 = 65.4 mm: 20 per rise needs h ≤ 3.27 mm.
  const auto coarse = warning_for(scenario_text("5 mm", "25 us"));
  ASSERT_TRUE(coarse.has_value());
  EXPECT_NE(coarse->find("13.1 elements"), std::string::npos) << *coarse;
  EXPECT_FALSE(warning_for(scenario_text("3 mm", "25 us")).has_value());
  // A slower pulse is resolved by the same mesh: 250 µs rise, 654 mm over 5 mm elements.
  EXPECT_FALSE(warning_for(scenario_text("5 mm", "250 us")).has_value());
}

TEST(PulseResolution, OnlyTheKinkedEq6PulseIsJudged) {
  // A ramped step has no short-wavelength content the measurement covers: no warning.
  EXPECT_FALSE(warning_for(scenario_text("20 mm", "25 us", "step")).has_value());
}

TEST(PulseResolution, AppearsAmongTheScenarioWarnings) {
  const auto warnings = scenario_warnings(scenario::parse_scenario(scenario_text("10 mm", "25 us"), "pulse.toml"));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("rise length"), std::string::npos);
}

}  // namespace
}  // namespace brisance::app
