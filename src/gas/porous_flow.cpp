// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/porous_flow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace brisance::gas {

double PolytropicGas::pressure(double density) const { return coefficient * std::pow(density, exponent); }

double PolytropicGas::density(double pressure) const { return std::pow(pressure / coefficient, 1.0 / exponent); }

PorousFlow::PorousFlow(FlowGrid grid, PolytropicGas gas, double eddy_viscosity, double atmospheric_pressure)
    : grid_(grid), gas_(gas), eddy_viscosity_(eddy_viscosity), atmospheric_pressure_(atmospheric_pressure) {
  if (grid.nx <= 0 || grid.ny <= 0 || !(grid.dx > 0.0) || !(grid.dy > 0.0))
    throw std::invalid_argument(
        fmt::format("porous flow: a grid of {} x {} cells of {} x {} m", grid.nx, grid.ny, grid.dx, grid.dy));
  if (!(gas.coefficient > 0.0) || !(gas.exponent > 0.0) || !(eddy_viscosity > 0.0) || !(atmospheric_pressure > 0.0))
    throw std::invalid_argument(fmt::format("porous flow: c = {}, gamma = {}, eddy viscosity {} Pa s, atmosphere {} Pa",
                                            gas.coefficient, gas.exponent, eddy_viscosity, atmospheric_pressure));
  const auto count = static_cast<std::size_t>(grid.size());
  kind_.assign(count, CellKind::rock);
  void_fraction_.assign(count, 0.0);
  height_x_.assign(count, 0.0);
  height_y_.assign(count, 0.0);
  mass_.assign(count, 0.0);
  pressure_.assign(count, 0.0);
  change_.assign(count, 0.0);
}

void PorousFlow::set_kind(std::int64_t cell, CellKind kind) {
  kind_.at(static_cast<std::size_t>(cell)) = kind;
  if (kind != CellKind::vent) return;
  // A cell that opens to the atmosphere releases the gas it held: vented, not lost.
  vented_ += mass_[cell];
  mass_[cell] = 0.0, pressure_[cell] = atmospheric_pressure_;
}

void PorousFlow::set_geometry(const PorousGeometry& geometry) {
  const auto count = static_cast<std::size_t>(grid_.size());
  if (geometry.void_fraction.size() != count || geometry.height_x.size() != count || geometry.height_y.size() != count)
    throw std::invalid_argument(fmt::format("porous flow: geometry of {}, {}, {} values for {} cells",
                                            geometry.void_fraction.size(), geometry.height_x.size(), geometry.height_y.size(),
                                            count));
  for (std::size_t i = 0; i < count; ++i) {
    const double fraction = geometry.void_fraction[i];
    if (!(fraction >= 0.0 && fraction <= 1.0) || !(geometry.height_x[i] >= 0.0) || !(geometry.height_y[i] >= 0.0))
      throw std::invalid_argument(fmt::format("porous flow: cell {} has void fraction {} and heights {}, {} m", i, fraction,
                                              geometry.height_x[i], geometry.height_y[i]));
    // Gas trapped in a void that closes stays (mass is conserved) at the smallest void.
    void_fraction_[i] = mass_[i] > 0.0 ? std::max(fraction, closed_void_fraction_) : fraction;
  }
  height_x_ = geometry.height_x;
  height_y_ = geometry.height_y;
  update_pressures();
}

void PorousFlow::set_pressure(std::int64_t cell, double pressure) {
  const auto i = static_cast<std::size_t>(cell);
  if (kind_.at(i) != CellKind::rock || !(void_fraction_[i] > 0.0) || !(pressure >= 0.0))
    throw std::invalid_argument(
        fmt::format("porous flow: cell {} cannot hold gas at {} Pa (void fraction {})", cell, pressure, void_fraction_[i]));
  mass_[i] = void_fraction_[i] * grid_.dx * grid_.dy * (pressure > 0.0 ? gas_.density(pressure) : 0.0);
  pressure_[i] = pressure;
}

void PorousFlow::add_mass(std::int64_t cell, double mass) {
  const auto i = static_cast<std::size_t>(cell);
  if (kind_.at(i) != CellKind::rock || !(void_fraction_[i] > 0.0) || !(mass >= 0.0))
    throw std::invalid_argument(
        fmt::format("porous flow: cell {} cannot take {} kg/m of gas (void fraction {})", cell, mass, void_fraction_[i]));
  mass_[i] += mass;
  pressure_[i] = gas_.pressure(mass_[i] / (void_fraction_[i] * grid_.dx * grid_.dy));
}

void PorousFlow::restore(std::vector<double> mass, const std::vector<double>& chamber_mass, double vented) {
  if (mass.size() != mass_.size() || chamber_mass.size() != chambers_.size())
    throw std::invalid_argument(fmt::format("porous flow: {} masses for {} cells, {} for {} chambers", mass.size(), mass_.size(),
                                            chamber_mass.size(), chambers_.size()));
  mass_ = std::move(mass);
  for (std::size_t c = 0; c < chambers_.size(); ++c) chambers_[c].mass = chamber_mass[c];
  vented_ = vented;
  update_pressures();
}

std::size_t PorousFlow::add_chamber() {
  chambers_.emplace_back();
  return chambers_.size() - 1;
}

void PorousFlow::set_chamber(std::size_t chamber, double volume, std::vector<ChamberLink> links) {
  Chamber& c = chambers_.at(chamber);
  if (!(volume > 0.0)) throw std::invalid_argument(fmt::format("porous flow: chamber {} with volume {} m^2", chamber, volume));
  for (const ChamberLink& link : links)
    if (link.cell < 0 || link.cell >= grid_.size() || !(link.length >= 0.0))
      throw std::invalid_argument(
          fmt::format("porous flow: chamber {} linked to cell {} over {} m", chamber, link.cell, link.length));
  c.volume = volume;
  c.links = std::move(links);
  c.pressure = c.mass > 0.0 ? gas_.pressure(c.mass / c.volume) : 0.0;
}

void PorousFlow::add_chamber_mass(std::size_t chamber, double mass) {
  Chamber& c = chambers_.at(chamber);
  if (!(mass >= 0.0) || !(c.volume > 0.0))
    throw std::invalid_argument(fmt::format("porous flow: {} kg/m into chamber {} of volume {} m^2", mass, chamber, c.volume));
  c.mass += mass;
  c.pressure = gas_.pressure(c.mass / c.volume);
}

void PorousFlow::update_pressures() {
  for (Chamber& c : chambers_) c.pressure = c.mass > 0.0 && c.volume > 0.0 ? gas_.pressure(c.mass / c.volume) : 0.0;
  const double area = grid_.dx * grid_.dy;
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    if (kind_[i] == CellKind::vent) {
      pressure_[i] = atmospheric_pressure_;
    } else {
      const double volume = void_fraction_[i] * area;
      pressure_[i] = mass_[i] > 0.0 && volume > 0.0 ? gas_.pressure(mass_[i] / volume) : 0.0;
    }
  }
}

double PorousFlow::face_conductance(std::int64_t a, std::int64_t b, const std::vector<double>& heights, double length,
                                    double distance) const {
  const bool vent_a = kind_[a] == CellKind::vent, vent_b = kind_[b] == CellKind::vent;
  if (vent_a && vent_b) return 0.0;
  // A face is open between two voids, or between a void and a vent; vents only take gas (the
  // products do not draw the atmosphere in).
  if ((!vent_a && !(void_fraction_[a] > 0.0)) || (!vent_b && !(void_fraction_[b] > 0.0))) return 0.0;
  const std::int64_t upstream = pressure_[a] >= pressure_[b] ? a : b;
  if (kind_[upstream] == CellKind::vent || mass_[upstream] <= 0.0) return 0.0;
  const double density = mass_[upstream] / (void_fraction_[upstream] * grid_.dx * grid_.dy);
  const double height = heights[upstream];
  // α ρ v L = K (p_a − p_b) with v = −(h̄²/12μ_t) ∂p/∂n, all upstream (eqs. 3.9-3.10).
  return void_fraction_[upstream] * density * height * height / (12.0 * eddy_viscosity_) * length / distance;
}

double PorousFlow::link_conductance(const Chamber& chamber, const ChamberLink& link) const {
  const auto c = static_cast<std::size_t>(link.cell);
  if (kind_[c] != CellKind::rock || !(void_fraction_[c] > 0.0)) return 0.0;
  const bool from_chamber = chamber.pressure >= pressure_[c];
  const double mass = from_chamber ? chamber.mass : mass_[c];
  if (!(mass > 0.0)) return 0.0;
  const double density = from_chamber ? mass / chamber.volume : mass / (void_fraction_[c] * grid_.dx * grid_.dy);
  // Into the cell's cracks over the wall length inside it, across half a cell: the cracks carry
  // the flow whatever their direction, so their full aperture h² = h̄_x² + h̄_y² (void_raster.hpp).
  const double height_squared = height_x_[c] * height_x_[c] + height_y_[c] * height_y_[c];
  const double distance = 0.25 * (grid_.dx + grid_.dy);
  return void_fraction_[c] * density * height_squared / (12.0 * eddy_viscosity_) * link.length / distance;
}

double PorousFlow::stable_time_step() const {
  // Σ_f K_f and the highest pressure among each cell and its neighbours, face by face.
  std::vector<double>& sum = scratch_sum_;
  std::vector<double>& high = scratch_high_;
  sum.assign(mass_.size(), 0.0);
  high = pressure_;
  auto face = [&](std::int64_t a, std::int64_t b, const std::vector<double>& heights, double length, double distance) {
    const double k = face_conductance(a, b, heights, length, distance);
    if (!(k > 0.0)) return;
    sum[a] += k, sum[b] += k;
    if (kind_[a] == CellKind::rock && kind_[b] == CellKind::rock)
      high[a] = std::max(high[a], pressure_[b]), high[b] = std::max(high[b], pressure_[a]);
  };
  for (std::int32_t j = 0; j < grid_.ny; ++j)
    for (std::int32_t i = 0; i < grid_.nx; ++i) {
      const std::int64_t c = grid_.index(i, j);
      if (i + 1 < grid_.nx) face(c, c + 1, height_x_, grid_.dy, grid_.dx);
      if (j + 1 < grid_.ny) face(c, c + grid_.nx, height_y_, grid_.dx, grid_.dy);
    }
  double step = std::numeric_limits<double>::infinity();
  for (const Chamber& chamber : chambers_) {
    double chamber_sum = 0.0, chamber_high = chamber.pressure;
    for (const ChamberLink& link : chamber.links) {
      const double k = link_conductance(chamber, link);
      if (!(k > 0.0)) continue;
      chamber_sum += k, sum[link.cell] += k;
      chamber_high = std::max(chamber_high, pressure_[link.cell]);
      high[link.cell] = std::max(high[link.cell], chamber.pressure);
    }
    if (chamber_sum > 0.0 && chamber_high > 0.0)
      step = std::min(step, chamber.volume * gas_.density(chamber_high) / (gas_.exponent * chamber_high * chamber_sum));
  }
  // Linearised about the higher of its own and its neighbours' pressures: a cell that receives gas
  // is then limited as if it already held the upstream's, so it cannot overshoot it.
  const double area = grid_.dx * grid_.dy;
  for (std::size_t c = 0; c < mass_.size(); ++c) {
    if (kind_[c] != CellKind::rock || !(sum[c] > 0.0) || !(high[c] > 0.0)) continue;
    step = std::min(step, void_fraction_[c] * area * gas_.density(high[c]) / (gas_.exponent * high[c] * sum[c]));
  }
  return step;
}

void PorousFlow::euler_step(double time_step) {
  std::fill(change_.begin(), change_.end(), 0.0);
  // Each face once: the flux leaves one cell and enters the other, so the update conserves mass exactly.
  for (std::int32_t j = 0; j < grid_.ny; ++j)
    for (std::int32_t i = 0; i < grid_.nx; ++i) {
      const std::int64_t c = grid_.index(i, j);
      if (i + 1 < grid_.nx) {
        const double flux =
            time_step * face_conductance(c, c + 1, height_x_, grid_.dy, grid_.dx) * (pressure_[c] - pressure_[c + 1]);
        change_[c] -= flux, change_[c + 1] += flux;
      }
      if (j + 1 < grid_.ny) {
        const double flux = time_step * face_conductance(c, c + grid_.nx, height_y_, grid_.dx, grid_.dy) *
                            (pressure_[c] - pressure_[c + grid_.nx]);
        change_[c] -= flux, change_[c + grid_.nx] += flux;
      }
    }
  for (Chamber& chamber : chambers_) {
    double out = 0.0;
    for (const ChamberLink& link : chamber.links) {
      const double flux = time_step * link_conductance(chamber, link) * (chamber.pressure - pressure_[link.cell]);
      out += flux, change_[link.cell] += flux;
    }
    chamber.mass -= out;
  }
  for (std::size_t c = 0; c < mass_.size(); ++c) {
    if (kind_[c] == CellKind::vent) {
      vented_ += change_[c];
    } else {
      mass_[c] += change_[c];  // never clamped: a stable step keeps it >= 0, and clamping would create mass
    }
  }
  update_pressures();
}

std::int64_t PorousFlow::advance(double time_step, double safety) {
  if (!(time_step >= 0.0) || !(safety > 0.0 && safety <= 1.0))
    throw std::invalid_argument(fmt::format("porous flow: advance by {} s with safety {}", time_step, safety));
  double remaining = time_step;
  std::int64_t steps = 0;
  while (remaining > 0.0) {
    const double limit = safety * stable_time_step();
    // Equal sub-steps over what remains, each within the current limit.
    const double count = std::isfinite(limit) ? std::ceil(remaining / limit * (1.0 - 1e-12)) : 1.0;
    const double step = remaining / std::max(1.0, count);
    euler_step(step);
    remaining -= step;
    ++steps;
    if (remaining <= 1e-12 * time_step) break;
  }
  return steps;
}

double PorousFlow::total_mass() const {
  double total = 0.0;
  for (const Chamber& c : chambers_) total += c.mass;
  for (std::size_t c = 0; c < mass_.size(); ++c)
    if (kind_[c] == CellKind::rock) total += mass_[c];
  return total;
}

}  // namespace brisance::gas
