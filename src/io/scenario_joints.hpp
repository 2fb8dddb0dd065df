// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The [[joint_set]] tables of a scenario: joint sets of a discrete fracture network
/// (dfn/joint_network.hpp; seed 004 Table 2), their declarations and their reading.
#include <vector>

#include "dfn/joint_network.hpp"
#include "io/parameters.hpp"

namespace brisance::io {

/// Declares the joint_set[] keys (type, unit, default, doc) in the scenario schema.
void declare_joint_set_keys(ParameterSchema& schema);

/// The [[joint_set]] tables in file order, each checked (InputError naming file, line and key).
std::vector<dfn::JointSetSpec> read_joint_sets(const ScenarioDocument& document);

/// The seed of the whole network (each set's own `seed` is mixed with it and the set's index).
inline constexpr std::uint64_t joint_network_seed = 0;

}  // namespace brisance::io
