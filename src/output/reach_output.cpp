// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/reach_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "analysis/fracture_reach.hpp"
#include "core/error.hpp"

namespace brisance::output {
namespace {

/// Mesh vertices and reference segments of a boundary group's edges.
void group_outline(const fdem::Solver& solver, const std::string& name, std::vector<std::int32_t>& vertices,
                   std::vector<std::array<double, 4>>& edges) {
  const mesh::TriangleMesh& mesh = solver.setup().mesh;
  const fdem::NodeArrays& nodes = solver.nodes();
  const auto& original = solver.original_triangles();
  const std::int32_t group = mesh.find_boundary(name);
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
    if (mesh.boundary_edge_group[e] != group) continue;
    const auto [a, b] = mesh.boundary_edges[e];
    edges.push_back({nodes.x0[a], nodes.y0[a], nodes.x0[b], nodes.y0[b]});
    for (const std::int32_t node : {a, b}) vertices.push_back(original[node / 3][node % 3]);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
}

}  // namespace

ReachInputs reach_inputs(const scenario::Scenario& scenario, const fdem::Solver& solver) {
  const fracture::JointSet& joints = solver.joints();
  const fdem::NodeArrays& nodes = solver.nodes();
  const auto& original = solver.original_triangles();
  ReachInputs inputs;
  analysis::JointLayout& layout = inputs.layout;
  for (const auto& t : original) layout.vertex_count = std::max({layout.vertex_count, t[0] + 1, t[1] + 1, t[2] + 1});
  for (const auto& n : joints.nodes) {
    layout.vertices.push_back({original[n[0] / 3][n[0] % 3], original[n[1] / 3][n[1] % 3]});
    layout.segment.push_back({nodes.x0[n[0]], nodes.y0[n[0]], nodes.x0[n[1]], nodes.y0[n[1]]});
  }
  for (const scenario::HoleSpec& hole : scenario.holes) {
    analysis::HoleOutline outline{hole.geometry.x, hole.geometry.y, 0.5 * hole.geometry.diameter, {}};
    std::vector<std::array<double, 4>> unused;
    group_outline(solver, hole.geometry.name, outline.wall_vertices, unused);
    inputs.holes.push_back(std::move(outline));
  }
  return inputs;
}

nlohmann::json write_reach(const scenario::Scenario& scenario, const fdem::Solver& solver, const std::filesystem::path& folder) {
  const fracture::JointSet& joints = solver.joints();
  const auto [layout, holes] = reach_inputs(scenario, solver);
  std::vector<analysis::SurfaceOutline> surfaces;
  std::vector<std::string> surface_names;
  for (const auto& [side, kind] : scenario.boundaries) {
    if (kind != core::BoundaryKind::free || solver.setup().mesh.find_boundary(side) < 0) continue;
    analysis::SurfaceOutline surface;
    group_outline(solver, side, surface.vertices, surface.edges);
    surfaces.push_back(std::move(surface));
    surface_names.push_back(side);
  }
  const std::vector<analysis::HoleReach> reach = analysis::hole_reach(layout, joints.broken, holes);
  const std::vector<double> depth = analysis::damage_depth(layout, joints.broken, holes, surfaces);

  nlohmann::json result = {{"holes", nlohmann::json::object()}, {"free_surfaces", nlohmann::json::object()}};
  const std::filesystem::path file = folder / "holes.csv";
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(file.c_str(), "w"), &std::fclose);
  if (!out) throw Error(ExitCode::failure, fmt::format("cannot write {}", file.string()));
  fmt::print(out.get(),
             "hole,x,y,radius,equivalent_radius,reach_plus_x,reach_minus_x,reach_plus_y,reach_minus_y,"
             "crushed_radius,main_cracks,main_crack_length,axial_plus_x,axial_minus_x,axial_plus_y,axial_minus_y,radius_90\n");
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const analysis::HoleReach& r = reach[h];
    result["holes"][scenario.holes[h].geometry.name] = {
        {"equivalent_radius", r.equivalent_radius},
        {"reach", {{"+x", r.reach_plus_x}, {"-x", r.reach_minus_x}, {"+y", r.reach_plus_y}, {"-y", r.reach_minus_y}}},
        {"axial_reach", {{"+x", r.axial_plus_x}, {"-x", r.axial_minus_x}, {"+y", r.axial_plus_y}, {"-y", r.axial_minus_y}}},
        {"crushed_radius", r.crushed_radius},
        {"main_cracks", r.main_cracks},
        {"main_crack_length", r.main_crack_length},
        {"radius_90", r.radius_90},
        {"crack_rose",
         {{"sector_degrees", 360 / analysis::HoleReach::sectors},
          {"sector_length", r.sector_length},
          {"harmonic_2", r.harmonic_2},
          {"harmonic_2_direction_degrees", r.harmonic_2_direction * 180.0 / M_PI},
          {"harmonic_6", r.harmonic_6}}}};
    fmt::print(out.get(),
               "{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n",
               scenario.holes[h].geometry.name, holes[h].centre_x, holes[h].centre_y, holes[h].radius, r.equivalent_radius,
               r.reach_plus_x, r.reach_minus_x, r.reach_plus_y, r.reach_minus_y, r.crushed_radius, r.main_cracks,
               r.main_crack_length, r.axial_plus_x, r.axial_minus_x, r.axial_plus_y, r.axial_minus_y, r.radius_90);
  }
  for (std::size_t s = 0; s < surfaces.size(); ++s) result["free_surfaces"][surface_names[s]] = {{"damage_depth", depth[s]}};
  return result;
}

}  // namespace brisance::output
