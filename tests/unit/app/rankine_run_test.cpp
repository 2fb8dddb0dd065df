// SPDX-License-Identifier: GPL-3.0-or-later
// `[fracture] model = "rankine"` from a scenario (seed 000's cracking): the keys reach the solver,
// a blasted hole grows tensile cracks out of softened triangles, each released joint lies on a
// triangle that softened fully, the energy balance holds with the softening work in it, the seed
// 000 gas flow runs on it, and the keys it does not read are reported as ignored.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "scenario/scenario.hpp"
#include "unit/app/blast_case.hpp"

namespace brisance::app {
namespace {

/// The small blast (unit/app/blast_case.hpp) cracking by Rankine softening, with more [fracture]
/// lines and the [gas] table `gas`, all sides non-reflecting, 0.5 ms.
std::string blast(const std::string& fracture_extra, const std::string& gas = "front_speed = \"200 m/s\"\n") {
  testing::BlastText text;
  text.rock = testing::damped_sandstone + R"(
[fracture]
model = "rankine"
tensile_strength = "6 MPa"
fracture_energy_mode_i = "200 J/m2"
joint_normal_penalty = "540 GPa"
joint_shear_penalty = "540 GPa"
contact_penalty = "78.2 GPa"
sliding_friction_angle = 40
)" + fracture_extra;
  text.top = "non_reflecting";
  text.end_time = "0.5 ms";
  text.gas = gas;
  return testing::blast_scenario(text);
}

struct Blast : verification::Case {
  explicit Blast(const std::string& toml) : Case(toml, "rankine.toml") {}
  /// Runs to the end; returns |balance error| / external work there (the first microseconds of the
  /// pulse's rise carry a 1 % integration error of the wall load, with or without fracture).
  double run() {
    while (solver.time() < scenario.run.end_time) solver.step();
    solver.request_energy();
    solver.step();
    const fdem::Energies& e = solver.energies();
    return std::abs(e.balance_error()) / e.external_work;
  }
};

TEST(RankineRun, KeysReachTheSolver) {
  const scenario::Scenario s =
      scenario::parse_scenario(blast("characteristic_length = \"sqrt_area\"\ncohesion = \"19 MPa\"\n"), "rankine.toml");
  ASSERT_TRUE(s.fracture.has_value());
  EXPECT_EQ(s.fracture->model, fracture::FractureModel::rankine);
  EXPECT_EQ(s.fracture->rankine.tensile_strength, 6e6);
  EXPECT_EQ(s.fracture->rankine.fracture_energy, 200.0);
  EXPECT_EQ(s.fracture->rankine.length, fracture::CharacteristicLength::sqrt_area);
  EXPECT_NE(std::find(s.ignored.begin(), s.ignored.end(), "fracture.cohesion"), s.ignored.end());
  EXPECT_THROW(scenario::parse_scenario(blast("characteristic_length = \"diagonal\"\n"), "rankine.toml"), InputError);
  // The cohesive model still needs its shear keys.
  std::string cohesive = blast("");
  cohesive.replace(cohesive.find("model = \"rankine\""), 17, "model = \"cohesive\"");
  EXPECT_THROW(scenario::parse_scenario(cohesive, "rankine.toml"), InputError);
}

TEST(RankineRun, BlastGrowsTensileCracksFromSoftenedTriangles) {
  Blast b(blast(""));
  const double balance = b.run();
  const fracture::RankineSet* rankine = b.solver.rankine();
  ASSERT_NE(rankine, nullptr);
  const fracture::JointSet& joints = b.solver.joints();
  std::size_t open = 0;
  for (std::size_t t = 0; t < rankine->size(); ++t) open += rankine->damage(t) >= 1.0;
  std::printf(
      "rankine blast: %zu joints released, %zu triangles open, softening work %.4g J/m, fracture %.4g J/m, "
      "balance error %.2e of the work\n",
      joints.breaks.size(), open, b.solver.rankine_work(), b.solver.energies().fracture, balance);
  ASSERT_GT(joints.breaks.size(), 20u);
  // Every released joint borders a fully softened triangle, and every break is mode I.
  for (const fracture::BreakRecord& record : joints.breaks) {
    EXPECT_EQ(record.mode, fracture::FractureMode::mode_i);
    const auto& pair = joints.triangles[record.joint];
    EXPECT_TRUE(rankine->damage(pair[0]) >= 1.0 || rankine->damage(pair[1]) >= 1.0) << "joint " << record.joint;
  }
  // Cracks reach beyond the crushed-free wall: some released joint lies 0.2 m or more from the centre.
  double farthest = 0.0;
  for (const fracture::BreakRecord& record : joints.breaks) farthest = std::max(farthest, std::hypot(record.x, record.y));
  EXPECT_GT(farthest, 0.2);
  EXPECT_GT(b.solver.rankine_work(), 0.0);
  EXPECT_LE(b.solver.rankine_work(), b.solver.energies().fracture);
  EXPECT_LT(balance, 0.01);
}

TEST(RankineRun, PorousFlowGasRunsOnRankineCracks) {
  Blast b(blast("", "model = \"porous_flow\"\neddy_viscosity = \"0.1 Pa s\"\ncell_size = \"50 mm\"\n"));
  const double balance = b.run();
  EXPECT_GT(b.solver.joints().breaks.size(), 20u);
  double largest = 0.0;
  for (const double p : b.solver.gas()->joint_pressure()) largest = std::max(largest, p);
  EXPECT_GT(largest, 1e6) << "the gas enters the released cracks";
  EXPECT_LT(balance, 0.01);
}

}  // namespace
}  // namespace brisance::app
