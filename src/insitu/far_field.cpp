// SPDX-License-Identifier: GPL-3.0-or-later
#include "insitu/far_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace brisance::insitu {

fdem::CauchyStress FarFieldStress::tension_positive(double y) const {
  return {-horizontal, -(vertical + vertical_gradient * (top - y)), -shear};
}

std::pair<double, double> FarFieldStress::principal_magnitudes(double y) const {
  const fdem::CauchyStress s = tension_positive(y);
  const double centre = 0.5 * (s.xx + s.yy);
  const double radius = std::sqrt(0.25 * (s.xx - s.yy) * (s.xx - s.yy) + s.xy * s.xy);
  const double first = std::abs(centre + radius), second = std::abs(centre - radius);
  return {std::max(first, second), std::min(first, second)};
}

std::vector<fdem::StaticNodalForce> far_field_forces(const fdem::Solver& solver, const FarFieldStress& stress,
                                                     const std::vector<std::string>& sides) {
  const mesh::TriangleMesh& mesh = solver.setup().mesh;
  const fdem::NodeArrays& nodes = solver.nodes();
  std::vector<double> fx(nodes.size(), 0.0), fy(nodes.size(), 0.0);
  std::vector<char> loaded(nodes.size(), 0);
  for (const std::string& side : sides) {
    const std::int32_t group = mesh.find_boundary(side);
    if (group < 0) throw InputError(fmt::format("in_situ: the mesh has no boundary named '{}'", side));
    for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
      if (mesh.boundary_edge_group[e] != group) continue;
      const auto [a, b] = mesh.boundary_edges[e];
      // n L = (dy, −dx): outward, the rock being on the left of a→b.
      const double nx = nodes.y0[b] - nodes.y0[a], ny = -(nodes.x0[b] - nodes.x0[a]);
      const fdem::CauchyStress sa = stress.tension_positive(nodes.y0[a]), sb = stress.tension_positive(nodes.y0[b]);
      const double tax = sa.xx * nx + sa.xy * ny, tay = sa.xy * nx + sa.yy * ny;  // t_a L
      const double tbx = sb.xx * nx + sb.xy * ny, tby = sb.xy * nx + sb.yy * ny;  // t_b L
      fx[a] += (2.0 * tax + tbx) / 6.0, fy[a] += (2.0 * tay + tby) / 6.0;
      fx[b] += (tax + 2.0 * tbx) / 6.0, fy[b] += (tay + 2.0 * tby) / 6.0;
      loaded[a] = loaded[b] = 1;
    }
  }
  if (stress.vertical_gradient != 0.0) {
    for (std::size_t t = 0; t < solver.triangles().size(); ++t)
      for (const std::int32_t node : solver.triangles()[t]) {
        fy[node] -= stress.vertical_gradient * solver.references()[t].area / 3.0;
        loaded[node] = 1;
      }
  }
  std::vector<fdem::StaticNodalForce> forces;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (loaded[i]) forces.push_back({static_cast<std::int32_t>(i), fx[i], fy[i]});
  return forces;
}

std::pair<double, double> net_force(const std::vector<fdem::StaticNodalForce>& forces) {
  double x = 0.0, y = 0.0;
  for (const fdem::StaticNodalForce& force : forces) x += force.fx, y += force.fy;
  return {x, y};
}

}  // namespace brisance::insitu
