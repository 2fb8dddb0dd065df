// SPDX-License-Identifier: GPL-3.0-or-later
/// Detonation gas in the solver: the hole and crack volumes the gas model sees, and the gas
/// pressure on hole walls and crack faces (seed 001 eq. 7; gas/constant_front_gas.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {

namespace {

/// The nodes at the two open ends of a hole wall that does not close (a notch of the outer
/// boundary): the first node of the edge whose start vertex ends no edge, and the last node of the
/// edge whose end vertex starts none; {−1, −1} for a closed wall.
template <class VertexOf>
std::array<std::int32_t, 2> open_ends(const std::vector<std::array<std::int32_t, 2>>& edges, const VertexOf& vertex_of) {
  std::vector<std::int32_t> starts, ends;
  for (const auto& [a, b] : edges) starts.push_back(vertex_of(a)), ends.push_back(vertex_of(b));
  std::sort(starts.begin(), starts.end());
  std::sort(ends.begin(), ends.end());
  std::array<std::int32_t, 2> open{-1, -1};
  for (const auto& [a, b] : edges) {
    if (!std::binary_search(ends.begin(), ends.end(), vertex_of(a))) open[0] = a;
    if (!std::binary_search(starts.begin(), starts.end(), vertex_of(b))) open[1] = b;
  }
  return open[0] >= 0 && open[1] >= 0 ? open : std::array<std::int32_t, 2>{-1, -1};
}

}  // namespace

void Solver::build_gas() {
  if (!setup_.gas) return;
  if (!setup_.fracture || !setup_.contact)
    throw InputError("gas: detonation gas needs [fracture] with contact: it flows through broken joints");
  gas::CrackTopology topology;
  auto vertex_of = [this](std::int32_t node) { return original_triangles_[node / 3][node % 3]; };
  for (const auto& t : original_triangles_)
    topology.vertex_count = std::max({topology.vertex_count, t[0] + 1, t[1] + 1, t[2] + 1});
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    topology.joint_vertices.push_back({vertex_of(joints_.nodes[j][0]), vertex_of(joints_.nodes[j][1])});
    topology.joint_length.push_back(joints_.length[j]);
  }
  std::vector<gas::HoleCharge> charges;
  std::vector<double> initial_volume;
  const mesh::TriangleMesh& mesh = setup_.mesh;
  for (const GasHole& hole : setup_.gas->holes) {
    const std::int32_t group = mesh.find_boundary(hole.boundary);
    const auto load = std::find_if(setup_.loads.begin(), setup_.loads.end(),
                                   [&](const PressureLoad& l) { return l.boundary == hole.boundary && !l.tangential; });
    if (group < 0 || load == setup_.loads.end())
      throw InputError(fmt::format("gas: hole '{}' needs a wall group and a pressure load", hole.boundary));
    gas_hole_load_.push_back(static_cast<std::int32_t>(load - setup_.loads.begin()));
    std::vector<std::array<std::int32_t, 2>> edges;
    std::vector<std::int32_t> vertices;
    for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
      if (mesh.boundary_edge_group[e] != group) continue;
      edges.push_back(mesh.boundary_edges[e]);
      for (const std::int32_t node : mesh.boundary_edges[e]) vertices.push_back(vertex_of(node));
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    topology.hole_vertices.push_back(std::move(vertices));
    // The wall's mean point in the reference configuration: the origin of the hole's area.
    double centre_x = 0.0, centre_y = 0.0;
    for (const auto& [a, b] : edges) centre_x += mesh.x[a] + mesh.x[b], centre_y += mesh.y[a] + mesh.y[b];
    const double count = 2.0 * static_cast<double>(std::max<std::size_t>(edges.size(), 1));
    gas_hole_centre_.push_back({centre_x / count, centre_y / count});
    gas_hole_open_ends_.push_back(open_ends(edges, vertex_of));
    gas_hole_edges_.push_back(std::move(edges));
    initial_volume.push_back(hole_area(gas_hole_edges_.size() - 1));
    charges.push_back(hole.charge);
  }
  gas_hole_volume_ = initial_volume;
  if (setup_.gas->porous_flow) {
    gas::PorousRockTopology rock{joints_.nodes, gas_hole_edges_};
    std::vector<double> fill_density;
    for (const GasHole& hole : setup_.gas->holes) fill_density.push_back(hole.fill_density);
    gas_ = std::make_unique<gas::PorousFlowGas>(*setup_.gas->porous_flow, std::move(rock), std::move(charges),
                                                std::move(fill_density), std::move(initial_volume));
  } else {
    gas_ = std::make_unique<gas::ConstantFrontGas>(std::move(topology), std::move(charges), setup_.gas->parameters,
                                                   std::move(initial_volume));
  }
  load_gas_pressure_.assign(setup_.loads.size(), 0.0);
  joint_volume_.assign(joints_.size(), 0.0);
}

double Solver::hole_area(std::size_t hole) const {
  // The wall's edges run with the rock on their left, so clockwise around the hole: the area is
  // the sum of the triangles from the hole's centre to each edge. Once cracks open at the wall the
  // edges no longer close a polygon (each triangle owns its nodes), and a sum of cross products
  // about any other origin o would be off by o × (the crack openings), which is metres² for a
  // hole metres from the origin; about the centre it is off by the openings' own small wedges.
  auto [centre_x, centre_y] = gas_hole_centre_[hole];
  // An open hole (a slot's notch at its collar): about the middle of the chord across its mouth,
  // which then adds nothing, so the area is the notch's, closed by that chord.
  if (const auto [first, last] = gas_hole_open_ends_[hole]; first >= 0) {
    centre_x = 0.5 * (nodes_.x[first] + nodes_.x[last]);
    centre_y = 0.5 * (nodes_.y[first] + nodes_.y[last]);
  }
  double twice_area = 0.0;
  for (const auto& [a, b] : gas_hole_edges_[hole])
    twice_area -= (nodes_.x[a] - centre_x) * (nodes_.y[b] - centre_y) - (nodes_.x[b] - centre_x) * (nodes_.y[a] - centre_y);
  return 0.5 * twice_area;
}

void Solver::update_gas() {
  gas_force_node_.clear();
  gas_force_x_.clear();
  gas_force_y_.clear();
  if (!gas_ || relaxing_) return;
  const double* x = nodes_.x.data();
  const double* y = nodes_.y.data();
  gas_hole_volume_.resize(gas_hole_edges_.size());
  for (std::size_t h = 0; h < gas_hole_edges_.size(); ++h) gas_hole_volume_[h] = hole_area(h);
  for (const std::int32_t j : broken_joint_list_) {
    // The gap between the faces: quadrilateral a1, a2, b2, b1 (clockwise when open, B being on
    // the right of a1 → a2), area −½ (b2 − a1) × (b1 − a2).
    const auto& n = joints_.nodes[j];
    const double cross = (x[n[3]] - x[n[0]]) * (y[n[2]] - y[n[1]]) - (y[n[3]] - y[n[0]]) * (x[n[2]] - x[n[1]]);
    joint_volume_[j] = std::max(0.0, -0.5 * cross);
  }
  gas_->update({gas_hole_volume_, joint_volume_, joints_.broken, broken_joint_list_, nodes_.x, nodes_.y}, time_);
  for (std::size_t h = 0; h < gas_hole_load_.size(); ++h) load_gas_pressure_[gas_hole_load_[h]] = gas_->hole_pressure()[h];
  const std::span<const double> pressure = gas_->joint_pressure();
  for (const std::int32_t j : broken_joint_list_) {  // only cracks hold gas; ascending, as the forces' order
    if (!(pressure[j] > 0.0)) continue;
    // Each face is pushed back into its triangle: face a1 → a2 of A has L n_out = (dy, −dx);
    // face b1 → b2 of B (B on its right) has L n_out = (−dy, dx). Half to each node.
    const auto& n = joints_.nodes[j];
    const double half = 0.5 * pressure[j];
    const double ax = x[n[1]] - x[n[0]], ay = y[n[1]] - y[n[0]];
    const double bx = x[n[3]] - x[n[2]], by = y[n[3]] - y[n[2]];
    const double force[4][2] = {
        {-half * ay, half * ax}, {-half * ay, half * ax}, {half * by, -half * bx}, {half * by, -half * bx}};
    for (int k = 0; k < 4; ++k) {
      gas_force_node_.push_back(n[k]);
      gas_force_x_.push_back(force[k][0]);
      gas_force_y_.push_back(force[k][1]);
    }
  }
}

bool Solver::add_gas_forces() {
  gas_saved_vx_.resize(gas_force_node_.size());
  gas_saved_vy_.resize(gas_force_node_.size());
  for (std::size_t k = 0; k < gas_force_node_.size(); ++k) {
    const std::int32_t node = gas_force_node_[k];
    contact_fx_[node] += gas_force_x_[k];
    contact_fy_[node] += gas_force_y_[k];
    gas_saved_vx_[k] = nodes_.vx[node];
    gas_saved_vy_[k] = nodes_.vy[node];
  }
  return !gas_force_node_.empty();
}

void Solver::gas_power(double& before, double& after) const {
  for (std::size_t k = 0; k < gas_force_node_.size(); ++k) {
    const std::int32_t node = gas_force_node_[k];
    before += gas_force_x_[k] * gas_saved_vx_[k] + gas_force_y_[k] * gas_saved_vy_[k];
    after += gas_force_x_[k] * nodes_.vx[node] + gas_force_y_[k] * nodes_.vy[node];
  }
}

}  // namespace brisance::fdem
