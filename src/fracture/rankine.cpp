// SPDX-License-Identifier: GPL-3.0-or-later
#include "fracture/rankine.hpp"

#include <fmt/format.h>

#include <random>

#include "core/error.hpp"

namespace brisance::fracture {

RankineSet make_rankine_set(std::size_t count, const RankineParameters& parameters, double strength_variation,
                            std::uint64_t seed) {
  RankineSet set;
  set.plastic00.assign(count, 0.0);
  set.plastic01.assign(count, 0.0);
  set.plastic11.assign(count, 0.0);
  set.kappa.assign(count, 0.0);
  set.strength.assign(count, parameters.tensile_strength);
  set.branch.assign(count, SofteningBranch{parameters.tensile_strength, 0.0, 0.0});
  set.separated.assign(count, 0);
  set.fracture_energy = parameters.fracture_energy;
  set.length = parameters.length;
  if (strength_variation > 0.0) {
    // The joints' generator and Box–Muller (fracture/joint_set.cpp), one variate per element.
    std::mt19937_64 generator(seed);
    auto uniform = [&generator] { return (static_cast<double>(generator() >> 11) + 0.5) * 0x1.0p-53; };
    for (double& strength : set.strength) {
      const double normal = std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform());
      strength *= std::clamp(1.0 + strength_variation * normal, 0.05, 3.0);
    }
  }
  if (!parameters.element_strength_factor.empty()) {
    if (parameters.element_strength_factor.size() != count)
      throw InputError(fmt::format("fracture: {} element strength factors for {} triangles",
                                   parameters.element_strength_factor.size(), count));
    for (std::size_t t = 0; t < count; ++t) {
      const double factor = parameters.element_strength_factor[t];
      if (!(factor >= 0.0 && std::isfinite(factor)))
        throw InputError(fmt::format("fracture: triangle {} has the strength factor {}; it must be finite and >= 0", t, factor));
      set.strength[t] *= factor;
    }
  }
  for (std::size_t t = 0; t < count; ++t) set.branch[t].strength = set.strength[t];
  set.threshold = set.strength;
  return set;
}

}  // namespace brisance::fracture
