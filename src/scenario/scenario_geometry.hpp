// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The geometry tables of a scenario: a polygon [domain] (a bench section) and the [[hole]]
/// tables (circles in plan, slots in elevation), each checked key by key.
#include <set>
#include <string>

#include "mesh/mesh_generator.hpp"
#include "scenario/parameters.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {

/// A [domain] with shape = "polygon": its points and side names (InputError at the key for fewer
/// than three points or not one name per side; the mesher checks that it does not cross itself).
/// `sized_elsewhere` (a mesh file, or bonded particles, which do not take polygons) is an error.
mesh::DomainShape read_polygon(const Section& domain, bool sized_elsewhere);

/// One [[hole]] table: a circle (x, y, diameter) or a slot (x, width, bottom, top,
/// stemming_length, column_length, initiation, detonation_velocity), its charge, delay, liner and
/// stemming. `names` collects the holes' names (a repeated one is an error); keys read only by the
/// other shape are errors, and keys the hole does not use are appended to scenario.ignored.
HoleSpec read_hole(const ScenarioDocument& document, const Section& table, Scenario& scenario, std::set<std::string>& names);

}  // namespace brisance::scenario
