// SPDX-License-Identifier: GPL-3.0-or-later
/// The solver's hooks for dynamic relaxation (in-situ stress): static nodal forces, the relaxation
/// phase with its mass-proportional damping, and the largest nodal speed.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/parallel.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {

void Solver::set_static_forces(std::vector<StaticNodalForce> forces) {
  for (const StaticNodalForce& force : forces)
    if (force.node < 0 || static_cast<std::size_t>(force.node) >= nodes_.size())
      throw std::out_of_range(fmt::format("static force on node {} of {}", force.node, nodes_.size()));
  static_forces_ = std::move(forces);
  static_saved_vx_.assign(static_forces_.size(), 0.0);
  static_saved_vy_.assign(static_forces_.size(), 0.0);
}

void Solver::build_gravity() {
  if (setup_.gravity == 0.0) return;
  // The weight m g of every node (per radian when axisymmetric), as static nodal forces.
  std::vector<StaticNodalForce> weight;
  weight.reserve(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    weight.push_back({static_cast<std::int32_t>(i), 0.0, -nodes_.mass[i] * setup_.gravity});
  set_static_forces(std::move(weight));
}

void Solver::begin_relaxation(double mass_damping_rate, bool scale_masses) {
  relaxing_ = true;
  mass_damping_rate_ = mass_damping_rate;
  if (!scale_masses || triangles_.empty()) return;
  const double safety = time_step_ / stable_.critical;
  triangle_critical_.assign(triangles_.size(), 0.0);
  compute_stable_time_step();
  // Area-weighted median of the triangles' critical steps: half the rock steps at least this fast.
  std::vector<std::pair<double, double>> step_area(triangles_.size());
  double total_area = 0.0;
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    step_area[t] = {triangle_critical_[t], references_[t].area};
    total_area += references_[t].area;
  }
  std::sort(step_area.begin(), step_area.end());
  double target = step_area.back().first, area = 0.0;
  for (const auto& [step, a] : step_area)
    if ((area += a) >= 0.5 * total_area) {
      target = step;
      break;
    }
  mass_scale_.assign(triangles_.size(), 1.0);
  unscaled_mass_ = nodes_.mass;
  std::vector<double> node_scale(nodes_.size(), 1.0);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const double ratio = target / triangle_critical_[t];
    mass_scale_[t] = std::max(1.0, ratio * ratio);
    // A node shared by triangles (a mesh without joints) takes the largest of their scales.
    for (const std::int32_t node : triangles_[t]) node_scale[node] = std::max(node_scale[node], mass_scale_[t]);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    nodes_.mass[i] = unscaled_mass_[i] * node_scale[i];
    nodes_.inverse_mass[i] = 1.0 / nodes_.mass[i];
  }
  triangle_critical_.clear();
  compute_stable_time_step();
  time_step_ = safety * stable_.critical;
}

void Solver::end_relaxation() {
  relaxing_ = false;
  mass_damping_rate_ = 0.0;
  time_ = 0.0;
  step_count_ = 0;
  if (mass_scale_.empty()) return;
  const double safety = time_step_ / stable_.critical;
  nodes_.mass = std::move(unscaled_mass_);
  unscaled_mass_.clear();
  mass_scale_.clear();
  for (std::size_t i = 0; i < nodes_.size(); ++i) nodes_.inverse_mass[i] = 1.0 / nodes_.mass[i];
  compute_stable_time_step();
  time_step_ = safety * stable_.critical;
}

double Solver::joint_penalty_energy() const {
  const auto count = static_cast<std::int64_t>(joints_.nodes.size());
  return core::deterministic_sum<double>(count, energy_chunk, [&](std::int64_t begin, std::int64_t end) {
    double total = 0.0;
    for (std::int64_t j = begin; j < end; ++j) {
      if (joints_.broken[j]) continue;
      double fx[4], fy[4], stored = 0.0;
      fracture::elastic_joint_forces(nodes_.x.data(), nodes_.y.data(), joints_.nodes[j], joints_.inverse_length[j],
                                     joints_.strength[j], joints_.constants, fx, fy, 1, stored);
      total += stored;
    }
    return total;
  });
}

void Solver::place_at_rest(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != nodes_.size() || y.size() != nodes_.size())
    throw std::invalid_argument(
        fmt::format("place_at_rest: {} and {} positions for {} nodes", x.size(), y.size(), nodes_.size()));
  const double stored_before = strain_energy() + joint_penalty_energy();
  double work = 0.0;
  for (const StaticNodalForce& force : static_forces_)
    work += static_force_scale_ *
            (force.fx * (x[force.node] - nodes_.x[force.node]) + force.fy * (y[force.node] - nodes_.y[force.node]));
  nodes().x = x;
  nodes_.y = y;
  std::fill(nodes_.vx.begin(), nodes_.vx.end(), 0.0);
  std::fill(nodes_.vy.begin(), nodes_.vy.end(), 0.0);
  const double stored_after = strain_energy() + joint_penalty_energy();
  work_total_ += work;
  damping_total_ += work - (stored_after - stored_before);
}

double Solver::largest_mass_scale() const {
  return mass_scale_.empty() ? 1.0 : *std::max_element(mass_scale_.begin(), mass_scale_.end());
}

double Solver::max_speed() const {
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  double largest = 0.0;
  // A maximum is exact, so its reduction is the same on any thread count.
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (std::int64_t i = 0; i < node_count; ++i)
    largest = std::max(largest, nodes_.vx[i] * nodes_.vx[i] + nodes_.vy[i] * nodes_.vy[i]);
  return std::sqrt(largest);
}

double Solver::apply_mass_damping(double dt) {
  // (1 + α) v⁺ = v_explicit − α v⁻ with α = cΔt/2; the position moves by Δt times the change.
  const double alpha = 0.5 * mass_damping_rate_ * dt, inverse = 1.0 / (1.0 + alpha);
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  // Summed by fixed chunks in chunk order: the same on any thread count (core/parallel.hpp).
  return core::deterministic_sum<double>(node_count, energy_chunk, [&](std::int64_t begin, std::int64_t end) {
    double dissipated = 0.0;
    for (std::int64_t i = begin; i < end; ++i) {
      const double new_vx = (nodes_.vx[i] - alpha * previous_vx_[i]) * inverse;
      const double new_vy = (nodes_.vy[i] - alpha * previous_vy_[i]) * inverse;
      nodes_.x[i] += dt * (new_vx - nodes_.vx[i]);
      nodes_.y[i] += dt * (new_vy - nodes_.vy[i]);
      nodes_.vx[i] = new_vx;
      nodes_.vy[i] = new_vy;
      // Work of −c m v over the step with the mid-step velocity.
      const double mx = 0.5 * (new_vx + previous_vx_[i]), my = 0.5 * (new_vy + previous_vy_[i]);
      dissipated += dt * mass_damping_rate_ * nodes_.mass[i] * (mx * mx + my * my);
    }
    return dissipated;
  });
}

}  // namespace brisance::fdem
