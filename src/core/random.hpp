// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Platform-independent random numbers (packings, joint networks). std::mt19937_64's output
/// sequence is fixed by the C++ standard, but std::uniform_real_distribution is not (libstdc++
/// and libc++ draw differently), so the conversion to doubles is written out here.
#include <cstdint>
#include <random>

namespace brisance {

/// A double uniform in [0, 1): the top 53 bits of one engine output times 2^-53 (exact).
inline double uniform_unit(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

/// A double uniform in [low, high).
inline double uniform_between(std::mt19937_64& engine, double low, double high) {
  return low + (high - low) * uniform_unit(engine);
}

}  // namespace brisance
