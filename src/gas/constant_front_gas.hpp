// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Detonation-gas pressurisation with a constant-speed front (seed 001 section 2.2, after
/// Munjiza et al. 2000 and Mohammadi & Pooladi 2012; as in Y-Geo's gas model, An et al. 2017):
///
///  * After its shock pulse, hole h holds detonation products at the fill pressure p_gm
///    (seed 001 eq. 4); from its start time t_h they flow into the broken joints connected to
///    the hole. The front advances along the cracks at a constant speed c_f (200 m/s, seed 001):
///    a broken joint is behind the front once the path distance from the hole wall to its
///    midpoint, along broken joints, is at most c_f (t − t_h).
///  * The gas of a group of connected cracks and holes is adiabatic, p = p_gm (V₀/V)^γ
///    (seed 001 eq. 7), V the volume of the hole plus the opened volume of the cracks behind the
///    front, recomputed every step; the products only expand, so p is at most p_gm (the group's
///    largest). Written with the gas content μ = V₀ p_gm^{1/γ} of each hole
///    (proportional to its mass of products), p = (Σμ / ΣV)^γ over the group, so that groups that
///    join share their gas and conserve its mass. All holes' products share one γ.
///  * Gas flows through a hole: cracks that meet the walls of one hole are connected. A lined hole
///    (`liner`) lets no gas into its cracks and adds none to others (seed 001's runs "without gas
///    pressurisation": its wall carries the shock pulse only).
/// Per unit thickness: volumes are areas [m²].
#include <limits>
#include <vector>

#include "gas/gas_model.hpp"

namespace brisance::gas {

/// The charge of one hole as the gas model needs it.
struct HoleCharge {
  double fill_pressure = 0.0;  ///< p_gm [Pa]: the products' pressure once they fill the hole
  double start_time = 0.0;     ///< t_h [s]: when the products have filled the hole and start to flow
  bool liner = false;          ///< no gas enters this hole's cracks
};

/// Constants of the model.
struct ConstantFrontParameters {
  double front_speed = 200.0;       ///< c_f [m/s] (seed 001: 196–279 m/s measured, 200 used)
  double adiabatic_exponent = 3.0;  ///< γ of the products (seed 001 after [52])
};

/// The seed 001 gas model; see the file comment.
class ConstantFrontGas final : public GasModel {
public:
  /// `initial_hole_volume` [m²] per hole is V₀ of eq. 7. Throws std::invalid_argument on
  /// inconsistent sizes or non-positive volumes, speeds or exponents.
  ConstantFrontGas(CrackTopology topology, std::vector<HoleCharge> holes, ConstantFrontParameters parameters,
                   std::vector<double> initial_hole_volume);

  void update(const GasGeometry& geometry, double time) override;
  std::span<const double> hole_pressure() const override { return hole_pressure_; }
  std::span<const double> joint_pressure() const override { return joint_pressure_; }
  std::span<const double> hole_gas_volume() const override { return hole_gas_volume_; }
  std::span<const std::int32_t> hole_wetted_joints() const override { return hole_wetted_joints_; }
  /// Checkpoint of the graph grown by the broken joints, the fronts and the last pressures
  /// (gas/constant_front_gas_checkpoint.cpp).
  void save_state(core::CheckpointWriter& writer) const override;
  void load_state(core::CheckpointReader& reader) override;

  /// Time at which the front reaches each joint's midpoint [s] (infinite: not on a gas path yet).
  std::span<const double> joint_arrival() const { return joint_arrival_; }
  std::span<const std::int32_t> hole_group() const override { return hole_group_; }
  std::span<const std::int32_t> joint_group() const override { return joint_group_; }
  /// Total gas content Σμ released so far [m² Pa^{1/γ}] (constant once every hole has started).
  double gas_content() const { return released_content_; }

private:
  static constexpr double infinity = std::numeric_limits<double>::infinity();
  /// Whether a hole releases gas (charged and unlined): the fronts start from these.
  bool emits(std::size_t hole) const { return content_[hole] > 0.0; }
  std::int32_t hole_node(std::size_t hole) const { return topology_.vertex_count + static_cast<std::int32_t>(hole); }
  void add_broken_joints(std::span<const std::uint8_t> joint_broken, std::span<const std::int32_t> broken_list);
  void relax(std::size_t hole, std::vector<std::int32_t>& changed);
  std::int32_t find(std::int32_t node);

  CrackTopology topology_;
  std::vector<HoleCharge> holes_;
  ConstantFrontParameters parameters_;
  std::vector<double> content_;  ///< μ_h = V₀ p_gm^{1/γ} per hole

  // Graph of the gas paths: mesh vertices, then one node per unlined hole joined to its wall at
  // zero distance; edges are broken joints (grown as joints break).
  std::vector<std::vector<std::int32_t>> incident_;  ///< per node: broken joints (≥ 0) or −1 − hole
  std::vector<std::uint8_t> joint_known_;            ///< broken joints already in the graph
  std::vector<std::int32_t> broken_joints_;
  std::vector<std::vector<double>> distance_;  ///< per emitting hole, per node [m]
  std::vector<double> joint_arrival_;

  std::vector<std::int32_t> parent_;  ///< union–find over the nodes, reset each update
  std::vector<double> group_content_, group_volume_, group_fill_pressure_;
  std::vector<std::int32_t> group_joints_;
  std::vector<double> hole_pressure_, joint_pressure_, hole_gas_volume_;
  std::vector<std::int32_t> hole_wetted_joints_;
  std::vector<std::int32_t> hole_group_;
  std::vector<std::int32_t> joint_group_;
  double released_content_ = 0.0;
};

}  // namespace brisance::gas
