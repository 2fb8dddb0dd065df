// SPDX-License-Identifier: GPL-3.0-or-later
#include "contact/contact_search.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace brisance::contact {

ContactSearch::ContactSearch(double buffer, ExclusionPredicate excluded) : buffer_(buffer), excluded_(std::move(excluded)) {
  if (!(buffer > 0.0) || !std::isfinite(buffer))
    throw std::invalid_argument("ContactSearch: the buffer must be a positive length");
}

bool ContactSearch::needs_search(std::span<const double> x, std::span<const double> y, std::size_t triangle_count) const {
  if (!valid_ || triangle_count != reference_triangles_ || x.size() != reference_x_.size()) return true;
  const auto count = static_cast<std::int64_t>(x.size());
  int moved = 0;
#pragma omp parallel reduction(| : moved) if (count > 20000)
  {
    const std::int64_t threads = omp_get_num_threads(), thread = omp_get_thread_num();
    moved |= moved_in_range(x.data(), y.data(), count * thread / threads, count * (thread + 1) / threads) ? 1 : 0;
  }
  return moved != 0;
}

bool ContactSearch::moved_in_range(const double* x, const double* y, std::int64_t begin, std::int64_t end) const {
  if (!valid_ || end > static_cast<std::int64_t>(reference_x_.size())) return true;
  const double limit = 0.5 * buffer_;
  const double* __restrict px = x;
  const double* __restrict py = y;
  const double* __restrict rx = reference_x_.data();
  const double* __restrict ry = reference_y_.data();
  int moved = 0;
  // Per-axis motion suffices because the boxes are per-axis (see the header). Written as "not
  // within the limit" so that a NaN position counts as moved.
#pragma omp simd reduction(| : moved)
  for (std::int64_t i = begin; i < end; ++i)
    moved |= !(std::abs(px[i] - rx[i]) <= limit && std::abs(py[i] - ry[i]) <= limit) ? 1 : 0;
  return moved != 0;
}

bool ContactSearch::update_after_check(bool moved, std::span<const double> x, std::span<const double> y,
                                       std::span<const std::array<std::int32_t, 3>> triangles,
                                       std::span<const std::uint8_t> active) {
  if (!moved && valid_ && triangles.size() == reference_triangles_ && x.size() == reference_x_.size()) return false;
  search(x, y, triangles, active);
  return true;
}

bool ContactSearch::update(std::span<const double> x, std::span<const double> y,
                           std::span<const std::array<std::int32_t, 3>> triangles, std::span<const std::uint8_t> active) {
  if (!needs_search(x, y, triangles.size())) return false;
  search(x, y, triangles, active);
  return true;
}

void ContactSearch::search(std::span<const double> x, std::span<const double> y,
                           std::span<const std::array<std::int32_t, 3>> triangles, std::span<const std::uint8_t> active) {
  grid_.find_pairs(x, y, triangles, buffer_, found_, active);
  if (excluded_) std::erase_if(found_, [&](const TrianglePair& pair) { return excluded_(pair[0], pair[1]); });
  const std::uint64_t generation = list_.generation;
  std::swap(previous_, list_);
  list_.pairs.swap(found_);
  carry_history(previous_);
  list_.generation = generation + 1;
  reference_x_.assign(x.begin(), x.end());
  reference_y_.assign(y.begin(), y.end());
  reference_triangles_ = triangles.size();
  valid_ = true;
  ++search_count_;
}

namespace {

/// A pair as one 64-bit key whose order is that of (i, j): comparisons without memcmp.
inline std::uint64_t key(const TrianglePair& pair) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(pair[0])) << 32) | static_cast<std::uint32_t>(pair[1]);
}

/// Pair `index` of `from`, with its history, as entry `at` of `to`.
inline void copy_pair(ContactPairList& to, std::size_t at, const ContactPairList& from, std::size_t index) {
  to.pairs[at] = from.pairs[index];
  to.tangential_force[at] = from.tangential_force[index];
  to.energy_offset[at] = from.energy_offset[index];
  to.start[at] = from.start[index];
}

/// A new pair without history as entry `at` of `to`.
inline void new_pair(ContactPairList& to, std::size_t at, const TrianglePair& pair, PairStart start) {
  to.pairs[at] = pair;
  to.tangential_force[at] = 0.0;
  to.energy_offset[at] = 0.0;
  to.start[at] = start;
}

inline void resize(ContactPairList& list, std::size_t size) {
  list.pairs.resize(size);
  list.tangential_force.resize(size);
  list.energy_offset.resize(size);
  list.start.resize(size);
}

}  // namespace

void ContactSearch::carry_history(const ContactPairList& old_list) {
  // Both lists are sorted by (i, j): one merge walk finds the pairs that persist.
  const std::size_t count = list_.pairs.size();
  resize(list_, count);
  // The first search meets the geometry as given: its overlaps are real and act at once.
  const PairStart new_start = search_count_ == 0 ? PairStart::settled : PairStart::fresh;
  std::size_t old_index = 0;
  const std::size_t old_count = old_list.pairs.size();
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t wanted = key(list_.pairs[i]);
    while (old_index < old_count && key(old_list.pairs[old_index]) < wanted) ++old_index;
    if (old_index < old_count && key(old_list.pairs[old_index]) == wanted)
      copy_pair(list_, i, old_list, old_index);
    else
      new_pair(list_, i, list_.pairs[i], new_start);
  }
}

void ContactSearch::insert_pairs(std::span<const TrianglePair> added, PairStart start) {
  inserted_start_list_.assign(added.size(), start);
  insert_pairs(added, inserted_start_list_);
}

void ContactSearch::insert_pairs(std::span<const TrianglePair> added, std::span<const PairStart> starts) {
  if (starts.size() != added.size()) throw std::invalid_argument("ContactSearch::insert_pairs: one start per pair");
  // The few pairs not listed yet, sorted, then merged in place from the back: O(list + added
  // log added), with no allocation once the list has grown.
  std::vector<std::pair<std::uint64_t, PairStart>>& fresh = inserted_starts_;
  fresh.clear();
  for (std::size_t i = 0; i < added.size(); ++i) {
    const TrianglePair& pair = added[i];
    if (pair[0] == pair[1]) continue;
    const TrianglePair ordered{std::min(pair[0], pair[1]), std::max(pair[0], pair[1])};
    if (excluded_ && excluded_(ordered[0], ordered[1])) continue;
    const auto at = std::lower_bound(list_.pairs.begin(), list_.pairs.end(), ordered,
                                     [](const TrianglePair& a, const TrianglePair& b) { return key(a) < key(b); });
    if (at == list_.pairs.end() || *at != ordered) fresh.push_back({key(ordered), starts[i]});
  }
  if (fresh.empty()) return;
  // Stable, so that of duplicates the first listed stays.
  std::stable_sort(fresh.begin(), fresh.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  fresh.erase(std::unique(fresh.begin(), fresh.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
              fresh.end());
  std::size_t old_end = list_.pairs.size(), new_end = fresh.size(), out = old_end + new_end;
  resize(list_, out);
  while (new_end > 0) {
    --out;
    if (old_end > 0 && key(list_.pairs[old_end - 1]) > fresh[new_end - 1].first) {
      copy_pair(list_, out, list_, --old_end);
    } else {
      const auto& [k, start] = fresh[--new_end];
      new_pair(list_, out, TrianglePair{static_cast<std::int32_t>(k >> 32), static_cast<std::int32_t>(k & 0xffffffffu)}, start);
    }
  }
  ++list_.generation;
}

}  // namespace brisance::contact
