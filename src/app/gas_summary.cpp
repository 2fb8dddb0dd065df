// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gas_summary.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "gas/gas_model.hpp"
#include "gas/porous_flow_gas.hpp"

namespace brisance::app {

nlohmann::json gas_summary(const scenario::Scenario& scenario, const fdem::Solver& solver) {
  const fdem::GasSetup& setup = *solver.setup().gas;
  const gas::GasModel& gas = *solver.gas();
  if (setup.porous_flow) {
    // Seed 000's flow: no front; the mass bookkeeping instead (conserved but for what vents).
    const auto& flow = dynamic_cast<const gas::PorousFlowGas&>(gas).flow();
    const gas::FlowGrid& grid = setup.porous_flow->grid;
    nlohmann::json json = {{"model", "porous_flow"},    {"cells", {grid.nx, grid.ny}},       {"cell_size", grid.dx},
                           {"mass", flow.total_mass()}, {"vented_mass", flow.vented_mass()}, {"holes", nlohmann::json::object()}};
    for (std::size_t h = 0; h < setup.holes.size() && h < scenario.holes.size(); ++h)
      json["holes"][scenario.holes[h].geometry.name] = {{"start_time", setup.holes[h].charge.start_time},
                                                        {"pressure", gas.hole_pressure()[h]},
                                                        {"volume", gas.hole_gas_volume()[h]}};
    return json;
  }
  const double speed = setup.parameters.front_speed;
  nlohmann::json json = {{"model", "front"}, {"front_speed", speed}, {"front_travel", 0.0}, {"holes", nlohmann::json::object()}};
  for (std::size_t h = 0; h < setup.holes.size() && h < scenario.holes.size(); ++h) {
    const gas::HoleCharge& charge = setup.holes[h].charge;
    const bool emits = charge.fill_pressure > 0.0 && !charge.liner;
    const double travel = emits ? speed * std::max(0.0, solver.time() - charge.start_time) : 0.0;
    json["front_travel"] = std::max(json["front_travel"].get<double>(), travel);
    json["holes"][scenario.holes[h].geometry.name] = {{"start_time", charge.start_time},
                                                      {"front_travel", travel},
                                                      {"pressure", gas.hole_pressure()[h]},
                                                      {"volume", gas.hole_gas_volume()[h]}};
  }
  return json;
}

std::vector<std::string> gas_front_warnings(const scenario::Scenario& scenario, const nlohmann::json& summary) {
  std::vector<std::string> warnings;
  for (const scenario::HoleSpec& hole : scenario.holes) {
    const std::string& name = hole.geometry.name;
    if (!summary["gas"].contains("front_speed") || !summary["gas"]["holes"].contains(name) ||
        !summary["holes"][name].contains("reach"))
      continue;
    const double travel = summary["gas"]["holes"][name]["front_travel"].get<double>();
    if (!(travel > 0.0)) continue;
    double reach = 0.0;
    for (const auto& [direction, value] : summary["holes"][name]["reach"].items())
      if (value.is_number()) reach = std::max(reach, value.get<double>());
    const double beyond_wall = reach - 0.5 * hole.geometry.diameter;
    if (beyond_wall > travel)
      warnings.push_back(
          fmt::format("hole '{}': its cracks reach {:.3g} m beyond the wall, but the gas front could travel only "
                      "{:.3g} m of crack path by the end (t = {:.3g} s): the run ended before the gas "
                      "reached the crack tips; a longer run.end_time or run.stop_at_arrest = true lets it",
                      name, beyond_wall, travel, summary["run"]["end_time"].get<double>()));
  }
  return warnings;
}

}  // namespace brisance::app
