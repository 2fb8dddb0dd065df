// SPDX-License-Identifier: GPL-3.0-or-later
#include "dem/blast_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>

#include "core/error.hpp"

namespace brisance::dem {
namespace {

/// A square grid of cells over a box, for the crack zone.
struct CellGrid {
  double origin_x = 0.0, origin_y = 0.0, size = 1.0;
  std::int64_t columns = 1, rows = 1;

  std::int64_t column(double x) const {
    return std::clamp(static_cast<std::int64_t>(std::floor((x - origin_x) / size)), std::int64_t{0}, columns - 1);
  }
  std::int64_t row(double y) const {
    return std::clamp(static_cast<std::int64_t>(std::floor((y - origin_y) / size)), std::int64_t{0}, rows - 1);
  }
  std::int64_t cell(double x, double y) const { return row(y) * columns + column(x); }
};

/// The contact point of a bond at t = 0, x_C = x_A + (R_A - delta/2) n (dem/pair_geometry.hpp).
void contact_point(const ParticleSet& disks, ParticleIndex a, ParticleIndex b, double& x, double& y) {
  const double dx = disks.x[b] - disks.x[a], dy = disks.y[b] - disks.y[a];
  const double distance = std::hypot(dx, dy);
  const double arm = distance > 0.0 ? (disks.radius[a] - 0.5 * (disks.radius[a] + disks.radius[b] - distance)) / distance
                                    : 0.0;
  x = disks.x[a] + arm * dx, y = disks.y[a] + arm * dy;
}

/// The broken bonds linked to a hole through cracked cells (8-connected flood fill); marks them in
/// `connected`.
void connected_cracks(const ParticleSet& disks, const BondSet& bonds, const std::vector<BlastHole>& holes,
                        double cell_size, std::vector<bool>& connected) {
  double low_x = disks.x[0], high_x = disks.x[0], low_y = disks.y[0], high_y = disks.y[0];
  for (std::size_t i = 0; i < disks.size(); ++i) {
    low_x = std::min(low_x, disks.x[i] - disks.radius[i]), high_x = std::max(high_x, disks.x[i] + disks.radius[i]);
    low_y = std::min(low_y, disks.y[i] - disks.radius[i]), high_y = std::max(high_y, disks.y[i] + disks.radius[i]);
  }
  CellGrid grid;
  grid.origin_x = low_x, grid.origin_y = low_y, grid.size = cell_size;
  grid.columns = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((high_x - low_x) / cell_size)));
  grid.rows = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((high_y - low_y) / cell_size)));
  const std::int64_t cells = grid.columns * grid.rows;
  std::vector<std::int64_t> bond_cell(bonds.size(), -1);
  std::vector<std::uint8_t> cracked(cells, 0), reached(cells, 0);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    if (bonds.intact(static_cast<BondIndex>(b))) continue;
    double x = 0.0, y = 0.0;
    contact_point(disks, bonds.particle_a[b], bonds.particle_b[b], x, y);
    bond_cell[b] = grid.cell(x, y);
    cracked[bond_cell[b]] = 1;
  }
  // Seeds: the cells that meet a hole grown by one cell, so that the lining's broken bonds (one
  // disk radius outside the wall) are reached however the grid falls.
  std::vector<std::int64_t> queue;
  for (const BlastHole& hole : holes) {
    const double reach = hole.radius + cell_size;
    for (std::int64_t row = grid.row(hole.y - reach); row <= grid.row(hole.y + reach); ++row)
      for (std::int64_t column = grid.column(hole.x - reach); column <= grid.column(hole.x + reach); ++column) {
        const double x0 = grid.origin_x + static_cast<double>(column) * cell_size;
        const double y0 = grid.origin_y + static_cast<double>(row) * cell_size;
        const double nearest_x = std::clamp(hole.x, x0, x0 + cell_size), nearest_y = std::clamp(hole.y, y0, y0 + cell_size);
        const std::int64_t cell = row * grid.columns + column;
        if (std::hypot(nearest_x - hole.x, nearest_y - hole.y) <= reach && !reached[cell]) {
          reached[cell] = 1;
          queue.push_back(cell);
        }
      }
  }
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const std::int64_t row = queue[next] / grid.columns, column = queue[next] % grid.columns;
    for (std::int64_t r = std::max<std::int64_t>(0, row - 1); r <= std::min(grid.rows - 1, row + 1); ++r)
      for (std::int64_t c = std::max<std::int64_t>(0, column - 1); c <= std::min(grid.columns - 1, column + 1); ++c) {
        const std::int64_t cell = r * grid.columns + c;
        if (cracked[cell] && !reached[cell]) reached[cell] = 1, queue.push_back(cell);
      }
  }
  connected.assign(bonds.size(), false);
  for (std::size_t b = 0; b < bonds.size(); ++b) connected[b] = bond_cell[b] >= 0 && reached[bond_cell[b]];
}

}  // namespace

double fragment_rock_size(double solid_area, double porosity) {
  return std::sqrt(4.0 * solid_area / ((1.0 - porosity) * std::numbers::pi));
}

std::optional<double> passing_size(const std::vector<PassingPoint>& curve, double fraction) {
  for (const PassingPoint& point : curve)
    if (point.passing >= fraction * (1.0 - 1e-12)) return point.size;
  return std::nullopt;
}

BlastMetrics blast_metrics(const ParticleSet& reference, const BondSet& bonds, const ParticleFragments& fragments,
                           double porosity, const std::vector<BlastHole>& holes, const BlastGeometry& geometry,
                           const BlastMetricsOptions& options) {
  for (const double value : {options.powder_size, options.oversize_size, options.cell_size})
    if (value < 0.0 || !std::isfinite(value))
      throw InputError(fmt::format("blast metrics: thresholds and the cell size must be >= 0, got {}", value));
  if (!(porosity >= 0.0 && porosity < 1.0))
    throw InputError(fmt::format("blast metrics: the porosity must lie in [0, 1), got {}", porosity));
  const std::size_t count = reference.size();
  if (fragments.particle_fragment.size() != count)
    throw InputError(fmt::format("blast metrics: {} disks but fragments of {}", count, fragments.particle_fragment.size()));
  BlastMetrics metrics;
  metrics.problem = geometry.problem;
  if (count == 0) {
    if (metrics.problem.empty()) metrics.problem = "no disks";
    return metrics;
  }

  double mean_diameter = 0.0;
  for (const double radius : reference.radius) mean_diameter += 2.0 * radius / static_cast<double>(count);
  metrics.powder_size = options.powder_size > 0.0 ? options.powder_size : powder_diameters * mean_diameter;
  metrics.cell_size = options.cell_size > 0.0 ? options.cell_size : 2.0 * reference.largest_radius();

  // Back-break: the deepest broken bond behind the row among those linked to a hole.
  std::vector<bool> connected;
  connected_cracks(reference, bonds, holes, metrics.cell_size, connected);
  double deepest = 0.0;
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    if (bonds.intact(static_cast<BondIndex>(b))) continue;
    ++metrics.broken_bonds;
    if (!connected[b]) continue;
    ++metrics.connected_cracks;
    if (!geometry.valid()) continue;
    double x = 0.0, y = 0.0;
    contact_point(reference, bonds.particle_a[b], bonds.particle_b[b], x, y);
    deepest = std::max(deepest, -geometry.ahead(x, y));
  }

  // Fragment sizes and the powder, over every bonded disk.
  std::vector<bool> bonded(count, false);
  for (std::size_t b = 0; b < bonds.size(); ++b) bonded[bonds.particle_a[b]] = bonded[bonds.particle_b[b]] = true;
  for (const ParticleFragment& fragment : fragments.fragments)
    metrics.fragment_size.push_back(fragment_rock_size(fragment.area, porosity));
  for (std::size_t i = 0; i < count; ++i) {
    if (!bonded[i]) {
      ++metrics.unbonded_particles;
      continue;
    }
    if (metrics.fragment_size[fragments.particle_fragment[i]] < metrics.powder_size)
      metrics.powdered_area += std::numbers::pi * reference.radius[i] * reference.radius[i] / (1.0 - porosity);
  }
  if (!geometry.valid()) return metrics;

  // The blasted zone and its mass per fragment.
  metrics.back_break = deepest;
  metrics.oversize_size =
      options.oversize_size > 0.0 ? options.oversize_size : oversize_burden_fraction * geometry.burden;
  metrics.zone_lateral_margin = holes.size() > 1 ? 0.5 * geometry.spacing : geometry.burden;
  std::vector<double> zone_mass(fragments.fragments.size(), 0.0);
  for (std::size_t i = 0; i < count; ++i) {
    const double along = geometry.along(reference.x[i], reference.y[i]);
    if (!bonded[i] || geometry.ahead(reference.x[i], reference.y[i]) < -deepest ||
        along < geometry.row_start - metrics.zone_lateral_margin || along > geometry.row_end + metrics.zone_lateral_margin)
      continue;
    zone_mass[fragments.particle_fragment[i]] += reference.mass[i];
    metrics.zone_mass += reference.mass[i];
    ++metrics.zone_particles;
  }
  if (!(metrics.zone_mass > 0.0)) {
    metrics.problem = "the blasted zone holds no bonded disk";
    return metrics;
  }
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < zone_mass.size(); ++f)
    if (zone_mass[f] > 0.0) order.push_back(f);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return metrics.fragment_size[a] < metrics.fragment_size[b]; });
  double passed = 0.0, oversize = 0.0;
  for (const std::size_t f : order) {
    passed += zone_mass[f];
    if (metrics.fragment_size[f] > metrics.oversize_size) oversize += zone_mass[f];
    // Fragments of one size are one step of the curve.
    if (!metrics.passing.empty() && metrics.passing.back().size == metrics.fragment_size[f])
      metrics.passing.back().passing = passed / metrics.zone_mass;
    else
      metrics.passing.push_back({metrics.fragment_size[f], passed / metrics.zone_mass});
  }
  metrics.passing.back().passing = 1.0;  // the sum's round-off
  metrics.oversize_fraction = oversize / metrics.zone_mass;
  return metrics;
}

}  // namespace brisance::dem
