// SPDX-License-Identifier: GPL-3.0-or-later
/// Checkpoint of the contact search (core/checkpoint_archive.hpp).
#include <cstdint>

#include "contact/contact_search.hpp"

namespace brisance::contact {

void ContactSearch::save_state(core::CheckpointWriter& writer) const {
  // Not saved: buffer_ and excluded_ (set-up), grid_ (rebuilt by every search), found_,
  // inserted_starts_, inserted_start_list_ and previous_ (scratch of update() and insert_pairs()).
  writer.write(list_.pairs);
  writer.write(list_.tangential_force);
  writer.write(list_.energy_offset);
  writer.write(list_.start);
  writer.write(list_.generation);
  writer.write(reference_x_);
  writer.write(reference_y_);
  writer.write(static_cast<std::uint64_t>(reference_triangles_));
  writer.write(search_count_);
  writer.write(valid_);
}

void ContactSearch::load_state(core::CheckpointReader& reader, std::size_t triangle_count, std::size_t node_count) {
  ContactPairList list;
  reader.read(list.pairs, "contact pairs");
  reader.read(list.tangential_force, list.pairs.size(), "contact pair tangential forces");
  reader.read(list.energy_offset, list.pairs.size(), "contact pair energy offsets");
  reader.read(list.start, list.pairs.size(), "contact pair starts");
  reader.read(list.generation, "contact pair generation");
  const auto triangles = static_cast<std::int64_t>(triangle_count);
  for (std::size_t p = 0; p < list.pairs.size(); ++p) {
    const auto [first, second] = list.pairs[p];
    if (first < 0 || first >= second || second >= triangles || (p > 0 && !(list.pairs[p - 1] < list.pairs[p])))
      reader.fail("contact pair list: pairs of triangles must be (i < j) and sorted, within the model's triangles");
    if (static_cast<std::uint8_t>(list.start[p]) > static_cast<std::uint8_t>(PairStart::handover))
      reader.fail("contact pair list: corrupt pair start");
  }
  std::vector<double> reference_x, reference_y;
  reader.read(reference_x, "contact search reference x");
  reader.read(reference_y, reference_x.size(), "contact search reference y");
  if (!reference_x.empty()) reader.expect_count(reference_x.size(), node_count, "nodes at the last contact search");
  const auto reference_triangles = reader.read<std::uint64_t>("contact search triangle count");
  if (reference_triangles != 0) reader.expect_count(reference_triangles, triangle_count, "triangles at the last contact search");
  const auto search_count = reader.read<std::int64_t>("contact search count");
  const auto valid = reader.read<bool>("contact search validity");

  list_ = std::move(list);
  reference_x_ = std::move(reference_x);
  reference_y_ = std::move(reference_y);
  reference_triangles_ = static_cast<std::size_t>(reference_triangles);
  search_count_ = search_count;
  valid_ = valid;
}

}  // namespace brisance::contact
