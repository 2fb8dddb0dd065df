// SPDX-License-Identifier: GPL-3.0-or-later
#include "fdem/solver.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "fdem/axisymmetric_kernel.hpp"

namespace brisance::fdem {
namespace {

/// When a travelling detonation reaches a wall edge [s after the load's start], or +∞ when the
/// edge's midpoint lies beyond the column (ChargeColumn). The column's ends are included within
/// a millionth of its length, so that the end faces of a slot's charge are loaded.
double column_arrival(const ChargeColumn& column, const mesh::TriangleMesh& mesh, const std::array<std::int32_t, 2>& edge) {
  const double mid_x = 0.5 * (mesh.x[edge[0]] + mesh.x[edge[1]]), mid_y = 0.5 * (mesh.y[edge[0]] + mesh.y[edge[1]]);
  const double along = (mid_x - column.origin_x) * column.direction_x + (mid_y - column.origin_y) * column.direction_y;
  const double tolerance = 1e-6 * column.length;
  if (along < -tolerance || along > column.length + tolerance) return std::numeric_limits<double>::infinity();
  return column.detonation_velocity > 0.0 ? std::clamp(along, 0.0, column.length) / column.detonation_velocity : 0.0;
}

}  // namespace

Solver::Solver(ModelSetup setup) : setup_(std::move(setup)) {
  const std::string_view problem = material::elastic_material_problem(setup_.rock);
  if (!problem.empty()) throw InputError(fmt::format("rock: {}", problem));
  lambda_ = setup_.rock.lame_lambda();
  mu_ = setup_.rock.shear_modulus();
  mesh::JointTopology topology;
  original_triangles_ = setup_.mesh.triangles;
  if (setup_.fracture) setup_.mesh = mesh::split_into_fdem_mesh(setup_.mesh, topology);
  build_nodes_and_triangles();
  if (setup_.fracture) joints_ = fracture::make_joint_set(topology, setup_.mesh.x, setup_.mesh.y, *setup_.fracture);
  build_rankine();
  build_joints();
  build_boundary_conditions();
  build_axisymmetry();
  build_contact();
  build_gas();

  build_gravity();

  compute_stable_time_step();
  time_step_ = stable_.critical * 0.5;
  // A velocity of ten P-wave speeds means strains of order ten: the run has blown up.
  const double limit = 10.0 * setup_.rock.p_wave_speed();
  speed_limit_squared_ = limit * limit;
}

void Solver::build_nodes_and_triangles() {
  const mesh::TriangleMesh& mesh = setup_.mesh;
  const std::size_t node_count = mesh.node_count();
  nodes_.x = mesh.x;
  nodes_.y = mesh.y;
  nodes_.x0 = mesh.x;
  nodes_.y0 = mesh.y;
  nodes_.vx.assign(node_count, 0.0);
  nodes_.vy.assign(node_count, 0.0);
  nodes_.mass.assign(node_count, 0.0);
  triangles_ = mesh.triangles;
  references_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& n = triangles_[t];
    references_[t] = make_triangle_reference(mesh.x[n[0]], mesh.y[n[0]], mesh.x[n[1]], mesh.y[n[1]], mesh.x[n[2]], mesh.y[n[2]]);
    // Lumped mass: a third of the triangle's mass to each of its nodes.
    const double third = setup_.rock.density * references_[t].area / 3.0;
    for (int k = 0; k < 3; ++k) nodes_.mass[n[k]] += third;
  }
  const std::size_t triangle_count = triangles_.size();
  reference_components_.resize(5 * triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const TriangleReference& r = references_[t];
    const double components[5] = {r.inverse00, r.inverse01, r.inverse10, r.inverse11, r.area};
    for (std::size_t c = 0; c < 5; ++c) reference_components_[c * triangle_count + t] = components[c];
  }
  owned_nodes_ = true;
  for (std::size_t t = 0; t < triangles_.size() && owned_nodes_; ++t)
    for (int k = 0; k < 3; ++k) owned_nodes_ = owned_nodes_ && triangles_[t][k] == static_cast<std::int32_t>(3 * t + k);
  nodes_.inverse_mass.resize(node_count);
  for (std::size_t i = 0; i < node_count; ++i) {
    if (!(nodes_.mass[i] > 0.0))
      throw InputError(fmt::format("mesh: node {} at ({}, {}) belongs to no triangle", i, mesh.x[i], mesh.y[i]));
    nodes_.inverse_mass[i] = 1.0 / nodes_.mass[i];
  }
}

void Solver::build_joints() {
  const std::size_t node_count = nodes_.size();
  const std::size_t triangle_slots = 3 * triangles_.size();
  // Gather table over all force slots: 3 per triangle, then 4 per joint, corner-major (corner k of
  // triangle t at slot kT + t; corner k = a1, a2, b1, b2 of joint j at slot 3T + kJ + j).
  // The table is padded to the largest count (ELLPACK) and stored slot-major, gather_slots_[s·N + i],
  // so that the node loop vectorises; padding points at a last slot that stays zero.
  const std::size_t slot_total = triangle_slots + 4 * joints_.size();
  std::vector<std::int32_t> slot_count(node_count, 0);
  for (const auto& n : triangles_)
    for (int k = 0; k < 3; ++k) ++slot_count[n[k]];
  for (const auto& n : joints_.nodes)
    for (int k = 0; k < 4; ++k) ++slot_count[n[k]];
  gather_width_ = padded_gather_width(*std::max_element(slot_count.begin(), slot_count.end()));
  gather_slots_.assign(static_cast<std::size_t>(gather_width_) * node_count, static_cast<std::int32_t>(slot_total));
  std::vector<std::size_t> fill(node_count, 0);
  auto add_slot = [&](std::int32_t node, std::size_t slot) {
    gather_slots_[fill[node]++ * node_count + node] = static_cast<std::int32_t>(slot);
  };
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) add_slot(triangles_[t][k], k * triangles_.size() + t);
  for (std::size_t j = 0; j < joints_.size(); ++j)
    for (std::size_t k = 0; k < 4; ++k) add_slot(joints_.nodes[j][k], triangle_slots + k * joints_.size() + j);
  slot_fx_.assign(slot_total + 1, 0.0);
  slot_fy_.assign(slot_fx_.size(), 0.0);
  joint_slow_.assign(joints_.size(), 0);
  uniform_joint_strength_ = std::all_of(joints_.strength.begin(), joints_.strength.end(), [&](const auto& s) {
    const auto& first = joints_.strength.front();
    return s.tensile_strength == first.tensile_strength && s.cohesion == first.cohesion && s.tan_friction == first.tan_friction;
  });
  if (setup_.damping_ratio > 0.0) {
    // η = k_μ 2 h √(E ρ) with the element size h = √(2 A₀), or the one damping_length.
    viscosity_.resize(triangles_.size());
    const double impedance = std::sqrt(setup_.rock.youngs_modulus * setup_.rock.density);
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      const double length = setup_.damping_length > 0.0 ? setup_.damping_length : std::sqrt(2.0 * references_[t].area);
      viscosity_[t] = setup_.damping_ratio * 2.0 * length * impedance;
    }
  }
}

void Solver::build_boundary_conditions() {
  const mesh::TriangleMesh& mesh = setup_.mesh;
  const std::size_t node_count = mesh.node_count();
  const double rho = setup_.rock.density;
  const double impedance_p = rho * setup_.rock.p_wave_speed(), impedance_s = rho * setup_.rock.s_wave_speed();

  // Per node: fixed flag and the constrained directions collected from each group.
  std::vector<char> fixed(node_count, 0);
  std::vector<std::vector<std::array<double, 2>>> directions(node_count);
  std::vector<std::array<double, 3>> dashpot(node_count, {0.0, 0.0, 0.0});
  std::vector<char> has_dashpot(node_count, 0);

  for (const auto& [group_name, kind] : setup_.boundaries) {
    const std::int32_t group = mesh.find_boundary(group_name);
    if (group < 0) throw InputError(fmt::format("boundary: the mesh has no boundary named '{}'", group_name));
    if (kind == core::BoundaryKind::free) continue;
    // Roller normals are averaged over the group's edges at each node, so a curved boundary
    // constrains its smooth normal and not two slightly different directions.
    std::vector<std::array<double, 2>> normal_sum(kind == core::BoundaryKind::roller ? node_count : 0, {0.0, 0.0});
    std::vector<std::int32_t> group_nodes;
    for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
      if (mesh.boundary_edge_group[e] != group) continue;
      const auto [a, b] = mesh.boundary_edges[e];
      const double dx = mesh.x[b] - mesh.x[a], dy = mesh.y[b] - mesh.y[a];
      const double length = std::hypot(dx, dy);
      const double nx = dy / length, ny = -dx / length;  // outward normal, rock on the left
      group_nodes.push_back(a);
      group_nodes.push_back(b);
      switch (kind) {
        case core::BoundaryKind::fixed: fixed[a] = fixed[b] = 1; break;
        case core::BoundaryKind::roller:
          for (auto node : {a, b}) normal_sum[node] = {normal_sum[node][0] + nx * length, normal_sum[node][1] + ny * length};
          break;
        case core::BoundaryKind::fixed_x:
          directions[a].push_back({1.0, 0.0});
          directions[b].push_back({1.0, 0.0});
          break;
        case core::BoundaryKind::fixed_y:
          directions[a].push_back({0.0, 1.0});
          directions[b].push_back({0.0, 1.0});
          break;
        case core::BoundaryKind::non_reflecting: {
          // Lumped dashpot matrix (L/2)(ρ c_p n nᵀ + ρ c_s s sᵀ) to each end node.
          const double half = 0.5 * length;
          const double cxx = half * (impedance_p * nx * nx + impedance_s * ny * ny);
          const double cyy = half * (impedance_p * ny * ny + impedance_s * nx * nx);
          const double cxy = half * (impedance_p - impedance_s) * nx * ny;
          for (auto node : {a, b}) {
            dashpot[node] = {dashpot[node][0] + cxx, dashpot[node][1] + cxy, dashpot[node][2] + cyy};
            has_dashpot[node] = 1;
          }
          break;
        }
        case core::BoundaryKind::free: break;
      }
    }
    if (kind == core::BoundaryKind::roller) {
      std::sort(group_nodes.begin(), group_nodes.end());
      group_nodes.erase(std::unique(group_nodes.begin(), group_nodes.end()), group_nodes.end());
      for (auto node : group_nodes) {
        const double norm = std::hypot(normal_sum[node][0], normal_sum[node][1]);
        directions[node].push_back({normal_sum[node][0] / norm, normal_sum[node][1] / norm});
      }
    }
  }

  for (std::size_t i = 0; i < node_count; ++i) {
    const auto node = static_cast<std::int32_t>(i);
    if (has_dashpot[i]) dashpots_.push_back({node, dashpot[i][0], dashpot[i][1], dashpot[i][2]});
    if (fixed[i]) {
      constraints_.push_back({node, true, 0.0, 0.0});
      continue;
    }
    if (directions[i].empty()) continue;
    const auto first = directions[i][0];
    bool independent = false;  // two non-parallel constrained directions fix the node
    for (const auto& d : directions[i]) independent |= std::abs(first[0] * d[1] - first[1] * d[0]) > 1e-6;
    constraints_.push_back({node, independent, first[0], first[1]});
  }

  for (const KinematicBody& body : setup_.kinematic_bodies) {
    auto& body_nodes = body_nodes_.emplace_back();
    for (const std::int32_t t : body.triangles)
      for (const std::int32_t node : triangles_.at(static_cast<std::size_t>(t))) body_nodes.push_back(node);
    std::sort(body_nodes.begin(), body_nodes.end());
    body_nodes.erase(std::unique(body_nodes.begin(), body_nodes.end()), body_nodes.end());
    for (const std::int32_t node : body_nodes) nodes_.vx[node] = body.velocity_x, nodes_.vy[node] = body.velocity_y;
  }
  body_forces_.assign(body_nodes_.size(), {0.0, 0.0});

  // Pressure loads: collect the loaded nodes once; edges refer to them by local index.
  node_to_loaded_.assign(node_count, -1);
  for (const PressureLoad& load : setup_.loads) {
    auto& edges = load_edges_.emplace_back();
    auto& arrival = load_edge_arrival_.emplace_back();
    const std::int32_t group = mesh.find_boundary(load.boundary);
    if (group < 0) throw InputError(fmt::format("load: the mesh has no boundary named '{}'", load.boundary));
    for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
      if (mesh.boundary_edge_group[e] != group) continue;
      const auto& edge = mesh.boundary_edges[e];
      std::array<std::int32_t, 2> local{};
      for (int k = 0; k < 2; ++k) {
        if (node_to_loaded_[edge[k]] < 0) {
          node_to_loaded_[edge[k]] = static_cast<std::int32_t>(loaded_nodes_.size());
          loaded_nodes_.push_back(edge[k]);
        }
        local[k] = node_to_loaded_[edge[k]];
      }
      edges.push_back(local);
      if (load.column) arrival.push_back(load.start_time + column_arrival(*load.column, mesh, edge));
    }
  }
  load_fx_.assign(loaded_nodes_.size(), 0.0);
  load_fy_.assign(loaded_nodes_.size(), 0.0);
  saved_vx_.assign(loaded_nodes_.size() + dashpots_.size(), 0.0);
  saved_vy_.assign(loaded_nodes_.size() + dashpots_.size(), 0.0);
}

void Solver::apply_external_loads() {
  std::fill(load_fx_.begin(), load_fx_.end(), 0.0);
  std::fill(load_fy_.begin(), load_fy_.end(), 0.0);
  if (relaxing_) return;  // the holes stay unloaded while the in-situ stress settles
  for (std::size_t l = 0; l < setup_.loads.size(); ++l) {
    const PressureLoad& load = setup_.loads[l];
    // The wall of a gas hole carries the larger of its pulse and the gas pressure (a side's load,
    // without gas, may pull).
    const bool gas_hole = !load_gas_pressure_.empty();
    const auto with_gas = [&](double pulse) { return gas_hole ? std::max(pulse, load_gas_pressure_[l]) : pulse; };
    const double uniform = with_gas(explosive::evaluate(load.history, time_ - load.start_time));
    if (!load.column && uniform == 0.0) continue;
    const auto& arrival = load_edge_arrival_[l];
    for (std::size_t e = 0; e < load_edges_[l].size(); ++e) {
      const auto [a, b] = load_edges_[l][e];
      // A travelling detonation reaches each edge at its own time (never, beyond the column).
      const double pressure =
          !load.column ? uniform
                       : with_gas(std::isfinite(arrival[e]) ? explosive::evaluate(load.history, time_ - arrival[e]) : 0.0);
      if (pressure == 0.0) continue;
      const std::int32_t na = loaded_nodes_[a], nb = loaded_nodes_[b];
      // Force −p n L split equally: with n L = (dy, −dx) the pressure pushes into the rock;
      // a tangential traction acts along s L = (dx, dy).
      const double dx = nodes_.x[nb] - nodes_.x[na], dy = nodes_.y[nb] - nodes_.y[na];
      // Axisymmetric: per radian, on the ring of the edge's midpoint radius.
      const double half = triangle_radius_.empty() ? 0.5 * pressure : 0.25 * pressure * (nodes_.x[na] + nodes_.x[nb]);
      const double fx = load.tangential ? half * dx : -half * dy;
      const double fy = load.tangential ? half * dy : half * dx;
      load_fx_[a] += fx;
      load_fy_[a] += fy;
      load_fx_[b] += fx;
      load_fy_[b] += fy;
    }
  }
}

void Solver::save_velocities(bool energy_step) {
  const std::size_t loaded = loaded_nodes_.size();
  for (std::size_t i = 0; i < loaded; ++i) {
    saved_vx_[i] = nodes_.vx[loaded_nodes_[i]];
    saved_vy_[i] = nodes_.vy[loaded_nodes_[i]];
  }
  for (std::size_t i = 0; i < dashpots_.size(); ++i) {
    saved_vx_[loaded + i] = nodes_.vx[dashpots_[i].node];
    saved_vy_[loaded + i] = nodes_.vy[dashpots_[i].node];
  }
  for (std::size_t i = 0; i < static_forces_.size(); ++i) {
    static_saved_vx_[i] = nodes_.vx[static_forces_[i].node];
    static_saved_vy_[i] = nodes_.vy[static_forces_[i].node];
  }
  if (energy_step || relaxing_) {
    previous_vx_ = nodes_.vx;
    previous_vy_ = nodes_.vy;
  }
}

void Solver::set_velocity(std::int32_t node, double new_vx, double new_vy) {
  // Each correction moves the position by Δt times its velocity change.
  nodes_.x[node] += time_step_ * (new_vx - nodes_.vx[node]);
  nodes_.y[node] += time_step_ * (new_vy - nodes_.vy[node]);
  nodes_.vx[node] = new_vx;
  nodes_.vy[node] = new_vy;
  // The step's node loop checked the motion before this correction.
  if (contact_search_ && !contact_moved_)
    contact_moved_ = contact_search_->moved_in_range(nodes_.x.data(), nodes_.y.data(), node, node + 1);
}

double Solver::apply_boundary_velocities(double dt, double& damping_power) {
  const std::size_t loaded = loaded_nodes_.size();
  // Not __restrict: set_velocity writes the velocities these read.
  const double* vx = nodes_.vx.data();
  const double* vy = nodes_.vy.data();
  const double* inverse_mass = nodes_.inverse_mass.data();
  for (std::size_t i = 0; i < loaded; ++i) {
    const std::int32_t node = loaded_nodes_[i];
    set_velocity(node, vx[node] + dt * load_fx_[i] * inverse_mass[node], vy[node] + dt * load_fy_[i] * inverse_mass[node]);
  }
  const double scale = static_force_scale_;
  for (const StaticNodalForce& force : static_forces_) {
    const std::int32_t node = force.node;
    set_velocity(node, vx[node] + dt * scale * force.fx * inverse_mass[node],
                 vy[node] + dt * scale * force.fy * inverse_mass[node]);
  }
  // Relaxation damping acts on the explicit velocity of all the forces above, so that v = 0 exactly
  // where they balance; it dissipates like element damping (damping_power is minus that rate).
  if (relaxing_ && mass_damping_rate_ > 0.0) damping_power -= apply_mass_damping(dt) / dt;
  for (std::size_t i = 0; i < dashpots_.size(); ++i) {
    // (M/Δt + C/2) v⁺ = (M/Δt − C/2) v⁻ + f, with M/Δt (v_explicit − v⁻) = f already in vx.
    const DashpotNode& d = dashpots_[i];
    const double old_vx = saved_vx_[loaded + i], old_vy = saved_vy_[loaded + i];
    const double m = nodes_.mass[d.node] / dt;
    const double rhs_x = m * vx[d.node] - 0.5 * (d.cxx * old_vx + d.cxy * old_vy);
    const double rhs_y = m * vy[d.node] - 0.5 * (d.cxy * old_vx + d.cyy * old_vy);
    const double a00 = m + 0.5 * d.cxx, a01 = 0.5 * d.cxy, a11 = m + 0.5 * d.cyy;
    const double inverse_determinant = 1.0 / (a00 * a11 - a01 * a01);
    set_velocity(d.node, (a11 * rhs_x - a01 * rhs_y) * inverse_determinant, (a00 * rhs_y - a01 * rhs_x) * inverse_determinant);
  }
  for (const NodeConstraint& c : constraints_) {
    if (c.fixed) {
      set_velocity(c.node, 0.0, 0.0);
    } else {
      const double along = vx[c.node] * c.dx + vy[c.node] * c.dy;
      set_velocity(c.node, vx[c.node] - along * c.dx, vy[c.node] - along * c.dy);
    }
  }
  double body_power = 0.0;
  for (std::size_t b = 0; b < body_nodes_.size(); ++b) {
    const KinematicBody& body = setup_.kinematic_bodies[b];
    double force_x = 0.0, force_y = 0.0;
    for (const std::int32_t node : body_nodes_[b]) {
      force_x += nodes_.mass[node] * (vx[node] - body.velocity_x) / dt;
      force_y += nodes_.mass[node] * (vy[node] - body.velocity_y) / dt;
      set_velocity(node, body.velocity_x, body.velocity_y);
    }
    body_forces_[b] = {force_x, force_y};
    // The body's drive does work against the sample: its force −F on the nodes at the body's velocity.
    body_power -= force_x * body.velocity_x + force_y * body.velocity_y;
  }
  return body_power;
}

Solver::BoundaryPower Solver::boundary_power(double body_power) const {
  // Work of loads and dashpots over the step with the mid-step velocity v^n = (v^{n−½} + v^{n+½})/2,
  // split into the halves before and after t^n: the energies sampled at t^n pair with the first.
  // The kinematic bodies move at constant velocity, so their power is the same in both halves.
  const std::size_t loaded = loaded_nodes_.size();
  const double* __restrict vx = nodes_.vx.data();
  const double* __restrict vy = nodes_.vy.data();
  const double scale = static_force_scale_;
  BoundaryPower power{body_power, body_power, 0.0, 0.0};
  if (gas_) gas_power(power.work_before, power.work_after);
  for (std::size_t i = 0; i < loaded; ++i) {
    const std::int32_t node = loaded_nodes_[i];
    power.work_before += load_fx_[i] * saved_vx_[i] + load_fy_[i] * saved_vy_[i];
    power.work_after += load_fx_[i] * vx[node] + load_fy_[i] * vy[node];
  }
  for (std::size_t i = 0; i < static_forces_.size(); ++i) {
    const StaticNodalForce& force = static_forces_[i];
    power.work_before += scale * (force.fx * static_saved_vx_[i] + force.fy * static_saved_vy_[i]);
    power.work_after += scale * (force.fx * vx[force.node] + force.fy * vy[force.node]);
  }
  for (std::size_t i = 0; i < dashpots_.size(); ++i) {
    const DashpotNode& d = dashpots_[i];
    const double old_vx = saved_vx_[loaded + i], old_vy = saved_vy_[loaded + i];
    // The dashpot force is −C v^n with the mid-step velocity; split its work like the loads'.
    const double mx = 0.5 * (old_vx + vx[d.node]), my = 0.5 * (old_vy + vy[d.node]);
    const double fx = d.cxx * mx + d.cxy * my, fy = d.cxy * mx + d.cyy * my;
    power.absorbed_before += fx * old_vx + fy * old_vy;
    power.absorbed_after += fx * vx[d.node] + fy * vy[d.node];
  }
  return power;
}

void Solver::record_energies(double dt, double strain, double joint_stored, double damping_power, const BoundaryPower& power) {
  // ½ v^{n−½}·M v^{n+½} + U(x^n) − W(t^n) is what the central-difference scheme conserves
  // exactly for linear problems (its discrete energy), so report that kinetic energy.
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  const double* __restrict vx = nodes_.vx.data();
  const double* __restrict vy = nodes_.vy.data();
  const double* __restrict mass = nodes_.mass.data();
  const double* __restrict previous_vx = previous_vx_.data();
  const double* __restrict previous_vy = previous_vy_.data();
  const double kinetic = core::deterministic_sum<double>(node_count, energy_chunk, [&](std::int64_t begin, std::int64_t end) {
    double sum = 0.0;
    for (std::int64_t i = begin; i < end; ++i) sum += mass[i] * (previous_vx[i] * vx[i] + previous_vy[i] * vy[i]);
    return sum;
  });
  energies_.kinetic = 0.5 * kinetic;
  energies_.initial = initial_kinetic_;
  energies_.strain = strain;
  energies_.external_work = work_total_ + 0.5 * dt * power.work_before;
  energies_.boundary_absorbed = absorbed_total_ + 0.5 * dt * power.absorbed_before;
  energies_.joint_stored = joint_stored;
  // The softening's plastic work, summed by the law itself (an independent check of the balance).
  energies_.fracture = joint_dissipated_;
  energies_.damping = damping_total_ - 0.5 * dt * damping_power;
  energies_.contact_elastic = contact_forces_.energies().elastic();
  energies_.friction = contact_forces_.energies().frictional_dissipation;
}

void Solver::report_blow_up() const {
  std::size_t worst = 0;
  double worst_speed = -1.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double speed = std::hypot(nodes_.vx[i], nodes_.vy[i]);
    if (!std::isfinite(speed)) {
      worst = i;
      worst_speed = speed;
      break;
    }
    if (speed > worst_speed) worst = i, worst_speed = speed;
  }
  std::int32_t element = -1;
  for (std::size_t t = 0; t < triangles_.size() && element < 0; ++t)
    for (int k = 0; k < 3; ++k)
      if (triangles_[t][k] == static_cast<std::int32_t>(worst)) element = static_cast<std::int32_t>(t);
  throw NumericalError(fmt::format(
      "numerical blow-up at step {} (t = {:.6g} s): node {} of triangle {} at ({:.6g}, {:.6g}) m has speed {:.6g} m/s "
      "(time step {:.3g} s; try a smaller [run] time_step_safety)",
      step_count_, time_, worst, element, nodes_.x0[worst], nodes_.y0[worst], worst_speed, time_step_));
}

CauchyStress Solver::triangle_stress(std::int32_t triangle) const {
  const auto& n = triangles_[triangle];
  const auto& x = nodes_.x;
  const auto& y = nodes_.y;
  if (!triangle_radius_.empty())
    return axisymmetric_cauchy_stress({x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]]}, references_[triangle],
                                      triangle_radius_[triangle], lambda_, mu_);
  if (!rankine_on_)
    return triangle_cauchy_stress(x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]], references_[triangle], lambda_, mu_);
  const DeformationGradient f = deformation_gradient(x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]], references_[triangle]);
  return cauchy_stress(f, rankine_elastic_stress(triangle, f));
}

void Solver::stresses(std::vector<double>& xx, std::vector<double>& yy, std::vector<double>& xy) const {
  const auto count = static_cast<std::int64_t>(triangles_.size());
  xx.resize(triangles_.size());
  yy.resize(triangles_.size());
  xy.resize(triangles_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t t = 0; t < count; ++t) {
    const CauchyStress s = triangle_stress(static_cast<std::int32_t>(t));
    xx[t] = s.xx;
    yy[t] = s.yy;
    xy[t] = s.xy;
  }
}

double Solver::strain_energy() const {
  const auto count = static_cast<std::int64_t>(triangles_.size());
  return core::deterministic_sum<double>(count, energy_chunk, [&](std::int64_t begin, std::int64_t end) {
    double total = 0.0;
    for (std::int64_t t = begin; t < end; ++t) {
      const auto& n = triangles_[t];
      const auto& x = nodes_.x;
      const auto& y = nodes_.y;
      if (!triangle_radius_.empty()) {
        total += axisymmetric_triangle_forces({x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]]}, {}, references_[t],
                                              triangle_radius_[t], lambda_, mu_, 0.0)
                     .energy;
        continue;
      }
      const DeformationGradient f = deformation_gradient(x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]], references_[t]);
      const PiolaStress s =
          rankine_on_ ? rankine_elastic_stress(static_cast<std::int32_t>(t), f) : st_venant_kirchhoff(f, lambda_, mu_);
      total += references_[t].area * s.energy_density;
    }
    return total;
  });
}

}  // namespace brisance::fdem
