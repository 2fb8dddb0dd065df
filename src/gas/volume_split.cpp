// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/volume_split.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace brisance::gas {

std::vector<GasVolumeParts> split_gas_volume(const GasModel& gas, std::span<const double> hole_volume,
                                             std::span<const double> joint_volume,
                                             std::span<const std::uint8_t> joint_in_crushed_zone) {
  const std::span<const std::int32_t> hole_group = gas.hole_group(), joint_group = gas.joint_group();
  if (hole_volume.size() != hole_group.size() || joint_volume.size() != joint_group.size() ||
      joint_in_crushed_zone.size() != joint_group.size())
    throw std::invalid_argument("split_gas_volume: hole or joint counts differ from the gas model's");
  // Parts per gas group, then each hole takes its group's.
  std::unordered_map<std::int32_t, GasVolumeParts> groups;
  for (std::size_t h = 0; h < hole_group.size(); ++h)
    if (hole_group[h] >= 0) groups[hole_group[h]].hole += hole_volume[h];
  for (std::size_t j = 0; j < joint_group.size(); ++j) {
    if (joint_group[j] < 0) continue;
    const auto found = groups.find(joint_group[j]);
    if (found == groups.end()) continue;  // gas from no hole (cannot happen: a wetted group holds a hole)
    (joint_in_crushed_zone[j] ? found->second.crushed_zone : found->second.cracks) += std::max(0.0, joint_volume[j]);
  }
  std::vector<GasVolumeParts> parts(hole_group.size());
  for (std::size_t h = 0; h < hole_group.size(); ++h)
    if (hole_group[h] >= 0) parts[h] = groups[hole_group[h]];
  return parts;
}

}  // namespace brisance::gas
