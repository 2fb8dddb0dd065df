// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/fdem_blast_output.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "analysis/fdem_blast_metrics.hpp"
#include "output/blast_output.hpp"

namespace brisance::output {

analysis::BlastDomain fdem_blast_domain(const scenario::Scenario& scenario, const fdem::Solver& solver) {
  const fdem::NodeArrays& nodes = solver.nodes();
  if (scenario.domain.kind == mesh::DomainShape::Kind::disc || nodes.x0.empty()) return analysis::BlastDomain::disc();
  const auto [low_x, high_x] = std::minmax_element(nodes.x0.begin(), nodes.x0.end());
  const auto [low_y, high_y] = std::minmax_element(nodes.y0.begin(), nodes.y0.end());
  return analysis::BlastDomain::box(*low_x, *low_y, *high_x, *high_y);
}

nlohmann::json fdem_blast_metrics(const scenario::Scenario& scenario, const fdem::Solver& solver,
                                  const analysis::FragmentSet& fragments, const std::filesystem::path& folder, bool write_curve) {
  const analysis::BlastGeometry geometry = scenario_blast_geometry(scenario, fdem_blast_domain(scenario, solver));
  const analysis::BlastMetrics metrics =
      analysis::fdem_blast_metrics(solver, fragments, charged_holes(scenario), geometry,
                                   {scenario.blast.powder_size.value_or(0.0), scenario.blast.oversize_size.value_or(0.0), 0.0});
  return blast_summary(scenario, geometry, metrics, {"broken_joints", "triangles", ""}, folder, write_curve);
}

}  // namespace brisance::output
