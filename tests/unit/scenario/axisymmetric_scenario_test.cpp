// SPDX-License-Identifier: GPL-3.0-or-later
// rock.plane = "axisymmetric": a polygon at x >= 0 runs as an axisymmetric continuum; fracture is
// refused at the key, and rock at negative radius by the solver.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "fdem/solver.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {
namespace {

std::string cylinder(const std::string& domain, const std::string& extra = "") {
  return domain + R"(
[mesh]
size_max = "100 mm"
[rock]
density = 2500
youngs_modulus = "13 GPa"
poisson_ratio = 0.25
plane = "axisymmetric"
[[pressure]]
name = "push"
shape = "step"
value = "1 MPa"
[[load]]
boundary = "right"
pressure = "push"
[run]
end_time = "0.1 ms"
)" + extra;
}

const std::string polygon = R"(
[domain]
shape = "polygon"
points = [[0, 0], [1, 0], [1, 2], [0, 2]]
sides = ["bottom", "right", "top", "left"]
)";

TEST(AxisymmetricScenario, PolygonAtPositiveRadiusRuns) {
  const Scenario scenario = parse_scenario(cylinder(polygon), "cylinder.toml");
  EXPECT_EQ(scenario.rock.plane, material::PlaneAssumption::axisymmetric);
  fdem::Solver solver(build_model(scenario, build_mesh(scenario)));
  EXPECT_TRUE(solver.axisymmetric());
  // The pressure on the mantle r = 1 m pushes inwards; the axis nodes stay on the axis.
  for (int i = 0; i < 20; ++i) solver.step();
  const auto& nodes = solver.nodes();
  double inward = 0.0;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes.x0[n] == 0.0) {
      EXPECT_NEAR(nodes.x[n], 0.0, 1e-20);  // held radially (to round-off)
    }
    if (nodes.x0[n] == 1.0) inward = std::min(inward, nodes.vx[n]);
  }
  EXPECT_LT(inward, 0.0);
}

TEST(AxisymmetricScenario, RefusesFractureAndNegativeRadius) {
  const std::string fracture = R"(
[fracture]
tensile_strength = "5 MPa"
fracture_energy_mode_i = "50 J/m2"
)";
  try {
    parse_scenario(cylinder(polygon, fracture), "cylinder.toml");
    ADD_FAILURE() << "fracture accepted with axisymmetry";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("rock.plane"), std::string::npos) << error.what();
  }
  const Scenario centred = parse_scenario(cylinder("[domain]\nwidth = 2\nheight = 2\n"), "cylinder.toml");
  try {
    fdem::Solver solver(build_model(centred, build_mesh(centred)));
    ADD_FAILURE() << "rock at negative radius accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("negative radius"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace brisance::scenario
