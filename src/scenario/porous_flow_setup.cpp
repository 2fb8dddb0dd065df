// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/porous_flow_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.hpp"

namespace brisance::scenario {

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
  for (const auto& [side, kind] : scenario.boundaries) {
    if (kind != core::BoundaryKind::free) continue;
    if (side == "left") free_side[0] = true;
    if (side == "right") free_side[1] = true;
    if (side == "bottom") free_side[2] = true;
    if (side == "top") free_side[3] = true;
    if (side == "outer") std::fill(std::begin(free_side), std::end(free_side), true);
  }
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
  for (std::int32_t j = 0; j < grid.ny; ++j)
    for (std::int32_t i = 0; i < grid.nx; ++i) {
      const bool vent = (free_side[0] && i == 0) || (free_side[1] && i == grid.nx - 1) || (free_side[2] && j == 0) ||
                        (free_side[3] && j == grid.ny - 1);
      parameters.vent[static_cast<std::size_t>(grid.index(i, j))] = vent;
    }
  // An unstemmed hole's collar: its cross-section over the column it drains.
  parameters.collar_opening.assign(holes.size(), 0.0);
  // (With gas, the gas holes are the scenario's holes in order.)
  for (std::size_t h = 0; h < holes.size() && h < scenario.holes.size(); ++h) {
    const HoleSpec& hole = scenario.holes[h];
    if (!hole.stemmed)
      parameters.collar_opening[h] = 0.25 * M_PI * hole.geometry.diameter * hole.geometry.diameter / hole.column_length;
  }
  return parameters;
}

}  // namespace brisance::scenario
