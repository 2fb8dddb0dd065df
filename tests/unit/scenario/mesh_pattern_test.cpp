// SPDX-License-Identifier: GPL-3.0-or-later
// mesh.pattern = "radial": the zone's radius and its default, the refusals that name their key, and
// the zone left unjittered by mesh.jitter (the mesh beyond it moves).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "mesh/radial_pattern.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {
namespace {

std::string text(const std::string& mesh_keys) {
  return R"(
[domain]
width = "3 m"
height = "3 m"
[[hole]]
name = "hole"
diameter = "100 mm"
[mesh]
size_at_holes = "10 mm"
size_max = "40 mm"
)" + mesh_keys +
         R"(
[rock]
density = "2825 kg/m3"
youngs_modulus = "18 GPa"
poisson_ratio = 0.17
[run]
end_time = "1 ms"
)";
}

std::string error_of(const std::string& scenario) {
  try {
    parse_scenario(scenario, "pattern.toml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(MeshPattern, RadialRadiusAndItsDefault) {
  EXPECT_EQ(parse_scenario(text(""), "pattern.toml").mesh.sizing.radial_radius, 0.0);
  EXPECT_DOUBLE_EQ(parse_scenario(text("pattern = \"radial\""), "pattern.toml").mesh.sizing.radial_radius, 1.0)
      << "10 diameters of the 100 mm hole";
  EXPECT_DOUBLE_EQ(
      parse_scenario(text("pattern = \"radial\"\nradial_radius = \"0.5 m\""), "pattern.toml").mesh.sizing.radial_radius, 0.5);
}

TEST(MeshPattern, RefusalsNameTheKey) {
  EXPECT_NE(error_of(text("radial_radius = \"0.5 m\"")).find("radial_radius"), std::string::npos);
  EXPECT_NE(error_of(text("pattern = \"radial\"\nradial_radius = \"55 mm\"")).find("radial_radius"), std::string::npos);
  EXPECT_NE(error_of(text("pattern = \"radial\"\ngenerator = \"structured\"")).find("pattern"), std::string::npos);
  EXPECT_NE(error_of(text("pattern = \"spiral\"")).find("pattern"), std::string::npos);
}

TEST(MeshPattern, JitterLeavesTheZoneAlone) {
  const Scenario plain = parse_scenario(text("pattern = \"radial\"\nradial_radius = \"0.4 m\"\njitter = 0"), "pattern.toml");
  const Scenario jittered = parse_scenario(text("pattern = \"radial\"\nradial_radius = \"0.4 m\"\njitter = 0.3"), "pattern.toml");
  const mesh::TriangleMesh before = build_mesh(plain), after = build_mesh(jittered);
  ASSERT_EQ(before.node_count(), after.node_count());
  const double outer = mesh::radial_zone(plain.holes[0].geometry, plain.mesh.sizing, 0.4).ring_radius.back();
  int inside = 0, moved_outside = 0;
  for (std::size_t n = 0; n < before.node_count(); ++n) {
    const bool in_zone = std::hypot(before.x[n], before.y[n]) <= outer * (1.0 + 1e-9);
    const bool moved = after.x[n] != before.x[n] || after.y[n] != before.y[n];
    if (in_zone) {
      ++inside;
      EXPECT_FALSE(moved) << "node " << n;
    } else {
      moved_outside += moved;
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(moved_outside, 500);
}

}  // namespace
}  // namespace brisance::scenario
