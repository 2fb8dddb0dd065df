// SPDX-License-Identifier: GPL-3.0-or-later
#include "gas/porous_flow_gas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace brisance::gas {

PorousFlowGas::PorousFlowGas(PorousFlowParameters parameters, PorousRockTopology topology, std::vector<HoleCharge> charges,
                             std::vector<double> fill_density, std::vector<double> initial_hole_volume)
    : parameters_(std::move(parameters)),
      topology_(std::move(topology)),
      charges_(std::move(charges)),
      fill_density_(std::move(fill_density)),
      initial_volume_(std::move(initial_hole_volume)),
      flow_(parameters_.grid, parameters_.products, parameters_.eddy_viscosity, parameters_.atmospheric_pressure) {
  const std::size_t holes = charges_.size();
  if (fill_density_.size() != holes || initial_volume_.size() != holes || topology_.hole_edges.size() != holes)
    throw std::invalid_argument(fmt::format("porous flow gas: {} charges, {} fill densities, {} volumes, {} walls", holes,
                                            fill_density_.size(), initial_volume_.size(), topology_.hole_edges.size()));
  if (parameters_.vent.size() != static_cast<std::size_t>(parameters_.grid.size()))
    throw std::invalid_argument(
        fmt::format("porous flow gas: {} vent flags for {} cells", parameters_.vent.size(), parameters_.grid.size()));
  for (std::int64_t c = 0; c < parameters_.grid.size(); ++c)
    if (parameters_.vent[static_cast<std::size_t>(c)]) flow_.set_kind(c, CellKind::vent);
  if (!parameters_.collar_opening.empty() && parameters_.collar_opening.size() != holes)
    throw std::invalid_argument(
        fmt::format("porous flow gas: {} collar openings for {} holes", parameters_.collar_opening.size(), holes));
  for (std::size_t h = 0; h < holes; ++h) {
    flow_.add_chamber();
    if (!parameters_.collar_opening.empty()) flow_.set_collar_opening(h, parameters_.collar_opening[h]);
  }
  released_.assign(holes, 0);
  hole_pressure_.assign(holes, 0.0);
  hole_gas_volume_.assign(holes, 0.0);
  hole_wetted_joints_.assign(holes, 0);
  hole_group_.assign(holes, -1);
  joint_pressure_.assign(topology_.joint_nodes.size(), 0.0);
  joint_group_.assign(topology_.joint_nodes.size(), -1);
}

void PorousFlowGas::update(const GasGeometry& geometry, double time) {
  if (geometry.node_x.empty() || geometry.node_y.empty() || geometry.hole_volume.size() != charges_.size())
    throw std::invalid_argument("porous flow gas: the geometry needs the node positions and every hole's volume");
  const double* x = geometry.node_x.data();
  const double* y = geometry.node_y.data();
  const FlowGrid& grid = parameters_.grid;
  std::vector<CrackVoid> cracks;
  std::vector<std::int32_t> crack_joints;
  // Every broken joint: a closed one adds no void, but where its cell holds gas (at a hole's wall,
  // in the hole's chamber) the pressure acts on its faces and opens it.
  auto add_crack = [&](std::size_t j) {
    const auto& n = topology_.joint_nodes[j];
    const double ax = 0.5 * (x[n[0]] + x[n[2]]), ay = 0.5 * (y[n[0]] + y[n[2]]);
    const double bx = 0.5 * (x[n[1]] + x[n[3]]), by = 0.5 * (y[n[1]] + y[n[3]]);
    const double residual =
        parameters_.residual_aperture > 0.0 ? parameters_.residual_aperture * std::hypot(bx - ax, by - ay) : 0.0;
    cracks.push_back({ax, ay, bx, by, std::max(geometry.joint_volume[j], residual)});
    crack_joints.push_back(static_cast<std::int32_t>(j));
  };
  if (!geometry.broken_list.empty()) {
    for (const std::int32_t j : geometry.broken_list) add_crack(static_cast<std::size_t>(j));
  } else {
    for (std::size_t j = 0; j < geometry.joint_broken.size(); ++j)
      if (geometry.joint_broken[j]) add_crack(j);
  }
  // The rock moved: each cell and hole keeps its gas, its pressure follows its new void (Fig. 4).
  const PorousGeometry voids = rasterise_cracks(grid, cracks);
  flow_.set_geometry(voids);
  for (std::size_t h = 0; h < charges_.size(); ++h) {
    std::vector<std::int64_t> cells;
    if (!charges_[h].liner)
      for (const auto& [a, b] : topology_.hole_edges[h])
        for (const auto& [cell, fraction] : segment_cells(grid, x[a], y[a], x[b], y[b])) cells.push_back(cell);
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    flow_.set_chamber(h, std::max(geometry.hole_volume[h], 1e-6 * initial_volume_[h]), cells);
    if (!released_[h] && !charges_[h].liner && time >= charges_[h].start_time && fill_density_[h] > 0.0) {
      flow_.add_chamber_mass(h, initial_volume_[h] * fill_density_[h]);
      released_[h] = 1;
    }
  }
  if (started_ && time > last_time_)
    last_substeps_ =
        parameters_.implicit ? flow_.advance_implicit(time - last_time_) : flow_.advance(time - last_time_, parameters_.safety);
  else
    last_substeps_ = 0;
  last_time_ = time;
  started_ = true;

  const std::vector<double>& pressure = flow_.pressure();
  const std::vector<double>& mass = flow_.mass();
  std::int32_t wetted = 0;
  std::fill(joint_pressure_.begin(), joint_pressure_.end(), 0.0);
  std::fill(joint_group_.begin(), joint_group_.end(), -1);
  for (std::size_t k = 0; k < cracks.size(); ++k) {
    const double mx = 0.5 * (cracks[k].ax + cracks[k].bx), my = 0.5 * (cracks[k].ay + cracks[k].by);
    const auto i = static_cast<std::int32_t>(std::floor((mx - grid.x0) / grid.dx));
    const auto j = static_cast<std::int32_t>(std::floor((my - grid.y0) / grid.dy));
    if (i < 0 || j < 0 || i >= grid.nx || j >= grid.ny) continue;
    const auto c = static_cast<std::size_t>(grid.index(i, j));
    const bool has_gas = flow_.owner()[c] >= 0 ? pressure[c] > 0.0 : mass[c] > 0.0;
    if (!has_gas) continue;
    joint_pressure_[static_cast<std::size_t>(crack_joints[k])] = pressure[c];
    joint_group_[static_cast<std::size_t>(crack_joints[k])] = 0;
    ++wetted;
  }
  double gas_void = 0.0;
  for (std::size_t c = 0; c < mass.size(); ++c)
    if (mass[c] > 0.0 || (flow_.owner()[c] >= 0 && pressure[c] > 0.0)) gas_void += voids.void_fraction[c] * grid.dx * grid.dy;
  for (std::size_t h = 0; h < charges_.size(); ++h)
    if (flow_.chamber_mass(h) > 0.0) gas_void += geometry.hole_volume[h];
  for (std::size_t h = 0; h < charges_.size(); ++h) {
    hole_pressure_[h] = flow_.chamber_pressure(h);
    const bool has_gas = released_[h] || flow_.chamber_mass(h) > 0.0;
    hole_gas_volume_[h] = has_gas ? gas_void : 0.0;
    hole_wetted_joints_[h] = has_gas ? wetted : 0;
    hole_group_[h] = has_gas ? 0 : -1;
  }
}

void PorousFlowGas::save_state(core::CheckpointWriter& writer) const {
  // Not saved: the set-up (parameters_, topology_, charges_, fill densities and volumes); the
  // voids, which the next update maps again from the rock.
  writer.write(flow_.mass());
  std::vector<double> chamber_mass;
  for (std::size_t h = 0; h < charges_.size(); ++h) chamber_mass.push_back(flow_.chamber_mass(h));
  writer.write(chamber_mass);
  writer.write(flow_.owner());
  writer.write(flow_.vented_mass());
  writer.write(released_);
  writer.write(last_time_);
  writer.write(started_);
  writer.write(hole_pressure_);
  writer.write(joint_pressure_);
  writer.write(hole_gas_volume_);
  writer.write(hole_wetted_joints_);
  writer.write(hole_group_);
  writer.write(joint_group_);
}

void PorousFlowGas::load_state(core::CheckpointReader& reader) {
  std::vector<double> mass;
  reader.read(mass, static_cast<std::size_t>(parameters_.grid.size()), "gas cell masses");
  std::vector<double> chamber_mass;
  reader.read(chamber_mass, charges_.size(), "gas hole masses");
  std::vector<std::int32_t> owner;
  reader.read(owner, static_cast<std::size_t>(parameters_.grid.size()), "gas cell chambers");
  const double vented = reader.read<double>("vented gas mass");
  reader.read(released_, charges_.size(), "gas release flags");
  reader.read(last_time_, "gas time");
  reader.read(started_, "gas started flag");
  reader.read(hole_pressure_, charges_.size(), "gas hole pressures");
  reader.read(joint_pressure_, topology_.joint_nodes.size(), "gas joint pressures");
  reader.read(hole_gas_volume_, charges_.size(), "gas volumes");
  reader.read(hole_wetted_joints_, charges_.size(), "gas wetted joints");
  reader.read(hole_group_, charges_.size(), "gas hole groups");
  reader.read(joint_group_, topology_.joint_nodes.size(), "gas joint groups");
  flow_.restore(std::move(mass), chamber_mass, std::move(owner), vented);
}

}  // namespace brisance::gas
