// SPDX-License-Identifier: GPL-3.0-or-later
#include "output/fracture_output.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "output/vtk_writer.hpp"
#include "report/crack_map.hpp"

namespace brisance::output {

void write_cracks_vtu(const fdem::Solver& solver, const std::filesystem::path& file) {
  const fracture::JointSet& joints = solver.joints();
  const auto& nodes = solver.nodes();
  std::vector<double> x, y, displacement, broken, mode, time, damage;
  std::vector<int> connectivity;
  std::vector<double> break_time(joints.size(), -1.0), break_mode(joints.size(), 0.0);
  for (const fracture::BreakRecord& record : joints.breaks) {
    break_time[record.joint] = record.time;
    break_mode[record.joint] = static_cast<double>(record.mode);
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const double mean_damage = fracture::joint_damage(joints, j);
    if (mean_damage <= 0.0 && !joints.broken[j]) continue;
    for (int end = 0; end < 2; ++end) {
      const std::int32_t a = joints.nodes[j][end];
      connectivity.push_back(static_cast<int>(x.size()));
      x.push_back(nodes.x0[a]);
      y.push_back(nodes.y0[a]);
      displacement.insert(displacement.end(), {nodes.x[a] - nodes.x0[a], nodes.y[a] - nodes.y0[a], 0.0});
    }
    broken.push_back(joints.broken[j]);
    mode.push_back(break_mode[j]);
    time.push_back(break_time[j]);
    damage.push_back(mean_damage);
  }
  write_vtu(file, {x, y, connectivity, 2, VtkCellType::line}, {{"displacement", 3, displacement}},
            {{"broken", 1, broken}, {"mode", 1, mode}, {"time", 1, time}, {"damage", 1, damage}}, solver.time());
}

void write_cracks_png(const fdem::Solver& solver, const std::string& title, const std::filesystem::path& file) {
  report::CrackMapInput input;
  input.title = title;
  const mesh::TriangleMesh& mesh = solver.setup().mesh;
  for (const auto& [a, b] : mesh.boundary_edges) input.outline.push_back({mesh.x[a], mesh.y[a], mesh.x[b], mesh.y[b]});
  const fracture::JointSet& joints = solver.joints();
  const auto& nodes = solver.nodes();
  for (const fracture::BreakRecord& record : joints.breaks) {
    const auto& n = joints.nodes[record.joint];
    input.cracks.push_back({nodes.x0[n[0]], nodes.y0[n[0]], nodes.x0[n[1]], nodes.y0[n[1]], static_cast<int>(record.mode)});
  }
  report::write_crack_map(file, input);
}

void write_fragments_csv(const analysis::FragmentSet& fragments, const std::filesystem::path& file) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(file.c_str(), "w"), &std::fclose);
  if (!out) throw Error(ExitCode::failure, fmt::format("cannot write {}", file.string()));
  fmt::print(out.get(), "id,triangles,area,mass,centroid_x,centroid_y,equivalent_diameter,velocity_x,velocity_y\n");
  for (std::size_t i = 0; i < fragments.fragments.size(); ++i) {
    const analysis::Fragment& f = fragments.fragments[i];
    fmt::print(out.get(), "{},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", i, f.triangles, f.area, f.mass,
               f.centroid_x, f.centroid_y, f.equivalent_diameter, f.velocity_x, f.velocity_y);
  }
}

nlohmann::json fracture_summary(const fdem::Solver& solver) {
  const fracture::JointSet& joints = solver.joints();
  std::int64_t by_mode[4] = {0, 0, 0, 0};
  double crack_length = 0.0;
  for (const fracture::BreakRecord& record : joints.breaks) {
    ++by_mode[static_cast<int>(record.mode)];
    crack_length += joints.length[record.joint];
  }
  // The softening's plastic work by mode, over every joint (broken or still softening); the rest
  // of the fracture energy is the penalty energy a joint held when it broke (less what its
  // contact took over), lost at the break.
  double work_opening = 0.0, work_slip = 0.0;
  for (const fracture::CohesiveState& point : joints.state) work_opening += point.work_opening, work_slip += point.work_slip;
  const double dissipated = solver.energies().fracture;
  nlohmann::json rankine = nullptr;
  if (const fracture::RankineSet* set = solver.rankine()) {
    // Seed 000's model: the triangles' softening is mode I work; the joints never soften.
    std::int64_t softening = 0, open = 0, separated = 0, reduced = 0;
    for (std::size_t t = 0; t < set->size(); ++t) {
      const double damage = set->damage(t);
      softening += damage > 0.0 && damage < 1.0;
      open += damage >= 1.0;
      separated += set->separated[t];
      reduced += set->branch[t].ultimate > 0.0 && set->branch[t].strength < set->strength[t];
    }
    work_opening += solver.rankine_work();
    rankine = {{"softening_elements", softening},
               {"open_elements", open},
               {"separated_elements", separated},
               {"strength_reduced_elements", reduced},
               {"softening_work", solver.rankine_work()},
               {"characteristic_length", fracture::characteristic_length_names[static_cast<int>(set->length)]}};
  }
  nlohmann::json result = {
      {"model", solver.rankine() ? "rankine" : "cohesive"},
      {"joints", joints.size()},
      {"broken_joints", joints.breaks.size()},
      {"broken_by_mode", {{"I", by_mode[1]}, {"II", by_mode[2]}, {"mixed", by_mode[3]}}},
      {"crack_length", crack_length},
      {"last_break_time", joints.breaks.empty() ? 0.0 : joints.breaks.back().time},
      {"dissipated_energy", dissipated},
      {"dissipated_by_mode", {{"I", work_opening}, {"II", work_slip}, {"at_break", dissipated - work_opening - work_slip}}}};
  if (!rankine.is_null()) result["rankine"] = rankine;
  return result;
}

}  // namespace brisance::output
