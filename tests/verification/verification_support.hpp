// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared pieces of the verification cases: the reference sandstone of seed 001 and a solver built
// from scenario text (support/scenario_case.hpp), and reading arrival times off a sampled signal.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "analysis/probes.hpp"
#include "fdem/solver.hpp"
#include "scenario/scenario.hpp"
#include "support/scenario_case.hpp"

namespace brisance::verification {

/// Dashpots (Lysmer–Kuhlemeyer) on all four sides of a rectangle, as a [boundary] table.
inline const char* non_reflecting_sides_toml = R"(
[boundary]
left = "non_reflecting"
right = "non_reflecting"
top = "non_reflecting"
bottom = "non_reflecting"
)";

/// First time a sampled signal crosses `level` (|level| rising), linearly interpolated; NaN if never.
inline double crossing_time(const std::vector<double>& time, const std::vector<double>& signal, double level) {
  for (std::size_t i = 1; i < signal.size(); ++i) {
    const bool before = level > 0 ? signal[i - 1] < level : signal[i - 1] > level;
    const bool after = level > 0 ? signal[i] >= level : signal[i] <= level;
    if (before && after) return time[i - 1] + (time[i] - time[i - 1]) * (level - signal[i - 1]) / (signal[i] - signal[i - 1]);
  }
  return std::nan("");
}

/// Mean of a signal over a time window.
inline double window_mean(const std::vector<double>& time, const std::vector<double>& signal, double from, double to) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= from && time[i] <= to) sum += signal[i], ++count;
  return count ? sum / count : std::nan("");
}

}  // namespace brisance::verification
