// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// An independent solution for the axisymmetric borehole test: a velocity–stress finite-difference
/// scheme on a staggered grid in cylindrical coordinates (Virieux 1986's grid, with the r-weighted,
/// conservative form of the momentum equations), written only for this test.
///
///   ρ ∂v_r/∂t = (1/r) ∂(r σ_rr)/∂r − σ_θθ/r + ∂σ_rz/∂z,   ρ ∂v_z/∂t = (1/r) ∂(r σ_rz)/∂r + ∂σ_zz/∂z,
///   ∂σ_rr/∂t = (λ + 2μ) ε̇_rr + λ (ε̇_θθ + ε̇_zz) and cyclically, ∂σ_rz/∂t = μ (∂v_r/∂z + ∂v_z/∂r),
///   ε̇_θθ = v_r/r.
///
/// Normal stresses at cell centres ((i + ½)Δ, (j + ½)Δ), v_r on the r-faces (iΔ, (j + ½)Δ), v_z on the
/// z-faces ((i + ½)Δ, jΔ), σ_rz at the corners (iΔ, jΔ); leapfrog in time. The rock fills
/// r ∈ [0, R], z ∈ [0, Z] less a borehole r < a for z < h (a, h multiples of Δ). Boundaries: the
/// axis (v_r = σ_rz = 0), the free surface z = 0 and the hole's bottom (σ_zz = σ_rz = 0, half cells),
/// the hole wall (σ_rr = −p(t, z), σ_rz = 0, half cells), and r = R, z = Z held (the test ends before
/// their reflections return).
#include <cmath>
#include <functional>
#include <vector>

namespace brisance::verification {

class CylindricalFiniteDifference {
public:
  /// `pressure(t, z)` on the hole wall [Pa].
  CylindricalFiniteDifference(double spacing, double radius, double height, double hole_radius, double hole_depth, double density,
                              double lambda, double mu, std::function<double(double, double)> pressure)
      : d_(spacing),
        nr_(static_cast<int>(std::lround(radius / spacing))),
        nz_(static_cast<int>(std::lround(height / spacing))),
        hole_i_(static_cast<int>(std::lround(hole_radius / spacing))),
        hole_j_(static_cast<int>(std::lround(hole_depth / spacing))),
        rho_(density),
        lambda_(lambda),
        mu_(mu),
        pressure_(std::move(pressure)),
        vr_(static_cast<std::size_t>((nr_ + 1) * nz_), 0.0),
        vz_(static_cast<std::size_t>(nr_ * (nz_ + 1)), 0.0),
        ur_(vr_.size(), 0.0),
        srr_(static_cast<std::size_t>(nr_ * nz_), 0.0),
        stt_(srr_.size(), 0.0),
        szz_(srr_.size(), 0.0),
        srz_(static_cast<std::size_t>((nr_ + 1) * (nz_ + 1)), 0.0) {}

  /// The largest stable step of the scheme, times a safety of 0.9 [s].
  double stable_step() const { return 0.9 * d_ / (std::sqrt(2.0) * std::sqrt((lambda_ + 2.0 * mu_) / rho_)); }

  /// Advances by dt: velocities at t + dt/2 from the stresses at t, then the stresses at t + dt.
  void step(double dt) {
    update_velocities(dt);
    update_stresses(dt);
    time_ += dt;
  }

  double time() const { return time_; }

  /// Radial displacement at (r, z) [m], bilinear between the v_r nodes.
  double radial_displacement(double r, double z) const {
    const double fi = r / d_, fj = z / d_ - 0.5;
    const int i = static_cast<int>(fi), j = static_cast<int>(fj);
    const double a = fi - i, b = fj - j;
    return (1 - a) * (1 - b) * ur_[vr(i, j)] + a * (1 - b) * ur_[vr(i + 1, j)] + (1 - a) * b * ur_[vr(i, j + 1)] +
           a * b * ur_[vr(i + 1, j + 1)];
  }

private:
  std::size_t vr(int i, int j) const { return static_cast<std::size_t>(i + (nr_ + 1) * j); }
  std::size_t vz(int i, int j) const { return static_cast<std::size_t>(i + nr_ * j); }
  std::size_t cell(int i, int j) const { return static_cast<std::size_t>(i + nr_ * j); }
  std::size_t corner(int i, int j) const { return static_cast<std::size_t>(i + (nr_ + 1) * j); }
  bool void_cell(int i, int j) const { return i < hole_i_ && j < hole_j_; }

  void update_velocities(double dt) {
    const double a = hole_i_ * d_;
    for (int j = 0; j < nz_; ++j) {
      for (int i = 1; i < nr_; ++i) {
        if (i < hole_i_ && j < hole_j_) continue;  // inside the hole
        const double r = i * d_, outer = r + 0.5 * d_, inner = r - 0.5 * d_;
        double rate = 0.0;
        if (i == hole_i_ && j < hole_j_) {
          // The wall: the half cell [a, a + Δ/2], loaded by σ_rr = −p and free of shear.
          const double wall = -pressure_(time_, (j + 0.5) * d_);
          const double volume = 0.5 * (outer * outer - a * a);
          rate = (outer * srr_[cell(i, j)] - a * wall - 0.5 * d_ * stt_[cell(i, j)]) / (rho_ * volume);
        } else {
          const double shear = (srz_[corner(i, j + 1)] - srz_[corner(i, j)]) / d_;
          rate =
              ((outer * srr_[cell(i, j)] - inner * srr_[cell(i - 1, j)]) / d_ - 0.5 * (stt_[cell(i, j)] + stt_[cell(i - 1, j)])) /
                  (rho_ * r) +
              shear / rho_;
        }
        vr_[vr(i, j)] += dt * rate;
        ur_[vr(i, j)] += dt * vr_[vr(i, j)];
      }
    }
    for (int j = 0; j < nz_; ++j)
      for (int i = 0; i < nr_; ++i) {
        if (void_cell(i, j) || (j == 0 && i < hole_i_)) continue;
        const double r = (i + 0.5) * d_;
        const double left = i * d_, right = (i + 1) * d_;
        const bool free_above = j == 0 || (j == hole_j_ && i < hole_i_);
        const double radial = (right * srz_[corner(i + 1, j)] - left * srz_[corner(i, j)]) / d_;
        double rate = 0.0;
        if (free_above) {
          // The half cell below a free face: σ_zz = 0 on it, σ_rz from 0 there to its corner value at Δ.
          const double radial_half = 0.25 * (right * srz_[corner(i + 1, j + 1)] - left * srz_[corner(i, j + 1)]) / d_;
          rate = (r * szz_[cell(i, j)] / (0.5 * d_) + radial_half) / (rho_ * r);
        } else {
          rate = (radial + r * (szz_[cell(i, j)] - szz_[cell(i, j - 1)]) / d_) / (rho_ * r);
        }
        vz_[vz(i, j)] += dt * rate;
      }
  }

  void update_stresses(double dt) {
    const double modulus = lambda_ + 2.0 * mu_;
    for (int j = 0; j < nz_; ++j)
      for (int i = 0; i < nr_; ++i) {
        if (void_cell(i, j)) continue;
        const double r = (i + 0.5) * d_;
        const double err = (vr_[vr(i + 1, j)] - vr_[vr(i, j)]) / d_;
        const double ett = 0.5 * (vr_[vr(i + 1, j)] + vr_[vr(i, j)]) / r;
        const double top = j + 1 < nz_ ? vz_[vz(i, j + 1)] : 0.0;
        const double ezz = (top - vz_[vz(i, j)]) / d_;
        srr_[cell(i, j)] += dt * (modulus * err + lambda_ * (ett + ezz));
        stt_[cell(i, j)] += dt * (modulus * ett + lambda_ * (err + ezz));
        szz_[cell(i, j)] += dt * (modulus * ezz + lambda_ * (err + ett));
      }
    for (int j = 1; j < nz_; ++j)
      for (int i = 1; i < nr_; ++i) {
        // Zero on the axis, the surface, the wall and the hole's bottom, and inside the hole.
        if ((i <= hole_i_ && j <= hole_j_)) continue;
        const double rate = mu_ * ((vr_[vr(i, j)] - vr_[vr(i, j - 1)]) / d_ + (vz_[vz(i, j)] - vz_[vz(i - 1, j)]) / d_);
        srz_[corner(i, j)] += dt * rate;
      }
  }

  double d_;
  int nr_, nz_, hole_i_, hole_j_;
  double rho_, lambda_, mu_;
  std::function<double(double, double)> pressure_;
  std::vector<double> vr_, vz_, ur_, srr_, stt_, szz_, srz_;
  double time_ = 0.0;
};

}  // namespace brisance::verification
