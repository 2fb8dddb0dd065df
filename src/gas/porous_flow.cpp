// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/porous_flow.hpp"

#include "gas/collar_vent.hpp"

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
  owner_.assign(count, -1);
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

void PorousFlow::restore(std::vector<double> mass, const std::vector<double>& chamber_mass, std::vector<std::int32_t> owner,
                         double vented) {
  if (mass.size() != mass_.size() || chamber_mass.size() != chambers_.size() || owner.size() != mass_.size())
    throw std::invalid_argument(fmt::format("porous flow: {} masses and {} owners for {} cells, {} for {} chambers", mass.size(),
                                            owner.size(), mass_.size(), chamber_mass.size(), chambers_.size()));
  for (const std::int32_t o : owner)
    if (o < -1 || o >= static_cast<std::int32_t>(chambers_.size()))
      throw std::invalid_argument(fmt::format("porous flow: a cell owned by chamber {} of {}", o, chambers_.size()));
  mass_ = std::move(mass);
  owner_ = std::move(owner);
  for (std::size_t c = 0; c < chambers_.size(); ++c) chambers_[c].mass = chamber_mass[c];
  vented_ = vented;
  update_pressures();
}

std::size_t PorousFlow::add_chamber() {
  chambers_.emplace_back();
  return chambers_.size() - 1;
}

void PorousFlow::set_chamber(std::size_t chamber, double hole_volume, const std::vector<std::int64_t>& cells) {
  Chamber& c = chambers_.at(chamber);
  if (!(hole_volume > 0.0))
    throw std::invalid_argument(fmt::format("porous flow: chamber {} with a hole of {} m^2", chamber, hole_volume));
  const auto self = static_cast<std::int32_t>(chamber);
  const double area = grid_.dx * grid_.dy;
  std::vector<std::uint8_t> keep(mass_.size(), 0);
  for (const std::int64_t cell : cells) {
    if (cell < 0 || cell >= grid_.size())
      throw std::invalid_argument(fmt::format("porous flow: chamber {} owns cell {} of {}", chamber, cell, grid_.size()));
    // A vent cell stays open to the atmosphere; a cell another chamber holds stays with it.
    if (kind_[cell] == CellKind::rock && (owner_[cell] == -1 || owner_[cell] == self)) keep[cell] = 1;
  }
  // Cells the wall has left take their share of the chamber's gas; cells it now crosses bring theirs.
  const double density = c.volume > 0.0 ? c.mass / c.volume : 0.0;
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    if (owner_[i] == self && !keep[i]) {
      const double share = std::min(c.mass, density * void_fraction_[i] * area);
      mass_[i] += share, c.mass -= share, owner_[i] = -1;
    } else if (keep[i] && owner_[i] != self) {
      c.mass += mass_[i], mass_[i] = 0.0, owner_[i] = self;
    }
  }
  c.hole_volume = hole_volume;
  update_pressures();
}

void PorousFlow::set_collar_opening(std::size_t chamber, double opening) {
  if (!(opening >= 0.0) || !std::isfinite(opening))
    throw std::invalid_argument(fmt::format("porous flow: collar opening {} m of chamber {}", opening, chamber));
  chambers_.at(chamber).collar_opening = opening;
}

double PorousFlow::collar_outflow(const Chamber& c) const {
  if (!(c.collar_opening > 0.0) || !(c.mass > 0.0) || !(c.volume > 0.0)) return 0.0;
  return c.collar_opening * collar_mass_flux(c.pressure, c.mass / c.volume, gas_.exponent, atmospheric_pressure_);
}

void PorousFlow::add_chamber_mass(std::size_t chamber, double mass) {
  Chamber& c = chambers_.at(chamber);
  if (!(mass >= 0.0) || !(c.hole_volume > 0.0))
    throw std::invalid_argument(
        fmt::format("porous flow: {} kg/m into chamber {} with a hole of {} m^2", mass, chamber, c.hole_volume));
  c.mass += mass;
  update_pressures();
}

void PorousFlow::update_pressures() {
  // A chamber fills its hole and the crack voids of the cells its wall crosses.
  const double area = grid_.dx * grid_.dy;
  for (Chamber& c : chambers_) c.volume = c.hole_volume;
  for (std::size_t i = 0; i < mass_.size(); ++i)
    if (owner_[i] >= 0) chambers_[static_cast<std::size_t>(owner_[i])].volume += void_fraction_[i] * area;
  for (Chamber& c : chambers_) c.pressure = c.mass > 0.0 && c.volume > 0.0 ? gas_.pressure(c.mass / c.volume) : 0.0;
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    if (kind_[i] == CellKind::vent) {
      pressure_[i] = atmospheric_pressure_;
    } else if (owner_[i] >= 0) {
      pressure_[i] = chambers_[static_cast<std::size_t>(owner_[i])].pressure;
    } else {
      const double volume = void_fraction_[i] * area;
      pressure_[i] = mass_[i] > 0.0 && volume > 0.0 ? gas_.pressure(mass_[i] / volume) : 0.0;
    }
  }
}

double PorousFlow::node_density(std::int64_t cell) const {
  if (owner_[cell] >= 0) {
    const Chamber& c = chambers_[static_cast<std::size_t>(owner_[cell])];
    return c.volume > 0.0 ? c.mass / c.volume : 0.0;
  }
  return mass_[cell] > 0.0 ? mass_[cell] / (void_fraction_[cell] * grid_.dx * grid_.dy) : 0.0;
}

double PorousFlow::face_conductance(std::int64_t a, std::int64_t b, const std::vector<double>& heights, double length,
                                    double distance) const {
  const bool vent_a = kind_[a] == CellKind::vent, vent_b = kind_[b] == CellKind::vent;
  if (vent_a && vent_b) return 0.0;
  if (owner_[a] >= 0 && owner_[a] == owner_[b]) return 0.0;  // inside one chamber: one pressure
  // A face is open between two voids, or between a void and a vent; vents only take gas (the
  // products do not draw the atmosphere in).
  if ((!vent_a && !(void_fraction_[a] > 0.0)) || (!vent_b && !(void_fraction_[b] > 0.0))) return 0.0;
  const std::int64_t upstream = pressure_[a] >= pressure_[b] ? a : b;
  if (kind_[upstream] == CellKind::vent) return 0.0;
  const double density = node_density(upstream);
  const double height = heights[upstream];
  // α ρ v L = K (p_a − p_b) with v = −(h̄²/12μ_t) ∂p/∂n, all upstream (eqs. 3.9-3.10); a
  // chamber's cell lends its cracks' α and h̄ and the chamber's density.
  return void_fraction_[upstream] * density * height * height / (12.0 * eddy_viscosity_) * length / distance;
}

void PorousFlow::compute_conductances() const {
  conductance_x_.assign(mass_.size(), 0.0);
  conductance_y_.assign(mass_.size(), 0.0);
  for (std::int32_t j = 0; j < grid_.ny; ++j)
    for (std::int32_t i = 0; i < grid_.nx; ++i) {
      const std::int64_t c = grid_.index(i, j);
      if (i + 1 < grid_.nx) conductance_x_[c] = face_conductance(c, c + 1, height_x_, grid_.dy, grid_.dx);
      if (j + 1 < grid_.ny) conductance_y_[c] = face_conductance(c, c + grid_.nx, height_y_, grid_.dx, grid_.dy);
    }
}

double PorousFlow::limit_from_conductances() const {
  // Σ_f K_f and the highest pressure among each node (a free cell, or a chamber with its cells)
  // and its neighbours, face by face.
  const std::size_t count = mass_.size(), nodes = count + chambers_.size();
  auto node = [&](std::int64_t cell) {
    return owner_[cell] >= 0 ? count + static_cast<std::size_t>(owner_[cell]) : static_cast<std::size_t>(cell);
  };
  std::vector<double>& sum = scratch_sum_;
  std::vector<double>& high = scratch_high_;
  sum.assign(nodes, 0.0);
  high.assign(nodes, 0.0);
  for (std::size_t c = 0; c < count; ++c) high[node(static_cast<std::int64_t>(c))] = pressure_[c];
  auto face = [&](std::int64_t a, std::int64_t b, double k) {
    if (!(k > 0.0)) return;
    const std::size_t na = node(a), nb = node(b);
    sum[na] += k, sum[nb] += k;
    if (kind_[a] == CellKind::rock && kind_[b] == CellKind::rock)
      high[na] = std::max(high[na], pressure_[b]), high[nb] = std::max(high[nb], pressure_[a]);
  };
  for (std::int32_t j = 0; j < grid_.ny; ++j)
    for (std::int32_t i = 0; i < grid_.nx; ++i) {
      const std::int64_t c = grid_.index(i, j);
      if (i + 1 < grid_.nx) face(c, c + 1, conductance_x_[c]);
      if (j + 1 < grid_.ny) face(c, c + grid_.nx, conductance_y_[c]);
    }
  // Linearised about the higher of its own and its neighbours' pressures: a node that receives gas
  // is then limited as if it already held the upstream's, so it cannot overshoot it.
  const double area = grid_.dx * grid_.dy;
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < nodes; ++n) {
    if (!(sum[n] > 0.0) || !(high[n] > 0.0)) continue;
    if (n < count && kind_[n] != CellKind::rock) continue;
    const double volume = n < count ? void_fraction_[n] * area : chambers_[n - count].volume;
    step = std::min(step, volume * gas_.density(high[n]) / (gas_.exponent * high[n] * sum[n]));
  }
  // A venting collar empties its chamber at the rate q/M: a step of at most M/q keeps its mass
  // positive (it is far longer than the cracks' limit: M/q ~ L_column/a, milliseconds).
  for (const Chamber& c : chambers_)
    if (const double out = collar_outflow(c); out > 0.0) step = std::min(step, c.mass / out);
  return step;
}

double PorousFlow::stable_time_step() const {
  compute_conductances();
  return limit_from_conductances();
}

void PorousFlow::apply_fluxes(double time_step) {
  std::fill(change_.begin(), change_.end(), 0.0);
  // Each face once: the flux leaves one cell and enters the other, so the update conserves mass exactly.
  for (std::int32_t j = 0; j < grid_.ny; ++j)
    for (std::int32_t i = 0; i < grid_.nx; ++i) {
      const std::int64_t c = grid_.index(i, j);
      if (i + 1 < grid_.nx) {
        const double flux = time_step * conductance_x_[c] * (pressure_[c] - pressure_[c + 1]);
        change_[c] -= flux, change_[c + 1] += flux;
      }
      if (j + 1 < grid_.ny) {
        const double flux = time_step * conductance_y_[c] * (pressure_[c] - pressure_[c + grid_.nx]);
        change_[c] -= flux, change_[c + grid_.nx] += flux;
      }
    }
  // An unstemmed hole's collar, at the sub-step's start state like the faces.
  for (Chamber& c : chambers_) {
    // Never below the atmosphere's density: the subsonic flux ~ √(p − p_a) would overshoot it.
    const double out =
        std::min(std::max(0.0, c.mass - gas_.density(atmospheric_pressure_) * c.volume), time_step * collar_outflow(c));
    c.mass -= out;
    vented_ += out;
  }
  for (std::size_t c = 0; c < mass_.size(); ++c) {
    if (kind_[c] == CellKind::vent) {
      vented_ += change_[c];
    } else if (owner_[c] >= 0) {
      chambers_[static_cast<std::size_t>(owner_[c])].mass += change_[c];
    } else {
      mass_[c] += change_[c];  // never clamped: a stable step keeps it >= 0, and clamping would create mass
    }
  }
  update_pressures();
}

void PorousFlow::euler_step(double time_step) {
  compute_conductances();
  apply_fluxes(time_step);
}

std::int64_t PorousFlow::advance(double time_step, double safety) {
  if (!(time_step >= 0.0) || !(safety > 0.0 && safety <= 1.0))
    throw std::invalid_argument(fmt::format("porous flow: advance by {} s with safety {}", time_step, safety));
  double remaining = time_step;
  std::int64_t steps = 0;
  while (remaining > 0.0) {
    // The faces' conductances once per sub-step: they give both its limit and its fluxes.
    compute_conductances();
    const double limit = safety * limit_from_conductances();
    // Equal sub-steps over what remains, each within the current limit.
    const double count = std::isfinite(limit) ? std::ceil(remaining / limit * (1.0 - 1e-12)) : 1.0;
    const double step = remaining / std::max(1.0, count);
    apply_fluxes(step);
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
