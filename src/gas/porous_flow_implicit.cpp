// SPDX-License-Identifier: GPL-3.0-or-later
/// The porous flow's linearly implicit step (gas/porous_flow.hpp, advance_implicit).
// GCC 12 reports a false "may be used uninitialized" inside Eigen's AVX-512 reductions (predux of
// a norm) when built for a machine with AVX-512, a known false positive; the reports point into the
// compiler's own intrinsics header, so they are silenced for this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "gas/porous_flow.hpp"

namespace brisance::gas {

bool PorousFlow::implicit_step(double time_step) {
  const std::size_t count = mass_.size();
  // Nodes: a free rock cell, or a chamber with its cells (one pressure); vents are held at p_a.
  auto node = [&](std::int64_t cell) -> std::int64_t {
    if (kind_[cell] == CellKind::vent) return -1;
    return owner_[cell] >= 0 ? static_cast<std::int64_t>(count) + owner_[cell] : cell;
  };
  std::vector<std::int64_t> unknown(count + chambers_.size(), -1);
  std::vector<std::int64_t> nodes;  // unknown → node
  struct Face {
    std::int64_t a, b;  // unknowns, −1 for a vent
    double k;
  };
  std::vector<Face> faces;
  auto add_face = [&](std::int64_t a, std::int64_t b, double k) {
    if (!(k > 0.0)) return;
    const std::int64_t na = node(a), nb = node(b);
    if (na == nb) return;
    std::int64_t ua = -1, ub = -1;
    for (auto [n, u] : {std::pair{na, &ua}, std::pair{nb, &ub}}) {
      if (n < 0) continue;
      if (unknown[static_cast<std::size_t>(n)] < 0) {
        unknown[static_cast<std::size_t>(n)] = static_cast<std::int64_t>(nodes.size());
        nodes.push_back(n);
      }
      *u = unknown[static_cast<std::size_t>(n)];
    }
    faces.push_back({ua, ub, k});
  };
  for (std::int32_t j = 0; j < grid_.ny; ++j)
    for (std::int32_t i = 0; i < grid_.nx; ++i) {
      const std::int64_t c = grid_.index(i, j);
      if (i + 1 < grid_.nx) add_face(c, c + 1, conductance_x_[c]);
      if (j + 1 < grid_.ny) add_face(c, c + grid_.nx, conductance_y_[c]);
    }
  if (faces.empty()) return true;
  const auto n = static_cast<Eigen::Index>(nodes.size());
  // Each node's pressure, volume and mass, and the highest pressure among its neighbours.
  std::vector<double> pressure(nodes.size()), slope(nodes.size()), volume(nodes.size()), mass(nodes.size());
  const double area = grid_.dx * grid_.dy;
  for (std::size_t u = 0; u < nodes.size(); ++u) {
    const std::int64_t node_index = nodes[u];
    if (node_index >= static_cast<std::int64_t>(count)) {
      const Chamber& chamber = chambers_[static_cast<std::size_t>(node_index) - count];
      pressure[u] = chamber.pressure, mass[u] = chamber.mass, volume[u] = chamber.volume;
    } else {
      const auto c = static_cast<std::size_t>(node_index);
      pressure[u] = pressure_[c], mass[u] = mass_[c], volume[u] = void_fraction_[c] * area;
    }
  }
  std::vector<double> highest = pressure;
  for (const Face& f : faces) {
    const double pa = f.a >= 0 ? pressure[static_cast<std::size_t>(f.a)] : atmospheric_pressure_;
    const double pb = f.b >= 0 ? pressure[static_cast<std::size_t>(f.b)] : atmospheric_pressure_;
    if (f.a >= 0) highest[static_cast<std::size_t>(f.a)] = std::max(highest[static_cast<std::size_t>(f.a)], pb);
    if (f.b >= 0) highest[static_cast<std::size_t>(f.b)] = std::max(highest[static_cast<std::size_t>(f.b)], pa);
  }
  // p' of each node. A node that neighbours higher pressure fills towards it: the secant
  // (p_high − p)/(M(p_high) − M) of the convex p(M) ∝ M^γ lies above the curve up to p_high, so the
  // step under-fills rather than overshoots (the tangent γ p/M is 0 in an empty cell, which would
  // let it take any mass, at any pressure). Otherwise the tangent γ p/M.
  for (std::size_t u = 0; u < nodes.size(); ++u) {
    const double filled = volume[u] * gas_.density(highest[u]);
    if (highest[u] > pressure[u] && filled > mass[u])
      slope[u] = (highest[u] - pressure[u]) / (filled - mass[u]);
    else
      slope[u] = mass[u] > 0.0 ? gas_.exponent * pressure[u] / mass[u] : 0.0;
  }
  // (I + Δt L P') ΔM = −Δt L pⁿ, face by face.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(nodes.size() + 4 * faces.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (Eigen::Index u = 0; u < n; ++u) entries.emplace_back(u, u, 1.0);
  for (const Face& f : faces) {
    const double pa = f.a >= 0 ? pressure[static_cast<std::size_t>(f.a)] : atmospheric_pressure_;
    const double pb = f.b >= 0 ? pressure[static_cast<std::size_t>(f.b)] : atmospheric_pressure_;
    const double coupling = time_step * f.k;
    for (auto [row, other, sign] : {std::tuple{f.a, f.b, 1.0}, std::tuple{f.b, f.a, -1.0}}) {
      if (row < 0) continue;
      rhs[row] -= sign * coupling * (pa - pb);
      entries.emplace_back(row, row, coupling * slope[static_cast<std::size_t>(row)]);
      if (other >= 0) entries.emplace_back(row, other, -coupling * slope[static_cast<std::size_t>(other)]);
    }
  }
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> solver;
  solver.setTolerance(1e-12);
  solver.setMaxIterations(1000);
  solver.compute(matrix);
  const Eigen::VectorXd change = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !change.allFinite())
    throw std::runtime_error(fmt::format("porous flow: the implicit step of {} s did not converge ({} unknowns, error {})",
                                         time_step, n, solver.error()));
  // The masses by the faces' fluxes at the linearised pressures (conservative), unless one would
  // turn negative.
  const std::vector<double> saved_pressure = pressure_;
  for (std::size_t u = 0; u < nodes.size(); ++u) {
    const double linear = pressure[u] + slope[u] * change[static_cast<Eigen::Index>(u)];
    const std::int64_t node_index = nodes[u];
    if (node_index < static_cast<std::int64_t>(count)) pressure_[static_cast<std::size_t>(node_index)] = linear;
  }
  for (std::size_t c = 0; c < count; ++c)
    if (owner_[c] >= 0) {
      const std::int64_t u = unknown[count + static_cast<std::size_t>(owner_[c])];
      if (u >= 0) pressure_[c] = pressure[static_cast<std::size_t>(u)] + slope[static_cast<std::size_t>(u)] * change[u];
    }
  const std::vector<double> saved_mass = mass_;
  std::vector<double> saved_chambers;
  for (const Chamber& c : chambers_) saved_chambers.push_back(c.mass);
  const double saved_vented = vented_;
  apply_fluxes(time_step);
  // Round-off may leave a drained cell a hair below zero (its pressure is then 0, harmlessly).
  const double floor = -1e-12 * (total_mass() + vented_);
  bool negative = false;
  for (std::size_t c = 0; c < count; ++c) negative |= kind_[c] == CellKind::rock && owner_[c] < 0 && mass_[c] < floor;
  for (const Chamber& c : chambers_) negative |= c.mass < floor;
  // No new maximum: backward Euler's M-matrix keeps every linearised pressure a weighted mean of
  // the old ones, so no node may end above the highest old pressure (gas can cross several cells
  // in a step, so the bound is the whole grid's, not the neighbours'); the EOS's curvature could
  // only break it where the secant under-predicts, which this catches.
  const double ceiling = *std::max_element(pressure.begin(), pressure.end()) * (1.0 + 1e-9);
  for (std::size_t u = 0; u < nodes.size() && !negative; ++u) {
    const std::int64_t node_index = nodes[u];
    const double now = node_index >= static_cast<std::int64_t>(count)
                           ? chambers_[static_cast<std::size_t>(node_index) - count].pressure
                           : pressure_[static_cast<std::size_t>(node_index)];
    negative |= now > ceiling;
  }
  if (!negative) return true;
  mass_ = saved_mass;
  for (std::size_t c = 0; c < chambers_.size(); ++c) chambers_[c].mass = saved_chambers[c];
  vented_ = saved_vented;
  pressure_ = saved_pressure;
  update_pressures();
  return false;
}

std::int64_t PorousFlow::advance_implicit(double time_step) {
  if (!(time_step >= 0.0)) throw std::invalid_argument(fmt::format("porous flow: advance by {} s", time_step));
  if (time_step == 0.0) return 0;
  compute_conductances();
  if (implicit_step(time_step)) return 1;
  // Too long for the linearisation (a cell drained past empty): two halves, each afresh.
  if (time_step < 1e-15) throw std::runtime_error("porous flow: the implicit step fell below 1e-15 s with a negative mass");
  return advance_implicit(0.5 * time_step) + advance_implicit(0.5 * time_step);
}

}  // namespace brisance::gas
