// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/scenario_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace brisance::scenario {
namespace {

/// True when [gas] is on with the porous flow (the only gas model that can vent a hole).
bool porous_flow_gas(const ScenarioDocument& document) {
  return document.has_section("gas") && document.section("gas").boolean("enabled") &&
         document.section("gas").string("model") == "porous_flow";
}

/// Reads the slot keys of `h` into `hole`.
void read_slot(const ScenarioDocument& document, const Section& h, HoleSpec& hole, std::vector<std::string>& ignored) {
  for (const char* key : {"diameter", "y"})
    if (h.has(key)) h.fail(key, fmt::format("a slot has no '{}': it is given by x, width, bottom and top (the collar)", key));
  const double width = h.positive("width");
  const double bottom = h.number("bottom");
  const double top = h.number("top");
  if (!(top > bottom)) h.fail("top", fmt::format("'top' (the collar, {:g} m) must lie above 'bottom' ({:g} m)", top, bottom));
  const double stemming = h.number("stemming_length");
  if (!(stemming >= 0.0 && stemming < top - bottom))
    h.fail("stemming_length",
           fmt::format("'stemming_length' must lie in [0, top - bottom = {:g} m), got {:g} m", top - bottom, stemming));
  if (!hole.stemmed && stemming > 0.0)
    h.fail("stemming_length", "an unstemmed slot (stemmed = false) has no stemming: its collar is open");
  if (!hole.stemmed && document.has_section("gas") && document.section("gas").boolean("enabled") && !porous_flow_gas(document))
    h.fail("stemmed", "an unstemmed slot with [gas] needs model = \"porous_flow\" (the front model cannot vent its collar)");
  const double cavity_top = top - stemming;
  hole.column_length = cavity_top - bottom;
  if (h.has("column_length")) {
    hole.column_length = h.positive("column_length");
    if (hole.column_length > (cavity_top - bottom) * (1.0 + 1e-12))
      h.fail("column_length", fmt::format("the charge column ({:g} m) must fit the hole below the stemming ({:g} m)",
                                          hole.column_length, cavity_top - bottom));
  }
  hole.collar = top;
  const std::string initiation = h.string("initiation");
  // One of the names (the schema's choices).
  hole.initiation = static_cast<Initiation>(std::find(std::begin(initiation_names), std::end(initiation_names), initiation) -
                                            std::begin(initiation_names));
  if (h.has("detonation_velocity")) {
    if (hole.initiation == Initiation::simultaneous)
      ignored.push_back(h.path() + ".detonation_velocity");  // an instantaneous column has no speed
    else
      hole.detonation_velocity = h.positive("detonation_velocity");
  }
  hole.geometry = mesh::slot_hole(hole.geometry.name, h.number("x"), width, bottom, cavity_top, !hole.stemmed);
}

}  // namespace

mesh::DomainShape read_polygon(const Section& domain, bool sized_elsewhere) {
  if (sized_elsewhere)
    domain.fail("shape",
                "a polygon domain is meshed by Gmsh for [solver] method = \"fdem\"; with a mesh file or bonded "
                "particles use \"rectangle\" or \"disc\"");
  mesh::DomainShape shape;
  shape.kind = mesh::DomainShape::Kind::polygon;
  shape.points = domain.points("points");
  if (shape.points.size() < 3)
    domain.fail("points", fmt::format("a polygon needs at least 3 points, got {}", shape.points.size()));
  shape.side_names = domain.strings("sides");
  if (shape.side_names.size() != shape.points.size())
    domain.fail("sides", fmt::format("'sides' names each side (from point i to point i + 1): {} points need {} names, got {}",
                                     shape.points.size(), shape.points.size(), shape.side_names.size()));
  for (const char* key : {"width", "height", "diameter"})
    if (domain.has(key)) domain.fail(key, fmt::format("a polygon has no '{}': its points give its size", key));
  return shape;
}

HoleSpec read_hole(const ScenarioDocument& document, const Section& h, Scenario& scenario, std::set<std::string>& names) {
  HoleSpec hole;
  hole.geometry.name = h.string("name");
  if (!names.insert(hole.geometry.name).second)
    h.fail("name", fmt::format("a hole named '{}' already exists", hole.geometry.name));
  hole.charge = h.string("charge");
  hole.delay = h.number("delay");
  if (hole.delay < 0.0) h.fail("delay", "'delay' must not be negative");
  hole.liner = h.boolean("liner");
  hole.stemmed = h.boolean("stemmed");
  if (h.string("shape") == "slot") {
    if (scenario.method == SolverMethod::bonded_particles)
      h.fail("shape", "slot holes are meshed for [solver] method = \"fdem\"; bonded particles take circles");
    read_slot(document, h, hole, scenario.ignored);
    scenario.locations[h.path()] = h.where("shape");
    return hole;
  }
  for (const char* key : {"width", "bottom", "top", "stemming_length", "initiation", "detonation_velocity"})
    if (h.has(key)) h.fail(key, fmt::format("'{}' is a key of slots (shape = \"slot\"); a circle has x, y and diameter", key));
  hole.geometry = mesh::circular_hole(hole.geometry.name, h.number("x"), h.number("y"), h.positive("diameter"));
  if (!hole.stemmed) {
    hole.column_length = h.positive("column_length");
    // Only the porous flow's chambers hold a hole's gas as a mass that can leave by the collar.
    if (!porous_flow_gas(document)) h.fail("stemmed", "'stemmed = false' (a venting collar) needs [gas] model = \"porous_flow\"");
  } else if (h.has("column_length")) {
    scenario.ignored.push_back(fmt::format("hole[{}].column_length", scenario.holes.size()));  // read only when unstemmed
  }
  return hole;
}

}  // namespace brisance::scenario
