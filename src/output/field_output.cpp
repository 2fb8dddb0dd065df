// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/field_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "analysis/fragments.hpp"

#include "material/principal_stresses.hpp"

namespace brisance::output {

FieldOutput::FieldOutput(const std::filesystem::path& output_folder)
    : folder_(output_folder), collection_(output_folder / "fields.pvd") {
  std::filesystem::create_directories(folder_ / "fields");
}

void FieldOutput::write(const fdem::Solver& solver) {
  const std::string name = fmt::format("fields_{:04d}.vtu", count_);
  write_state_vtu(solver, folder_ / "fields" / name);
  collection_.add(solver.time(), "fields/" + name);
  ++count_;
}

void write_state_vtu(const fdem::Solver& solver, const std::filesystem::path& file) {
  const fdem::NodeArrays& nodes = solver.nodes();
  const std::size_t node_count = nodes.size();
  std::vector<double> displacement(3 * node_count), velocity(3 * node_count);
  for (std::size_t i = 0; i < node_count; ++i) {
    displacement[3 * i] = nodes.x[i] - nodes.x0[i];
    displacement[3 * i + 1] = nodes.y[i] - nodes.y0[i];
    displacement[3 * i + 2] = 0.0;
    velocity[3 * i] = nodes.vx[i];
    velocity[3 * i + 1] = nodes.vy[i];
    velocity[3 * i + 2] = 0.0;
  }
  std::vector<double> xx, yy, xy;
  solver.stresses(xx, yy, xy);
  const std::size_t triangle_count = xx.size();
  std::vector<double> maximum(triangle_count), minimum(triangle_count), zz(triangle_count);
  // Out-of-plane stress of plane strain, σzz = ν(σxx + σyy) (small strain); zero in plane stress;
  // the hoop stress σθθ of an axisymmetric model.
  const bool plane_strain = solver.rock().plane == material::PlaneAssumption::strain;
  const std::vector<double> hoop = solver.hoop_stresses();
  for (std::size_t t = 0; t < triangle_count; ++t) {
    std::tie(maximum[t], minimum[t]) = material::principal_stresses(xx[t], yy[t], xy[t]);
    zz[t] = solver.axisymmetric() ? hoop[t] : plane_strain ? solver.rock().poisson_ratio * (xx[t] + yy[t]) : 0.0;
  }
  std::vector<int> connectivity(3 * triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t)
    for (int k = 0; k < 3; ++k) connectivity[3 * t + k] = solver.triangles()[t][k];

  std::vector<VtkArray> cell_data = {{"stress_xx", 1, xx},
                                     {"stress_yy", 1, yy},
                                     {"stress_xy", 1, xy},
                                     {"stress_zz", 1, zz},
                                     {"principal_stress_max", 1, maximum},
                                     {"principal_stress_min", 1, minimum}};
  std::vector<double> fragment;
  if (solver.has_joints()) {
    const analysis::FragmentSet fragments = analysis::find_fragments(solver);
    fragment.assign(fragments.triangle_fragment.begin(), fragments.triangle_fragment.end());
    cell_data.push_back({"fragment", 1, fragment});
  }
  // Rankine softening: κ/κ_u of each triangle (0 intact, 1 a fully open crack).
  std::vector<double> softening;
  if (const fracture::RankineSet* rankine = solver.rankine()) {
    softening.resize(triangle_count);
    for (std::size_t t = 0; t < triangle_count; ++t) softening[t] = rankine->damage(t);
    cell_data.push_back({"softening", 1, softening});
  }
  // Points are the reference positions; ParaView's "Warp By Vector" on displacement shows the motion.
  write_vtu(file, {nodes.x0, nodes.y0, connectivity, 3, VtkCellType::triangle},
            {{"displacement", 3, displacement}, {"velocity", 3, velocity}}, cell_data, solver.time());
}

void write_mesh_vtu(const mesh::TriangleMesh& mesh, const std::filesystem::path& output_folder) {
  std::filesystem::create_directories(output_folder);
  std::vector<int> connectivity;
  connectivity.reserve(3 * mesh.triangle_count());
  std::vector<double> area(mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& n = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) connectivity.push_back(n[k]);
    area[t] = 0.5 * ((mesh.x[n[1]] - mesh.x[n[0]]) * (mesh.y[n[2]] - mesh.y[n[0]]) -
                     (mesh.x[n[2]] - mesh.x[n[0]]) * (mesh.y[n[1]] - mesh.y[n[0]]));
  }
  write_vtu(output_folder / "mesh.vtu", {mesh.x, mesh.y, connectivity, 3, VtkCellType::triangle}, {}, {{"area", 1, area}});
  std::vector<int> edges;
  std::vector<double> group;
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
    edges.push_back(mesh.boundary_edges[e][0]);
    edges.push_back(mesh.boundary_edges[e][1]);
    group.push_back(mesh.boundary_edge_group[e]);
  }
  write_vtu(output_folder / "boundary.vtu", {mesh.x, mesh.y, edges, 2, VtkCellType::line}, {}, {{"group", 1, group}});
}

}  // namespace brisance::output
