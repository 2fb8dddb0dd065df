// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/fragments.hpp"

#include <cmath>

#include "core/fragment_clusters.hpp"

namespace brisance::analysis {

double FragmentSet::largest_mass_fraction() const {
  double total = 0.0;
  for (const Fragment& f : fragments) total += f.mass;
  return fragments.empty() || total == 0.0 ? 0.0 : fragments.front().mass / total;
}

FragmentSet find_fragments(const fdem::Solver& solver) {
  const std::size_t triangle_count = solver.triangles().size();
  const fracture::JointSet& joints = solver.joints();
  ElementClusters clusters = connected_clusters(triangle_count, [&](auto join) {
    if (!solver.has_joints()) {  // no joints: the mesh is one body
      for (std::size_t t = 1; t < triangle_count; ++t) join(0, static_cast<std::int32_t>(t));
      return;
    }
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (!joints.broken[j]) join(joints.triangles[j][0], joints.triangles[j][1]);
  });

  // Mass-weighted sums per cluster, then fragments ordered by mass.
  std::vector<Fragment> sums(clusters.first_element.size());
  const auto& nodes = solver.nodes();
  const double density = solver.rock().density;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    Fragment& f = sums[clusters.cluster[t]];
    const auto& n = solver.triangles()[t];
    const double area = solver.references()[t].area, mass = density * area;
    f.triangles += 1;
    f.area += area;
    f.mass += mass;
    for (int k = 0; k < 3; ++k) {
      f.centroid_x += mass / 3.0 * nodes.x[n[k]];
      f.centroid_y += mass / 3.0 * nodes.y[n[k]];
      f.velocity_x += mass / 3.0 * nodes.vx[n[k]];
      f.velocity_y += mass / 3.0 * nodes.vy[n[k]];
    }
  }
  FragmentSet set;
  set.fragments = finish_fragments(std::move(sums), clusters);
  set.triangle_fragment = std::move(clusters.cluster);
  return set;
}

}  // namespace brisance::analysis
