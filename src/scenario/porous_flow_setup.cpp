// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/porous_flow_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "mesh/mesh_request.hpp"

namespace brisance::scenario {
namespace {

/// True when the point lies outside the polygon and the side nearest to it is free (a vent cell).
bool outside_free_side(const mesh::OuterPolygon& outer, const std::vector<std::string>& free_names, const mesh::Point& centre) {
  if (mesh::point_in_polygon(centre, outer.points)) return false;
  double nearest = std::numeric_limits<double>::infinity();
  std::size_t side = 0;
  for (std::size_t i = 0; i < outer.points.size(); ++i) {
    const double distance = mesh::point_segment_distance(centre, outer.points[i], outer.points[(i + 1) % outer.points.size()]);
    if (distance < nearest) nearest = distance, side = i;
  }
  return std::find(free_names.begin(), free_names.end(), outer.side_names[side]) != free_names.end();
}

}  // namespace

gas::PorousFlowParameters porous_flow_parameters(const Scenario& scenario, const mesh::TriangleMesh& mesh,
                                                 const std::vector<fdem::GasHole>& holes, double gamma) {
  const GasSpec& spec = *scenario.gas;
  std::optional<gas::PolytropicGas> products;
  for (const fdem::GasHole& hole : holes) {
    if (!(hole.fill_density > 0.0)) continue;
    const gas::PolytropicGas own{hole.charge.fill_pressure / std::pow(hole.fill_density, gamma), gamma};
    if (products && std::abs(own.coefficient / products->coefficient - 1.0) > 1e-9)
      throw InputError(fmt::format("{}: [gas] model = \"porous_flow\" needs one adiabat for all charges (one explosive)",
                                   scenario.locations.at("gas")));
    products = own;
  }
  if (!products)
    throw InputError(fmt::format("{}: [gas] model = \"porous_flow\" needs a hole with a Chapman-Jouguet charge",
                                 scenario.locations.at("gas")));
  bool free_side[4] = {false, false, false, false};  // left, right, bottom, top
  const bool polygon = scenario.domain.kind == mesh::DomainShape::Kind::polygon;
  std::vector<std::string> free_names;
  for (const auto& [side, kind] : scenario.boundaries) {
    if (kind != core::BoundaryKind::free) continue;
    free_names.push_back(side);
    if (side == "left") free_side[0] = true;
    if (side == "right") free_side[1] = true;
    if (side == "bottom") free_side[2] = true;
    if (side == "top") free_side[3] = true;
    if (side == "outer") std::fill(std::begin(free_side), std::end(free_side), true);
  }
  // A polygon gets a ring of cells all round; those outside it next to a free side vent.
  if (polygon && !free_names.empty()) std::fill(std::begin(free_side), std::end(free_side), true);
  const auto [x_low, x_high] = std::minmax_element(mesh.x.begin(), mesh.x.end());
  const auto [y_low, y_high] = std::minmax_element(mesh.y.begin(), mesh.y.end());
  // A mesh read from a file or structured has no size_at_holes: a hundredth of its extent then.
  const double at_holes = scenario.mesh.sizing.size_at_holes;
  const double size =
      spec.cell_size.value_or(at_holes > 0.0 ? 4.0 * at_holes : 0.01 * std::max(*x_high - *x_low, *y_high - *y_low));
  const auto across = [size](double low, double high) {
    return static_cast<std::int32_t>(std::ceil((high - low) / size - 1e-9));
  };
  const std::int32_t inner_x = std::max(1, across(*x_low, *x_high)), inner_y = std::max(1, across(*y_low, *y_high));
  // Centred on the mesh, with the vent rings outside it.
  const double x0 = 0.5 * (*x_low + *x_high) - 0.5 * inner_x * size - (free_side[0] ? size : 0.0);
  const double y0 = 0.5 * (*y_low + *y_high) - 0.5 * inner_y * size - (free_side[2] ? size : 0.0);
  gas::PorousFlowParameters parameters;
  parameters.grid = {x0, y0, size, size, inner_x + free_side[0] + free_side[1], inner_y + free_side[2] + free_side[3]};
  parameters.products = *products;
  parameters.eddy_viscosity = spec.eddy_viscosity;
  parameters.atmospheric_pressure = spec.atmospheric_pressure;
  parameters.implicit = spec.implicit;
  parameters.residual_aperture = spec.residual_aperture;
  const gas::FlowGrid& grid = parameters.grid;
  parameters.vent.assign(static_cast<std::size_t>(grid.size()), 0);
  const mesh::OuterPolygon outer = polygon ? mesh::outer_polygon(scenario.domain) : mesh::OuterPolygon{};
  for (std::int32_t j = 0; j < grid.ny; ++j)
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const bool vent = polygon
                            ? outside_free_side(outer, free_names, {grid.x0 + (i + 0.5) * grid.dx, grid.y0 + (j + 0.5) * grid.dy})
                            : (free_side[0] && i == 0) || (free_side[1] && i == grid.nx - 1) || (free_side[2] && j == 0) ||
                                  (free_side[3] && j == grid.ny - 1);
      parameters.vent[static_cast<std::size_t>(grid.index(i, j))] = vent;
    }
  // An unstemmed hole's collar: its cross-section over the column it drains.
  parameters.collar_opening.assign(holes.size(), 0.0);
  // (With gas, the gas holes are the scenario's holes in order.)
  for (std::size_t h = 0; h < holes.size() && h < scenario.holes.size(); ++h) {
    const HoleSpec& hole = scenario.holes[h];
    // A slot is the whole column in section: its collar opens by its width per unit thickness.
    if (!hole.stemmed)
      parameters.collar_opening[h] = hole.geometry.shape == mesh::Hole::Shape::slot
                                         ? hole.geometry.diameter
                                         : 0.25 * M_PI * hole.geometry.diameter * hole.geometry.diameter / hole.column_length;
  }
  return parameters;
}

}  // namespace brisance::scenario
