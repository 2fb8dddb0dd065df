// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/scenario_joints.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace brisance::scenario {

void declare_joint_set_keys(ParameterSchema& s) {
  using K = ValueKind;
  using D = Dimension;
  auto number = [&s](const char* key, D dimension, std::optional<std::string> default_value, std::string doc) {
    s.declare({std::string("joint_set[].") + key, K::number, dimension, std::move(default_value), std::move(doc), {}});
  };
  number("orientation", D::angle, std::nullopt,
         "direction of the set's traces in the model plane, counter-clockwise from +x (plain numbers are degrees); "
         "seed 004 Table 2's 'average azimuth angle of joint dip direction' (7, 125, 15 deg) is read as this angle");
  number("mean_spacing", D::length, std::nullopt,
         "mean distance between the set's trace lines, along their normal "
         "(seed 004: 1.5, 3, 2 m)");
  s.declare({"joint_set[].spacing_distribution",
             K::string,
             D::dimensionless,
             "exponential",
             "spacings between successive lines: exponential (a Poisson line process, Priest & Hudson 1976), uniform "
             "in [mean/2, 3 mean/2], or constant",
             {std::begin(dfn::spacing_distribution_names), std::end(dfn::spacing_distribution_names)}});
  number("aperture", D::length, "0",
         "separation g of the joint walls: the joint carries no load until it has closed "
         "by g (seed 004: 2, 3.5, 6.5 mm)");
  number("trace_length", D::length, std::nullopt,
         "mean trace length L_t (exponential) with rock bridges between "
         "traces; default: fully persistent traces across the domain");
  number("rock_bridge", D::length, std::nullopt,
         "mean rock-bridge length L_b (exponential) between the traces of "
         "one line (with trace_length)");
  number("persistence", D::dimensionless, std::nullopt,
         "expected trace length per line length k in (0, 1], instead "
         "of rock_bridge: L_b = L_t (1 - k)/k (with trace_length)");
  number("friction_angle", D::angle, "33", "joint friction angle phi of the Coulomb slip (seed 004: 33 deg)");
  number("cohesion", D::pressure, "0", "joint cohesion c: |F_s| <= c A + F_n tan(phi) (seed 004: 0)");
  number("normal_stiffness", D::stress_gradient, std::nullopt,
         "joint normal stiffness k_n (e.g. \"10 GPa/m\"); "
         "default: each pair's parallel-bond kn_bar, so that a "
         "closed joint carries load like the rock");
  number("shear_stiffness", D::stress_gradient, std::nullopt,
         "joint shear stiffness k_s; default: each pair's "
         "parallel-bond ks_bar");
  number("strength_factor", D::dimensionless, "0",
         "fdem: fraction of the rock's cohesive strength ([fracture] tensile_strength and cohesion) kept by the "
         "cohesive joints along the set's traces, in [0, 1]; 0: open joints, broken from the start (bonded_particles "
         "models open joints only: 0)");
  s.declare({"joint_set[].enabled",
             K::boolean,
             D::dimensionless,
             "true",
             "false leaves the set out (e.g. a study's intact-rock runs of a jointed base scenario)",
             {}});
  s.declare({"joint_set[].seed",
             K::integer,
             D::dimensionless,
             "1",
             "random seed of the set's spacings and rock bridges (mixed with the set's index, so sets of one seed "
             "still differ)",
             {}});
}

std::vector<dfn::JointSetSpec> read_joint_sets(const ScenarioDocument& document) {
  std::vector<dfn::JointSetSpec> sets;
  for (const Section& j : document.array("joint_set")) {
    dfn::JointSetSpec spec;
    auto not_negative = [&j](const char* key) {
      const double value = j.number(key);
      if (!(value >= 0.0)) j.fail(key, fmt::format("'{}' must not be negative (got {})", key, value));
      return value;
    };
    spec.orientation = j.number("orientation");
    spec.mean_spacing = j.positive("mean_spacing");
    const std::string distribution = j.string("spacing_distribution");
    for (std::size_t k = 0; k < std::size(dfn::spacing_distribution_names); ++k)
      if (distribution == dfn::spacing_distribution_names[k])
        spec.spacing_distribution = static_cast<dfn::SpacingDistribution>(k);
    spec.aperture = not_negative("aperture");
    if (j.has("rock_bridge") && j.has("persistence"))
      j.fail("persistence", "give either 'rock_bridge' or 'persistence', not both");
    const bool bridged = j.has("rock_bridge") || j.has("persistence");
    if (j.has("trace_length") && !bridged)
      j.fail("trace_length",
             "'trace_length' needs 'rock_bridge' or 'persistence' (without them the traces are fully "
             "persistent: leave 'trace_length' out)");
    if (bridged && !j.has("trace_length"))
      j.fail(j.has("rock_bridge") ? "rock_bridge" : "persistence",
             "rock bridges need a mean 'trace_length' (without it the traces are fully persistent)");
    if (j.has("trace_length")) {
      spec.trace_length = j.positive("trace_length");
      if (j.has("rock_bridge")) {
        spec.rock_bridge = not_negative("rock_bridge");
      } else {
        const double persistence = j.number("persistence");
        if (!(persistence > 0.0 && persistence <= 1.0))
          j.fail("persistence", fmt::format("'persistence' must lie in (0, 1] (got {})", persistence));
        spec.rock_bridge = spec.trace_length * (1.0 - persistence) / persistence;
      }
    }
    spec.friction_angle = j.number("friction_angle");
    if (!(spec.friction_angle >= 0.0 && spec.friction_angle < 0.5 * std::numbers::pi))
      j.fail("friction_angle", "'friction_angle' must lie in [0, 90) degrees");
    spec.cohesion = not_negative("cohesion");
    if (j.has("normal_stiffness")) spec.normal_stiffness = j.positive("normal_stiffness");
    if (j.has("shear_stiffness")) spec.shear_stiffness = j.positive("shear_stiffness");
    spec.strength_factor = j.number("strength_factor");
    if (!(spec.strength_factor >= 0.0 && spec.strength_factor <= 1.0))
      j.fail("strength_factor", fmt::format("'strength_factor' must lie in [0, 1] (got {})", spec.strength_factor));
    const std::int64_t seed = j.integer("seed");
    if (seed < 0) j.fail("seed", "'seed' must not be negative");
    spec.seed = static_cast<std::uint64_t>(seed);
    try {
      dfn::validate(spec);
    } catch (const InputError& error) {
      j.fail("orientation", error.what());
    }
    if (j.boolean("enabled")) sets.push_back(spec);
  }
  return sets;
}

void check_joint_sets(const ScenarioDocument& document, bool bonded_particles, bool cohesive_joints,
                      std::vector<std::string>& ignored) {
  for (const Section& j : document.array("joint_set")) {
    if (!j.boolean("enabled")) continue;
    if (bonded_particles) {
      if (j.number("strength_factor") != 0.0)
        j.fail("strength_factor",
               "[solver] method = \"bonded_particles\" models open joints only (smooth joints across "
               "the traces): 'strength_factor' must be 0");
      continue;
    }
    if (!cohesive_joints)
      j.fail("orientation",
             "[[joint_set]] with [solver] method = \"fdem\" opens or weakens the cohesive joints along "
             "its traces, so it needs [fracture] enabled (method = \"bonded_particles\" cuts the "
             "bonds across them instead)");
    // The smooth-joint properties are the bonded-particle engine's: FDEM's open joints slide by the
    // contact's friction, its weakened ones by the rock's.
    for (const char* key : {"aperture", "friction_angle", "cohesion", "normal_stiffness", "shear_stiffness"})
      if (j.has(key)) ignored.push_back(j.path() + "." + key);
  }
}

}  // namespace brisance::scenario
