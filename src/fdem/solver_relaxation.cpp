// SPDX-License-Identifier: GPL-3.0-or-later
/// The solver's hooks for dynamic relaxation (in-situ stress): static nodal forces, the relaxation
/// phase with its mass-proportional damping, and the largest nodal speed.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

void Solver::begin_relaxation(double mass_damping_rate) {
  relaxing_ = true;
  mass_damping_rate_ = mass_damping_rate;
}

void Solver::end_relaxation() {
  relaxing_ = false;
  mass_damping_rate_ = 0.0;
  time_ = 0.0;
  step_count_ = 0;
}

double Solver::max_speed() const {
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (std::int64_t i = 0; i < node_count; ++i)
    largest = std::max(largest, nodes_.vx[i] * nodes_.vx[i] + nodes_.vy[i] * nodes_.vy[i]);
  return std::sqrt(largest);
}

double Solver::apply_mass_damping(double dt) {
  // (1 + α) v⁺ = v_explicit − α v⁻ with α = cΔt/2; the position moves by Δt times the change.
  const double alpha = 0.5 * mass_damping_rate_ * dt, inverse = 1.0 / (1.0 + alpha);
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  double dissipated = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : dissipated)
  for (std::int64_t i = 0; i < node_count; ++i) {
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
}

}  // namespace brisance::fdem
