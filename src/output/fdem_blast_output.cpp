// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/fdem_blast_output.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/fdem_blast_metrics.hpp"
#include "mesh/mesh_request.hpp"
#include "output/blast_output.hpp"

namespace brisance::output {

analysis::BlastDomain fdem_blast_domain(const scenario::Scenario& scenario, const fdem::Solver& solver) {
  const fdem::NodeArrays& nodes = solver.nodes();
  if (scenario.domain.kind == mesh::DomainShape::Kind::disc || nodes.x0.empty()) return analysis::BlastDomain::disc();
  const auto [low_x, high_x] = std::minmax_element(nodes.x0.begin(), nodes.x0.end());
  const auto [low_y, high_y] = std::minmax_element(nodes.y0.begin(), nodes.y0.end());
  analysis::BlastDomain domain = analysis::BlastDomain::box(*low_x, *low_y, *high_x, *high_y);
  if (scenario.domain.kind != mesh::DomainShape::Kind::polygon) return domain;
  domain.polygon = true;
  // The named face: the first side of that name, its outward normal (dy, −dx)/L on the
  // counter-clockwise outline.
  const mesh::OuterPolygon outer = mesh::outer_polygon(scenario.domain);
  for (std::size_t i = 0; i < outer.points.size() && scenario.blast.free_face; ++i) {
    if (outer.side_names[i] != *scenario.blast.free_face) continue;
    const mesh::Point& a = outer.points[i];
    const mesh::Point& b = outer.points[(i + 1) % outer.points.size()];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double normal_x = (b[1] - a[1]) / length, normal_y = -(b[0] - a[0]) / length;
    domain.face = analysis::FacePlane{outer.side_names[i], normal_x, normal_y, normal_x * a[0] + normal_y * a[1]};
    break;
  }
  return domain;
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
