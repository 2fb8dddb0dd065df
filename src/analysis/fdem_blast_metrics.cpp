// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/fdem_blast_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace brisance::analysis {

BlastMetrics fdem_blast_metrics(const fdem::Solver& solver, const FragmentSet& fragments, const std::vector<BlastHole>& holes,
                                const BlastGeometry& geometry, const FdemBlastOptions& options) {
  for (const double value : {options.powder_size, options.oversize_size, options.cell_size})
    if (value < 0.0 || !std::isfinite(value))
      throw InputError(fmt::format("blast metrics: thresholds and the cell size must be >= 0, got {}", value));
  const auto& triangles = solver.triangles();
  const std::size_t count = triangles.size();
  if (fragments.triangle_fragment.size() != count)
    throw InputError(fmt::format("blast metrics: {} triangles but fragments of {}", count, fragments.triangle_fragment.size()));
  const fdem::NodeArrays& nodes = solver.nodes();
  const fracture::JointSet& joints = solver.joints();

  // The items: the triangles at their reference centroids.
  std::vector<double> x(count), y(count), mass(count), area(count), vx(count), vy(count);
  double mean_size = 0.0;
  for (std::size_t t = 0; t < count; ++t) {
    const auto& n = triangles[t];
    x[t] = (nodes.x0[n[0]] + nodes.x0[n[1]] + nodes.x0[n[2]]) / 3.0;
    y[t] = (nodes.y0[n[0]] + nodes.y0[n[1]] + nodes.y0[n[2]]) / 3.0;
    area[t] = solver.references()[t].area;
    vx[t] = (nodes.vx[n[0]] + nodes.vx[n[1]] + nodes.vx[n[2]]) / 3.0;
    vy[t] = (nodes.vy[n[0]] + nodes.vy[n[1]] + nodes.vy[n[2]]) / 3.0;
    mass[t] = solver.rock().density * area[t];
    mean_size += equivalent_circle_diameter(area[t]) / static_cast<double>(count);
  }
  std::vector<double> fragment_size;
  for (const Fragment& fragment : fragments.fragments) fragment_size.push_back(equivalent_circle_diameter(fragment.area));

  // The broken links: the broken joints' reference midpoints.
  std::vector<double> broken_x, broken_y, broken_length;
  double mean_length = 0.0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    mean_length += joints.length[j] / static_cast<double>(joints.size());
    if (!joints.broken[j]) continue;
    const auto& n = joints.nodes[j];
    broken_x.push_back(0.25 * (nodes.x0[n[0]] + nodes.x0[n[1]] + nodes.x0[n[2]] + nodes.x0[n[3]]));
    broken_y.push_back(0.25 * (nodes.y0[n[0]] + nodes.y0[n[1]] + nodes.y0[n[2]] + nodes.y0[n[3]]));
    broken_length.push_back(joints.length[j]);
  }
  BlastBox bounds;
  if (!nodes.x0.empty()) {
    const auto [low_x, high_x] = std::minmax_element(nodes.x0.begin(), nodes.x0.end());
    const auto [low_y, high_y] = std::minmax_element(nodes.y0.begin(), nodes.y0.end());
    bounds = {*low_x, *low_y, *high_x, *high_y};
  }
  const std::vector<std::int32_t>& fragment = fragments.triangle_fragment;
  BlastState state;
  state.x = x, state.y = y, state.mass = mass, state.rock_area = area, state.fragment = fragment;
  state.fragment_size = fragment_size;
  state.broken_x = broken_x, state.broken_y = broken_y;
  state.vx = vx, state.vy = vy;
  state.bounds = bounds;

  BlastThresholds thresholds;
  thresholds.powder_size = options.powder_size > 0.0 ? options.powder_size : powder_triangle_sizes * mean_size;
  thresholds.oversize_size = options.oversize_size;
  thresholds.cell_size = options.cell_size;
  if (!(thresholds.cell_size > 0.0)) {
    // The crack zone's own resolution (see the header): grow h until the zone it links is stable.
    double longest = 0.0, at_walls = 0.0;
    for (std::size_t k = 0; k < broken_length.size(); ++k) {
      longest = std::max(longest, broken_length[k]);
      for (const BlastHole& hole : holes)
        if (std::hypot(broken_x[k] - hole.x, broken_y[k] - hole.y) <= hole.radius + broken_length[k])
          at_walls = std::max(at_walls, broken_length[k]);
    }
    double cell = crack_cell_over_joint * (at_walls > 0.0 ? at_walls : longest > 0.0 ? longest : mean_length);
    while (at_walls > 0.0) {
      const std::vector<std::uint8_t> connected = connected_cracks(state, holes, cell);
      double reached = 0.0;
      for (std::size_t k = 0; k < connected.size(); ++k)
        if (connected[k]) reached = std::max(reached, broken_length[k]);
      if (!(crack_cell_over_joint * reached > cell)) break;
      cell = crack_cell_over_joint * reached;
    }
    thresholds.cell_size = cell > 0.0 ? cell : 1.0;
  }
  if (count == 0) {
    BlastMetrics empty;
    empty.problem = geometry.problem.empty() ? "no triangles" : geometry.problem;
    return empty;
  }
  return blast_metrics(state, holes, geometry, thresholds);
}

}  // namespace brisance::analysis
