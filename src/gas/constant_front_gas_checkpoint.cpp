// SPDX-License-Identifier: GPL-3.0-or-later
/// Checkpoint of the constant-front gas model (core/checkpoint_archive.hpp).
#include <cstdint>

#include "gas/constant_front_gas.hpp"

namespace brisance::gas {

void ConstantFrontGas::save_state(core::CheckpointWriter& writer) const {
  // Not saved: topology_, holes_, parameters_ and content_ (the set-up); parent_ and the group_
  // arrays (scratch of update(): reset at its start, zeroed again at its end).
  writer.write(incident_);
  writer.write(joint_known_);
  writer.write(broken_joints_);
  writer.write(distance_);
  writer.write(joint_arrival_);
  writer.write(hole_pressure_);
  writer.write(joint_pressure_);
  writer.write(hole_gas_volume_);
  writer.write(hole_wetted_joints_);
  writer.write(hole_group_);
  writer.write(joint_group_);
  writer.write(released_content_);
}

void ConstantFrontGas::load_state(core::CheckpointReader& reader) {
  const std::size_t hole_count = holes_.size(), joint_count = topology_.joint_vertices.size();
  const std::size_t node_count = static_cast<std::size_t>(topology_.vertex_count) + hole_count;
  const auto vertices = static_cast<std::int64_t>(topology_.vertex_count);
  const auto holes = static_cast<std::int64_t>(hole_count), joints = static_cast<std::int64_t>(joint_count);

  std::vector<std::vector<std::int32_t>> incident;
  reader.read(incident, node_count, "gas graph nodes");
  // The codes index the topology in relax(): a vertex lists joints (>= 0) and holes (-1 - h), a
  // hole node its wall vertices (-1 - v).
  for (std::size_t node = 0; node < node_count; ++node)
    for (const std::int32_t code : incident[node]) {
      const bool valid = node < static_cast<std::size_t>(vertices)
                             ? (code >= 0 ? code < joints : -1 - static_cast<std::int64_t>(code) < holes)
                             : code < 0 && -1 - static_cast<std::int64_t>(code) < vertices;
      if (!valid) reader.fail("gas graph: an edge outside the model's joints, holes or vertices");
    }
  std::vector<std::uint8_t> joint_known;
  reader.read(joint_known, joint_count, "gas joints in the graph");
  std::vector<std::int32_t> broken_joints;
  reader.read(broken_joints, "gas broken joints");
  for (const std::int32_t j : broken_joints)
    if (j < 0 || j >= joints) reader.fail("gas broken joints: a joint outside the model");
  std::vector<std::vector<double>> distance;
  reader.read(distance, hole_count, "gas hole distances");
  for (std::size_t h = 0; h < hole_count; ++h)
    reader.expect_count(distance[h].size(), emits(h) ? node_count : 0, "gas distances of a hole");
  std::vector<double> joint_arrival, hole_pressure, joint_pressure, hole_gas_volume;
  std::vector<std::int32_t> hole_wetted_joints, hole_group, joint_group;
  reader.read(joint_arrival, joint_count, "gas joint arrival times");
  reader.read(hole_pressure, hole_count, "gas hole pressures");
  reader.read(joint_pressure, joint_count, "gas joint pressures");
  reader.read(hole_gas_volume, hole_count, "gas hole volumes");
  reader.read(hole_wetted_joints, hole_count, "gas wetted joint counts");
  reader.read(hole_group, hole_count, "gas hole groups");
  for (const std::int32_t group : hole_group)
    if (group < -1 || group >= static_cast<std::int64_t>(node_count)) reader.fail("gas hole groups: a group outside the graph");
  reader.read(joint_group, joint_count, "gas joint groups");
  for (const std::int32_t group : joint_group)
    if (group < -1 || group >= static_cast<std::int64_t>(node_count)) reader.fail("gas joint groups: a group outside the graph");
  const auto released_content = reader.read<double>("gas released content");

  incident_ = std::move(incident);
  joint_known_ = std::move(joint_known);
  broken_joints_ = std::move(broken_joints);
  distance_ = std::move(distance);
  joint_arrival_ = std::move(joint_arrival);
  hole_pressure_ = std::move(hole_pressure);
  joint_pressure_ = std::move(joint_pressure);
  hole_gas_volume_ = std::move(hole_gas_volume);
  hole_wetted_joints_ = std::move(hole_wetted_joints);
  hole_group_ = std::move(hole_group);
  joint_group_ = std::move(joint_group);
  released_content_ = released_content;
}

}  // namespace brisance::gas
