// SPDX-License-Identifier: GPL-3.0-or-later
// The contact list stays complete between searches: after every step of a blast the pairs of
// triangles that share a vertex and may touch (the faces of every broken joint, and the corner
// neighbours no longer joined around their vertex by intact joints) are all listed, and none
// that the rule keeps out is. Checked against a reference written here from the rule as
// docs/models.md states it (a union-find over each vertex's fan), not from the solver's code:
// the pairs must not wait for a search, so no result depends on how often one runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "fdem/solver.hpp"
#include "fdem_test_support.hpp"

namespace brisance::fdem {
namespace {

/// The rule, from the public state: which vertex-sharing pairs may have contact now.
class VertexPairRule {
public:
  explicit VertexPairRule(const Solver& solver) : solver_(solver) {
    const auto& corners = solver.original_triangles();
    std::int32_t vertices = 0;
    for (const auto& c : corners) vertices = std::max({vertices, c[0] + 1, c[1] + 1, c[2] + 1});
    fans_.resize(static_cast<std::size_t>(vertices));
    for (std::size_t t = 0; t < corners.size(); ++t)
      for (const std::int32_t v : corners[t]) fans_[v].push_back(static_cast<std::int32_t>(t));
    const fracture::JointSet& joints = solver.joints();
    joints_of_.resize(corners.size());
    for (std::size_t j = 0; j < joints.size(); ++j)
      for (const std::int32_t t : joints.triangles[j]) joints_of_[t].push_back(static_cast<std::int32_t>(j));
  }

  /// Every pair of vertex-sharing triangles that the rule lets touch, sorted.
  std::vector<contact::TrianglePair> allowed() const {
    const fracture::JointSet& joints = solver_.joints();
    std::vector<std::uint8_t> free_face(solver_.triangles().size(), 0);
    for (std::size_t t = 0; t < free_face.size(); ++t) {
      free_face[t] = joints_of_[t].size() < 3;  // a boundary edge
      for (const std::int32_t j : joints_of_[t]) free_face[t] |= joints.broken[j];
    }
    std::vector<contact::TrianglePair> pairs;
    for (const auto& fan : fans_) {
      // Components of the fan over intact joints between its triangles.
      std::vector<std::int32_t> parent(fan.size());
      std::iota(parent.begin(), parent.end(), 0);
      auto root = [&](std::int32_t i) {
        while (parent[i] != i) i = parent[i];
        return i;
      };
      for (std::size_t i = 0; i < fan.size(); ++i)
        for (const std::int32_t j : joints_of_[fan[i]]) {
          if (joints.broken[j]) continue;
          const std::int32_t other = joints.triangles[j][0] == fan[i] ? joints.triangles[j][1] : joints.triangles[j][0];
          const auto at = std::find(fan.begin(), fan.end(), other);
          if (at != fan.end()) parent[root(static_cast<std::int32_t>(i))] = root(static_cast<std::int32_t>(at - fan.begin()));
        }
      for (std::size_t i = 0; i < fan.size(); ++i)
        for (std::size_t k = i + 1; k < fan.size(); ++k) {
          const std::int32_t a = std::min(fan[i], fan[k]), b = std::max(fan[i], fan[k]);
          if (!free_face[a] && !free_face[b]) continue;
          // Edge neighbours: contact once the joint between them broke. Corner neighbours: once
          // no chain of intact joints around the vertex joins them.
          const std::int32_t edge = joint_between(a, b);
          if (edge >= 0 ? !joints.broken[edge] : root(static_cast<std::int32_t>(i)) == root(static_cast<std::int32_t>(k)))
            continue;
          pairs.push_back({a, b});
        }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  }

  /// The joint on the edge that triangles a and b share, or −1.
  std::int32_t joint_between(std::int32_t a, std::int32_t b) const {
    for (const std::int32_t j : joints_of_[a]) {
      const auto& t = solver_.joints().triangles[j];
      if (t[0] == b || t[1] == b) return j;
    }
    return -1;
  }

  /// True if triangles a and b share a vertex.
  bool share_vertex(std::int32_t a, std::int32_t b) const {
    const auto& va = solver_.original_triangles()[a];
    const auto& vb = solver_.original_triangles()[b];
    return std::find_first_of(va.begin(), va.end(), vb.begin(), vb.end()) != va.end();
  }

  /// True if the bounding boxes of triangles a and b, each grown by `margin` on every side, overlap.
  bool boxes_overlap(std::int32_t a, std::int32_t b, double margin) const {
    const auto& x = solver_.nodes().x;
    const auto& y = solver_.nodes().y;
    const auto& ta = solver_.triangles()[a];
    const auto& tb = solver_.triangles()[b];
    auto range = [](const std::vector<double>& c, const std::array<std::int32_t, 3>& t) {
      return std::array<double, 2>{std::min({c[t[0]], c[t[1]], c[t[2]]}), std::max({c[t[0]], c[t[1]], c[t[2]]})};
    };
    const auto ax = range(x, ta), bx = range(x, tb), ay = range(y, ta), by = range(y, tb);
    return ax[1] + margin >= bx[0] - margin && bx[1] + margin >= ax[0] - margin && ay[1] + margin >= by[0] - margin &&
           by[1] + margin >= ay[0] - margin;
  }

private:
  const Solver& solver_;
  std::vector<std::vector<std::int32_t>> fans_;
  std::vector<std::vector<std::int32_t>> joints_of_;
};

TEST(ContactList, BreaksListTheirFacesAndFreedCornersWithoutASearch) {
  Solver solver(testing::blast_disc());
  const VertexPairRule rule(solver);
  std::size_t checked_breaks = 0;
  std::int64_t vertex_pairs_checked = 0;
  for (int step = 0; step < 1500 && solver.joints().breaks.size() < 600; ++step) {
    solver.step();
    if (step % 25 != 0 && solver.joints().breaks.size() < 600) continue;
    const auto& listed = solver.contact_search()->pair_list().pairs;
    ASSERT_TRUE(std::is_sorted(listed.begin(), listed.end()));
    const std::vector<contact::TrianglePair> allowed = rule.allowed();
    // Every allowed vertex pair that may touch is listed: the breaks put them there, whenever the
    // last search ran. (A search drops pairs that have moved apart; their boxes, shrunk by a
    // twentieth of the buffer to allow for this step's motion since the motion check, are apart.)
    for (const contact::TrianglePair& pair : allowed) {
      if (!rule.boxes_overlap(pair[0], pair[1], -0.05 * solver.contact_search()->buffer())) continue;
      ASSERT_TRUE(std::binary_search(listed.begin(), listed.end(), pair))
          << "step " << step << ": triangles " << pair[0] << " and " << pair[1] << " may touch but are not listed";
      vertex_pairs_checked += 1;
    }
    // And every listed vertex pair is allowed (no intact edge, no corner still joined).
    for (const contact::TrianglePair& pair : listed) {
      if (!rule.share_vertex(pair[0], pair[1])) continue;
      ASSERT_TRUE(std::binary_search(allowed.begin(), allowed.end(), pair))
          << "step " << step << ": triangles " << pair[0] << " and " << pair[1] << " are listed but held by joints";
    }
    checked_breaks = solver.joints().breaks.size();
  }
  // The blast broke joints, and searches ran far fewer times than the checks above.
  EXPECT_GE(checked_breaks, 300u);
  EXPECT_GT(vertex_pairs_checked, 1000);
  EXPECT_LT(solver.contact_search()->search_count(), static_cast<std::int64_t>(checked_breaks) / 10);
}

}  // namespace
}  // namespace brisance::fdem
