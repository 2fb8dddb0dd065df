// SPDX-License-Identifier: GPL-3.0-or-later
// `[gas] model = "porous_flow"` coupled to the FDEM rock (gas/porous_flow_gas.hpp): a charged hole
// releases exactly its charge's mass at t_h, which the flow then only moves (into the cracks, out
// through the vents of a free side) but never makes or loses; its pressure loads the hole wall and
// the wetted crack faces; a lined hole releases nothing; the energy balance holds with the gas's
// work; a resumed run gives the same bits; the gas drives a notch that the pulse alone leaves; and
// the scenario keys are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/checkpoint_archive.hpp"
#include "core/error.hpp"
#include "gas/porous_flow_gas.hpp"
#include "scenario/scenario.hpp"
#include "unit/app/blast_case.hpp"

namespace brisance::app {
namespace {

using testing::blast_scenario;
using testing::BlastText;

/// The small blast with the [gas] table `gas`, its hole lined or not.
std::string blast(const std::string& gas, bool liner = false) {
  BlastText text;
  text.hole = liner ? "liner = true\n" : "";
  text.gas = gas;
  return blast_scenario(text);
}

const std::string porous = "model = \"porous_flow\"\neddy_viscosity = \"0.1 Pa s\"\ncell_size = \"50 mm\"\n";

struct Blast : verification::Case {
  explicit Blast(const std::string& toml) : Case(toml, "porous.toml") {}
  const gas::PorousFlowGas& gas() const { return dynamic_cast<const gas::PorousFlowGas&>(*solver.gas()); }
};

TEST(PorousFlowRun, ReleasedMassIsMovedNeverMadeOrLost) {
  Blast b(blast(porous));
  const fdem::GasSetup& setup = *b.solver.setup().gas;
  ASSERT_TRUE(setup.porous_flow.has_value());
  // The grid: 1.2 m in 50 mm cells, one ring of vents above the free top.
  EXPECT_EQ(setup.porous_flow->grid.nx, 24);
  EXPECT_EQ(setup.porous_flow->grid.ny, 25);
  const double start = setup.holes[0].charge.start_time;
  // ρ_fill = 1000 kg/m³ (70/100)², V₀ the meshed hole's area.
  const double fill = 1000.0 * 0.49;
  EXPECT_NEAR(setup.holes[0].fill_density, fill, 1e-9);
  const double initial_volume = b.solver.gas_hole_volume()[0];  // V₀: the meshed hole's area
  double released = 0.0, largest_joint_pressure = 0.0, balance = 0.0, work = 0.0;
  std::int32_t most_wetted = 0;
  while (b.solver.time() < b.scenario.run.end_time) {
    b.solver.request_energy();
    b.solver.step();
    const auto& flow = b.gas().flow();
    if (b.solver.time() < start) {
      EXPECT_EQ(flow.total_mass(), 0.0);
      continue;
    }
    if (released == 0.0) released = flow.total_mass() + flow.vented_mass();
    ASSERT_NEAR(flow.total_mass() + flow.vented_mass(), released, 1e-12 * released) << "t = " << b.solver.time();
    for (const double p : b.solver.gas()->joint_pressure()) largest_joint_pressure = std::max(largest_joint_pressure, p);
    most_wetted = std::max(most_wetted, b.solver.gas()->hole_wetted_joints()[0]);
    balance = b.solver.energies().balance_error(), work = b.solver.energies().external_work;
  }
  const auto& flow = b.gas().flow();
  const double hole_area = b.solver.gas_hole_volume()[0];
  std::printf(
      "released %.6g kg/m (rho_fill V0 with V0 %.5g m2), in the rock %.6g, vented %.3g; hole %.3g MPa, "
      "%d cracks wetted, largest crack pressure %.3g MPa; balance error %.3g of %.4g J/m\n",
      released, released / fill, flow.total_mass(), flow.vented_mass(), b.solver.gas()->hole_pressure()[0] * 1e-6, most_wetted,
      largest_joint_pressure * 1e-6, balance, work);
  // The charge's mass: ρ_fill V₀, with V₀ the meshed hole (a polygon 2.5 % inside the circle).
  EXPECT_NEAR(released, fill * initial_volume, 1e-12 * released);
  EXPECT_NEAR(initial_volume, 0.25 * std::numbers::pi * 0.01, 0.03 * 0.25 * std::numbers::pi * 0.01);
  EXPECT_GT(hole_area, 0.0);
  EXPECT_GT(most_wetted, 0) << "the gas enters the cracks";
  EXPECT_GT(largest_joint_pressure, 1e6);
  EXPECT_GT(b.solver.gas()->hole_pressure()[0], 0.0);
  // The gas's work on the rock counts as external work: the balance closes as well as without gas.
  EXPECT_LT(std::abs(balance), 0.01 * work);
}

TEST(PorousFlowRun, LinedHoleReleasesNothing) {
  Blast b(blast(porous, true));
  while (b.solver.time() < b.scenario.run.end_time) b.solver.step();
  EXPECT_EQ(b.gas().flow().total_mass(), 0.0);
  EXPECT_EQ(b.solver.gas()->hole_pressure()[0], 0.0);
}

TEST(PorousFlowRun, ResumedRunGivesTheSameBits) {
  Blast first(blast(porous)), second(blast(porous));
  while (first.solver.time() < 0.3e-3) first.solver.step();
  std::ostringstream out;
  core::CheckpointWriter writer(out, "porous.ckpt");
  first.solver.save_state(writer);
  writer.finish();
  std::istringstream in(out.str());
  core::CheckpointReader reader(in, "porous.ckpt");
  second.solver.load_state(reader);
  reader.finish();
  for (int n = 0; n < 300; ++n) first.solver.step(), second.solver.step();
  EXPECT_EQ(first.solver.nodes().x, second.solver.nodes().x);
  EXPECT_EQ(first.solver.nodes().y, second.solver.nodes().y);
  EXPECT_EQ(first.gas().flow().mass(), second.gas().flow().mass());
  EXPECT_EQ(first.solver.gas()->hole_pressure()[0], second.solver.gas()->hole_pressure()[0]);
}

/// A 100 mm hole with a weak charge (40 mm in the hole: p_gm = 6.3 MPa, peak factor 1), whose pulse
/// alone breaks no joint, and a 150 mm notch from its wall along +x (the radial zone's ray of
/// edges, pre-broken): the broken joints after 2 ms with the given [gas] table or lined.
std::size_t notch_breaks(const std::string& gas, bool liner, double& reach) {
  BlastText text;
  text.hole = liner ? "liner = true\n" : "";
  text.explosive = "base = \"seed001\"\ncharge_diameter = \"40 mm\"\npeak_factor = 1\n";
  text.mesh = "pattern = \"radial\"\nradial_radius = \"0.45 m\"\nsize_at_holes = \"10 mm\"\nsize_max = \"40 mm\"\n";
  text.top = "non_reflecting";
  text.end_time = "2 ms";
  text.gas = gas;
  Blast b(blast_scenario(text));
  const fracture::JointSet& joints = b.solver.joints();
  const fdem::NodeArrays& nodes = b.solver.nodes();
  std::vector<std::int32_t> notch;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto& n = joints.nodes[j];
    bool on_ray = true;
    for (const std::int32_t node : {n[0], n[1]})
      on_ray &= nodes.y0[node] == 0.0 && nodes.x0[node] > 0.0 && nodes.x0[node] < 0.2 + 1e-9;
    if (on_ray) notch.push_back(static_cast<std::int32_t>(j));
  }
  EXPECT_GE(notch.size(), 6u);
  b.solver.pre_break_joints(notch);
  while (b.solver.time() < b.scenario.run.end_time) b.solver.step();
  reach = 0.0;
  for (const fracture::BreakRecord& record : joints.breaks) reach = std::max(reach, std::hypot(record.x, record.y));
  return joints.breaks.size();
}

TEST(PorousFlowRun, GasDrivesANotchThatThePulseAloneLeaves) {
  double reach_porous = 0.0, reach_front = 0.0, reach_lined = 0.0;
  // The gas must enter a notch that the hole's pressure opens by tens of micrometres: with the
  // cubic law its diffusivity γ p h²/(12 μ_t) is 0.02 m²/s at μ_t = 0.1 Pa s (0.4 s to fill
  // 0.1 m: it never does within the run) and 20 m²/s at 10⁻⁴ Pa s (0.4 ms). The notch lies on a
  // grid line (y = 0); with its void counted there, the gas's spring γ p L/h on the few-micrometre
  // opening breaks the explicit step unless the residual aperture (20 um) bounds it.
  const std::string fast = "model = \"porous_flow\"\neddy_viscosity = \"1e-4 Pa s\"\nresidual_aperture = \"20 um\"\n";
  const std::size_t porous_breaks = notch_breaks(fast, false, reach_porous);
  const std::size_t front_breaks = notch_breaks("front_speed = \"200 m/s\"\n", false, reach_front);
  const std::size_t lined = notch_breaks(fast, true, reach_lined);
  std::printf("new breaks after 2 ms: porous flow %zu (reach %.3f m), front %zu (reach %.3f m), lined %zu\n", porous_breaks,
              reach_porous, front_breaks, reach_front, lined);
  // K_I = (p - 0) sqrt(pi a) = 6.3 MPa sqrt(pi 0.2 m) = 5 MPa m^0.5 with the gas in the notch, above
  // sqrt(E' G_I) = 1.9 MPa m^0.5: it grows; the lined notch's faces carry nothing once the pulse is over.
  EXPECT_GT(porous_breaks, 5u);
  EXPECT_GT(reach_porous, 0.25);
  EXPECT_GT(front_breaks, 5u);
  EXPECT_EQ(lined, 0u);
}

TEST(PorousFlowRun, ImplicitFlowMatchesTheExplicitOne) {
  // The same blast with μ_t = 0.01 Pa s, by explicit sub-steps and by one implicit step per
  // mechanical step (0.1 µs, first order in time): the same hole pressure and wetted cracks, the
  // mass conserved either way. With a residual aperture the gas also fills closed cracks.
  const std::string gas = "model = \"porous_flow\"\neddy_viscosity = \"0.01 Pa s\"\ncell_size = \"50 mm\"\n";
  Blast explicit_run(blast(gas)), implicit_run(blast(gas + "time_integration = \"implicit\"\n"));
  Blast residual(blast(gas + "time_integration = \"implicit\"\nresidual_aperture = \"50 um\"\n"));
  double released = 0.0;
  while (explicit_run.solver.time() < explicit_run.scenario.run.end_time) {
    explicit_run.solver.step();
    implicit_run.solver.step();
    residual.solver.step();
    const auto& flow = implicit_run.gas().flow();
    if (released == 0.0) released = flow.total_mass() + flow.vented_mass();
    if (released > 0.0) {
      ASSERT_NEAR(flow.total_mass() + flow.vented_mass(), released, 1e-12 * released);
    }
  }
  const double p_explicit = explicit_run.solver.gas()->hole_pressure()[0],
               p_implicit = implicit_run.solver.gas()->hole_pressure()[0];
  const std::int32_t wet_explicit = explicit_run.solver.gas()->hole_wetted_joints()[0];
  const std::int32_t wet_implicit = implicit_run.solver.gas()->hole_wetted_joints()[0];
  std::printf(
      "explicit: %.5g MPa, %d cracks wetted; implicit: %.5g MPa, %d; with h_r 50 um: %.5g MPa, gas volume %.4g m2 "
      "(implicit %.4g m2)\n",
      1e-6 * p_explicit, wet_explicit, 1e-6 * p_implicit, wet_implicit, 1e-6 * residual.solver.gas()->hole_pressure()[0],
      residual.solver.gas()->hole_gas_volume()[0], implicit_run.solver.gas()->hole_gas_volume()[0]);
  EXPECT_NEAR(p_implicit, p_explicit, 0.02 * p_explicit);
  EXPECT_NEAR(wet_implicit, wet_explicit, 0.1 * wet_explicit + 2);
  EXPECT_GT(residual.solver.gas()->hole_gas_volume()[0], implicit_run.solver.gas()->hole_gas_volume()[0]);
}

/// The blast with its hole unstemmed: the collar open over a 9 m column.
std::string unstemmed(const std::string& toml) {
  std::string text = toml;
  const std::string charge = "charge = \"seed001\"\n";
  text.insert(text.find(charge) + charge.size(), "stemmed = false\ncolumn_length = \"9 m\"\n");
  return text;
}

TEST(PorousFlowRun, UnstemmedHoleVentsThroughItsCollar) {
  // Same blast, stemmed and unstemmed: the open collar takes gas out of the hole (counted as
  // vented, the mass still conserved to round-off), so the hole's pressure falls below the stemmed
  // one's; at a choked rate of (A/L) ρ a Φ the column of 9 m drains over tens of milliseconds, so
  // in 0.6 ms it loses a few per cent.
  Blast stemmed(blast(porous)), open(unstemmed(blast(porous)));
  ASSERT_EQ(open.solver.setup().gas->porous_flow->collar_opening.size(), 1u);
  EXPECT_NEAR(open.solver.setup().gas->porous_flow->collar_opening[0], 0.25 * std::numbers::pi * 0.01 / 9.0, 1e-15);
  EXPECT_EQ(stemmed.solver.setup().gas->porous_flow->collar_opening[0], 0.0);
  double released = 0.0;
  while (open.solver.time() < open.scenario.run.end_time) {
    stemmed.solver.step();
    open.solver.step();
    const auto& flow = open.gas().flow();
    if (released == 0.0) released = flow.total_mass() + flow.vented_mass();
    if (released > 0.0) {
      ASSERT_NEAR(flow.total_mass() + flow.vented_mass(), released, 1e-12 * released);
    }
  }
  const double vented = open.gas().flow().vented_mass(), closed_vented = stemmed.gas().flow().vented_mass();
  std::printf("unstemmed: vented %.4g of %.4g kg/m (stemmed %.3g); hole %.4g MPa (stemmed %.4g MPa)\n", vented, released,
              closed_vented, 1e-6 * open.solver.gas()->hole_pressure()[0], 1e-6 * stemmed.solver.gas()->hole_pressure()[0]);
  EXPECT_GT(vented, closed_vented + 0.005 * released);
  EXPECT_LT(vented, 0.2 * released);
  EXPECT_LT(open.solver.gas()->hole_pressure()[0], stemmed.solver.gas()->hole_pressure()[0]);
}

TEST(PorousFlowRun, KeysAreChecked) {
  // An open collar needs its column's length, and the porous flow (the front model has no mass to vent).
  std::string no_length = unstemmed(blast(porous));
  no_length.erase(no_length.find("column_length"), std::string("column_length = \"9 m\"\n").size());
  EXPECT_THROW(scenario::parse_scenario(no_length, "porous.toml"), InputError);
  EXPECT_THROW(scenario::parse_scenario(unstemmed(blast("front_speed = \"200 m/s\"\n")), "porous.toml"), InputError);
  // No eddy viscosity: the seed gives none, so it must be given.
  EXPECT_THROW(scenario::parse_scenario(blast("model = \"porous_flow\"\n"), "porous.toml"), InputError);
  EXPECT_THROW(scenario::parse_scenario(blast(porous + "atmospheric_pressure = \"-1 kPa\"\n"), "porous.toml"), InputError);
  EXPECT_THROW(scenario::parse_scenario(blast("model = \"darcy\"\n"), "porous.toml"), InputError);
  // A column length on a stemmed hole is not read, and said so.
  std::string stemmed_with_length = unstemmed(blast(porous));
  stemmed_with_length.replace(stemmed_with_length.find("stemmed = false"), 15, "stemmed = true");
  const auto ignored = scenario::parse_scenario(stemmed_with_length, "porous.toml").ignored;
  EXPECT_NE(std::find(ignored.begin(), ignored.end(), "hole[0].column_length"), ignored.end());
  const scenario::Scenario s = scenario::parse_scenario(blast(porous), "porous.toml");
  EXPECT_TRUE(s.gas->porous_flow);
  EXPECT_DOUBLE_EQ(s.gas->eddy_viscosity, 0.1);
  EXPECT_DOUBLE_EQ(s.gas->atmospheric_pressure, 101325.0);
  // The front model stays the default.
  EXPECT_FALSE(scenario::parse_scenario(blast("front_speed = \"200 m/s\"\n"), "porous.toml").gas->porous_flow);
}

}  // namespace
}  // namespace brisance::app
