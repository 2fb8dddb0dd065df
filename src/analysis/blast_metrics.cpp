// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/blast_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace brisance::analysis {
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

}  // namespace

std::optional<double> passing_size(const std::vector<PassingPoint>& curve, double fraction) {
  for (const PassingPoint& point : curve)
    if (point.passing >= fraction * (1.0 - 1e-12)) return point.size;
  return std::nullopt;
}

std::vector<std::uint8_t> connected_cracks(const BlastState& state, const std::vector<BlastHole>& holes, double cell_size) {
  const BlastBox& box = state.bounds;
  CellGrid grid;
  grid.origin_x = box.x_min, grid.origin_y = box.y_min, grid.size = cell_size;
  grid.columns = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((box.x_max - box.x_min) / cell_size)));
  grid.rows = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((box.y_max - box.y_min) / cell_size)));
  const std::int64_t cells = grid.columns * grid.rows;
  const std::size_t broken = state.broken_x.size();
  std::vector<std::int64_t> link_cell(broken);
  std::vector<std::uint8_t> cracked(cells, 0), reached(cells, 0);
  for (std::size_t k = 0; k < broken; ++k) {
    link_cell[k] = grid.cell(state.broken_x[k], state.broken_y[k]);
    cracked[link_cell[k]] = 1;
  }
  // Seeds: the cells that meet a hole grown by one cell, so that the broken links lining its wall
  // (a particle radius or half an element outside it) are reached however the grid falls.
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
  std::vector<std::uint8_t> connected(broken);
  for (std::size_t k = 0; k < broken; ++k) connected[k] = reached[link_cell[k]];
  return connected;
}

BlastMetrics blast_metrics(const BlastState& state, const std::vector<BlastHole>& holes, const BlastGeometry& geometry,
                           const BlastThresholds& thresholds) {
  if (!(thresholds.powder_size > 0.0 && std::isfinite(thresholds.powder_size) && thresholds.cell_size > 0.0 &&
        std::isfinite(thresholds.cell_size) && std::isfinite(thresholds.oversize_size)))
    throw InputError(
        fmt::format("blast metrics: the powder size ({}) and the cell size ({}) must be positive and the "
                    "oversize size ({}) finite",
                    thresholds.powder_size, thresholds.cell_size, thresholds.oversize_size));
  const std::size_t count = state.x.size();
  if (state.y.size() != count || state.mass.size() != count || state.rock_area.size() != count ||
      state.fragment.size() != count || (!state.counted.empty() && state.counted.size() != count) ||
      (!state.vx.empty() && state.vx.size() != count) || state.vy.size() != state.vx.size() ||
      state.broken_y.size() != state.broken_x.size())
    throw InputError(fmt::format("blast metrics: the arrays of the {} items or of the {} broken links differ in length", count,
                                 state.broken_x.size()));
  for (const std::int32_t fragment : state.fragment)
    if (fragment < 0 || static_cast<std::size_t>(fragment) >= state.fragment_size.size())
      throw InputError(fmt::format("blast metrics: fragment {} of an item is not one of the {} fragments", fragment,
                                   state.fragment_size.size()));
  auto counted = [&state](std::size_t i) { return state.counted.empty() || state.counted[i] != 0; };
  BlastMetrics metrics;
  metrics.problem = geometry.problem;
  metrics.powder_size = thresholds.powder_size;
  metrics.cell_size = thresholds.cell_size;

  // Back-break: the deepest broken link behind the row among those linked to a hole.
  const std::vector<std::uint8_t> connected = connected_cracks(state, holes, metrics.cell_size);
  double deepest = 0.0;
  for (std::size_t k = 0; k < connected.size(); ++k) {
    ++metrics.broken_links;
    if (!connected[k]) continue;
    ++metrics.connected_cracks;
    if (geometry.valid()) deepest = std::max(deepest, -geometry.ahead(state.broken_x[k], state.broken_y[k]));
  }

  // The powder, over every counted item.
  for (std::size_t i = 0; i < count; ++i) {
    if (!counted(i)) {
      ++metrics.items_left_out;
      continue;
    }
    if (state.fragment_size[state.fragment[i]] < metrics.powder_size) metrics.powdered_area += state.rock_area[i];
  }
  if (!geometry.valid()) return metrics;

  // The blasted zone and its mass per fragment.
  metrics.back_break = deepest;
  metrics.oversize_size = thresholds.oversize_size > 0.0 ? thresholds.oversize_size : oversize_burden_fraction * geometry.burden;
  metrics.zone_lateral_margin = holes.size() > 1 ? 0.5 * geometry.spacing : geometry.burden;
  std::vector<double> zone_mass(state.fragment_size.size(), 0.0);
  double momentum = 0.0, kinetic = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double along = geometry.along(state.x[i], state.y[i]);
    if (!counted(i) || geometry.ahead(state.x[i], state.y[i]) < -deepest ||
        along < geometry.row_start - metrics.zone_lateral_margin || along > geometry.row_end + metrics.zone_lateral_margin)
      continue;
    zone_mass[state.fragment[i]] += state.mass[i];
    metrics.zone_mass += state.mass[i];
    ++metrics.zone_items;
    if (!state.vx.empty()) {
      momentum += state.mass[i] * (state.vx[i] * geometry.normal_x + state.vy[i] * geometry.normal_y);
      kinetic += 0.5 * state.mass[i] * (state.vx[i] * state.vx[i] + state.vy[i] * state.vy[i]);
    }
  }
  if (!state.vx.empty() && metrics.zone_mass > 0.0) {
    metrics.heave_velocity = momentum / metrics.zone_mass;
    metrics.zone_kinetic_energy = kinetic;
  }
  if (!(metrics.zone_mass > 0.0)) {
    metrics.problem = "the blasted zone holds no rock (no counted disk or triangle lies in it)";
    return metrics;
  }
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < zone_mass.size(); ++f)
    if (zone_mass[f] > 0.0) order.push_back(f);
  const std::span<const double> size = state.fragment_size;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] < size[b]; });
  double passed = 0.0, oversize = 0.0;
  for (const std::size_t f : order) {
    passed += zone_mass[f];
    if (size[f] > metrics.oversize_size) oversize += zone_mass[f];
    // Fragments of one size are one step of the curve.
    if (!metrics.passing.empty() && metrics.passing.back().size == size[f])
      metrics.passing.back().passing = passed / metrics.zone_mass;
    else
      metrics.passing.push_back({size[f], passed / metrics.zone_mass});
  }
  metrics.passing.back().passing = 1.0;  // the sum's round-off
  metrics.oversize_fraction = oversize / metrics.zone_mass;
  return metrics;
}

}  // namespace brisance::analysis
