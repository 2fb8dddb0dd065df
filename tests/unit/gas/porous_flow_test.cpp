// SPDX-License-Identifier: GPL-3.0-or-later
// The seed 000 porous gas flow (gas/porous_flow.hpp) against closed forms: mass conserved to
// round-off (and with vents, what leaves is counted), a small pressure perturbation decays at the
// linear diffusion rate D k² with D = γ p h̄²/(12 μ_t), the derived forward-Euler limit is sharp
// (the shortest mode is stable at the limit and grows just past it), and a gas pulse spreads as
// Barenblatt's similarity solutions of the porous-medium equation it reduces to (1D, and 2D radial:
// the validation catalogue's case G4), also when the gas starts in a hole's chamber; an unstemmed
// hole's chamber empties through its collar as the closed form of a choked reservoir.
#include "gas/porous_flow.hpp"

#include "gas/collar_vent.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace brisance::gas {
namespace {

// Seed 000's generic explosive: γ = 2.87, 4.2 GPa at 1300 kg/m³ (c from those).
const PolytropicGas products{4.2e9 / std::pow(1300.0, 2.87), 2.87};
constexpr double eddy_viscosity = 1.0;  // μ_t [Pa s]
constexpr double atmosphere = 1e5;

PorousGeometry uniform(const FlowGrid& grid, double fraction, double height) {
  const auto n = static_cast<std::size_t>(grid.size());
  return {std::vector<double>(n, fraction), std::vector<double>(n, height), std::vector<double>(n, height)};
}

/// Random voids (every seventh cell closed) and random pressures in a third of the open cells.
PorousGeometry random_voids(PorousFlow& flow, const FlowGrid& grid, unsigned seed, double largest_height,
                            double largest_pressure) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> fraction(0.01, 0.3), height(1e-4, largest_height), pressure(0.0, largest_pressure);
  PorousGeometry geometry = uniform(grid, 0.0, 0.0);
  for (std::size_t c = 0; c < geometry.void_fraction.size(); ++c)
    geometry.void_fraction[c] = c % 7 == 3 ? 0.0 : fraction(random), geometry.height_x[c] = height(random),
    geometry.height_y[c] = height(random);
  flow.set_geometry(geometry);
  for (std::int64_t c = 0; c < grid.size(); ++c)
    if (geometry.void_fraction[c] > 0.0 && c % 3 == 0) flow.set_pressure(c, pressure(random));
  return geometry;
}

TEST(PorousFlow, MassIsConservedAndWhatVentsIsCounted) {
  const FlowGrid grid{0.0, 0.0, 0.05, 0.04, 20, 15};
  PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
  PorousGeometry geometry = random_voids(flow, grid, 7, 1e-3, 200e6);
  const double initial = flow.total_mass();
  const std::int64_t steps = flow.advance(2e-3);
  std::printf("closed: %lld sub-steps, mass %.15g -> %.15g kg/m\n", static_cast<long long>(steps), initial, flow.total_mass());
  EXPECT_GT(steps, 1);
  EXPECT_NEAR(flow.total_mass(), initial, 1e-13 * initial);
  for (const double m : flow.mass()) EXPECT_GE(m, 0.0);
  // A new geometry moves no mass: each cell's pressure follows its void.
  const auto highest =
      static_cast<std::size_t>(std::max_element(flow.pressure().begin(), flow.pressure().end()) - flow.pressure().begin());
  geometry.void_fraction[highest] *= 0.5;
  const double before = flow.pressure()[highest];
  flow.set_geometry(geometry);
  EXPECT_NEAR(flow.total_mass(), initial, 1e-13 * initial);
  EXPECT_NEAR(flow.pressure()[highest], before * std::pow(2.0, products.exponent), 1e-9 * flow.pressure()[highest]);
  // Open the right column to the atmosphere: what leaves the rock is what the vents took.
  const double rock = flow.total_mass();
  for (std::int32_t j = 0; j < grid.ny; ++j) flow.set_kind(grid.index(grid.nx - 1, j), CellKind::vent);
  flow.advance(5e-3);
  std::printf("vented: rock %.6g -> %.6g kg/m, vented %.6g kg/m\n", rock, flow.total_mass(), flow.vented_mass());
  EXPECT_GT(flow.vented_mass(), 0.0);
  EXPECT_NEAR(flow.total_mass() + flow.vented_mass(), rock, 1e-13 * rock);
}

/// The amplitude of mode m (cos π m (i + ½)/n, the zero-flux modes of a 1D row) in a row of pressures.
double mode_amplitude(const std::vector<double>& p, int m) {
  const auto n = static_cast<double>(p.size());
  double mean = 0.0, sum = 0.0;
  for (const double v : p) mean += v / n;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += (p[i] - mean) * std::cos(std::numbers::pi * m * (static_cast<double>(i) + 0.5) / n);
  return 2.0 * sum / n;
}

TEST(PorousFlow, SmallPerturbationDecaysAtTheDiffusionRate) {
  constexpr int cells = 100, mode = 2;
  constexpr double length = 1.0, height = 5e-4, base = 50e6, epsilon = 1e-4;
  const FlowGrid grid{0.0, 0.0, length / cells, 0.1, cells, 1};
  PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
  flow.set_geometry(uniform(grid, 0.1, height));
  for (int i = 0; i < cells; ++i)
    flow.set_pressure(i, base * (1.0 + epsilon * std::cos(std::numbers::pi * mode * (i + 0.5) / cells)));
  const double diffusivity = products.exponent * base * height * height / (12.0 * eddy_viscosity);  // D [m²/s]
  const double k = std::numbers::pi * mode / length;
  const double rate = diffusivity * k * k;  // the continuum's decay rate
  // The grid's own rate for this mode, D (2/Δx)² sin²(kΔx/2), differs from it by (kΔx)²/12 = 0.03 %.
  const double grid_rate = diffusivity * std::pow(2.0 / grid.dx * std::sin(0.5 * k * grid.dx), 2);
  const double time = 1.0 / rate;  // one e-fold
  const double start = mode_amplitude(flow.pressure(), mode);
  const std::int64_t steps = flow.advance(time, 0.5);
  const double decay = mode_amplitude(flow.pressure(), mode) / start;
  std::printf("%lld sub-steps: amplitude x %.6f over one e-fold (continuum %.6f, grid %.6f)\n", static_cast<long long>(steps),
              decay, std::exp(-1.0), std::exp(-grid_rate * time));
  // Forward Euler's own error at half its limit is about Δt λ/2 per step for this slow mode, and
  // the perturbation's nonlinearity is O(ε): well inside 0.5 %.
  EXPECT_NEAR(decay, std::exp(-1.0), 0.005 * std::exp(-1.0));
}

TEST(PorousFlow, DerivedStabilityLimitIsSharp) {
  constexpr int cells = 64;
  const FlowGrid grid{0.0, 0.0, 0.01, 0.01, cells, 1};
  auto growth = [&](double fraction_of_limit) {
    PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
    flow.set_geometry(uniform(grid, 0.05, 3e-4));
    // The shortest mode, a checkerboard of ±10⁻⁶ on 50 MPa.
    for (int i = 0; i < cells; ++i) flow.set_pressure(i, 50e6 * (1.0 + 1e-6 * (i % 2 == 0 ? 1.0 : -1.0)));
    const double step = fraction_of_limit * flow.stable_time_step();
    const double start = mode_amplitude(flow.pressure(), cells - 1);
    for (int n = 0; n < 60; ++n) flow.euler_step(step);
    return std::abs(mode_amplitude(flow.pressure(), cells - 1) / start);
  };
  // Uniform row: the limit is Δx²/(2D), and this mode's factor per step is |1 − 2 (Δt/limit) sin²(π 63/128)|:
  // 0.9988 at the limit (0.93 after 60 steps), 1.099 at 1.05 times it (283 after 60 steps).
  const double at_limit = growth(1.0), past = growth(1.05);
  std::printf("checkerboard after 60 steps: x %.4g at the limit, x %.4g at 1.05 times it\n", at_limit, past);
  EXPECT_LT(at_limit, 1.0);
  EXPECT_GT(past, 100.0);
}

/// Barenblatt's solution of u_t = (u^m)_xx in 1D (Vázquez 2007, The Porous Medium Equation,
/// section 4.4): u = τ^(−a) [C − b ξ²]₊^(1/(m−1)), ξ = x τ^(−a), a = 1/(m+1), b = (m−1)/(2m(m+1)).
double barenblatt(double x, double tau, double constant, double m) {
  const double a = 1.0 / (m + 1.0), b = (m - 1.0) / (2.0 * m * (m + 1.0));
  const double xi = x * std::pow(tau, -a);
  return std::pow(tau, -a) * std::pow(std::max(0.0, constant - b * xi * xi), 1.0 / (m - 1.0));
}

TEST(PorousFlow, GasPulseSpreadsAsBarenblattsSolution) {
  // Uniform α and h̄: α ρ_t = (α ρ (h̄²/12μ_t) p_x)_x with p = c ρ^γ is u_t = (u^m)_xx with u = ρ,
  // m = γ + 1, in the time τ = κ t, κ = (h̄²/12μ_t) c γ/(γ + 1).
  const double gamma = products.exponent, m = gamma + 1.0, height = 1e-3;
  const double kappa = height * height / (12.0 * eddy_viscosity) * products.coefficient * gamma / (gamma + 1.0);
  // Scale: density 1000 kg/m³ at the centre at τ0, support half-width 0.2 m at τ0.
  const double tau0 = 1.0;
  const double constant = 1.0;
  auto error_on = [&](int cells, double& front_error) {
    const double length = 2.0;
    const FlowGrid grid{-0.5 * length, 0.0, length / cells, 0.1, cells, 1};
    // u = s barenblatt(x / w, ...): the solution's scalings u → s u, x → w x, τ → τ w²/s^(m−1).
    const double s = 1000.0, a = 1.0 / (m + 1.0), b = (m - 1.0) / (2.0 * m * (m + 1.0));
    const double w = 0.2 / std::sqrt(constant / b) / std::pow(tau0, a);  // half-width 0.2 m at τ0
    auto exact = [&](double x, double tau) { return s * barenblatt(x / w, tau * std::pow(s, m - 1.0) / (w * w), constant, m); };
    PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
    flow.set_geometry(uniform(grid, 0.1, height));
    const double t0 = tau0 * w * w / std::pow(s, m - 1.0) / kappa;  // the physical time of τ0 in the scaled solution
    for (int i = 0; i < cells; ++i) {
      const double x = grid.x0 + (i + 0.5) * grid.dx, u = exact(x, kappa * t0);
      if (u > 0.0) flow.set_pressure(i, products.pressure(u));
    }
    const double t1 = 8.0 * t0;  // the support doubles: (τ1/τ0)^a = 8^(1/(m+1))
    flow.advance(t1 - t0, 0.9);
    double difference = 0.0, total = 0.0, numeric_front = 0.0, exact_front = 0.0;
    for (int i = 0; i < cells; ++i) {
      const double x = grid.x0 + (i + 0.5) * grid.dx;
      const double u = flow.mass()[i] / (0.1 * grid.dx * grid.dy), e = exact(x, kappa * t1);
      difference += std::abs(u - e), total += e;
      if (u > 1e-6 * s) numeric_front = std::max(numeric_front, x);
      if (e > 0.0) exact_front = std::max(exact_front, x);
    }
    front_error = std::abs(numeric_front - exact_front) / grid.dx;
    return difference / total;
  };
  double coarse_front = 0.0, fine_front = 0.0;
  const double coarse = error_on(100, coarse_front), fine = error_on(200, fine_front);
  std::printf("Barenblatt: L1 error %.4f (100 cells, front off by %.1f cells), %.4f (200 cells, %.1f cells)\n", coarse,
              coarse_front, fine, fine_front);
  // First order in space (upstream faces): the error halves with the cell size; a few % at 100 cells.
  EXPECT_LT(coarse, 0.05);
  EXPECT_LT(fine, 0.65 * coarse);
  EXPECT_LT(fine_front, 3.0);
}

TEST(PorousFlow, GasPulseSpreadsAsTheRadialBarenblattPattleSolution) {
  // Validation catalogue G4: with uniform α and h̄, seed 000's network flow is the 2D porous-medium
  // equation ρ_t = D ∇²ρ^m, m = γ + 1 = 3.87, D = h̄² c γ/(12 μ_t (γ + 1)), whose point-source
  // solution is u = τ^(−1/m) [C − k ξ²]₊^n, τ = D t, ξ = r τ^(−1/(2m)), n = 1/(m − 1),
  // k = (m − 1)/(4m²), with C = (k (n + 1)/π)^(1/(n+1)) for unit mass (Barenblatt 1952, Pattle 1959).
  const double gamma = products.exponent, m = gamma + 1.0, n = 1.0 / (m - 1.0), k = (m - 1.0) / (4.0 * m * m);
  const double constant = std::pow(k * (n + 1.0) / std::numbers::pi, 1.0 / (n + 1.0));
  EXPECT_NEAR(constant, 0.056102, 1e-6);  // the catalogue's C for m = 3.87
  const double xi_front = std::sqrt(constant / k);
  EXPECT_NEAR(xi_front, 1.082151, 1e-6);
  auto unit = [&](double r, double tau) {
    const double xi = r * std::pow(tau, -0.5 / m);
    return std::pow(tau, -1.0 / m) * std::pow(std::max(0.0, constant - k * xi * xi), n);
  };
  const double height = 1e-3, fraction = 0.01;
  const double diffusivity = height * height * products.coefficient * gamma / (12.0 * eddy_viscosity * (gamma + 1.0));
  // ρ = s u(r/w, τ s^(m−1)/w²) solves the same equation: density scale s, length scale w.
  const double s = 2000.0, w = 0.1;
  auto exact = [&](double r, double t) { return s * unit(r / w, diffusivity * t * std::pow(s, m - 1.0) / (w * w)); };
  auto time_of = [&](double tau) { return tau * w * w / (std::pow(s, m - 1.0) * diffusivity); };
  const double t0 = time_of(0.1), t1 = time_of(1.0), front = w * xi_front;
  // 100 cells across the final front radius, the catalogue's resolution. One quadrant, the
  // source at the grid's corner: the closed sides x = 0 and y = 0 are the solution's mirror planes.
  const double dx = front / 100.0;
  const FlowGrid grid{0.0, 0.0, dx, dx, 130, 130};
  PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
  flow.set_geometry(uniform(grid, fraction, height));
  auto centre = [&](std::int32_t i, std::int32_t j) { return std::hypot(grid.x0 + (i + 0.5) * dx, grid.y0 + (j + 0.5) * dx); };
  for (std::int32_t j = 0; j < grid.ny; ++j)
    for (std::int32_t i = 0; i < grid.nx; ++i)
      if (const double u = exact(centre(i, j), t0); u > 0.0) flow.set_pressure(grid.index(i, j), products.pressure(u));
  const double initial = flow.total_mass();
  const std::int64_t steps = flow.advance(t1 - t0, 0.9);
  double difference = 0.0, total = 0.0, moment = 0.0, mass = 0.0;
  for (std::int32_t j = 0; j < grid.ny; ++j)
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const double r = centre(i, j), u = flow.mass()[grid.index(i, j)] / (fraction * dx * dx), e = exact(r, t1);
      difference += std::abs(u - e), total += e, moment += u * r * r, mass += u;
    }
  const double second_moment = moment / mass, exact_moment = front * front / (n + 2.0);
  std::printf(
      "radial Barenblatt-Pattle, a quadrant of %d x %d cells, %lld sub-steps: mass drift %.2e, L1 %.4f, <r^2> %.6g m^2 (exact "
      "%.6g)\n",
      grid.nx, grid.ny, static_cast<long long>(steps), flow.total_mass() / initial - 1.0, difference / total, second_moment,
      exact_moment);
  // The catalogue's tolerances for a code run: mass 1e-12, <r²> 1 %, L1 below 1 % at 100 cells across r_f.
  EXPECT_NEAR(flow.total_mass(), initial, 1e-12 * initial);
  EXPECT_NEAR(second_moment, exact_moment, 0.01 * exact_moment);
  EXPECT_LT(difference / total, 0.01);
}

TEST(PorousFlow, GasReleasedInAChamberSpreadsAsTheRadialPointSource) {
  // A hole (chamber) holding the cells around the origin releases its mass into a uniform network:
  // far from the hole, the gas must spread as the point-source Barenblatt–Pattle solution of the
  // same mass (catalogue G4), with the chamber's cells at its centre. Quadrant, as above.
  const double gamma = products.exponent, m = gamma + 1.0, n = 1.0 / (m - 1.0), k = (m - 1.0) / (4.0 * m * m);
  const double constant = std::pow(k * (n + 1.0) / std::numbers::pi, 1.0 / (n + 1.0)), xi_front = std::sqrt(constant / k);
  const double height = 1e-3, fraction = 0.01;
  const double diffusivity = height * height * products.coefficient * gamma / (12.0 * eddy_viscosity * (gamma + 1.0));
  // Total (four-quadrant) mass M: ρ = M u(r, M^(m−1) D t) with u the unit-mass solution.
  const double quadrant_mass = 5.0, mass = 4.0 * quadrant_mass / fraction;  // M of ρ (per unit void)
  const double front = 0.5;                                                 // r_f at the end [m]
  const double t1 = std::pow(front / xi_front, 2.0 * m) / (std::pow(mass, m - 1.0) * diffusivity);
  const double dx = front / 100.0;
  const FlowGrid grid{0.0, 0.0, dx, dx, 130, 130};
  PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
  flow.set_geometry(uniform(grid, fraction, height));
  std::vector<std::int64_t> cells;
  for (std::int32_t j = 0; j < 3; ++j)
    for (std::int32_t i = 0; i < 3; ++i) cells.push_back(grid.index(i, j));
  flow.add_chamber();
  flow.set_chamber(0, 1e-6 * dx * dx, cells);
  flow.add_chamber_mass(0, quadrant_mass);
  flow.advance(t1, 0.9);
  auto centre = [&](std::int32_t i, std::int32_t j) { return std::hypot((i + 0.5) * dx, (j + 0.5) * dx); };
  const double tau = std::pow(mass, m - 1.0) * diffusivity * t1;
  double moment = 0.0, total = flow.chamber_mass(0), difference = 0.0, exact_total = 0.0;
  for (std::int32_t j = 0; j < grid.ny; ++j)
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const double r = centre(i, j);
      const double xi = r * std::pow(tau, -0.5 / m);
      const double exact = mass * std::pow(tau, -1.0 / m) * std::pow(std::max(0.0, constant - k * xi * xi), n);
      moment += flow.mass()[grid.index(i, j)] * r * r, total += flow.mass()[grid.index(i, j)];
      if (i >= 3 || j >= 3) {
        difference += std::abs(flow.mass()[grid.index(i, j)] / (fraction * dx * dx) - exact), exact_total += exact;
      }
    }
  const double second_moment = moment / total, exact_moment = front * front / (n + 2.0);
  std::printf("chamber source: mass %.15g of %.15g, <r^2> %.6g m^2 (point source %.6g), L1 outside the chamber %.4f\n", total,
              quadrant_mass, second_moment, exact_moment, difference / exact_total);
  // The catalogue's tolerances (mass 1e-12, <r²> and L1 1 %): the chamber's 3 × 3 cells, 3 % of the
  // final front radius, are a small enough source (0.4 % and 0.6 % were measured).
  EXPECT_NEAR(total, quadrant_mass, 1e-12 * quadrant_mass);
  EXPECT_NEAR(second_moment, exact_moment, 0.01 * exact_moment);
  EXPECT_LT(difference / exact_total, 0.01);
}

TEST(CollarVent, MassFluxIsTheIsentropicNozzles) {
  const double gamma = 3.0, pressure = 1e8, density = 500.0, sound = std::sqrt(gamma * pressure / density);
  // Choked: (2/(γ+1))^((γ+1)/(2(γ−1))) = 0.5 for γ = 3.
  EXPECT_NEAR(collar_mass_flux(pressure, density, gamma, 1e5), 0.5 * density * sound, 1e-12 * density * sound);
  // The subsonic branch meets the choked one at the critical ratio (2/(γ+1))^(γ/(γ−1)) = 0.3536.
  const double critical = std::pow(0.5, 1.5);
  const double below = collar_mass_flux(pressure, density, gamma, critical * pressure * (1.0 - 1e-9));
  const double above = collar_mass_flux(pressure, density, gamma, critical * pressure * (1.0 + 1e-9));
  EXPECT_NEAR(above, below, 1e-6 * below);
  EXPECT_EQ(collar_mass_flux(1e5, density, gamma, 1e5), 0.0);
  EXPECT_EQ(collar_mass_flux(5e4, density, gamma, 1e5), 0.0);
}

TEST(CollarVent, UnstemmedChamberEmptiesAsAChokedReservoir) {
  // A chamber of fixed volume V with no cracks, open through a collar of A/L: while choked,
  // dρ/dt = −(A/L)/V · Φ √(γ c) ρ^((γ+1)/2), Φ = (2/(γ+1))^((γ+1)/(2(γ−1))), so
  // ρ^(−(γ−1)/2) = ρ₀^(−(γ−1)/2) + k (γ−1)/2 t with k = (A/L) Φ √(γ c)/V. The vented mass makes up
  // the rest exactly.
  const FlowGrid grid{0.0, 0.0, 0.05, 0.05, 4, 4};
  PorousFlow flow(grid, products, eddy_viscosity, atmosphere);
  flow.set_geometry(uniform(grid, 0.0, 0.0));
  const double diameter = 0.1, column = 9.0, volume = 0.25 * std::numbers::pi * diameter * diameter;
  const double opening = volume / column;
  flow.add_chamber();
  flow.set_chamber(0, volume, {});
  flow.set_collar_opening(0, opening);
  const double density0 = 490.0, mass0 = density0 * volume;
  flow.add_chamber_mass(0, mass0);
  const double gamma = products.exponent;
  const double phi = std::pow(2.0 / (gamma + 1.0), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
  const double k = opening * phi * std::sqrt(gamma * products.coefficient) / volume;
  const double critical = std::pow(2.0 / (gamma + 1.0), gamma / (gamma - 1.0));
  double time = 0.0, largest = 0.0;
  const double step = 1e-6;
  while (flow.chamber_pressure(0) * critical > atmosphere && time < 0.1) {
    flow.advance(step, 0.9);
    time += step;
    const double exact =
        std::pow(std::pow(density0, -0.5 * (gamma - 1.0)) + 0.5 * k * (gamma - 1.0) * time, -2.0 / (gamma - 1.0));
    largest = std::max(largest, std::abs(flow.chamber_mass(0) / volume - exact) / exact);
    ASSERT_NEAR(flow.chamber_mass(0) + flow.vented_mass(), mass0, 1e-12 * mass0);
  }
  std::printf("collar: choked for %.3g ms, density %.4g kg/m3 at the end, largest error %.2e\n", 1e3 * time,
              flow.chamber_mass(0) / volume, largest);
  EXPECT_GT(time, 1e-3);
  // Forward Euler on a decay of rate ~ a/L = 100/s with 1 µs steps: errors of order 1e-4.
  EXPECT_LT(largest, 1e-3);
  // Then subsonic to the atmosphere, never below it.
  for (int s = 0; s < 200; ++s) flow.advance(1e-3, 0.9);
  EXPECT_GE(flow.chamber_pressure(0), atmosphere * (1.0 - 1e-9));  // round-off of p(ρ(p_a))
  EXPECT_LT(flow.chamber_pressure(0), 1.01 * atmosphere);
}

TEST(PorousFlowImplicit, GasPulseSpreadsAsBarenblattsSolutionWithStepsFarBeyondTheExplicitLimit) {
  // The 1D Barenblatt case above (200 cells) by linearly implicit steps 20 times the explicit
  // limit at the start: the same solution (first order in time adds to the upstream scheme's
  // first order in space), mass to round-off, and a small fraction of the explicit sub-steps.
  const double gamma = products.exponent, m = gamma + 1.0, height = 1e-3, cells = 200, length = 2.0;
  const double kappa = height * height / (12.0 * eddy_viscosity) * products.coefficient * gamma / (gamma + 1.0);
  const FlowGrid grid{-0.5 * length, 0.0, length / cells, 0.1, static_cast<std::int32_t>(cells), 1};
  const double s = 1000.0, b = (m - 1.0) / (2.0 * m * (m + 1.0));
  const double w = 0.2 / std::sqrt(1.0 / b);
  auto exact = [&](double x, double tau) { return s * barenblatt(x / w, tau * std::pow(s, m - 1.0) / (w * w), 1.0, m); };
  const double t0 = w * w / std::pow(s, m - 1.0) / kappa, t1 = 8.0 * t0;
  auto start = [&](PorousFlow& flow) {
    flow.set_geometry(uniform(grid, 0.1, height));
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const double u = exact(grid.x0 + (i + 0.5) * grid.dx, kappa * t0);
      if (u > 0.0) flow.set_pressure(i, products.pressure(u));
    }
  };
  auto error = [&](const PorousFlow& flow) {
    double difference = 0.0, total = 0.0;
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const double u = flow.mass()[i] / (0.1 * grid.dx * grid.dy), e = exact(grid.x0 + (i + 0.5) * grid.dx, kappa * t1);
      difference += std::abs(u - e), total += e;
    }
    return difference / total;
  };
  PorousFlow explicit_flow(grid, products, eddy_viscosity, atmosphere), implicit_flow(grid, products, eddy_viscosity, atmosphere);
  start(explicit_flow), start(implicit_flow);
  const double initial = implicit_flow.total_mass();
  const double step = 20.0 * implicit_flow.stable_time_step();
  const std::int64_t explicit_steps = explicit_flow.advance(t1 - t0, 0.9);
  std::int64_t implicit_steps = 0;
  for (double t = t0; t < t1 - 1e-12 * t1;) {
    const double dt = std::min(step, t1 - t);
    implicit_steps += implicit_flow.advance_implicit(dt);
    t += dt;
  }
  std::printf("implicit Barenblatt: L1 %.4f in %lld steps (explicit %.4f in %lld sub-steps), mass %.15g of %.15g\n",
              error(implicit_flow), static_cast<long long>(implicit_steps), error(explicit_flow),
              static_cast<long long>(explicit_steps), implicit_flow.total_mass(), initial);
  EXPECT_NEAR(implicit_flow.total_mass(), initial, 1e-12 * initial);
  for (const double mass : implicit_flow.mass()) EXPECT_GE(mass, -1e-12 * initial);
  EXPECT_LT(error(implicit_flow), 0.05);  // the explicit bound at 100 cells
  EXPECT_LT(implicit_steps, explicit_steps / 5);
}

TEST(PorousFlowImplicit, MassIsConservedWithVentsAndChambers) {
  // Random voids and pressures, a chamber in the middle and a column of vents: every implicit
  // step moves gas without making or losing any, what leaves is counted, nothing goes negative and
  // no pressure rises above the highest at the start.
  const FlowGrid grid{0.0, 0.0, 0.05, 0.04, 20, 15};
  PorousFlow flow(grid, products, 1e-4, atmosphere);  // a small μ_t: the explicit limit is tiny
  random_voids(flow, grid, 11, 3e-3, 500e6);
  flow.add_chamber();
  flow.set_chamber(0, 0.003, {grid.index(9, 7), grid.index(10, 7)});
  flow.add_chamber_mass(0, 2.0);
  for (std::int32_t j = 0; j < grid.ny; ++j) flow.set_kind(grid.index(grid.nx - 1, j), CellKind::vent);
  const double initial = flow.total_mass() + flow.vented_mass();
  const double limit = flow.stable_time_step();
  std::int64_t steps = 0;
  const double highest = std::max(flow.chamber_pressure(0), *std::max_element(flow.pressure().begin(), flow.pressure().end()));
  for (int k = 0; k < 200; ++k) {
    steps += flow.advance_implicit(1e-7);
    ASSERT_NEAR(flow.total_mass() + flow.vented_mass(), initial, 1e-12 * initial) << "step " << k;
    // No new maximum (the gas only spreads), also where it enters empty cells.
    ASSERT_LE(*std::max_element(flow.pressure().begin(), flow.pressure().end()), highest * (1.0 + 1e-9)) << "step " << k;
  }
  std::printf("implicit with vents: explicit limit %.3g s, 200 steps of 1e-7 s took %lld, vented %.4g of %.4g kg/m\n", limit,
              static_cast<long long>(steps), flow.vented_mass(), initial);
  EXPECT_LT(limit, 1e-9);
  EXPECT_GT(flow.vented_mass(), 0.0);
  for (const double mass : flow.mass()) EXPECT_GE(mass, -1e-12 * initial);
}

}  // namespace
}  // namespace brisance::gas
