// SPDX-License-Identifier: GPL-3.0-or-later
/// The porous flow's residual aperture (PorousFlowParameters::residual_aperture): a broken joint
/// pressed shut holds h_r times its length of void, which the hole's gas fills; without it the
/// closed crack takes no gas. A square hole with a closed crack of four joints running from its
/// wall.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gas/porous_flow_gas.hpp"

namespace brisance::gas {
namespace {

constexpr double half = 0.05;         // the hole: the square |x|, |y| < half [m]
constexpr double crack_length = 0.4;  // from the wall at x = half [m]
constexpr int joints = 4;

struct ClosedCrack {
  std::vector<double> x, y;
  PorousRockTopology topology;
  explicit ClosedCrack(double crack_y) {
    // Nodes 0-3: the hole's corners, its wall clockwise (the rock on the left of each edge).
    x = {-half, -half, half, half};
    y = {-half, half, half, -half};
    topology.hole_edges = {{{0, 1}, {1, 2}, {2, 3}, {3, 0}}};
    // Each joint: faces a1–a2 and b1–b2 at the same place (closed), along y = crack_y.
    for (int j = 0; j < joints; ++j) {
      const double x1 = half + crack_length * j / joints, x2 = half + crack_length * (j + 1) / joints;
      const auto first = static_cast<std::int32_t>(x.size());
      for (const double at : {x1, x2, x1, x2}) x.push_back(at), y.push_back(crack_y);
      topology.joint_nodes.push_back({first, first + 1, first + 2, first + 3});
    }
  }
};

/// The gas's volume [m²] once it has spread for 50 ms from the hole, with residual aperture h_r,
/// the crack along y = crack_y.
double filled_volume(double residual, double crack_y) {
  const ClosedCrack crack(crack_y);
  PorousFlowParameters parameters;
  parameters.grid = {-0.5, -0.5, 0.1, 0.1, 10, 10};
  parameters.products = {1e5, 3.0};  // p = c ρ^γ: 1e8 Pa at ρ = 10 kg/m³
  parameters.eddy_viscosity = 1e-3;
  parameters.vent.assign(100, 0);
  parameters.residual_aperture = residual;
  parameters.implicit = true;  // a few large steps (the explicit limit in a 20 um crack is tiny)
  const double hole_area = 4.0 * half * half;
  PorousFlowGas gas(parameters, crack.topology, {HoleCharge{1e8, 0.0, false}}, {10.0}, {hole_area});
  const std::vector<double> hole_volume{hole_area};
  const std::vector<double> opening(joints, 0.0);
  const std::vector<std::uint8_t> broken(joints, 1);
  const GasGeometry geometry{hole_volume, opening, broken, {}, crack.x, crack.y};
  for (int step = 0; step <= 500; ++step) gas.update(geometry, step * 1e-4);
  return gas.hole_gas_volume()[0];
}

TEST(ResidualAperture, AClosedCrackHoldsItsResidualVoid) {
  const double hole_area = 4.0 * half * half;
  EXPECT_NEAR(filled_volume(0.0, 0.013), hole_area, 1e-12 * hole_area) << "a crack pressed shut takes no gas";
  const double residual = 20e-6;
  // Off the grid's lines, and on one (y = 0, where the cells' rounding once lost the whole crack).
  for (const double crack_y : {0.013, 0.0}) {
    const double filled = filled_volume(residual, crack_y);
    std::printf("crack at y = %g m: gas volume %.6e m2 = hole %.6e + residual void h_r L %.6e\n", crack_y, filled, hole_area,
                residual * crack_length);
    EXPECT_NEAR(filled, hole_area + residual * crack_length, 1e-9 * hole_area) << "crack at y = " << crack_y;
  }
}

}  // namespace
}  // namespace brisance::gas
