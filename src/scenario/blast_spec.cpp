// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/blast_spec.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {

BlastSpec read_blast_spec(const ScenarioDocument& document, const Scenario& scenario) {
  BlastSpec spec;
  if (!document.has_section("blast")) return spec;
  const Section blast = document.section("blast");
  if (auto side = blast.optional_string("free_face")) {
    const auto shape = scenario.domain.kind;
    const auto& sides = scenario.domain.side_names;
    if (shape == mesh::DomainShape::Kind::disc)
      blast.fail("free_face", "a disc has no plane free face; 'free_face' needs a rectangle or a polygon");
    const bool rectangle_side = *side == "left" || *side == "right" || *side == "top" || *side == "bottom";
    if (shape == mesh::DomainShape::Kind::rectangle ? !rectangle_side
                                                    : std::find(sides.begin(), sides.end(), *side) == sides.end())
      blast.fail("free_face", fmt::format("the domain has no side '{}'", *side));
    for (const auto& [name, kind] : scenario.boundaries)
      if (name == *side && kind != core::BoundaryKind::free)
        blast.fail("free_face", fmt::format("the free face '{}' has [boundary] {} = \"{}\"; a free face must be "
                                            "\"free\" (traction-free, where the wave reflects as tension)",
                                            *side, *side, core::boundary_kind_names[static_cast<int>(kind)]));
    spec.free_face = *side;
  }
  for (auto [key, value] : {std::pair{"powder_size", &spec.powder_size}, std::pair{"oversize_size", &spec.oversize_size}})
    if (blast.has(key)) {
      *value = blast.number(key);
      if (!(**value > 0.0)) blast.fail(key, fmt::format("'{}' must be positive (got {})", key, **value));
    }
  if (spec.powder_size && spec.oversize_size && *spec.powder_size >= *spec.oversize_size)
    blast.fail("oversize_size",
               fmt::format("'oversize_size' ({} m) must exceed 'powder_size' ({} m)", *spec.oversize_size, *spec.powder_size));
  return spec;
}

}  // namespace brisance::scenario
