// SPDX-License-Identifier: GPL-3.0-or-later
// One joint pulled apart and one sheared under compression (catalogue F1): the peak traction is the
// strength, and the work dissipated by the time the joint breaks is the fracture energy times the
// crack area. The 4-node element is driven kinematically (triangle B moved rigidly), so the work is
// ∫ F·dx exactly, with no waves or inertia in the way.
#include <gtest/gtest.h>

#include <cmath>

#include "fracture/joint_set.hpp"
#include "fracture/softening.hpp"

namespace brisance::fracture {
namespace {

constexpr double edge = 0.01;  // joint length [m]

/// Two triangles sharing the vertical edge x = 0, y ∈ [0, edge]: A on the left, B on the right.
struct TwoTriangles {
  std::vector<double> x, y, x0, y0;
  JointSet joints;
  explicit TwoTriangles(SofteningCurve curve) {
    // Split-mesh numbering: A = nodes 0, 1, 2 (counter-clockwise), B = nodes 3, 4, 5.
    x0 = {-edge, 0.0, 0.0, 0.0, edge, 0.0};
    y0 = {0.5 * edge, 0.0, edge, 0.0, 0.5 * edge, edge};
    x = x0;
    y = y0;
    mesh::JointTopology topology;
    // A's edge 1 → 2 runs up x = 0 with A on its left; B's nodes 3 (at node 1) and 5 (at node 2).
    topology.nodes = {{1, 2, 3, 5}};
    topology.triangles = {{0, 1}};
    FractureParameters parameters;
    parameters.strength = {6e6, 19e6, std::tan(40.0 * M_PI / 180.0)};  // seed 001 Table 1
    parameters.constants = {540e9, 540e9, 200.0, 600.0, curve, softening_integral(curve)};
    joints = make_joint_set(topology, x, y, parameters);
  }
  /// Moves triangle B rigidly by (dx, dy) from its reference position.
  void place_b(double dx, double dy) {
    for (int node = 3; node < 6; ++node) x[node] = x0[node] + dx, y[node] = y0[node] + dy;
  }
};

struct Pull {
  double peak_traction = 0.0;  ///< largest |force on B| / length along the loading direction [Pa]
  double work = 0.0;           ///< ∫ F·dx on B [J/m]
  bool broken = false;
};

/// Moves B from (normal, 0) along the loading direction in small steps until the joint breaks;
/// returns the peak traction and the work done on the joint (by the mover, against its forces).
Pull drive(TwoTriangles& pair, double normal, double along_x, double along_y, int steps, double range) {
  Pull result;
  pair.place_b(normal, 0.0);
  double previous_fx = 0.0, previous_fy = 0.0;
  {
    const JointResult r = joint_forces(pair.x.data(), pair.y.data(), pair.joints, 0);
    previous_fx = r.fx[2] + r.fx[3], previous_fy = r.fy[2] + r.fy[3];
  }
  for (int i = 1; i <= steps && !result.broken; ++i) {
    const double s = range * i / steps;
    pair.place_b(normal + s * along_x, s * along_y);
    const JointResult r = joint_forces(pair.x.data(), pair.y.data(), pair.joints, 0);
    const double fx = r.fx[2] + r.fx[3], fy = r.fy[2] + r.fy[3];
    // The mover works against the joint's force on B: dW = −F·dx, trapezoidal.
    const double ds = range / steps;
    result.work -= 0.5 * ((previous_fx + fx) * along_x + (previous_fy + fy) * along_y) * ds;
    result.peak_traction = std::max(result.peak_traction, -(fx * along_x + fy * along_y) / edge);
    previous_fx = fx, previous_fy = fy;
    result.broken = r.broken;
  }
  return result;
}

class JointLaw : public ::testing::TestWithParam<SofteningCurve> {};

TEST_P(JointLaw, ModeIPeakIsTensileStrengthAndWorkIsFractureEnergy) {
  TwoTriangles pair(GetParam());
  // Softening span G_I/(f_t ∫z) ≈ 67–86 µm; 200k steps of 1 nm resolve the 11 nm penalty branch.
  const Pull pull = drive(pair, 0.0, 1.0, 0.0, 200000, 200e-6);
  ASSERT_TRUE(pull.broken);
  EXPECT_NEAR(pull.peak_traction, 6e6, 0.01 * 6e6);
  // G_I × crack area: the penalty energy stored at the peak is given back as the traction softens.
  const double expected = 200.0 * edge;
  EXPECT_NEAR(pull.work, expected, 0.02 * expected);
  EXPECT_EQ(classify_break(pair.joints.state[0].damage_i, pair.joints.state[0].damage_ii), FractureMode::mode_i);
  // The law books that work as the opening's (mode I) plastic work at its two points, none as slip.
  const double opening_work = pair.joints.state[0].work_opening + pair.joints.state[1].work_opening;
  EXPECT_NEAR(opening_work, expected, 0.02 * expected);
  EXPECT_EQ(pair.joints.state[0].work_slip + pair.joints.state[1].work_slip, 0.0);
}

TEST_P(JointLaw, ModeIIUnderCompressionFollowsMohrCoulomb) {
  for (const double compression : {0.0, 10e6, 30e6}) {
    TwoTriangles pair(GetParam());
    // Overlap giving σ_n = −compression: o = −σ_n h / p_n; then slide B along +y.
    const double overlap = compression * edge / 540e9;
    const Pull pull = drive(pair, -overlap, 0.0, 1.0, 200000, 400e-6);
    ASSERT_TRUE(pull.broken) << "σ_n = " << compression;
    // c + σ_n tan φ: 19.000, 27.391, 44.173 MPa (catalogue F1, mode II variant).
    const double strength = 19e6 + compression * std::tan(40.0 * M_PI / 180.0);
    EXPECT_NEAR(pull.peak_traction, strength, 0.01 * strength) << "σ_n = " << compression;
    // The normal force does no work in a pure slide, so the work is G_II × area.
    const double expected = 600.0 * edge;
    EXPECT_NEAR(pull.work, expected, 0.02 * expected) << "σ_n = " << compression;
    EXPECT_EQ(classify_break(pair.joints.state[1].damage_i, pair.joints.state[1].damage_ii), FractureMode::mode_ii);
    const double slip_work = pair.joints.state[0].work_slip + pair.joints.state[1].work_slip;
    EXPECT_NEAR(slip_work, expected, 0.02 * expected) << "σ_n = " << compression;
    EXPECT_EQ(pair.joints.state[0].work_opening + pair.joints.state[1].work_opening, 0.0) << "σ_n = " << compression;
  }
}

TEST_P(JointLaw, InclinedOpeningPaysSlipAtTheCohesion) {
  // A crack that must follow mesh edges opens an edge inclined by β to its opening direction as
  // much by slip as by opening: B moves along (cos β, sin β). With both parts plastic from the
  // start (the penalty branch is ~0.1 µm of the ~66 µm), D = k u with
  // k = √((cos β/δ_I)² + (sin β/δ_II)²), δ_I = G_I/(f_t S), δ_II = G_II/(c S), S = ∫z, and the
  // works to D = 1 are W_I = f_t cos β S/k and W_II = c sin β S/k per unit length. For seed 001
  // (c = 19 MPa, 3.2 f_t; G_II = 3 G_I) at β = 30°: W_I = 171, W_II = 312 J/m² (linear), so an
  // edge 30° off a tensile crack costs 2.4 G_I, two thirds of it booked as slip: why the
  // Brazilian disc and the blasts dissipate mostly "mode II" work on edge-following cracks.
  const double beta = 30.0 * M_PI / 180.0, f_t = 6e6, c = 19e6;
  const double area = softening_integral(GetParam());
  const double delta_i = 200.0 / (f_t * area), delta_ii = 600.0 / (c * area);
  const double k = std::hypot(std::cos(beta) / delta_i, std::sin(beta) / delta_ii);
  TwoTriangles pair(GetParam());
  const Pull pull = drive(pair, 0.0, std::cos(beta), std::sin(beta), 200000, 200e-6);
  ASSERT_TRUE(pull.broken);
  const double opening = pair.joints.state[0].work_opening + pair.joints.state[1].work_opening;
  const double slip = pair.joints.state[0].work_slip + pair.joints.state[1].work_slip;
  const double expected_opening = f_t * std::cos(beta) * area / k * edge, expected_slip = c * std::sin(beta) * area / k * edge;
  EXPECT_NEAR(opening, expected_opening, 0.02 * expected_opening);
  EXPECT_NEAR(slip, expected_slip, 0.02 * expected_slip);
  EXPECT_NEAR(pull.work, expected_opening + expected_slip, 0.02 * (expected_opening + expected_slip));
  EXPECT_GT(slip, opening) << "the slip's share exceeds the opening's at 30° already";
}

INSTANTIATE_TEST_SUITE_P(Curves, JointLaw, ::testing::Values(SofteningCurve::linear, SofteningCurve::munjiza));

TEST(Softening, CurvesAndIntegrals) {
  EXPECT_DOUBLE_EQ(softening(SofteningCurve::munjiza, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(softening(SofteningCurve::munjiza, 1.0), 0.0);
  EXPECT_NEAR(softening_integral(SofteningCurve::linear), 0.5, 1e-12);
  // Catalogue F1 quotes ∫z = 0.386307 for a = 0.63, b = 1.8, c = 6.
  EXPECT_NEAR(softening_integral(SofteningCurve::munjiza), 0.386307, 1e-6);
}

TEST(JointSet, StrengthVariationIsReproducible) {
  mesh::JointTopology topology;
  for (int j = 0; j < 1000; ++j) topology.nodes.push_back({0, 1, 0, 1}), topology.triangles.push_back({0, 0});
  FractureParameters parameters;
  parameters.strength = {6e6, 19e6, 0.8};
  parameters.constants = {540e9, 540e9, 200.0, 600.0, SofteningCurve::linear, 0.5};
  parameters.strength_variation = 0.2;
  parameters.seed = 42;
  const std::vector<double> x = {0.0, 1.0}, y = {0.0, 0.0};
  const JointSet a = make_joint_set(topology, x, y, parameters), b = make_joint_set(topology, x, y, parameters);
  double mean = 0.0, square = 0.0;
  for (std::size_t j = 0; j < 1000; ++j) {
    EXPECT_EQ(a.strength[j].tensile_strength, b.strength[j].tensile_strength);
    mean += a.strength[j].tensile_strength / 1000.0;
    square += a.strength[j].tensile_strength * a.strength[j].tensile_strength / 1000.0;
  }
  // Sample mean and coefficient of variation of 1000 normal variates: within ~3 standard errors.
  EXPECT_NEAR(mean, 6e6, 3 * 0.2 * 6e6 / std::sqrt(1000.0));
  EXPECT_NEAR(std::sqrt(square - mean * mean) / mean, 0.2, 0.02);
  parameters.seed = 43;
  EXPECT_NE(make_joint_set(topology, x, y, parameters).strength[0].tensile_strength, a.strength[0].tensile_strength);
}

}  // namespace
}  // namespace brisance::fracture
