// SPDX-License-Identifier: GPL-3.0-or-later
// A bench section in elevation: [domain] shape = "polygon" with named sides, a slot hole with its
// stemming, charge column and initiation, what the model makes of them, and the refusals that
// name their key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fdem/solver.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {
namespace {

/// Seed 000 Fig. 6 in small: a 4 m bench with its face 2 m from a 0.1 m hole, 1 m of stemming.
std::string bench(const std::string& hole_keys, const std::string& extra = "") {
  return R"(
[domain]
shape = "polygon"
points = [[-4, -2], [5, -2], [5, 0], [2, 0], [2, 4], [-4, 4]]
sides = ["bottom", "right", "floor", "face", "top", "left"]
[[hole]]
name = "hole"
shape = "slot"
x = 0
width = "100 mm"
bottom = 0
top = 4
charge = "anfo"
)" + hole_keys +
         R"(
[mesh]
size_at_holes = "50 mm"
size_max = "200 mm"
[rock]
density = "2600 kg/m3"
youngs_modulus = "47 GPa"
poisson_ratio = 0.25
[boundary]
bottom = "non_reflecting"
right = "non_reflecting"
left = "non_reflecting"
[run]
end_time = "1 ms"
)" + extra;
}

/// `text` with its first `from` replaced by `to` (which must be there).
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.substr(0, at) + to + text.substr(at + from.size());
}

std::string error_of(const std::string& scenario) {
  try {
    parse_scenario(scenario, "bench.toml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(BenchSection, PolygonSidesAndStemmedSlot) {
  const Scenario scenario = parse_scenario(bench("stemming_length = \"1 m\""), "bench.toml");
  ASSERT_EQ(scenario.domain.kind, mesh::DomainShape::Kind::polygon);
  EXPECT_EQ(scenario.domain.points.size(), 6u);
  const HoleSpec& hole = scenario.holes.at(0);
  EXPECT_EQ(hole.geometry.shape, mesh::Hole::Shape::slot);
  EXPECT_FALSE(hole.geometry.open);
  EXPECT_DOUBLE_EQ(hole.geometry.top, 3.0) << "cut below the stemming";
  EXPECT_DOUBLE_EQ(hole.collar, 4.0);
  EXPECT_DOUBLE_EQ(hole.column_length, 3.0) << "the whole hole below the stemming";
  // Every named side is a boundary: the free ones too.
  int named = 0;
  for (const auto& [side, kind] : scenario.boundaries)
    named += side == "face" || side == "floor" || side == "top" || side == "bottom" || side == "left" || side == "right";
  EXPECT_EQ(named, 6);

  const fdem::ModelSetup setup = build_model(scenario, build_mesh(scenario));
  ASSERT_EQ(setup.loads.size(), 1u);
  ASSERT_TRUE(setup.loads[0].column.has_value());
  const fdem::ChargeColumn& column = *setup.loads[0].column;
  EXPECT_DOUBLE_EQ(column.origin_y, 0.0) << "initiated at the bottom";
  EXPECT_DOUBLE_EQ(column.direction_y, 1.0);
  EXPECT_DOUBLE_EQ(column.length, 3.0);
  EXPECT_GT(column.detonation_velocity, 3000.0) << "ANFO's";
  for (const char* side : {"face", "floor", "top", "bottom", "left", "right", "hole"})
    EXPECT_GE(setup.mesh.find_boundary(side), 0) << side;
}

TEST(BenchSection, OpenSlotShortColumnTopInitiation) {
  const Scenario scenario = parse_scenario(
      bench("stemmed = false\ncolumn_length = \"2 m\"\ninitiation = \"top\"\ndetonation_velocity = \"5000 m/s\""), "bench.toml");
  const HoleSpec& hole = scenario.holes.at(0);
  EXPECT_TRUE(hole.geometry.open);
  EXPECT_DOUBLE_EQ(hole.geometry.top, 4.0) << "cut to the collar";
  const fdem::ModelSetup setup = build_model(scenario, build_mesh(scenario));
  const fdem::ChargeColumn& column = *setup.loads.at(0).column;
  EXPECT_DOUBLE_EQ(column.origin_y, 2.0) << "the top of the 2 m column";
  EXPECT_DOUBLE_EQ(column.direction_y, -1.0);
  EXPECT_DOUBLE_EQ(column.detonation_velocity, 5000.0);
}

TEST(BenchSection, SimultaneousInitiationHasNoSpeed) {
  const Scenario scenario = parse_scenario(bench("initiation = \"simultaneous\"\nstemming_length = \"1 m\""), "bench.toml");
  EXPECT_EQ(build_model(scenario, build_mesh(scenario)).loads.at(0).column->detonation_velocity, 0.0);
}

TEST(BenchSection, PorousFlowVentsInFrontOfTheFreeSidesAndThroughTheOpenCollar) {
  const std::string gas = R"(
[fracture]
model = "rankine"
tensile_strength = "14.7 MPa"
fracture_energy_mode_i = "150 J/m2"
joint_normal_penalty = "470 GPa"
joint_shear_penalty = "470 GPa"
contact_penalty = "47 GPa"
sliding_friction_angle = 35
[gas]
model = "porous_flow"
eddy_viscosity = "1 mPa s"
cell_size = "250 mm"
)";
  const Scenario scenario = parse_scenario(bench("stemmed = false\ncolumn_length = \"2 m\"", gas), "bench.toml");
  const fdem::ModelSetup setup = build_model(scenario, build_mesh(scenario));
  const gas::PorousFlowParameters& flow = *setup.gas->porous_flow;
  const auto vent_at = [&flow](double x, double y) {
    const auto i = static_cast<std::int32_t>(std::floor((x - flow.grid.x0) / flow.grid.dx));
    const auto j = static_cast<std::int32_t>(std::floor((y - flow.grid.y0) / flow.grid.dy));
    return flow.vent.at(static_cast<std::size_t>(flow.grid.index(i, j))) != 0;
  };
  EXPECT_TRUE(vent_at(3.5, 2.0)) << "the air in front of the face";
  EXPECT_TRUE(vent_at(4.0, 0.1)) << "the air above the floor";
  EXPECT_TRUE(vent_at(-2.0, 4.1)) << "the air above the bench top";
  EXPECT_FALSE(vent_at(0.5, 1.0)) << "rock";
  EXPECT_FALSE(vent_at(-4.1, 1.0)) << "beyond the non-reflecting back";
  EXPECT_FALSE(vent_at(1.0, -2.1)) << "beyond the non-reflecting bottom";
  // The open slot is the whole column in section: its collar opens by the slot's width.
  ASSERT_EQ(flow.collar_opening.size(), 1u);
  EXPECT_DOUBLE_EQ(flow.collar_opening[0], 0.1);
  // The 2 m column's products fill the 4 m hole: half the density, p_gm (1/2)^γ.
  const explosive::ChapmanJouguetCharge charge = *resolve_charge(scenario, scenario.holes[0]);
  const fdem::GasHole& hole = setup.gas->holes.at(0);
  EXPECT_NEAR(hole.fill_density, 0.5 * charge.fill_density(), 1e-12 * charge.fill_density());
  EXPECT_NEAR(hole.charge.fill_pressure, charge.borehole_pressure() * std::pow(0.5, charge.gamma), 1e-6);
  // The chamber is the whole notch, closed by the chord across its collar: 0.1 m × 4 m.
  const fdem::Solver solver(setup);
  ASSERT_EQ(solver.gas_hole_volume().size(), 1u);
  EXPECT_NEAR(solver.gas_hole_volume()[0], 0.1 * 4.0, 1e-12);
}

TEST(BenchSection, RefusalsNameTheirKey) {
  EXPECT_NE(error_of(bench("diameter = \"100 mm\"")).find("hole[0].diameter"), std::string::npos);
  EXPECT_NE(error_of(bench("stemmed = false\nstemming_length = \"1 m\"")).find("stemming_length"), std::string::npos);
  EXPECT_NE(error_of(bench("column_length = \"5 m\"")).find("column_length"), std::string::npos);
  EXPECT_NE(error_of(bench("stemming_length = \"4 m\"")).find("stemming_length"), std::string::npos);
  const std::string fewer = replaced(bench("stemming_length = \"1 m\""), ", \"left\"]", "]");
  EXPECT_NE(error_of(fewer).find("domain.sides"), std::string::npos) << error_of(fewer);
  const std::string unknown = replaced(bench("stemming_length = \"1 m\""), "\"face\", \"top\"", "\"fase\", \"top\"");
  EXPECT_NE(error_of(unknown).find("did you mean"), std::string::npos) << error_of(unknown);
  // A [boundary] side the polygon does not have.
  EXPECT_NE(error_of(bench("stemming_length = \"1 m\"", "[boundary]\nback = \"fixed\"\n")).size(), 0u);
  // Bonded particles take circles only.
  EXPECT_NE(error_of(R"(
[solver]
method = "bonded_particles"
[domain]
width = 2
height = 2
[[hole]]
name = "h"
shape = "slot"
width = 0.1
bottom = -0.5
top = 0.5
[rock]
density = 2600
[run]
end_time = "1 ms"
)")
                .find("hole[0].shape"),
            std::string::npos);
  // A circle's keys on a circle only.
  EXPECT_NE(error_of(R"(
[domain]
width = 2
height = 2
[[hole]]
name = "h"
diameter = 0.1
width = 0.1
[rock]
density = 2600
youngs_modulus = 47e9
poisson_ratio = 0.25
[run]
end_time = "1 ms"
)")
                .find("hole[0].width"),
            std::string::npos);
}

TEST(BenchSection, PressureHistoryOnATravellingColumnNeedsASpeed) {
  const std::string pressure = R"(
[[pressure]]
name = "pulse"
shape = "power_exponential"
amplitude = "4.2 GPa"
exponent = 6
decay_rate = 5000
)";
  const std::string text = replaced(bench("stemming_length = \"1 m\"", pressure), "charge = \"anfo\"", "charge = \"pulse\"");
  const Scenario scenario = parse_scenario(text, "bench.toml");
  try {
    build_model(scenario, build_mesh(scenario));
    ADD_FAILURE() << "a [[pressure]] travelling without a speed was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("detonation_velocity"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace brisance::scenario
