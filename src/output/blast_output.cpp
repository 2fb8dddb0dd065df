// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/blast_output.hpp"

#include <fmt/format.h>

#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/size_distribution.hpp"
#include "output/passing_output.hpp"

namespace brisance::output {
namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

std::vector<dem::BlastHole> charged_holes(const scenario::Scenario& scenario) {
  std::vector<dem::BlastHole> holes;
  for (const scenario::HoleSpec& hole : scenario.holes)
    if (!hole.charge.empty()) holes.push_back({hole.geometry.x, hole.geometry.y, 0.5 * hole.geometry.diameter});
  return holes;
}

analysis::BlastGeometry scenario_blast_geometry(const scenario::Scenario& scenario, const analysis::BlastDomain& domain) {
  std::vector<bool> free_sides(std::size(dem::rectangle_side_names), false);
  std::int32_t requested = -1;
  for (std::size_t side = 0; side < free_sides.size(); ++side) {
    const std::string name = dem::rectangle_side_names[side];
    for (const auto& [boundary, kind] : scenario.boundaries)
      if (boundary == name) free_sides[side] = kind == core::BoundaryKind::free;
    if (scenario.blast.free_face == name) requested = static_cast<std::int32_t>(side);
  }
  return analysis::blast_geometry(domain, charged_holes(scenario), free_sides, requested);
}

dem::BlastGeometry scenario_blast_geometry(const scenario::Scenario& scenario, const dem::PackingShape& shape) {
  return scenario_blast_geometry(scenario, dem::blast_domain(shape));
}

nlohmann::json write_blast_metrics(const scenario::Scenario& scenario, const dem::PackingShape& shape,
                                   const dem::ParticleSet& reference, const dem::BondSet& bonds,
                                   const dem::ParticleFragments& fragments, double porosity,
                                   const std::filesystem::path& folder) {
  const dem::BlastGeometry geometry = scenario_blast_geometry(scenario, shape);
  const analysis::BlastMetrics metrics =
      dem::particle_blast_metrics(reference, bonds, fragments, porosity, charged_holes(scenario), geometry,
                                  {scenario.blast.powder_size.value_or(0.0), scenario.blast.oversize_size.value_or(0.0), 0.0});
  return blast_summary(scenario, geometry, metrics, {"broken_bonds", "particles", "unbonded_particles"}, folder);
}

nlohmann::json blast_summary(const scenario::Scenario& scenario, const analysis::BlastGeometry& geometry,
                             const analysis::BlastMetrics& metrics, const BlastSummaryNames& names,
                             const std::filesystem::path& folder, bool write_curve) {
  // The zone's curve as the metrics built it (fragments straddling the zone's edge count with
  // their items inside), written and fitted by the writer both engines share.
  const analysis::SizeDistribution zone = analysis::size_distribution_of_curve(metrics.passing);
  const nlohmann::json distribution =
      write_curve
          ? write_passing(zone, fmt::format("{} - fragment sizes of the blasted zone", scenario.name), folder,
                          {"blasted zone", {{"powder size", metrics.powder_size}, {"oversize size", metrics.oversize_size}}})
          : size_distribution_json(zone);

  nlohmann::json blast;
  const bool defined = geometry.valid();
  blast["free_face"] = defined ? nlohmann::json(geometry.free_face) : nlohmann::json(nullptr);
  if (defined) {
    blast["free_face_rule"] = geometry.free_face_rule;
    blast["hole_row"] = {{"x", geometry.row.point_x},
                         {"y", geometry.row.point_y},
                         {"direction_x", geometry.row.direction_x},
                         {"direction_y", geometry.row.direction_y},
                         {"holes", charged_holes(scenario).size()}};
    blast["burden"] = geometry.burden;
    blast["spacing"] = geometry.spacing;
  }
  blast["back_break"] = optional_json(metrics.back_break);
  blast["powder_size"] = metrics.powder_size;
  blast["powdered_area"] = metrics.powdered_area;
  blast["oversize_size"] = metrics.oversize_fraction ? nlohmann::json(metrics.oversize_size) : nlohmann::json(nullptr);
  blast["oversize_fraction"] = optional_json(metrics.oversize_fraction);
  for (const auto& [key, fraction] : {std::pair{"d10", 0.1}, std::pair{"d50", 0.5}, std::pair{"d80", 0.8}})
    blast[key] = optional_json(analysis::passing_size(metrics.passing, fraction));
  for (const char* key : {"passing", "swebrec", "rosin_rammler"})
    if (distribution.contains(key)) blast[key] = distribution[key];
  blast["zone"] = {
      {"mass", metrics.zone_mass}, {names.items, metrics.zone_items}, {"lateral_margin", metrics.zone_lateral_margin}};
  // The FDEM engine measures the zone's motion at the end (heave); the bonded particles do not yet.
  if (metrics.heave_velocity) {
    blast["heave_velocity"] = *metrics.heave_velocity;
    blast["zone"]["kinetic_energy"] = optional_json(metrics.zone_kinetic_energy);
  }
  blast["cracks"] = {{names.broken_links, metrics.broken_links},
                     {"connected_to_holes", metrics.connected_cracks},
                     {"cell_size", metrics.cell_size}};
  if (!names.items_left_out.empty()) blast[names.items_left_out] = metrics.items_left_out;
  if (!metrics.problem.empty()) blast["reason"] = metrics.problem;
  return blast;
}

}  // namespace brisance::output
