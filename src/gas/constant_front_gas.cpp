// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/constant_front_gas.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace brisance::gas {

ConstantFrontGas::ConstantFrontGas(CrackTopology topology, std::vector<HoleCharge> holes, ConstantFrontParameters parameters,
                                   std::vector<double> initial_hole_volume)
    : topology_(std::move(topology)), holes_(std::move(holes)), parameters_(parameters) {
  const std::size_t hole_count = holes_.size(), joint_count = topology_.joint_vertices.size();
  if (topology_.hole_vertices.size() != hole_count || initial_hole_volume.size() != hole_count ||
      topology_.joint_length.size() != joint_count)
    throw std::invalid_argument("ConstantFrontGas: holes, hole walls, volumes and joint lengths differ in number");
  if (!(parameters_.front_speed > 0.0) || !(parameters_.adiabatic_exponent > 0.0))
    throw std::invalid_argument("ConstantFrontGas: the front speed and the adiabatic exponent must be positive");
  const double inverse_exponent = 1.0 / parameters_.adiabatic_exponent;
  for (std::size_t h = 0; h < hole_count; ++h) {
    if (!(initial_hole_volume[h] > 0.0) || !(holes_[h].fill_pressure >= 0.0))
      throw std::invalid_argument("ConstantFrontGas: hole " + std::to_string(h) +
                                  " needs a positive volume and a non-negative fill pressure");
    // μ = V₀ p_gm^{1/γ}: then p = (μ/V)^γ = p_gm (V₀/V)^γ for the hole alone (eq. 7).
    content_.push_back(holes_[h].liner ? 0.0 : initial_hole_volume[h] * std::pow(holes_[h].fill_pressure, inverse_exponent));
  }
  const std::size_t node_count = static_cast<std::size_t>(topology_.vertex_count) + hole_count;
  incident_.assign(node_count, {});
  for (std::size_t h = 0; h < hole_count; ++h) {
    if (holes_[h].liner) continue;
    for (const std::int32_t v : topology_.hole_vertices[h]) {
      incident_[v].push_back(-1 - static_cast<std::int32_t>(h));
      incident_[hole_node(h)].push_back(-1 - v);  // hole → wall vertex, coded below
    }
  }
  joint_known_.assign(joint_count, 0);
  joint_arrival_.assign(joint_count, infinity);
  distance_.assign(hole_count, {});
  for (std::size_t h = 0; h < hole_count; ++h) {
    if (!emits(h)) continue;
    distance_[h].assign(node_count, infinity);
    distance_[h][hole_node(h)] = 0.0;
    std::vector<std::int32_t> seeds{hole_node(h)};
    relax(h, seeds);
  }
  parent_.resize(node_count);
  group_content_.assign(node_count, 0.0);
  group_volume_.assign(node_count, 0.0);
  group_joints_.assign(node_count, 0);
  group_fill_pressure_.assign(node_count, 0.0);
  hole_pressure_.assign(hole_count, 0.0);
  hole_gas_volume_.assign(hole_count, 0.0);
  hole_wetted_joints_.assign(hole_count, 0);
  joint_pressure_.assign(joint_count, 0.0);
  hole_group_.assign(hole_count, -1);
  joint_group_.assign(joint_count, -1);
}

void ConstantFrontGas::relax(std::size_t hole, std::vector<std::int32_t>& seeds) {
  // Dijkstra from the nodes whose distance just fell; adding edges only shortens paths, so
  // starting from those nodes updates every distance that changes.
  std::vector<double>& distance = distance_[hole];
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (const std::int32_t node : seeds) queue.push({distance[node], node});
  const std::int32_t vertex_count = topology_.vertex_count;
  while (!queue.empty()) {
    const auto [here, node] = queue.top();
    queue.pop();
    if (here > distance[node]) continue;
    for (const std::int32_t code : incident_[node]) {
      // A vertex lists broken joints (≥ 0) and its holes (−1 − h); a hole node lists its wall (−1 − v).
      std::int32_t next;
      double length = 0.0;
      if (node >= vertex_count) {
        next = -1 - code;
      } else if (code < 0) {
        next = vertex_count + (-1 - code);
      } else {
        const auto& ends = topology_.joint_vertices[code];
        next = ends[0] == node ? ends[1] : ends[0];
        length = topology_.joint_length[code];
      }
      if (here + length < distance[next]) {
        distance[next] = here + length;
        queue.push({distance[next], next});
      }
    }
  }
}

void ConstantFrontGas::add_broken_joints(std::span<const std::uint8_t> joint_broken, std::span<const std::int32_t> broken_list) {
  // The new cracks in ascending order, from the list when given (a few thousand) rather than the
  // flags of every joint (hundreds of thousands on a fine mesh, every step).
  std::vector<std::int32_t> added;
  auto consider = [&](std::size_t j) {
    if (joint_broken[j] && !joint_known_[j]) {
      joint_known_[j] = 1;
      added.push_back(static_cast<std::int32_t>(j));
    }
  };
  if (broken_list.empty()) {
    for (std::size_t j = 0; j < joint_broken.size(); ++j) consider(j);
  } else if (broken_list.size() > broken_joints_.size()) {
    for (const std::int32_t j : broken_list) consider(static_cast<std::size_t>(j));
  }
  if (added.empty()) return;
  for (const std::int32_t j : added) {
    broken_joints_.push_back(j);
    for (const std::int32_t v : topology_.joint_vertices[j]) incident_[v].push_back(j);
  }
  for (std::size_t h = 0; h < holes_.size(); ++h) {
    if (!emits(h)) continue;
    std::vector<double>& distance = distance_[h];
    std::vector<std::int32_t> seeds;
    for (const std::int32_t j : added) {
      const auto [a, b] = topology_.joint_vertices[j];
      const double length = topology_.joint_length[j];
      if (distance[a] + length < distance[b]) distance[b] = distance[a] + length, seeds.push_back(b);
      if (distance[b] + length < distance[a]) distance[a] = distance[b] + length, seeds.push_back(a);
    }
    relax(h, seeds);
  }
  // Arrival at a joint's midpoint: the earliest over the charged holes of t_h + (distance to its nearer end + L/2)/c_f.
  for (const std::int32_t j : broken_joints_) {
    const auto [a, b] = topology_.joint_vertices[j];
    double arrival = infinity;
    for (std::size_t h = 0; h < holes_.size(); ++h) {
      if (!emits(h)) continue;
      const double path = std::min(distance_[h][a], distance_[h][b]) + 0.5 * topology_.joint_length[j];
      arrival = std::min(arrival, holes_[h].start_time + path / parameters_.front_speed);
    }
    joint_arrival_[j] = arrival;
  }
}

std::int32_t ConstantFrontGas::find(std::int32_t node) {
  while (parent_[node] != node) node = parent_[node] = parent_[parent_[node]];
  return node;
}

void ConstantFrontGas::update(const GasGeometry& geometry, double time) {
  if (geometry.hole_volume.size() != holes_.size() || geometry.joint_volume.size() != joint_known_.size() ||
      geometry.joint_broken.size() != joint_known_.size())
    throw std::invalid_argument("ConstantFrontGas::update: the geometry does not match the topology");
  add_broken_joints(geometry.joint_broken, geometry.broken_list);

  // Groups: unlined holes with their walls, and the cracks behind the front, joined at vertices.
  // Only these nodes are ever united or looked up, so only they need resetting.
  auto reset = [this](std::int32_t node) { parent_[node] = node; };
  for (std::size_t h = 0; h < holes_.size(); ++h) {
    reset(hole_node(h));
    for (const std::int32_t v : topology_.hole_vertices[h]) reset(v);
  }
  for (const std::int32_t j : broken_joints_) reset(topology_.joint_vertices[j][0]), reset(topology_.joint_vertices[j][1]);
  auto unite = [this](std::int32_t a, std::int32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  };
  for (std::size_t h = 0; h < holes_.size(); ++h)
    if (!holes_[h].liner)
      for (const std::int32_t v : topology_.hole_vertices[h]) unite(hole_node(h), v);
  for (const std::int32_t j : broken_joints_)
    if (joint_arrival_[j] <= time) unite(topology_.joint_vertices[j][0], topology_.joint_vertices[j][1]);

  // Gas content and volume per group; then p = (Σμ/ΣV)^γ.
  std::vector<std::int32_t> roots;
  auto add = [&](std::int32_t root, double content, double volume, std::int32_t joints, double fill_pressure) {
    if (group_content_[root] == 0.0 && group_volume_[root] == 0.0 && group_joints_[root] == 0) roots.push_back(root);
    group_content_[root] += content;
    group_volume_[root] += volume;
    group_joints_[root] += joints;
    group_fill_pressure_[root] = std::max(group_fill_pressure_[root], fill_pressure);
  };
  released_content_ = 0.0;
  for (std::size_t h = 0; h < holes_.size(); ++h) {
    if (holes_[h].liner) continue;
    const double content = time >= holes_[h].start_time ? content_[h] : 0.0;
    released_content_ += content;
    add(find(hole_node(h)), content, geometry.hole_volume[h], 0, content > 0.0 ? holes_[h].fill_pressure : 0.0);
  }
  for (const std::int32_t j : broken_joints_)
    if (joint_arrival_[j] <= time)
      add(find(topology_.joint_vertices[j][0]), 0.0, std::max(0.0, geometry.joint_volume[j]), 1, 0.0);
  // The products only expand from the filled hole (seed 001 eq. 7 describes the decay from p_gm):
  // the pressure is capped at the group's largest fill pressure, i.e. V is taken as at least the
  // volume the gas filled at p_gm. Without the cap, wall fragments that the rebound throws into a
  // hole shrink the wall polygon's area, the pressure on their wall faces rises as V^-γ and pushes
  // them further in: a runaway (seen near a free face without in-situ stress, 11 GPa at 0.23 ms).
  auto pressure = [&](std::int32_t root) {
    const double content = group_content_[root], volume = group_volume_[root];
    if (!(content > 0.0 && volume > 0.0)) return 0.0;
    return std::min(std::pow(content / volume, parameters_.adiabatic_exponent), group_fill_pressure_[root]);
  };
  for (std::size_t h = 0; h < holes_.size(); ++h) {
    hole_pressure_[h] = hole_gas_volume_[h] = 0.0;
    hole_wetted_joints_[h] = 0;
    hole_group_[h] = -1;
    if (holes_[h].liner) continue;
    const std::int32_t root = find(hole_node(h));
    hole_pressure_[h] = pressure(root);
    if (group_content_[root] > 0.0) {
      hole_group_[h] = root;
      hole_gas_volume_[h] = group_volume_[root];
      hole_wetted_joints_[h] = group_joints_[root];
    }
  }
  for (const std::int32_t j : broken_joints_) {
    const bool wetted = joint_arrival_[j] <= time;
    const std::int32_t root = wetted ? find(topology_.joint_vertices[j][0]) : -1;
    joint_pressure_[j] = wetted ? pressure(root) : 0.0;
    // A wetted crack whose group holds no gas (e.g. one reached from a hole whose charge has not
    // started) belongs to no hole's gas.
    joint_group_[j] = wetted && group_content_[root] > 0.0 ? root : -1;
  }
  for (const std::int32_t root : roots)
    group_content_[root] = group_volume_[root] = group_fill_pressure_[root] = 0.0, group_joints_[root] = 0;
}

}  // namespace brisance::gas
