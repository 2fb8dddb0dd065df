// SPDX-License-Identifier: GPL-3.0-or-later
#include "insitu/static_equilibrium.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "fracture/joint_set.hpp"
#include "insitu/relaxation.hpp"

namespace brisance::insitu {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Triplet = Eigen::Triplet<double, int>;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A node whose motion is held: fixed, or held along the unit direction (dx, dy).
struct HeldNode {
  std::int32_t node;
  bool fixed;
  double dx, dy;
};

std::vector<HeldNode> held_nodes(const fdem::Solver& solver) {
  std::vector<HeldNode> held;
  for (const fdem::NodeConstraint& c : solver.constraints()) held.push_back({c.node, c.fixed, c.dx, c.dy});
  for (const auto& body : solver.body_nodes())
    for (const std::int32_t node : body) held.push_back({node, true, 0.0, 0.0});
  return held;
}

/// Lower triangle of the stiffness of the undeformed mesh, K = −∂f_int/∂x at the reference positions.
SparseMatrix reference_stiffness(const fdem::Solver& solver) {
  const double lambda = solver.rock().lame_lambda(), mu = solver.rock().shear_modulus();
  const auto& triangles = solver.triangles();
  const auto& references = solver.references();
  const fracture::JointSet& joints = solver.joints();
  std::vector<Triplet> entries;
  entries.reserve(21 * triangles.size() + 20 * joints.size());
  auto add = [&](int row, int column, double value) {
    if (row >= column) entries.emplace_back(row, column, value);
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const fdem::TriangleReference& r = references[t];
    // Shape-function gradients: ∇N₁, ∇N₂ are the rows of the inverse edge matrix, ∇N₀ = −∇N₁ − ∇N₂.
    const double g[3][2] = {
        {-(r.inverse00 + r.inverse10), -(r.inverse01 + r.inverse11)}, {r.inverse00, r.inverse01}, {r.inverse10, r.inverse11}};
    // K_{ai,bk} = A₀ (λ g_ai g_bk + μ g_ak g_bi + μ δ_ik g_a·g_b) (linear isotropic elasticity).
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double dot = g[a][0] * g[b][0] + g[a][1] * g[b][1];
        for (int i = 0; i < 2; ++i)
          for (int k = 0; k < 2; ++k)
            add(2 * triangles[t][a] + i, 2 * triangles[t][b] + k,
                r.area * (lambda * g[a][i] * g[b][k] + mu * g[a][k] * g[b][i] + (i == k ? mu * dot : 0.0)));
      }
  }
  const auto& x = solver.nodes().x0;
  const auto& y = solver.nodes().y0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints.broken[j]) continue;
    const auto& n = joints.nodes[j];
    const fracture::JointFrame frame = fracture::joint_frame(x.data(), y.data(), n);
    const double normal = frame.weight * joints.constants.normal_penalty * joints.inverse_length[j];
    const double shear = frame.weight * joints.constants.shear_penalty * joints.inverse_length[j];
    // Per end, the spring S = w (k_n n nᵀ + k_s t tᵀ) between a and b: [S −S; −S S].
    const double s[2][2] = {
        {normal * frame.nx * frame.nx + shear * frame.tx * frame.tx, normal * frame.nx * frame.ny + shear * frame.tx * frame.ty},
        {normal * frame.nx * frame.ny + shear * frame.tx * frame.ty, normal * frame.ny * frame.ny + shear * frame.ty * frame.ty}};
    for (int end = 0; end < 2; ++end) {
      const std::int32_t a = n[end], b = n[2 + end];
      for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) {
          add(2 * a + i, 2 * a + k, s[i][k]);
          add(2 * b + i, 2 * b + k, s[i][k]);
          add(2 * a + i, 2 * b + k, -s[i][k]);
          add(2 * b + i, 2 * a + k, -s[i][k]);
        }
    }
  }
  const auto unknowns = static_cast<int>(2 * solver.nodes().size());
  SparseMatrix matrix(unknowns, unknowns);
  matrix.setFromTriplets(entries.begin(), entries.end());
  return matrix;
}

/// f_ext + f_int(x) per unknown: the static forces (fully on) and the solver's own nonlinear
/// triangle and intact-joint kernels at the positions x, y.
void residual(const fdem::Solver& solver, const std::vector<double>& external, const std::vector<double>& x,
              const std::vector<double>& y, std::vector<double>& r) {
  r = external;
  const double lambda = solver.rock().lame_lambda(), mu = solver.rock().shear_modulus();
  const auto& triangles = solver.triangles();
  const auto& references = solver.references();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& n = triangles[t];
    const fdem::DeformationGradient f =
        fdem::deformation_gradient(x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]], references[t]);
    const fdem::PiolaStress s = fdem::st_venant_kirchhoff(f, lambda, mu);
    const fdem::TriangleForces forces = fdem::piola_forces(fdem::first_piola(f, s), references[t], 0.0, 0.0);
    const double fx[3] = {forces.fx0, forces.fx1, forces.fx2}, fy[3] = {forces.fy0, forces.fy1, forces.fy2};
    for (int k = 0; k < 3; ++k) r[2 * n[k]] += fx[k], r[2 * n[k] + 1] += fy[k];
  }
  const fracture::JointSet& joints = solver.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints.broken[j]) continue;
    double fx[4], fy[4], stored = 0.0;
    fracture::elastic_joint_forces(x.data(), y.data(), joints.nodes[j], joints.inverse_length[j], joints.strength[j],
                                   joints.constants, fx, fy, 1, stored);
    for (int k = 0; k < 4; ++k) r[2 * joints.nodes[j][k]] += fx[k], r[2 * joints.nodes[j][k] + 1] += fy[k];
  }
}

/// Removes the held components of a nodal vector (the reactions take them from a residual; a
/// displacement keeps none).
void remove_held(const std::vector<HeldNode>& held, std::vector<double>& v) {
  for (const HeldNode& h : held) {
    double& vx = v[2 * h.node];
    double& vy = v[2 * h.node + 1];
    if (h.fixed) {
      vx = vy = 0.0;
    } else {
      const double along = vx * h.dx + vy * h.dy;
      vx -= along * h.dx, vy -= along * h.dy;
    }
  }
}

double largest_nodal(const std::vector<double>& v) {
  double largest = 0.0;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) largest = std::max(largest, std::hypot(v[i], v[i + 1]));
  return largest;
}

}  // namespace

StaticResult solve_static_equilibrium(fdem::Solver& solver, const StaticSettings& settings) {
  StaticResult result;
  const fracture::JointSet& joints = solver.joints();
  if (std::any_of(joints.broken.begin(), joints.broken.end(), [](std::uint8_t b) { return b != 0; })) {
    result.applicable = false;
    result.reason = "the mesh has broken joints (their faces act by contact, which the static solve does not model)";
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const fdem::NodeArrays& nodes = solver.nodes();
  const std::size_t node_count = nodes.size();
  result.unknowns = static_cast<std::int64_t>(2 * node_count);
  std::vector<double> external(2 * node_count, 0.0);
  for (const fdem::StaticNodalForce& force : solver.static_forces())
    external[2 * force.node] += force.fx, external[2 * force.node + 1] += force.fy;
  const double load_scale = largest_nodal(external);
  if (load_scale == 0.0) {
    result.converged = true;
    return result;
  }

  const std::vector<HeldNode> held = held_nodes(solver);
  const bool free_floating = held.empty();
  SparseMatrix stiffness = reference_stiffness(solver);
  // Held components by a penalty 10⁶ times the node's own stiffness (the residual and the update
  // drop those components exactly; the penalty only keeps the factor regular), and a domain that
  // nothing holds gets a shift of 10⁻⁹ of each diagonal entry: it makes the rigid modes invertible
  // without moving the deformation modes, whose smallest eigenvalue is about (h/L)² ≈ 10⁻⁶ of it.
  const Eigen::VectorXd diagonal = stiffness.diagonal();
  for (const HeldNode& h : held) {
    const int i = 2 * h.node;
    const double penalty = 1e6 * std::max(diagonal[i], diagonal[i + 1]);
    if (h.fixed) {
      stiffness.coeffRef(i, i) += penalty;
      stiffness.coeffRef(i + 1, i + 1) += penalty;
    } else {
      stiffness.coeffRef(i, i) += penalty * h.dx * h.dx;
      stiffness.coeffRef(i + 1, i) += penalty * h.dx * h.dy;
      stiffness.coeffRef(i + 1, i + 1) += penalty * h.dy * h.dy;
    }
  }
  if (free_floating)
    for (int i = 0; i < stiffness.rows(); ++i) stiffness.coeffRef(i, i) += 1e-9 * diagonal[i];
  result.assembly_seconds = seconds_since(start);

  const auto factor_start = std::chrono::steady_clock::now();
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factor;
  factor.analyzePattern(stiffness);
  result.factor_nonzeros = static_cast<std::int64_t>(factor.cholmod().lnz);
  factor.factorize(stiffness);
  result.factor_seconds = seconds_since(factor_start);
  if (factor.info() != Eigen::Success) {
    result.applicable = false;
    result.reason = "the stiffness matrix is not positive definite (CHOLMOD could not factorise it)";
    return result;
  }

  const auto iteration_start = std::chrono::steady_clock::now();
  const std::vector<double> ones(node_count, 1.0);
  std::vector<double> x = nodes.x, y = nodes.y, r, update(2 * node_count);
  auto projected_residual = [&]() {
    residual(solver, external, x, y, r);
    remove_held(held, r);
    if (free_floating) remove_rigid_part(ones, x, y, r.data(), r.data() + 1, 2);
    return largest_nodal(r) / load_scale;
  };
  std::vector<double> best_x = x, best_y = y;
  double ratio = projected_residual(), best = ratio;
  while (true) {
    if (ratio <= settings.tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == settings.max_iterations) break;
    ++result.iterations;
    const Eigen::VectorXd increment =
        factor.solve(Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size())));
    std::copy(increment.data(), increment.data() + increment.size(), update.begin());
    remove_held(held, update);
    if (free_floating) remove_rigid_part(nodes.mass, x, y, update.data(), update.data() + 1, 2);
    for (std::size_t i = 0; i < node_count; ++i) x[i] += update[2 * i], y[i] += update[2 * i + 1];
    ratio = projected_residual();
    if (ratio < best) {
      best = ratio, best_x = x, best_y = y;
    } else if (ratio > 2.0 * best) {
      break;  // diverging: keep the best state reached
    }
  }
  result.residual_ratio = best;
  result.iteration_seconds = seconds_since(iteration_start);
  for (std::size_t i = 0; i < node_count; ++i)
    result.largest_displacement =
        std::max(result.largest_displacement, std::hypot(best_x[i] - nodes.x[i], best_y[i] - nodes.y[i]));
  solver.place_at_rest(best_x, best_y);
  return result;
}

}  // namespace brisance::insitu
