// SPDX-License-Identifier: GPL-3.0-or-later
// The muckpile profile (analysis/muckpile.hpp): the upper surface of triangles, exact for straight
// sides, and the throw beyond a face line.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/muckpile.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::analysis {
namespace {

TEST(RockSurface, StructuredBlockAndAHeap) {
  const mesh::TriangleMesh block = mesh::structured_rectangle(2.0, 1.0, 8, 4, mesh::Diagonal::alternating);
  const SurfaceProfile flat = rock_surface(block.x, block.y, block.triangles, -1.5, 1.5, 31);
  for (std::size_t k = 0; k < flat.x.size(); ++k) {
    if (std::abs(flat.x[k]) < 1.0 - 1e-9) {
      EXPECT_NEAR(flat.top[k], 0.5, 1e-12) << "x = " << flat.x[k];
    } else if (std::abs(flat.x[k]) > 1.0 + 1e-9) {
      EXPECT_TRUE(std::isnan(flat.top[k])) << "no rock at x = " << flat.x[k];
    }
  }
  // One triangle, a heap with its apex at (0, 1) over (−1, 0)–(1, 0): the top is 1 − |x|.
  const SurfaceProfile heap = rock_surface({-1.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {{0, 1, 2}}, -1.0, 1.0, 9);
  for (std::size_t k = 0; k < heap.x.size(); ++k) EXPECT_NEAR(heap.top[k], 1.0 - std::abs(heap.x[k]), 1e-12);
}

TEST(RockSurface, ThrowTowardsAFace) {
  // A face with outward normal +x: the point moved from x = 5 to 8.5 was thrown 3.5 m towards it.
  EXPECT_DOUBLE_EQ(largest_throw({0.0, 8.5, 4.0}, {0.0, 2.0, 1.0}, {0.0, 5.0, 4.5}, {0.0, 1.0, 1.0}, 1.0, 0.0), 3.5);
  EXPECT_DOUBLE_EQ(largest_throw({1.0}, {0.0}, {1.5}, {0.0}, 1.0, 0.0), -0.5) << "all moved back";
}

}  // namespace
}  // namespace brisance::analysis
