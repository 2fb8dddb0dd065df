// SPDX-License-Identifier: GPL-3.0-or-later
// Holes carved from a whole packing (dem/hole_carving.hpp): no disk centre is left inside a hole,
// the disks kept are exactly the others, in order and unmoved, the lining disks reach the circle
// and share its whole circumference, and the void has the hole's area on average.
#include "dem/hole_carving.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dem/hole_pressure.hpp"
#include "dem_lab_support.hpp"

namespace brisance::dem {
namespace {

TEST(HoleCarving, DeletesTheDisksInsideAndLinesTheWall) {
  const PackingShape shape = testing::rectangle(0.016, 0.012);
  const Packing whole = generate_packing(testing::seed004_packing(shape));
  const std::vector<PackingHole> holes = {{-0.003, 0.001, 0.005}, {0.004, -0.001, 0.004}};
  const Packing carved = carve_holes(whole, holes);

  // Kept = the disks whose centres lie outside every hole, in their order, unmoved.
  std::size_t next = 0;
  double removed_area = 0.0;
  for (std::size_t i = 0; i < whole.particles.size(); ++i) {
    bool inside = false;
    for (const PackingHole& hole : holes)
      inside = inside || std::hypot(whole.particles.x[i] - hole.x, whole.particles.y[i] - hole.y) < 0.5 * hole.diameter;
    if (inside) {
      removed_area += std::numbers::pi * whole.particles.radius[i] * whole.particles.radius[i];
      continue;
    }
    ASSERT_LT(next, carved.particles.size());
    EXPECT_EQ(carved.particles.x[next], whole.particles.x[i]);
    EXPECT_EQ(carved.particles.radius[next], whole.particles.radius[i]);
    ++next;
  }
  EXPECT_EQ(next, carved.particles.size());

  double hole_area = 0.0;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const double radius = 0.5 * holes[h].diameter;
    hole_area += std::numbers::pi * radius * radius;
    const HoleLining lining = hole_lining(carved, h);
    double circumference = 0.0;
    std::size_t reaching = 0;
    for (std::size_t k = 0; k < lining.particles.size(); ++k) {
      const ParticleIndex i = lining.particles[k];
      const double distance = std::hypot(carved.particles.x[i] - holes[h].x, carved.particles.y[i] - holes[h].y);
      EXPECT_GE(distance, radius) << "centre outside the hole";
      EXPECT_LT(distance - carved.particles.radius[i], radius + 2.0 * carved.particles.largest_radius())
          << "seen through a gap of the first ring at most";
      reaching += distance - carved.particles.radius[i] < radius;
      circumference += lining.share[k];
    }
    EXPECT_NEAR(circumference, 2.0 * std::numbers::pi * radius, 1e-12);
    // The ring of disks reaching the circle leaves gaps; disks further out seen through them line the hole too.
    EXPECT_GT(lining.particles.size(), reaching);
    // Angular coverage: a ray at any angle from the centre meets a lining disk.
    for (int k = 0; k < 360; ++k) {
      const double angle = 2.0 * std::numbers::pi * (k + 0.25) / 360.0, ux = std::cos(angle), uy = std::sin(angle);
      bool met = false;
      for (const ParticleIndex i : lining.particles) {
        const double px = carved.particles.x[i] - holes[h].x, py = carved.particles.y[i] - holes[h].y;
        const double along = px * ux + py * uy, r = carved.particles.radius[i];
        met = met || (along > 0.0 && px * px + py * py - along * along <= r * r);
      }
      EXPECT_TRUE(met) << "hole " << h << " ray at " << angle << " rad";
    }
  }
  // The deleted disks fill the holes as densely as the packing fills the rest: each of the ~45
  // disks straddling a circle is kept or deleted by where its centre falls, so their area
  // scatters by about sqrt(45) x half a disk, 4 % of (1 - n) x the holes' area; 12 % is 3 sigma.
  EXPECT_NEAR(removed_area, (1.0 - whole.porosity) * hole_area, 0.12 * (1.0 - whole.porosity) * hole_area);
  EXPECT_NEAR(carved.area, whole.area - hole_area, 1e-15);

  EXPECT_THROW(carve_holes(carved, holes), InputError) << "only from a packing without holes";
  EXPECT_THROW(carve_holes(whole, {{0.0079, 0.0, 0.004}}), InputError) << "a hole that does not fit";
}

TEST(HolePressure, AdiabaticFactorFollowsTheHolesArea) {
  // Moving every lining disk out by u widens the hole to a + u exactly, and the products' pressure
  // falls as (V0/V)^gamma = (a/(a+u))^(2 gamma) (seed 001 eq. 7); moving them in changes nothing
  // (the products only expand); moving half of the wall's shares out by u widens it by u/2.
  const PackingShape shape = testing::rectangle(0.012, 0.012);
  const Packing carved = carve_holes(generate_packing(testing::seed004_packing(shape)), {{0.0, 0.0, 0.004}});
  const HoleLining lining = hole_lining(carved, 0);
  const double a = lining.radius, u = 0.2e-3;
  auto moved = [&](double outward, bool half) {
    ParticleSet disks = carved.particles;
    double share = 0.0;
    for (std::size_t k = 0; k < lining.particles.size(); ++k) {
      if (half && share >= std::numbers::pi * a) break;
      share += lining.share[k];
      const ParticleIndex i = lining.particles[k];
      const double r = lining.initial_distance[k];
      disks.x[i] += outward * disks.x[i] / r;
      disks.y[i] += outward * disks.y[i] / r;
    }
    return std::pair{disks, share};
  };
  EXPECT_DOUBLE_EQ(adiabatic_factor(lining, carved.particles, 3.0), 1.0);
  const auto [out, all] = moved(u, false);
  EXPECT_NEAR(current_hole_radius(lining, out), a + u, 1e-15);
  EXPECT_NEAR(adiabatic_factor(lining, out, 3.0), std::pow(a / (a + u), 6.0), 1e-12);
  EXPECT_DOUBLE_EQ(adiabatic_factor(lining, moved(-u, false).first, 3.0), 1.0);
  const auto [half, share] = moved(u, true);
  EXPECT_NEAR(current_hole_radius(lining, half), a + u * share / (2.0 * std::numbers::pi * a), 1e-15);
}

}  // namespace
}  // namespace brisance::dem
