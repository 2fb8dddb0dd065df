// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/void_raster.hpp"

#include <algorithm>
#include <cmath>

namespace brisance::gas {
namespace {

using Polygon = std::vector<std::array<double, 2>>;

/// Keeps the part of `polygon` on the side of the line where inside(p) holds; `cut` gives the
/// crossing of an edge p → q with the line.
template <class Inside, class Cut>
Polygon clip(const Polygon& polygon, Inside inside, Cut cut) {
  Polygon out;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const auto& p = polygon[k];
    const auto& q = polygon[(k + 1) % polygon.size()];
    const bool p_in = inside(p), q_in = inside(q);
    if (p_in) out.push_back(p);
    if (p_in != q_in) out.push_back(cut(p, q));
  }
  return out;
}

double shoelace(const Polygon& polygon) {
  double twice = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const auto& p = polygon[k];
    const auto& q = polygon[(k + 1) % polygon.size()];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * std::abs(twice);
}

/// Cells [first, last] covering [low, high] along one axis of the grid, clamped to it.
std::pair<std::int32_t, std::int32_t> cell_range(double low, double high, double origin, double size, std::int32_t count) {
  const auto first = static_cast<std::int32_t>(std::floor((low - origin) / size));
  const auto last = static_cast<std::int32_t>(std::floor((high - origin) / size));
  return {std::max(first, 0), std::min(last, count - 1)};
}

}  // namespace

double clipped_area(const Polygon& polygon, double x0, double y0, double x1, double y1) {
  auto at_x = [](double x) {
    return [x](const std::array<double, 2>& p, const std::array<double, 2>& q) {
      const double s = (x - p[0]) / (q[0] - p[0]);
      return std::array<double, 2>{x, p[1] + s * (q[1] - p[1])};
    };
  };
  auto at_y = [](double y) {
    return [y](const std::array<double, 2>& p, const std::array<double, 2>& q) {
      const double s = (y - p[1]) / (q[1] - p[1]);
      return std::array<double, 2>{p[0] + s * (q[0] - p[0]), y};
    };
  };
  Polygon part = clip(
      polygon, [x0](const auto& p) { return p[0] >= x0; }, at_x(x0));
  part = clip(
      part, [x1](const auto& p) { return p[0] <= x1; }, at_x(x1));
  part = clip(
      part, [y0](const auto& p) { return p[1] >= y0; }, at_y(y0));
  part = clip(
      part, [y1](const auto& p) { return p[1] <= y1; }, at_y(y1));
  // Clipping a concave polygon can leave zero-width spurs along the rectangle's sides: they add
  // no area to the shoelace sum.
  return part.size() < 3 ? 0.0 : shoelace(part);
}

PorousGeometry rasterise_voids(const FlowGrid& grid, const RockVoids& voids) {
  const auto count = static_cast<std::size_t>(grid.size());
  std::vector<double> area(count, 0.0), weighted_x(count, 0.0), weighted_y(count, 0.0);
  for (const CrackVoid& crack : voids.cracks) {
    const double dx = crack.bx - crack.ax, dy = crack.by - crack.ay;
    const double length = std::hypot(dx, dy);
    if (!(length > 0.0) || !(crack.area > 0.0)) continue;
    const double aperture = crack.area / length, tx = dx / length, ty = dy / length;
    const auto [i0, i1] = cell_range(std::min(crack.ax, crack.bx), std::max(crack.ax, crack.bx), grid.x0, grid.dx, grid.nx);
    const auto [j0, j1] = cell_range(std::min(crack.ay, crack.by), std::max(crack.ay, crack.by), grid.y0, grid.dy, grid.ny);
    for (std::int32_t j = j0; j <= j1; ++j)
      for (std::int32_t i = i0; i <= i1; ++i) {
        // Liang–Barsky: the parameter interval [s0, s1] of a + s (b − a) inside the cell.
        const double low[2] = {grid.x0 + i * grid.dx, grid.y0 + j * grid.dy};
        const double high[2] = {low[0] + grid.dx, low[1] + grid.dy};
        const double start[2] = {crack.ax, crack.ay}, step[2] = {dx, dy};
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
        if (!(s1 > s0)) continue;
        const std::size_t c = static_cast<std::size_t>(grid.index(i, j));
        const double part = crack.area * (s1 - s0);
        area[c] += part;
        weighted_x[c] += part * aperture * aperture * tx * tx;
        weighted_y[c] += part * aperture * aperture * ty * ty;
      }
  }
  for (const Polygon& hole : voids.holes) {
    double x_low = hole.front()[0], x_high = x_low, y_low = hole.front()[1], y_high = y_low;
    for (const auto& p : hole)
      x_low = std::min(x_low, p[0]), x_high = std::max(x_high, p[0]), y_low = std::min(y_low, p[1]),
      y_high = std::max(y_high, p[1]);
    const auto [i0, i1] = cell_range(x_low, x_high, grid.x0, grid.dx, grid.nx);
    const auto [j0, j1] = cell_range(y_low, y_high, grid.y0, grid.dy, grid.ny);
    for (std::int32_t j = j0; j <= j1; ++j)
      for (std::int32_t i = i0; i <= i1; ++i) {
        const double x0 = grid.x0 + i * grid.dx, y0 = grid.y0 + j * grid.dy;
        const double part = clipped_area(hole, x0, y0, x0 + grid.dx, y0 + grid.dy);
        if (!(part > 0.0)) continue;
        const std::size_t c = static_cast<std::size_t>(grid.index(i, j));
        area[c] += part;
        weighted_x[c] += part * grid.dx * grid.dx;
        weighted_y[c] += part * grid.dy * grid.dy;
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
