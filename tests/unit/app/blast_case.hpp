// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The small blast of the app tests: a 1.2 m square with one 100 mm hole "blasthole" charged by seed
// 001's explosive (as [explosive.seed001]), its sides non-reflecting but the top, and the parts a
// test varies.
#include <string>

#include "support/scenario_case.hpp"

namespace brisance::app::testing {

/// Seed 001's sandstone with its element damping k_μ = 1 (Table 1), as [rock].
inline const std::string damped_sandstone = std::string(verification::sandstone_toml) + "damping = 1.0\n";

/// What a test varies in the blast; the defaults are seed 001's rock and joints, its 70 mm charge
/// at peak factor n = 6, 25 mm at the wall to 60 mm, a free top, 0.6 ms.
struct BlastText {
  std::string hole;  ///< more lines of the [[hole]] table
  std::string explosive = "base = \"seed001\"\ncharge_diameter = \"70 mm\"\npeak_factor = 6\n";
  std::string mesh = "size_at_holes = \"25 mm\"\nsize_max = \"60 mm\"\n";
  std::string rock = damped_sandstone + verification::seed_001_fracture_toml;  ///< the [rock] and [fracture] tables
  std::string top = "free";
  std::string end_time = "0.6 ms";
  std::string gas;  ///< the [gas] table's lines
};

/// The scenario text of `t`.
inline std::string blast_scenario(const BlastText& t) {
  return "[domain]\nwidth = \"1.2 m\"\nheight = \"1.2 m\"\n"
         "[[hole]]\nname = \"blasthole\"\ndiameter = \"100 mm\"\ncharge = \"seed001\"\n" +
         t.hole + "[explosive.seed001]\n" + t.explosive + "[mesh]\n" + t.mesh + t.rock +
         "\n[boundary]\nleft = \"non_reflecting\"\nright = \"non_reflecting\"\nbottom = \"non_reflecting\"\ntop = \"" + t.top +
         "\"\n[run]\nend_time = \"" + t.end_time + "\"\n[gas]\n" + t.gas;
}

}  // namespace brisance::app::testing
