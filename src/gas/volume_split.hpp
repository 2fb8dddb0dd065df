// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Where the gas of each hole is: the volume V of seed 001 eq. 7 that it fills, split into the
/// hole itself, the cracks of the crushed zone around it, and the cracks beyond.
///
/// V is the hole's current area plus the opened area of every crack the front has reached
/// (gas/constant_front_gas.hpp; seed 001 eq. 7 and the paragraph after it: "V is the volume of
/// the borehole and the cracks that the gas has penetrated"; Munjiza et al. 2000, Munjiza 2004
/// ch. 8). No separate crushed-zone term is added: the crushed zone's volume is the opening of its
/// broken joints, already in V. The split only says where that volume is.
#include <cstdint>
#include <span>
#include <vector>

#include "gas/gas_model.hpp"

namespace brisance::gas {

/// The parts of the volume one hole's gas fills, per unit thickness [m²]; they add up to
/// GasModel::hole_gas_volume(). Holes whose gas has joined report the same shared parts.
struct GasVolumeParts {
  double hole = 0.0;          ///< the areas of the holes in the gas group
  double crushed_zone = 0.0;  ///< the opening of reached cracks inside a crushed zone
  double cracks = 0.0;        ///< the opening of the reached cracks beyond
};

/// Splits each hole's gas volume at the model's last update. `hole_volume` and `joint_volume` are
/// the volumes that update saw (negative openings count as 0, as there); `joint_in_crushed_zone`
/// flags each joint that lies in a crushed zone. Throws std::invalid_argument on mismatched sizes.
std::vector<GasVolumeParts> split_gas_volume(const GasModel& gas, std::span<const double> hole_volume,
                                             std::span<const double> joint_volume,
                                             std::span<const std::uint8_t> joint_in_crushed_zone);

}  // namespace brisance::gas
