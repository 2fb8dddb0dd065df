// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/void_raster.hpp"

#include <algorithm>
#include <cmath>

namespace brisance::gas {
namespace {

/// Cells [first, last] covering [low, high] along one axis of the grid, clamped to it, with one
/// cell more on each side: a point on a grid line may round into the cell below it, where the
/// exact half-open test then finds it outside (a crack along a grid line was lost whole).
std::pair<std::int32_t, std::int32_t> cell_range(double low, double high, double origin, double size, std::int32_t count) {
  const auto first = static_cast<std::int32_t>(std::floor((low - origin) / size)) - 1;
  const auto last = static_cast<std::int32_t>(std::floor((high - origin) / size)) + 1;
  return {std::max(first, 0), std::min(last, count - 1)};
}

}  // namespace

std::vector<std::pair<std::int64_t, double>> segment_cells(const FlowGrid& grid, double ax, double ay, double bx, double by) {
  std::vector<std::pair<std::int64_t, double>> cells;
  const double dx = bx - ax, dy = by - ay;
  const auto [i0, i1] = cell_range(std::min(ax, bx), std::max(ax, bx), grid.x0, grid.dx, grid.nx);
  const auto [j0, j1] = cell_range(std::min(ay, by), std::max(ay, by), grid.y0, grid.dy, grid.ny);
  for (std::int32_t j = j0; j <= j1; ++j)
    for (std::int32_t i = i0; i <= i1; ++i) {
      // Liang–Barsky: the parameter interval [s0, s1] of a + s (b − a) inside the cell.
      const double low[2] = {grid.x0 + i * grid.dx, grid.y0 + j * grid.dy};
      const double high[2] = {low[0] + grid.dx, low[1] + grid.dy};
      const double start[2] = {ax, ay}, step[2] = {dx, dy};
      double s0 = 0.0, s1 = 1.0;
      for (int axis = 0; axis < 2 && s0 < s1; ++axis) {
        if (step[axis] == 0.0) {
          if (start[axis] < low[axis] || start[axis] >= high[axis]) s1 = s0;  // parallel, outside (half-open cells)
          continue;
        }
        const double a = (low[axis] - start[axis]) / step[axis], b = (high[axis] - start[axis]) / step[axis];
        s0 = std::max(s0, std::min(a, b));
        s1 = std::min(s1, std::max(a, b));
      }
      if (s1 > s0) cells.emplace_back(grid.index(i, j), s1 - s0);
    }
  return cells;
}

PorousGeometry rasterise_cracks(const FlowGrid& grid, const std::vector<CrackVoid>& cracks) {
  const auto count = static_cast<std::size_t>(grid.size());
  std::vector<double> area(count, 0.0), weighted_x(count, 0.0), weighted_y(count, 0.0);
  for (const CrackVoid& crack : cracks) {
    const double dx = crack.bx - crack.ax, dy = crack.by - crack.ay;
    const double length = std::hypot(dx, dy);
    if (!(length > 0.0) || !(crack.area > 0.0)) continue;
    const double aperture = crack.area / length, tx = dx / length, ty = dy / length;
    for (const auto& [cell, fraction] : segment_cells(grid, crack.ax, crack.ay, crack.bx, crack.by)) {
      const auto c = static_cast<std::size_t>(cell);
      const double part = crack.area * fraction;
      area[c] += part;
      weighted_x[c] += part * aperture * aperture * tx * tx;
      weighted_y[c] += part * aperture * aperture * ty * ty;
    }
  }
  PorousGeometry geometry{std::vector<double>(count, 0.0), std::vector<double>(count, 0.0), std::vector<double>(count, 0.0)};
  const double cell_area = grid.dx * grid.dy;
  for (std::size_t c = 0; c < count; ++c) {
    if (!(area[c] > 0.0)) continue;
    geometry.void_fraction[c] = std::min(1.0, area[c] / cell_area);
    geometry.height_x[c] = std::sqrt(weighted_x[c] / area[c]);
    geometry.height_y[c] = std::sqrt(weighted_y[c] / area[c]);
  }
  return geometry;
}

}  // namespace brisance::gas
