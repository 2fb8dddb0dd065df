// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Scenario text shared by the verification cases and the app tests: seed 001's sandstone and joints
// (catalogue set SST), and a solver built from scenario text.
#include <functional>
#include <string>

#include "fdem/solver.hpp"
#include "scenario/scenario.hpp"

namespace brisance::verification {

/// Sandstone of seed 001 Table 1 as a [rock] table.
inline const char* sandstone_toml = R"(
[rock]
density = "2825 kg/m3"
youngs_modulus = "18 GPa"
poisson_ratio = 0.17
)";

/// Seed 001 Table 1's joints and contact as a [fracture] table.
inline const char* seed_001_fracture_toml = R"(
[fracture]
tensile_strength = "6 MPa"
cohesion = "19 MPa"
friction_angle = 40
fracture_energy_mode_i = "200 J/m2"
fracture_energy_mode_ii = "600 J/m2"
joint_normal_penalty = "540 GPa"
joint_shear_penalty = "540 GPa"
softening = "munjiza"
contact_penalty = "78.2 GPa"
sliding_friction_angle = 40
)";

/// Solver built from scenario text (`file` names it in messages), with its time step set from the scenario's safety factor.
struct Case {
  scenario::Scenario scenario;
  fdem::Solver solver;
  explicit Case(const std::string& toml, const std::string& file = "verification.toml")
      : scenario(scenario::parse_scenario(toml, file)), solver(scenario::build_model(scenario, scenario::build_mesh(scenario))) {
    solver.set_time_step(scenario.run.time_step_safety * solver.stable_time_step().critical);
  }
  /// Steps to the scenario's end time, calling `each` after every step.
  void run(const std::function<void()>& each) {
    while (solver.time() < scenario.run.end_time) {
      solver.step();
      each();
    }
  }
};

}  // namespace brisance::verification
