// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Lanes for the batched narrow phase: one contact pair per lane of a GCC/Clang vector of
/// doubles as wide as the target's registers (8 with AVX-512, 4 with AVX, 2 otherwise). Kernels
/// are templates on their coordinate type `Real` (double for one pair, Lanes for a batch),
/// written without branches on data. A lane's result does not depend on the other lanes.
///
/// A comparison gives a Mask<Real>: bool for double, a vector of all-ones/all-zeros integers
/// for Lanes. `mask ? a : b`, `&`, `|` and `!` work on both.

#include <cmath>

namespace brisance::contact {

#if defined(__AVX512F__)
inline constexpr int lane_count = 8;
#elif defined(__AVX__)
inline constexpr int lane_count = 4;
#else
inline constexpr int lane_count = 2;
#endif

/// `lane_count` doubles, one per pair of a batch (GCC vector extension).
using Lanes = double __attribute__((vector_size(8 * lane_count)));

/// The type of a comparison of two Real values.
template <typename Real>
using Mask = decltype(Real{} < Real{});

/// A mask with no lane set.
template <typename Real>
constexpr Mask<Real> no_lanes() {
  return Real{} != Real{};
}

/// A Real with the value v in every lane.
template <typename Real>
constexpr Real broadcast(double v) {
  return Real{} + v;
}

/// |v|, lane by lane.
template <typename Real>
constexpr Real magnitude(Real v) {
  return v < 0.0 ? -v : v;
}

/// √v, lane by lane.
inline double square_root(double v) { return std::sqrt(v); }
inline Lanes square_root(Lanes v) {
  Lanes root;
  for (int lane = 0; lane < lane_count; ++lane) root[lane] = std::sqrt(v[lane]);
  return root;
}

}  // namespace brisance::contact
