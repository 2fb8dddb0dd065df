// SPDX-License-Identifier: GPL-3.0-or-later
#include "contact/contact_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace brisance::contact {

ContactSearch::ContactSearch(double buffer, ExclusionPredicate excluded)
    : buffer_(buffer), excluded_(std::move(excluded)) {
  if (!(buffer > 0.0) || !std::isfinite(buffer))
    throw std::invalid_argument("ContactSearch: the buffer must be a positive length");
}

bool ContactSearch::needs_search(std::span<const double> x, std::span<const double> y,
                                 std::size_t triangle_count) const {
  if (!valid_ || triangle_count != reference_triangles_ || x.size() != reference_x_.size()) return true;
  const double limit = 0.5 * buffer_;
  const double* __restrict px = x.data();
  const double* __restrict py = y.data();
  const double* __restrict rx = reference_x_.data();
  const double* __restrict ry = reference_y_.data();
  const auto count = static_cast<std::int64_t>(x.size());
  std::int64_t moved = 0;
  // Per-axis motion suffices because the boxes are per-axis (see the header). Written as
  // "not within the limit" so that a NaN position counts as moved.
#pragma omp parallel for schedule(static) reduction(+ : moved) if (count > 20000)
  for (std::int64_t i = 0; i < count; ++i)
    moved += !(std::abs(px[i] - rx[i]) <= limit && std::abs(py[i] - ry[i]) <= limit) ? 1 : 0;
  return moved > 0;
}

bool ContactSearch::update(std::span<const double> x, std::span<const double> y,
                           std::span<const std::array<std::int32_t, 3>> triangles,
                           std::span<const std::uint8_t> active) {
  if (!needs_search(x, y, triangles.size())) return false;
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
  return true;
}

namespace {

/// Appends a pair with its history (from `from`, index `index`) or as new.
void append_pair(ContactPairList& to, const TrianglePair& pair, const ContactPairList* from, std::size_t index,
                 PairStart new_start) {
  to.pairs.push_back(pair);
  to.tangential_force.push_back(from ? from->tangential_force[index] : 0.0);
  to.energy_offset.push_back(from ? from->energy_offset[index] : 0.0);
  to.start.push_back(from ? from->start[index] : new_start);
}

}  // namespace

void ContactSearch::carry_history(const ContactPairList& old_list) {
  // Both lists are sorted by (i, j): one merge walk finds the pairs that persist.
  std::vector<TrianglePair> pairs;
  pairs.swap(list_.pairs);
  list_.tangential_force.clear();
  list_.energy_offset.clear();
  list_.start.clear();
  std::size_t old_index = 0;
  for (const TrianglePair& pair : pairs) {
    while (old_index < old_list.pairs.size() && old_list.pairs[old_index] < pair) ++old_index;
    const bool persists = old_index < old_list.pairs.size() && old_list.pairs[old_index] == pair;
    // The first search meets the geometry as given: its overlaps are real and act at once.
    append_pair(list_, pair, persists ? &old_list : nullptr, old_index,
                search_count_ == 0 ? PairStart::settled : PairStart::fresh);
  }
}

void ContactSearch::insert_pairs(std::span<const TrianglePair> added) {
  std::vector<TrianglePair> sorted;
  sorted.reserve(added.size());
  for (const TrianglePair& pair : added) {
    if (pair[0] == pair[1]) continue;
    const TrianglePair ordered{std::min(pair[0], pair[1]), std::max(pair[0], pair[1])};
    if (excluded_ && excluded_(ordered[0], ordered[1])) continue;
    sorted.push_back(ordered);
  }
  if (sorted.empty()) return;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  ContactPairList merged;
  merged.generation = list_.generation + 1;
  std::size_t old_index = 0, new_index = 0;
  while (old_index < list_.pairs.size() || new_index < sorted.size()) {
    const bool take_old =
        new_index == sorted.size() || (old_index < list_.pairs.size() && list_.pairs[old_index] <= sorted[new_index]);
    if (take_old) {
      if (new_index < sorted.size() && list_.pairs[old_index] == sorted[new_index]) ++new_index;  // already listed
      append_pair(merged, list_.pairs[old_index], &list_, old_index, PairStart::settled);
      ++old_index;
    } else {
      append_pair(merged, sorted[new_index++], nullptr, 0, PairStart::handover);
    }
  }
  std::swap(list_, merged);
}

}  // namespace brisance::contact
