// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Contact search with a buffer (Verlet-list idea): the candidate pair list is rebuilt only when
/// some node has moved more than buffer/2 along x or y since the last search.
///
/// Why buffer/2 is safe: two triangles left out of the list had inflated boxes that did not
/// overlap, i.e. their true boxes were more than `buffer` apart along some axis. While every node
/// moves less than buffer/2 along each axis, each box edge moves less than buffer/2, the gap
/// shrinks by less than `buffer`, and the two triangles still cannot touch.
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "contact/cell_grid.hpp"
#include "core/checkpoint_archive.hpp"

namespace brisance::contact {

/// How a pair's first evaluation treats an overlap the two triangles already have.
enum class PairStart : std::uint8_t {
  settled = 0,   ///< evaluated before: nothing special
  fresh = 1,     ///< new to the list: an existing overlap becomes the pair's zero of energy
  handover = 2,  ///< takes over from a bond that just broke: the overlap acts at once, and its energy is reported
};

/// The candidate pairs and their per-pair history, aligned: the tangential (friction) spring and
/// the energy offset of the normal potential.
///
/// Energy offset W₀: two triangles that start to interact while already overlapping (corner
/// neighbours in a piece of rock that has just split, whose compression the joints around their
/// shared vertex carried until now) would release the overlap's potential energy W at once, as
/// kinetic energy from nothing. Such a pair keeps W₀, its energy at the first evaluation, as an
/// offset: its potential is 0 up to W₀ and then starts softly (ContactForces), and the offset is
/// cleared once the triangles separate. It is a function of the positions while it lasts, so
/// contact stays conservative.
struct ContactPairList {
  std::vector<TrianglePair> pairs;       ///< (i < j), sorted by (i, j)
  std::vector<double> tangential_force;  ///< F_t on triangle i along t = ẑ × n [N/m], one per pair
  std::vector<double> energy_offset;     ///< W₀ [J/m], one per pair
  std::vector<PairStart> start;          ///< one per pair
  std::uint64_t generation = 0;          ///< changes whenever `pairs` changes (for cached gathers)
};

/// Keeps the candidate pair list of a triangle set up to date, re-running the cell-grid search
/// only when motion exceeds buffer/2, and carrying the friction history of pairs that persist.
class ContactSearch {
public:
  /// Returns true when the pair (i, j), i < j, must never get contact, e.g. still bonded by an
  /// intact joint. Called only when the list is rebuilt (or pairs are inserted), never per step.
  using ExclusionPredicate = std::function<bool(std::int32_t, std::int32_t)>;

  /// buffer > 0 [m]: larger means rarer searches but longer lists.
  explicit ContactSearch(double buffer, ExclusionPredicate excluded = {});

  /// Re-runs the search if this is the first call, the triangle or node count changed,
  /// invalidate() was called, or some node moved more than buffer/2 along x or y since the
  /// last search. Returns true when it searched. With `active`, the search keeps only pairs with
  /// an active triangle (CellGrid::find_pairs); the flags may change between searches.
  bool update(std::span<const double> x, std::span<const double> y, std::span<const std::array<std::int32_t, 3>> triangles,
              std::span<const std::uint8_t> active = {});

  /// update() for a caller that has checked the motion itself (moved_in_range over all nodes,
  /// e.g. inside its own node loop): searches only when `moved`, when there is no valid list, or
  /// when the node or triangle count changed.
  bool update_after_check(bool moved, std::span<const double> x, std::span<const double> y,
                          std::span<const std::array<std::int32_t, 3>> triangles, std::span<const std::uint8_t> active = {});
  /// True if a node in [begin, end) has moved more than half the buffer along either axis since
  /// the last search (a non-finite position counts as moved), or if there is no valid list. Serial.
  bool moved_in_range(const double* x, const double* y, std::int64_t begin, std::int64_t end) const;

  /// Forces a search on the next update(), e.g. after the exclusion predicate changed.
  void invalidate() { valid_ = false; }
  /// Replaces the exclusion predicate; takes effect at the next search (call invalidate()).
  void set_exclusion(ExclusionPredicate excluded) { excluded_ = std::move(excluded); }
  /// Adds pairs (any order, i ≠ j) with zero friction history until the next search, e.g. the
  /// two triangles of a joint that just broke; they start as `start` (PairStart::handover by
  /// default; fresh for corner neighbours that a break has just set free). Cheaper than a
  /// search: O(list + added log added). Pairs that a search finds for the first time start fresh,
  /// except in the first search, which takes the geometry as given (PairStart::settled).
  void insert_pairs(std::span<const TrianglePair> added, PairStart start = PairStart::handover);
  /// The same with a start for each added pair; of duplicates, the first listed wins.
  void insert_pairs(std::span<const TrianglePair> added, std::span<const PairStart> starts);

  const ContactPairList& pair_list() const { return list_; }
  ContactPairList& pair_list() { return list_; }
  std::int64_t search_count() const { return search_count_; }  ///< searches run so far
  double buffer() const { return buffer_; }
  const CellGrid& grid() const { return grid_; }

  /// Writes what evolves (contact/contact_search_checkpoint.cpp): the pair list with its history
  /// and generation, the node positions at the last search, the search count and validity. The
  /// buffer and the exclusion predicate come from the set-up; the grid and the lists other than
  /// the pair list are scratch.
  void save_state(core::CheckpointWriter& writer) const;
  /// Reads what save_state wrote into a search built with the same buffer and predicate; checks
  /// the pairs against `triangle_count` and the positions against `node_count` (InputError).
  void load_state(core::CheckpointReader& reader, std::size_t triangle_count, std::size_t node_count);

private:
  bool needs_search(std::span<const double> x, std::span<const double> y, std::size_t triangle_count) const;
  /// The search itself: finds the pairs, carries their history over, keeps the positions.
  void search(std::span<const double> x, std::span<const double> y, std::span<const std::array<std::int32_t, 3>> triangles,
              std::span<const std::uint8_t> active);
  void carry_history(const ContactPairList& old_list);

  double buffer_;
  ExclusionPredicate excluded_;
  CellGrid grid_;
  ContactPairList list_;
  std::vector<TrianglePair> found_;
  std::vector<std::pair<std::uint64_t, PairStart>> inserted_starts_;  ///< insert_pairs' scratch
  std::vector<PairStart> inserted_start_list_;                        ///< insert_pairs' scratch
  ContactPairList previous_;
  std::vector<double> reference_x_, reference_y_;  ///< node positions at the last search
  std::size_t reference_triangles_ = 0;
  std::int64_t search_count_ = 0;
  bool valid_ = false;
};

}  // namespace brisance::contact
