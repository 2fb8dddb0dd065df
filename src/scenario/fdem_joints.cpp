// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/fdem_joints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "mesh/joint_insertion.hpp"
#include "scenario/scenario_joints.hpp"

namespace brisance::scenario {
namespace {

/// The chains of the network and each joint's factor: the smallest of the sets whose chains hold it.
FdemJointNetwork network_on_joints(const Scenario& scenario, const std::vector<std::array<std::int32_t, 4>>& joint_nodes,
                                   const std::vector<std::array<std::int32_t, 2>>& joint_triangles,
                                   const std::vector<std::array<std::int32_t, 3>>& original_triangles,
                                   const std::vector<double>& x, const std::vector<double>& y) {
  FdemJointNetwork result;
  result.network = dfn::generate_joints(scenario.joint_sets, fdem_joint_domain(scenario, x, y), joint_network_seed);
  result.chains = fracture::joints_along_traces(joint_nodes, joint_triangles, original_triangles, x, y, result.network.traces);
  result.strength_factor.assign(joint_nodes.size(), 1.0);
  for (const fracture::TraceJoint& found : result.chains) {
    const double factor = result.network.sets[result.network.traces[found.trace].set].strength_factor;
    result.strength_factor[found.joint] = std::min(result.strength_factor[found.joint], factor);
  }
  return result;
}

}  // namespace

dfn::JointDomain fdem_joint_domain(const Scenario& scenario, const std::vector<double>& x, const std::vector<double>& y) {
  const bool rectangle = scenario.domain.kind == mesh::DomainShape::Kind::rectangle;
  // A polygon's joints are traced over the box around its nodes, like a mesh file's.
  if (!scenario.mesh.file && scenario.domain.kind != mesh::DomainShape::Kind::polygon) {
    if (rectangle)
      return dfn::JointDomain::box(-0.5 * scenario.domain.width, -0.5 * scenario.domain.height, 0.5 * scenario.domain.width,
                                   0.5 * scenario.domain.height);
    return dfn::JointDomain::disc(0.0, 0.0, 0.5 * scenario.domain.diameter);
  }
  if (x.empty()) throw InputError(fmt::format("{}: [[joint_set]] in a mesh without nodes", scenario.file.string()));
  const auto [low_x, high_x] = std::minmax_element(x.begin(), x.end());
  const auto [low_y, high_y] = std::minmax_element(y.begin(), y.end());
  if (rectangle) return dfn::JointDomain::box(*low_x, *low_y, *high_x, *high_y);
  return dfn::JointDomain::disc(0.5 * (*low_x + *high_x), 0.5 * (*low_y + *high_y),
                                0.5 * std::max(*high_x - *low_x, *high_y - *low_y));
}

FdemJointNetwork fdem_joint_network(const Scenario& scenario, const mesh::TriangleMesh& mesh) {
  mesh::JointTopology topology;
  const mesh::TriangleMesh split = mesh::split_into_fdem_mesh(mesh, topology);
  return network_on_joints(scenario, topology.nodes, topology.triangles, mesh.triangles, split.x, split.y);
}

FdemJointNetwork fdem_joint_network(const Scenario& scenario, const fdem::Solver& solver) {
  return network_on_joints(scenario, solver.joints().nodes, solver.joints().triangles, solver.original_triangles(),
                           solver.nodes().x0, solver.nodes().y0);
}

}  // namespace brisance::scenario
