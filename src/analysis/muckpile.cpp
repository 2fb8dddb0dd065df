// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/muckpile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace brisance::analysis {

SurfaceProfile rock_surface(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<std::array<std::int32_t, 3>>& triangles, double x_min, double x_max,
                            std::size_t columns) {
  if (columns < 2 || !(x_max > x_min)) throw std::invalid_argument("rock_surface: needs two columns over a positive width");
  SurfaceProfile profile;
  const double spacing = (x_max - x_min) / static_cast<double>(columns - 1);
  profile.x.resize(columns);
  for (std::size_t k = 0; k < columns; ++k) profile.x[k] = x_min + spacing * static_cast<double>(k);
  profile.top.assign(columns, -std::numeric_limits<double>::infinity());
  for (const auto& t : triangles) {
    const double low = std::min({x[t[0]], x[t[1]], x[t[2]]}), high = std::max({x[t[0]], x[t[1]], x[t[2]]});
    const auto first = static_cast<std::int64_t>(std::ceil((low - x_min) / spacing));
    const auto last = static_cast<std::int64_t>(std::floor((high - x_min) / spacing));
    for (std::int64_t k = std::max<std::int64_t>(first, 0);
         k <= std::min<std::int64_t>(last, static_cast<std::int64_t>(columns) - 1); ++k) {
      const double column = profile.x[static_cast<std::size_t>(k)];
      // The line crosses the triangle's boundary on its edges: the highest crossing is its top there.
      double top = -std::numeric_limits<double>::infinity();
      for (int e = 0; e < 3; ++e) {
        const double xa = x[t[e]], ya = y[t[e]], xb = x[t[(e + 1) % 3]], yb = y[t[(e + 1) % 3]];
        if (column < std::min(xa, xb) || column > std::max(xa, xb)) continue;
        top = std::max(top, xa == xb ? std::max(ya, yb) : ya + (yb - ya) * (column - xa) / (xb - xa));
      }
      double& best = profile.top[static_cast<std::size_t>(k)];
      best = std::max(best, top);
    }
  }
  for (double& top : profile.top)
    if (std::isinf(top)) top = std::numeric_limits<double>::quiet_NaN();
  return profile;
}

double largest_throw(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& x0,
                     const std::vector<double>& y0, double normal_x, double normal_y) {
  double largest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) largest = std::max(largest, (x[i] - x0[i]) * normal_x + (y[i] - y0[i]) * normal_y);
  return largest;
}

}  // namespace brisance::analysis
