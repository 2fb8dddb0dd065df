// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Seed 000's gas model behind the gas interface: the products flow through the rock's voids on a
/// finite-volume grid (gas/porous_flow.hpp), re-mapped from the rock at every update
/// (gas/void_raster.hpp), in the coupling order of seed 000's Fig. 4: the rock moved to x^n, the
/// voids α, h̄ at x^n keep each cell's gas mass (its pressure follows its new void), the gas then
/// advances from t^{n−1} to t^n, and its pressures load the walls and crack faces of step n.
///
///  * Every hole is a chamber (PorousFlow): one well-mixed pressure in its current area and the
///    crack voids of the cells its wall crosses. A charged hole releases its products at t_h (after its pulse
///    has fallen to p_gm): the mass V₀ ρ_fill (ρ_fill = ρ_e (d_e/d_b)², the charge's mass over the
///    hole's area) goes into its chamber. A lined hole releases nothing and holds no cells.
///  * Cracks are the broken joints with their opened area, along the mid-line of their faces.
///  * A crack face carries the pressure of the cell holding the crack's midpoint; a hole wall its
///    chamber's.
///  * Vent cells (free faces) hold atmospheric pressure and take what flows in; an unstemmed hole's
///    chamber also vents through its collar (gas/collar_vent.hpp).
#include <array>
#include <cstdint>
#include <vector>

#include "gas/constant_front_gas.hpp"
#include "gas/gas_model.hpp"
#include "gas/porous_flow.hpp"
#include "gas/void_raster.hpp"

namespace brisance::gas {

/// Where the flow meets the rock: each joint's nodes (a1, a2, b1, b2; its faces a1–a2 and b1–b2),
/// and each hole's wall edges (node pairs).
struct PorousRockTopology {
  std::vector<std::array<std::int32_t, 4>> joint_nodes;
  std::vector<std::vector<std::array<std::int32_t, 2>>> hole_edges;
};

/// Constants of the model.
struct PorousFlowParameters {
  FlowGrid grid;
  PolytropicGas products;
  double eddy_viscosity = 0.0;             ///< μ_t [Pa s]
  double atmospheric_pressure = 101325.0;  ///< [Pa]
  std::vector<std::uint8_t> vent;          ///< per cell, 1 for a vent cell (open to the atmosphere)
  double safety = 0.9;                     ///< sub-steps at this fraction of the flow's stable step
  /// h_r [m]: a broken joint holds at least h_r times its length of void (the residual aperture of
  /// rough crack faces that never close), for its gas and its permeability. 0: none. Besides the
  /// physics, it bounds the gas's spring stiffness γ p L/h on a freshly opened crack, which at a
  /// nanometre aperture and hundreds of MPa exceeds the rock's and breaks the explicit step.
  double residual_aperture = 0.0;
  /// Advance by one linearly implicit step per update (PorousFlow::advance_implicit) instead of
  /// explicit sub-steps.
  bool implicit = false;
  /// Per hole, A_hole/L_column [m] of an unstemmed hole that vents through its collar
  /// (PorousFlow::set_collar_opening); 0 for a stemmed one; empty: all stemmed.
  std::vector<double> collar_opening;
};

/// The seed 000 gas model; see the file comment.
class PorousFlowGas final : public GasModel {
public:
  /// `fill_density` per hole is ρ_fill [kg/m³]; `initial_hole_volume` per hole V₀ [m²]. Throws
  /// std::invalid_argument on inconsistent sizes or a vent mask that is not one per cell.
  PorousFlowGas(PorousFlowParameters parameters, PorousRockTopology topology, std::vector<HoleCharge> charges,
                std::vector<double> fill_density, std::vector<double> initial_hole_volume);

  /// Needs geometry.node_x, node_y (the current positions) and hole_volume.
  void update(const GasGeometry& geometry, double time) override;
  std::span<const double> hole_pressure() const override { return hole_pressure_; }
  std::span<const double> joint_pressure() const override { return joint_pressure_; }
  /// The void the gas fills: the holes and every grid cell that hold gas (one network) [m²].
  std::span<const double> hole_gas_volume() const override { return hole_gas_volume_; }
  std::span<const std::int32_t> hole_wetted_joints() const override { return hole_wetted_joints_; }
  /// 0 for every hole that has released gas (the grid is one network), −1 before.
  std::span<const std::int32_t> hole_group() const override { return hole_group_; }
  std::span<const std::int32_t> joint_group() const override { return joint_group_; }
  void save_state(core::CheckpointWriter& writer) const override;
  void load_state(core::CheckpointReader& reader) override;

  const PorousFlow& flow() const { return flow_; }
  /// Sub-steps of the flow in the last update.
  std::int64_t last_substeps() const { return last_substeps_; }

private:
  PorousFlowParameters parameters_;
  PorousRockTopology topology_;
  std::vector<HoleCharge> charges_;
  std::vector<double> fill_density_, initial_volume_;
  PorousFlow flow_;
  std::vector<std::uint8_t> released_;
  double last_time_ = 0.0;
  bool started_ = false;
  std::int64_t last_substeps_ = 0;
  std::vector<double> hole_pressure_, joint_pressure_, hole_gas_volume_;
  std::vector<std::int32_t> hole_wetted_joints_, hole_group_, joint_group_;
};

}  // namespace brisance::gas
