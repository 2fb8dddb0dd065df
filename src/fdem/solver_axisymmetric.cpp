// SPDX-License-Identifier: GPL-3.0-or-later
/// Axisymmetric models (rock.plane = "axisymmetric", x the radius): per-radian masses, dashpots and
/// loads, the axis held radially, and the hoop-stress triangle pass (fdem/axisymmetric_kernel.hpp).
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "fdem/axisymmetric_kernel.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {

void Solver::build_axisymmetry() {
  if (setup_.rock.plane != material::PlaneAssumption::axisymmetric) return;
  if (setup_.fracture || setup_.contact || setup_.gas)
    throw InputError("rock: plane = \"axisymmetric\" models a continuum for now: fracture, contact and gas are not supported");
  const std::size_t node_count = nodes_.size();
  double extent = 0.0;
  for (std::size_t i = 0; i < node_count; ++i) extent = std::max({extent, std::abs(nodes_.x0[i]), std::abs(nodes_.y0[i])});
  const double on_axis = 1e-9 * extent;
  for (std::size_t i = 0; i < node_count; ++i)
    if (nodes_.x0[i] < -on_axis)
      throw InputError(
          fmt::format("mesh: node {} at ({:g}, {:g}) m lies at a negative radius; an axisymmetric model has "
                      "its axis at x = 0 and the rock at x >= 0",
                      i, nodes_.x0[i], nodes_.y0[i]));
  // Masses per radian: ρ A R̄/3 per corner, R̄ the reference centroid radius.
  triangle_radius_.resize(triangles_.size());
  std::fill(nodes_.mass.begin(), nodes_.mass.end(), 0.0);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& n = triangles_[t];
    triangle_radius_[t] = (nodes_.x0[n[0]] + nodes_.x0[n[1]] + nodes_.x0[n[2]]) / 3.0;
    const double third = setup_.rock.density * references_[t].area * triangle_radius_[t] / 3.0;
    for (const std::int32_t node : n) nodes_.mass[node] += third;
  }
  for (std::size_t i = 0; i < node_count; ++i) nodes_.inverse_mass[i] = 1.0 / nodes_.mass[i];
  // A dashpot's impedance acts on the boundary ring's area per radian: its coefficients scale by r.
  for (DashpotNode& dashpot : dashpots_) {
    const double radius = nodes_.x0[dashpot.node];
    dashpot.cxx *= radius, dashpot.cxy *= radius, dashpot.cyy *= radius;
  }
  // Nodes on the axis move only along it (symmetry); a constraint already there stays.
  for (std::size_t i = 0; i < node_count; ++i) {
    if (std::abs(nodes_.x0[i]) > on_axis) continue;
    const auto node = static_cast<std::int32_t>(i);
    const auto held =
        std::find_if(constraints_.begin(), constraints_.end(), [node](const NodeConstraint& c) { return c.node == node; });
    if (held == constraints_.end()) {
      constraints_.push_back({node, false, 1.0, 0.0});
    } else if (!held->fixed && std::abs(held->dx) < 1.0 - 1e-12) {
      held->fixed = true;  // held along another direction too: fixed
    }
  }
}

void Solver::axisymmetric_triangle_share() {
  const double lambda = lambda_, mu = mu_;
  const bool damped = !viscosity_.empty();
  const core::FixedChunks chunks(static_cast<std::int64_t>(triangles_.size()), triangle_chunk_size);
  const auto [first, last] = chunks.my_block();
  const std::size_t count = triangles_.size();
  const double* x = nodes_.x.data();
  const double* y = nodes_.y.data();
  const double* vx = nodes_.vx.data();
  const double* vy = nodes_.vy.data();
  for (std::int64_t c = first; c < last; ++c) {
    double strain = 0.0, power = 0.0;
    for (std::int64_t t = chunks.begin(c); t < chunks.end(c); ++t) {
      const auto& n = triangles_[static_cast<std::size_t>(t)];
      const CornerVectors position{x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]]};
      const CornerVectors velocity{vx[n[0]], vy[n[0]], vx[n[1]], vy[n[1]], vx[n[2]], vy[n[2]]};
      const TriangleForces f = axisymmetric_triangle_forces(position, velocity, references_[static_cast<std::size_t>(t)],
                                                            triangle_radius_[static_cast<std::size_t>(t)], lambda, mu,
                                                            damped ? viscosity_[static_cast<std::size_t>(t)] : 0.0);
      strain += f.energy;
      power += f.viscous_power;
      // Corner k of triangle t in slot kT + t, as triangle_pass stores them.
      slot_fx_[static_cast<std::size_t>(t)] = f.fx0, slot_fx_[count + t] = f.fx1, slot_fx_[2 * count + t] = f.fx2;
      slot_fy_[static_cast<std::size_t>(t)] = f.fy0, slot_fy_[count + t] = f.fy1, slot_fy_[2 * count + t] = f.fy2;
    }
    triangle_sums_[static_cast<std::size_t>(c)] = core::Sums<2>{{strain, power}};
  }
}

std::vector<double> Solver::hoop_stresses() const {
  std::vector<double> hoop(triangles_.size(), 0.0);
  if (triangle_radius_.empty()) return hoop;
  const auto count = static_cast<std::int64_t>(triangles_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t t = 0; t < count; ++t) {
    const auto& n = triangles_[static_cast<std::size_t>(t)];
    const CornerVectors position{nodes_.x[n[0]], nodes_.y[n[0]], nodes_.x[n[1]], nodes_.y[n[1]], nodes_.x[n[2]], nodes_.y[n[2]]};
    hoop[static_cast<std::size_t>(t)] = axisymmetric_hoop_stress(position, references_[static_cast<std::size_t>(t)],
                                                                 triangle_radius_[static_cast<std::size_t>(t)], lambda_, mu_);
  }
  return hoop;
}

}  // namespace brisance::fdem
