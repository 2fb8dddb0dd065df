// SPDX-License-Identifier: GPL-3.0-or-later
#include "dem/fragments.hpp"

#include <cmath>
#include <numbers>

#include "core/fragment_clusters.hpp"

namespace brisance::dem {

double ParticleFragments::largest_mass_fraction() const {
  return fragments.empty() || !(total_mass > 0.0) ? 0.0 : fragments.front().mass / total_mass;
}

ParticleFragments bonded_fragments(const ParticleSet& particles, const BondSet& bonds) {
  const std::size_t count = particles.size();
  ElementClusters clusters = connected_clusters(count, [&](auto join) {
    for (std::size_t b = 0; b < bonds.size(); ++b)
      if (bonds.intact(static_cast<BondIndex>(b))) join(bonds.particle_a[b], bonds.particle_b[b]);
  });
  std::vector<ParticleFragment> sums(clusters.first_element.size());
  ParticleFragments set;
  for (std::size_t i = 0; i < count; ++i) {
    ParticleFragment& f = sums[clusters.cluster[i]];
    const double mass = particles.mass[i];
    f.particles += 1;
    f.area += std::numbers::pi * particles.radius[i] * particles.radius[i];
    f.mass += mass;
    f.centroid_x += mass * particles.x[i];
    f.centroid_y += mass * particles.y[i];
    f.velocity_x += mass * particles.velocity_x[i];
    f.velocity_y += mass * particles.velocity_y[i];
    set.total_mass += mass;
  }
  set.fragments = finish_fragments(std::move(sums), clusters);
  set.particle_fragment = std::move(clusters.cluster);
  return set;
}

}  // namespace brisance::dem
