// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/muckpile_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/muckpile.hpp"
#include "output/fdem_blast_output.hpp"
#include "output/run_files.hpp"
#include "report/line_plot.hpp"

namespace brisance::output {

bool writes_muckpile(const scenario::Scenario& scenario) {
  return scenario.gravity > 0.0 || scenario.domain.kind == mesh::DomainShape::Kind::polygon;
}

nlohmann::json write_muckpile(const scenario::Scenario& scenario, const fdem::Solver& solver,
                              const std::filesystem::path& folder) {
  const fdem::NodeArrays& nodes = solver.nodes();
  const auto [low, high] = std::minmax_element(nodes.x.begin(), nodes.x.end());
  const auto [low0, high0] = std::minmax_element(nodes.x0.begin(), nodes.x0.end());
  const double x_min = std::min(*low, *low0), x_max = std::max(*high, *high0);
  const double spacing = scenario.mesh.sizing.size_max > 0.0 ? scenario.mesh.sizing.size_max : 0.01 * (x_max - x_min);
  const auto columns = static_cast<std::size_t>(std::max(2.0, std::ceil((x_max - x_min) / spacing) + 1.0));
  const analysis::SurfaceProfile before = analysis::rock_surface(nodes.x0, nodes.y0, solver.triangles(), x_min, x_max, columns);
  const analysis::SurfaceProfile after = analysis::rock_surface(nodes.x, nodes.y, solver.triangles(), x_min, x_max, columns);

  std::string csv = "x,surface_initial,surface_final\n";
  for (std::size_t k = 0; k < columns; ++k)
    csv += fmt::format("{:.6g},{:.6g},{:.6g}\n", before.x[k], before.top[k], after.top[k]);
  write_text(folder / "muckpile.csv", csv);
  report::LinePlot plot;
  plot.title = fmt::format("{} - rock surface at t = 0 and {:.1f} ms", scenario.name, solver.time() * 1e3);
  plot.x_label = "x [m]";
  plot.y_label = "surface y [m]";
  plot.series = {{"before", before.x, before.top}, {fmt::format("at {:.1f} ms", solver.time() * 1e3), after.x, after.top}};
  report::write_line_plot(folder / "muckpile.png", plot);

  double largest = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    largest = std::max(largest, std::hypot(nodes.x[i] - nodes.x0[i], nodes.y[i] - nodes.y0[i]));
  nlohmann::json json = {{"columns", columns},
                         {"spacing", (x_max - x_min) / static_cast<double>(columns - 1)},
                         {"largest_displacement", largest},
                         {"throw", nullptr}};
  const analysis::BlastDomain domain = fdem_blast_domain(scenario, solver);
  if (domain.face)
    json["throw"] = analysis::largest_throw(nodes.x, nodes.y, nodes.x0, nodes.y0, domain.face->normal_x, domain.face->normal_y);
  return json;
}

}  // namespace brisance::output
