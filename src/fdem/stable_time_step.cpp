// SPDX-License-Identifier: GPL-3.0-or-later
/// Critical time step of the central-difference scheme from element eigenvalues.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "contact/contact_time_step.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {
namespace {

using Matrix6 = std::array<std::array<double, 6>, 6>;

/// Largest eigenvalue of a symmetric 6×6 matrix by cyclic Jacobi rotations (Golub & Van Loan,
/// section 8.5); exact to round-off, unlike a power iteration, which underestimates it.
double largest_eigenvalue(Matrix6 a) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0, diagonal = 0.0;
    for (int i = 0; i < 6; ++i) {
      diagonal += a[i][i] * a[i][i];
      for (int j = i + 1; j < 6; ++j) off += a[i][j] * a[i][j];
    }
    if (off <= 1e-30 * diagonal) break;
    for (int p = 0; p < 6; ++p)
      for (int q = p + 1; q < 6; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 6; ++k) {  // A ← A J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 6; ++k) {  // A ← Jᵀ A (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  double largest = a[0][0];
  for (int i = 1; i < 6; ++i) largest = std::max(largest, a[i][i]);
  return largest;
}

/// Linear stiffness K = A Bᵀ D B of a constant-strain triangle (dofs x0, y0, x1, y1, x2, y2).
Matrix6 triangle_stiffness(const TriangleReference& r, double lambda, double mu) {
  const double gx[3] = {-(r.inverse00 + r.inverse10), r.inverse00, r.inverse10};
  const double gy[3] = {-(r.inverse01 + r.inverse11), r.inverse01, r.inverse11};
  Matrix6 k{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      k[2 * a][2 * b] = r.area * ((lambda + 2.0 * mu) * gx[a] * gx[b] + mu * gy[a] * gy[b]);
      k[2 * a + 1][2 * b + 1] = r.area * ((lambda + 2.0 * mu) * gy[a] * gy[b] + mu * gx[a] * gx[b]);
      k[2 * a][2 * b + 1] = r.area * (lambda * gx[a] * gy[b] + mu * gy[a] * gx[b]);
      k[2 * a + 1][2 * b] = r.area * (lambda * gy[a] * gx[b] + mu * gx[a] * gy[b]);
    }
  return k;
}

}  // namespace

void Solver::compute_stable_time_step() {
  // Joints add springs k = p w/h = p/2 per end pair (p the stiffer penalty). Gershgorin's bound on
  // their part of M^{-½} K M^{-½}, row a: Σ k (1/m_a + 1/√(m_a m_b)).
  std::vector<double> joint_row(nodes_.size(), 0.0);
  if (!joints_.nodes.empty()) {
    const double spring = 0.5 * std::max(joints_.constants.normal_penalty, joints_.constants.shear_penalty);
    for (const auto& n : joints_.nodes)
      for (int end = 0; end < 2; ++end) {
        const std::int32_t a = n[end], b = n[2 + end];
        const double coupling = spring / std::sqrt(nodes_.mass[a] * nodes_.mass[b]);
        joint_row[a] += spring / nodes_.mass[a] + coupling;
        joint_row[b] += spring / nodes_.mass[b] + coupling;
      }
  }
  // Per triangle: its element frequency ω_e (Irons: the assembled ω_max is at most the largest
  // element ω_e, elements with masses ρA/3), plus the joints at its nodes (Weyl: λ_max(A + B) ≤
  // λ_max(A) + λ_max(B)). Element viscosity σ_v = η ε̇ acts as stiffness-proportional damping with
  // β = η/(λ + 2μ); it damps the element's own mode at ξ = β ω_e/2, for which central difference
  // needs Δt ≤ (2/ω_e)(√(1 + ξ²) − ξ) (Belytschko et al. 2014, eq. 6.2.20). It does not act on the
  // joint springs, whose limit stays the undamped 2/ω.
  stable_.critical = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < references_.size(); ++t) {
    // The triangle's own third of its mass at each corner (times its relaxation mass scale).
    const double node_mass = setup_.rock.density * references_[t].area / 3.0 * (mass_scale_.empty() ? 1.0 : mass_scale_[t]);
    double element = largest_eigenvalue(triangle_stiffness(references_[t], lambda_, mu_)) / node_mass;
    // Axisymmetric: the in-plane part per radian is R̄ times the plane one over masses R̄ times
    // larger (the same ω²); the hoop strain adds a mode of ω² up to (3λ + 2μ)/(ρ R̄²) (the three
    // normal strains at once against the bulk stiffness; Weyl: the bounds add).
    if (!triangle_radius_.empty())
      element += (3.0 * lambda_ + 2.0 * mu_) / (setup_.rock.density * triangle_radius_[t] * triangle_radius_[t]);
    const auto& n = triangles_[t];
    const double joints = std::max({joint_row[n[0]], joint_row[n[1]], joint_row[n[2]]});
    double critical = 2.0 / std::sqrt(element + joints);
    std::string reason = joints > element ? "joint penalty" : "continuum P wave";
    if (!viscosity_.empty()) {
      const double omega = std::sqrt(element);
      const double xi = viscosity_[t] / (lambda_ + 2.0 * mu_) * omega / 2.0;
      const double damped = 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
      if (damped < critical) critical = damped, reason = fmt::format("viscous damping (element ratio {:.2f})", xi);
    }
    if (!triangle_critical_.empty()) triangle_critical_[t] = critical;
    if (critical < stable_.critical) {
      stable_.critical = critical;
      stable_.triangle = static_cast<std::int32_t>(t);
      stable_.limited_by = fmt::format("{} in triangle {}", reason, t);
    }
  }
  if (setup_.contact) {
    const contact::ContactTimeStep limit =
        contact::contact_stable_time_step(nodes_.x, nodes_.y, triangles_, nodes_.mass, *setup_.contact);
    if (limit.critical < stable_.critical) {
      stable_.critical = limit.critical;
      stable_.triangle = limit.triangle;
      stable_.limited_by = fmt::format("contact penalty at triangle {}", limit.triangle);
    }
  }
}

}  // namespace brisance::fdem
