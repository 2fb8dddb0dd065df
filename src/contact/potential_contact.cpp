// SPDX-License-Identifier: GPL-3.0-or-later
#include "contact/potential_contact.hpp"

#include <stdexcept>

namespace brisance::contact {

void touching_contacts(std::span<const TouchingPair> pairs, double penalty, std::span<PairContact> out) {
  if (out.size() != pairs.size()) throw std::invalid_argument("touching_contacts: one result per pair");
  const std::size_t count = pairs.size();
  for (std::size_t first = 0; first < count; first += lane_count) {
    // Lanes past the end repeat the batch's first pair; their results are dropped.
    Corners<Lanes> a, b;
    Vector2<Lanes> origin;
    for (int lane = 0; lane < lane_count; ++lane) {
      const TouchingPair& pair = pairs[first + lane < count ? first + lane : first];
      for (int k = 0; k < 3; ++k) {
        a[k].x[lane] = pair.a[k].x, a[k].y[lane] = pair.a[k].y;
        b[k].x[lane] = pair.b[k].x, b[k].y[lane] = pair.b[k].y;
      }
      origin.x[lane] = pair.origin.x, origin.y[lane] = pair.origin.y;
    }
    const BasicPairContact<Lanes> batch = prepared_contact(a, b, origin, penalty);
    for (int lane = 0; lane < lane_count && first + lane < count; ++lane) {
      PairContact& result = out[first + lane];
      for (int k = 0; k < 3; ++k) {
        result.force_a[k] = {batch.force_a[k].x[lane], batch.force_a[k].y[lane]};
        result.force_b[k] = {batch.force_b[k].x[lane], batch.force_b[k].y[lane]};
      }
      result.energy = batch.energy[lane];
      result.overlap_area = batch.overlap_area[lane];
      result.overlap_centroid = {batch.overlap_centroid.x[lane], batch.overlap_centroid.y[lane]};
      result.active = batch.active[lane] != 0;
    }
  }
}

}  // namespace brisance::contact
