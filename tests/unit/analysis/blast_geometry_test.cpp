// SPDX-License-Identifier: GPL-3.0-or-later
// The blast geometry of a polygon (a bench section): burden and row against its named face, and
// the problem when no face is named.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/blast_geometry.hpp"

namespace brisance::analysis {
namespace {

TEST(PolygonBlastGeometry, BurdenSquareToTheNamedFace) {
  // A face through (6, 0) tilted 10 degrees from the vertical: outward normal (cos 10°, sin 10°).
  const double tilt = 10.0 * M_PI / 180.0;
  BlastDomain domain = BlastDomain::box(-10.0, -8.0, 16.0, 14.5);
  domain.polygon = true;
  domain.face = FacePlane{"face", std::cos(tilt), std::sin(tilt), 6.0 * std::cos(tilt)};
  const BlastGeometry geometry = blast_geometry(domain, {{0.0, 5.75, 0.15}}, {false, false, false, false});
  ASSERT_TRUE(geometry.valid()) << geometry.problem;
  EXPECT_EQ(geometry.free_face, "face");
  // Distance from (0, 5.75) to the line p . n = 6 cos: 6 cos - 5.75 sin.
  EXPECT_NEAR(geometry.burden, 6.0 * std::cos(tilt) - 5.75 * std::sin(tilt), 1e-12);
  // One hole: the row runs along the face, its normal is the face's.
  EXPECT_NEAR(geometry.normal_x, std::cos(tilt), 1e-12);
  EXPECT_NEAR(geometry.normal_y, std::sin(tilt), 1e-12);
  EXPECT_GT(geometry.ahead(3.0, 5.75), 0.0);
}

TEST(PolygonBlastGeometry, UnnamedFaceIsAProblem) {
  BlastDomain domain = BlastDomain::box(-10.0, -8.0, 16.0, 14.5);
  domain.polygon = true;
  const BlastGeometry geometry = blast_geometry(domain, {{0.0, 5.75, 0.15}}, {true, true, true, true});
  EXPECT_FALSE(geometry.valid());
  EXPECT_NE(geometry.problem.find("free_face"), std::string::npos);
}

}  // namespace
}  // namespace brisance::analysis
