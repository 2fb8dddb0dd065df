// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The interface between the rock and a detonation-gas model: what the model sees of the rock
/// each step (hole and crack volumes), and what it returns (the pressure on each hole wall and on
/// the faces of each broken joint). Models: ConstantFrontGas (seed 001, gas/constant_front_gas.hpp);
/// the porous-flow model of seed 000 (its flow: gas/porous_flow.hpp) is to slot in behind the same interface.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/checkpoint_archive.hpp"

namespace brisance::gas {

/// The fixed topology the gas can flow through: each joint's two mesh vertices (the vertices of
/// the shared-node mesh before splitting, so that cracks meeting at a vertex connect) and its
/// length, and each hole's wall vertices.
struct CrackTopology {
  std::int32_t vertex_count = 0;
  std::vector<std::array<std::int32_t, 2>> joint_vertices;  ///< per joint
  std::vector<double> joint_length;                         ///< per joint, reference [m]
  std::vector<std::vector<std::int32_t>> hole_vertices;     ///< per hole, its wall vertices
};

/// The rock's state as the gas sees it at one instant, per unit thickness.
struct GasGeometry {
  std::span<const double> hole_volume;         ///< current cross-section area of each hole [m²]
  std::span<const double> joint_volume;        ///< opened area between each joint's faces, ≥ 0 [m²]
  std::span<const std::uint8_t> joint_broken;  ///< 1 for a broken joint (a crack the gas may enter)
  /// Optionally, the broken joints listed in ascending order (exactly those flagged in
  /// joint_broken): a model then visits them instead of scanning every joint each step.
  std::span<const std::int32_t> broken_list = {};
  /// The current node positions [m], for models that place the voids in space (PorousFlowGas).
  std::span<const double> node_x = {}, node_y = {};
};

/// A detonation-gas model. update() is called once per step; the pressures hold until the next call.
class GasModel {
public:
  virtual ~GasModel() = default;
  /// Advances the gas to `time` [s] given the current geometry.
  virtual void update(const GasGeometry& geometry, double time) = 0;
  /// Gas pressure on each hole's wall [Pa] (0 where there is no gas).
  virtual std::span<const double> hole_pressure() const = 0;
  /// Gas pressure on the two faces of each joint [Pa] (0 where the gas has not arrived).
  virtual std::span<const double> joint_pressure() const = 0;
  /// Volume the gas of each hole fills: the hole with the cracks its gas has reached (shared by
  /// holes whose gas has joined) [m²]; 0 where there is no gas.
  virtual std::span<const double> hole_gas_volume() const = 0;
  /// Number of cracks (broken joints) each hole's gas has reached; 0 where there is no gas.
  virtual std::span<const std::int32_t> hole_wetted_joints() const = 0;
  /// Gas group of each hole at the last update (holes whose gas has joined share one), −1 for none.
  virtual std::span<const std::int32_t> hole_group() const = 0;
  /// Gas group of each joint whose faces the gas reached at the last update, −1 for the others.
  virtual std::span<const std::int32_t> joint_group() const = 0;
  /// Writes the state that evolves (checkpoints, core/checkpoint_archive.hpp), in the open section.
  virtual void save_state(core::CheckpointWriter& writer) const = 0;
  /// Reads what save_state wrote into a model built from the same set-up (InputError when it does not match).
  virtual void load_state(core::CheckpointReader& reader) = 0;
};

}  // namespace brisance::gas
