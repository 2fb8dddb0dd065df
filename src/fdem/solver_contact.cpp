// SPDX-License-Identifier: GPL-3.0-or-later
/// Contact in the solver: which triangle pairs may touch, and keeping the pair list current as
/// joints break.
#include <algorithm>
#include <cmath>

#include "contact/contact_time_step.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {

void Solver::build_contact() {
  if (!setup_.contact) return;
  const std::size_t triangle_count = triangles_.size();
  triangle_joints_.assign(triangle_count, {-1, -1, -1});
  for (std::size_t j = 0; j < joints_.size(); ++j)
    for (const std::int32_t t : joints_.triangles[j]) {
      auto& slots = triangle_joints_[t];
      *std::find(slots.begin(), slots.end(), -1) = static_cast<std::int32_t>(j);
    }
  // A triangle takes part in contact once it has a free face: a boundary edge (the outside of
  // a body) or a broken joint. Two triangles without free faces are inside the same intact
  // rock, and skipping their pairs is what saves an FDEM code most of its contact time.
  contact_active_.assign(triangle_count, 0);
  for (std::size_t t = 0; t < triangle_count; ++t)
    if (std::count(triangle_joints_[t].begin(), triangle_joints_[t].end(), -1) > 0) contact_active_[t] = 1;
  triangle_body_.assign(triangle_count, -1);
  for (std::size_t b = 0; b < setup_.kinematic_bodies.size(); ++b)
    for (const std::int32_t t : setup_.kinematic_bodies[b].triangles) triangle_body_[t] = static_cast<std::int32_t>(b);

  // The fan of every mesh vertex (compressed lists), for the corner-neighbour rule below.
  std::int32_t vertex_count = 0;
  for (const auto& corners : original_triangles_)
    vertex_count = std::max({vertex_count, corners[0] + 1, corners[1] + 1, corners[2] + 1});
  fan_first_.assign(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (const auto& corners : original_triangles_)
    for (const std::int32_t v : corners) ++fan_first_[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 1; v < fan_first_.size(); ++v) fan_first_[v] += fan_first_[v - 1];
  fan_triangles_.resize(static_cast<std::size_t>(fan_first_.back()));
  std::vector<std::int32_t> fill(fan_first_.begin(), fan_first_.end() - 1);
  for (std::size_t t = 0; t < triangle_count; ++t)
    for (const std::int32_t v : original_triangles_[t])
      fan_triangles_[static_cast<std::size_t>(fill[v]++)] = static_cast<std::int32_t>(t);
  fan_component_.assign(fan_triangles_.size(), 0);
  label_fans();

  auto excluded = [this](std::int32_t a, std::int32_t b) {
    if (!contact_active_[a] && !contact_active_[b]) return true;
    if (triangle_body_[a] >= 0 && triangle_body_[a] == triangle_body_[b]) return true;  // one rigid platen
    for (const std::int32_t j : triangle_joints_[a])  // edge neighbours: contact once their joint broke
      if (j >= 0 && (joints_.triangles[j][0] == b || joints_.triangles[j][1] == b)) return !joints_.broken[j];
    // Corner neighbours still joined around their shared vertex are held apart by those joints;
    // a contact force there would count the compression a second time. Once cracks cut the fan
    // between them (a crack through the vertex) nothing holds them but contact. The rule is
    // local, so a break decides it at once (contact_after_breaks adds the pairs it frees).
    const auto& va = original_triangles_[a];
    const auto& vb = original_triangles_[b];
    for (const std::int32_t v : va)
      if (std::find(vb.begin(), vb.end(), v) != vb.end()) return joined_around_vertex(a, b, v);
    return false;
  };
  // Buffer: a fifth of the smallest element size; the list is rebuilt once a node has moved half of it.
  double smallest = std::numeric_limits<double>::infinity();
  for (const TriangleReference& r : references_) smallest = std::min(smallest, std::sqrt(2.0 * r.area));
  contact_search_ = std::make_unique<contact::ContactSearch>(0.2 * smallest, excluded);
  contact_fx_.assign(nodes_.size(), 0.0);
  contact_fy_.assign(nodes_.size(), 0.0);
}

void Solver::pre_break_joints(const std::vector<std::int32_t>& joints) {
  std::vector<std::int32_t> broken_now;
  for (const std::int32_t j : joints) {
    if (joints_.broken.at(static_cast<std::size_t>(j))) continue;
    // Its penalty energy at the current positions is lost, as when a joint breaks in the run
    // (evaluated on a copy of its history, which the break then overwrites).
    const fracture::CohesiveState saved[2] = {joints_.state[2 * j], joints_.state[2 * j + 1]};
    joint_dissipated_ +=
        fracture::joint_forces(nodes_.x.data(), nodes_.y.data(), joints_, static_cast<std::size_t>(j)).stored_energy;
    joints_.state[2 * j] = saved[0];
    joints_.state[2 * j + 1] = saved[1];
    joints_.broken[j] = 1;
    joints_.state[2 * j].damage_i = joints_.state[2 * j + 1].damage_i = 1.0;
    joints_.damaged[j] = 1;
    const auto& pair = joints_.triangles[j];
    if (contact_search_) contact_active_[pair[0]] = contact_active_[pair[1]] = 1;
    broken_now.push_back(j);
  }
  rebuild_broken_list();
  if (!contact_search_) return;
  // The faces take over at once (handover), and the corner neighbours set free join (fresh).
  std::vector<contact::TrianglePair> faces, corners;
  for (const std::int32_t j : broken_now) add_freed_pairs(j, faces, corners);
  insert_freed_pairs(faces, corners);
}

void Solver::label_fans() {
  for (std::int32_t v = 0; v + 1 < static_cast<std::int32_t>(fan_first_.size()); ++v) label_fan(v);
}

void Solver::label_fan(std::int32_t vertex) {
  // Components of the fan over its intact joints (a joint between two triangles that both have
  // the vertex has it on its edge): a flood fill from each unlabelled triangle. About six each.
  const std::int32_t first = fan_first_[vertex], end = fan_first_[vertex + 1];
  for (std::int32_t i = first; i < end; ++i) fan_component_[i] = -1;
  // Each entry is pushed once, when labelled: the stack never holds more than the fan.
  std::vector<std::int32_t> stack(static_cast<std::size_t>(end - first));
  for (std::int32_t seed = first; seed < end; ++seed) {
    if (fan_component_[seed] >= 0) continue;
    fan_component_[seed] = seed - first;
    std::int32_t depth = 0;
    stack[depth++] = seed;
    while (depth > 0) {
      const std::int32_t slot = stack[--depth];
      const std::int32_t t = fan_triangles_[slot];
      for (const std::int32_t j : triangle_joints_[t]) {
        if (j < 0 || joints_.broken[j]) continue;
        const std::int32_t other = joints_.triangles[j][0] == t ? joints_.triangles[j][1] : joints_.triangles[j][0];
        for (std::int32_t k = first; k < end; ++k)
          if (fan_triangles_[k] == other && fan_component_[k] < 0) {
            fan_component_[k] = seed - first;
            stack[depth++] = k;
          }
      }
    }
  }
}

bool Solver::joined_around_vertex(std::int32_t a, std::int32_t b, std::int32_t vertex) const {
  std::int32_t label_a = -1, label_b = -2;
  for (std::int32_t i = fan_first_[vertex]; i < fan_first_[vertex + 1]; ++i) {
    if (fan_triangles_[i] == a) label_a = fan_component_[i];
    if (fan_triangles_[i] == b) label_b = fan_component_[i];
  }
  return label_a == label_b;
}

void Solver::insert_freed_pairs(std::vector<contact::TrianglePair>& faces, const std::vector<contact::TrianglePair>& corners) {
  std::vector<contact::PairStart> starts(faces.size(), contact::PairStart::handover);
  starts.resize(faces.size() + corners.size(), contact::PairStart::fresh);
  faces.insert(faces.end(), corners.begin(), corners.end());
  contact_search_->insert_pairs(faces, starts);
}

void Solver::add_freed_pairs(std::int32_t joint, std::vector<contact::TrianglePair>& faces,
                             std::vector<contact::TrianglePair>& corners) {
  const auto& pair = joints_.triangles[joint];
  faces.push_back({std::min(pair[0], pair[1]), std::max(pair[0], pair[1])});
  // The break may have cut the fans of its edge's two vertices: their triangles, pairwise, are
  // the corner neighbours it can set free (insert_pairs keeps those the exclusion rule lets in).
  const auto& va = original_triangles_[pair[0]];
  const auto& vb = original_triangles_[pair[1]];
  for (const std::int32_t v : va) {
    if (std::find(vb.begin(), vb.end(), v) == vb.end()) continue;
    label_fan(v);
    for (std::int32_t i = fan_first_[v]; i < fan_first_[v + 1]; ++i)
      for (std::int32_t k = i + 1; k < fan_first_[v + 1]; ++k) {
        const std::int32_t p = fan_triangles_[i], q = fan_triangles_[k];
        corners.push_back({std::min(p, q), std::max(p, q)});
      }
  }
}

void Solver::contact_after_breaks(std::size_t first_new_break) {
  if (!contact_search_ || first_new_break >= joints_.breaks.size()) return;
  // The two faces of a broken joint may touch at once (handover), and corner neighbours that
  // the break set free may too (fresh, with the energy offset of an overlap they start with).
  // So the list is complete again without a search: the next one comes when nodes have moved.
  std::vector<contact::TrianglePair> faces, corners;
  for (std::size_t b = first_new_break; b < joints_.breaks.size(); ++b) {
    const auto& pair = joints_.triangles[joints_.breaks[b].joint];
    contact_active_[pair[0]] = contact_active_[pair[1]] = 1;
  }
  for (std::size_t b = first_new_break; b < joints_.breaks.size(); ++b) add_freed_pairs(joints_.breaks[b].joint, faces, corners);
  insert_freed_pairs(faces, corners);
}

}  // namespace brisance::fdem
