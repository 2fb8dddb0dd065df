// SPDX-License-Identifier: GPL-3.0-or-later
// The rock's cracks on the porous-flow grid (gas/void_raster.hpp): every crack's area lands in the
// cells it crosses and nowhere else, and the mean crack heights give each cell the cubic-law
// conductance of its cracks.
#include "gas/void_raster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace brisance::gas {
namespace {

TEST(VoidRaster, CrackAreaGoesToTheCellsItCrosses) {
  const FlowGrid grid{0.0, 0.0, 0.1, 0.1, 10, 10};
  // From (0.05, 0.12) to (0.93, 0.71): 30 mm² of opening (an aperture of about 0.03 mm).
  const CrackVoid crack{0.05, 0.12, 0.93, 0.71, 3e-5};
  const PorousGeometry g = rasterise_cracks(grid, {crack});
  double total = 0.0;
  int cells = 0;
  const double length = std::hypot(crack.bx - crack.ax, crack.by - crack.ay), aperture = crack.area / length;
  const double tx = (crack.bx - crack.ax) / length, ty = (crack.by - crack.ay) / length;
  for (std::int32_t j = 0; j < grid.ny; ++j)
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(grid.index(i, j));
      total += g.void_fraction[c] * grid.dx * grid.dy;
      if (g.void_fraction[c] == 0.0) continue;
      ++cells;
      // One crack in a cell: its heights are its aperture projected on the axes.
      EXPECT_NEAR(g.height_x[c], aperture * std::abs(tx), 1e-12 * aperture);
      EXPECT_NEAR(g.height_y[c], aperture * std::abs(ty), 1e-12 * aperture);
    }
  EXPECT_NEAR(total, crack.area, 1e-15);
  // It starts in cell (0, 1), ends in (9, 7) and crosses 9 vertical and 6 horizontal grid lines.
  EXPECT_EQ(cells, 16);
  EXPECT_GT(g.void_fraction[grid.index(0, 1)], 0.0);
  EXPECT_GT(g.void_fraction[grid.index(9, 7)], 0.0);
}

TEST(VoidRaster, CracksAlongGridLinesKeepTheirWholeArea) {
  // Grid lines at −0.5 + k 0.1: y = 0 and x = 0 round (0.5/0.1 < 5 in floating point) into the
  // cells below them, where the half-open cells do not hold them.
  const FlowGrid grid{-0.5, -0.5, 0.1, 0.1, 10, 10};
  for (const CrackVoid& crack : {CrackVoid{0.05, 0.0, 0.45, 0.0, 8e-6}, CrackVoid{0.0, -0.42, 0.0, 0.31, 5e-6}}) {
    const PorousGeometry g = rasterise_cracks(grid, {crack});
    double total = 0.0;
    for (const double fraction : g.void_fraction) total += fraction * grid.dx * grid.dy;
    EXPECT_NEAR(total, crack.area, 1e-18) << "crack from (" << crack.ax << ", " << crack.ay << ")";
  }
}

TEST(VoidRaster, HeightsGiveTheCubicLawOfACellsCracks) {
  // Two cracks in one cell, apertures 0.1 and 0.3 mm, along x and at 60 degrees: the cell's
  // conductances α h̄_x², α h̄_y² are the sums of h³ L t_x² / A and h³ L t_y² / A of its cracks.
  const FlowGrid grid{0.0, 0.0, 1.0, 1.0, 1, 1};
  const double h1 = 1e-4, h2 = 3e-4, l1 = 0.8, l2 = 0.6, angle = std::numbers::pi / 3;
  const CrackVoid along_x{0.1, 0.5, 0.1 + l1, 0.5, h1 * l1};
  const CrackVoid inclined{0.3, 0.2, 0.3 + l2 * std::cos(angle), 0.2 + l2 * std::sin(angle), h2 * l2};
  const PorousGeometry g = rasterise_cracks(grid, {along_x, inclined});
  const double cubic_x = h1 * h1 * h1 * l1 + h2 * h2 * h2 * l2 * std::pow(std::cos(angle), 2);
  const double cubic_y = h2 * h2 * h2 * l2 * std::pow(std::sin(angle), 2);
  EXPECT_NEAR(g.void_fraction[0], h1 * l1 + h2 * l2, 1e-18);
  EXPECT_NEAR(g.void_fraction[0] * g.height_x[0] * g.height_x[0], cubic_x, 1e-12 * cubic_x);
  EXPECT_NEAR(g.void_fraction[0] * g.height_y[0] * g.height_y[0], cubic_y, 1e-12 * cubic_y);
}

}  // namespace
}  // namespace brisance::gas
