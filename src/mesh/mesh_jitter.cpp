// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/mesh_jitter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"

namespace brisance::mesh {
namespace {

/// Halvings of a rejected move before the node stays where it is.
constexpr int move_halvings = 3;

/// The triangles around each node (compressed rows: triangles of node i are
/// triangles_of[offset[i] .. offset[i + 1])).
struct NodeTriangles {
  std::vector<std::int32_t> offset;
  std::vector<std::int32_t> triangles_of;
};

NodeTriangles node_triangles(const TriangleMesh& mesh) {
  NodeTriangles table;
  table.offset.assign(mesh.node_count() + 1, 0);
  for (const auto& triangle : mesh.triangles)
    for (const std::int32_t node : triangle) ++table.offset[node + 1];
  for (std::size_t i = 0; i < mesh.node_count(); ++i) table.offset[i + 1] += table.offset[i];
  table.triangles_of.resize(static_cast<std::size_t>(table.offset.back()));
  std::vector<std::int32_t> next(table.offset.begin(), table.offset.end() - 1);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (const std::int32_t node : mesh.triangles[t]) table.triangles_of[next[node]++] = static_cast<std::int32_t>(t);
  return table;
}

double signed_double_area(const TriangleMesh& mesh, const std::array<std::int32_t, 3>& t) {
  return (mesh.x[t[1]] - mesh.x[t[0]]) * (mesh.y[t[2]] - mesh.y[t[0]]) -
         (mesh.x[t[2]] - mesh.x[t[0]]) * (mesh.y[t[1]] - mesh.y[t[0]]);
}

/// Smallest altitude of a counter-clockwise triangle [m]: twice its area over its longest side.
double smallest_altitude(const TriangleMesh& mesh, const std::array<std::int32_t, 3>& t) {
  double longest = 0.0;
  for (int k = 0; k < 3; ++k)
    longest = std::max(longest, std::hypot(mesh.x[t[(k + 1) % 3]] - mesh.x[t[k]], mesh.y[t[(k + 1) % 3]] - mesh.y[t[k]]));
  return signed_double_area(mesh, t) / longest;
}

double triangle_angle(const TriangleMesh& mesh, const std::array<std::int32_t, 3>& t) {
  return smallest_angle(mesh.x[t[0]], mesh.y[t[0]], mesh.x[t[1]], mesh.y[t[1]], mesh.x[t[2]], mesh.y[t[2]]);
}

/// What each triangle must keep through the moves of its nodes.
struct TriangleFloor {
  std::vector<double> angle;     ///< smallest angle [rad]
  std::vector<double> altitude;  ///< smallest altitude [m]
};

/// Whether every triangle around `node` is counter-clockwise and above its floors.
bool acceptable(const TriangleMesh& mesh, const NodeTriangles& table, const TriangleFloor& floor, std::int32_t node) {
  for (std::int32_t k = table.offset[node]; k < table.offset[node + 1]; ++k) {
    const std::int32_t index = table.triangles_of[k];
    const auto& t = mesh.triangles[index];
    if (!(signed_double_area(mesh, t) > 0.0) || triangle_angle(mesh, t) < floor.angle[index] ||
        smallest_altitude(mesh, t) < floor.altitude[index])
      return false;
  }
  return true;
}

/// Mean length of the edges from `node` to the other nodes of its triangles (each edge twice,
/// once per triangle, which weights none of them differently on an interior node).
double local_size(const TriangleMesh& mesh, const NodeTriangles& table, std::int32_t node) {
  double sum = 0.0;
  int count = 0;
  for (std::int32_t k = table.offset[node]; k < table.offset[node + 1]; ++k)
    for (const std::int32_t other : mesh.triangles[table.triangles_of[k]])
      if (other != node) {
        sum += std::hypot(mesh.x[other] - mesh.x[node], mesh.y[other] - mesh.y[node]);
        ++count;
      }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace

double smallest_angle(double ax, double ay, double bx, double by, double cx, double cy) {
  // Each angle from its two edge vectors: atan2(|u x v|, u . v) is accurate for small angles too.
  auto angle = [](double ux, double uy, double vx, double vy) {
    return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  const double at_a = angle(bx - ax, by - ay, cx - ax, cy - ay);
  const double at_b = angle(cx - bx, cy - by, ax - bx, ay - by);
  const double at_c = std::numbers::pi - at_a - at_b;
  return std::max(0.0, std::min({at_a, at_b, at_c}));
}

double minimum_angle(const TriangleMesh& mesh) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    smallest =
        std::min(smallest, smallest_angle(mesh.x[t[0]], mesh.y[t[0]], mesh.x[t[1]], mesh.y[t[1]], mesh.x[t[2]], mesh.y[t[2]]));
  return mesh.triangles.empty() ? 0.0 : smallest;
}

JitterResult jitter_nodes(TriangleMesh& mesh, double fraction, std::uint64_t seed, double angle_floor,
                          std::span<const std::uint8_t> pinned) {
  if (!(fraction >= 0.0 && fraction < 1.0))
    throw InputError(fmt::format("mesh jitter {} must be at least 0 and below 1 (a fraction of the element size)", fraction));
  JitterResult result;
  result.min_angle_before = minimum_angle(mesh);
  std::vector<char> on_boundary(mesh.node_count(), 0);
  for (const auto& edge : mesh.boundary_edges) on_boundary[edge[0]] = on_boundary[edge[1]] = 1;
  if (!pinned.empty() && pinned.size() != mesh.node_count())
    throw std::invalid_argument("jitter_nodes: the pinned flags are not one per node");
  for (std::size_t i = 0; i < pinned.size(); ++i) on_boundary[i] |= pinned[i];
  const NodeTriangles table = node_triangles(mesh);
  // Each triangle's floors from the mesh as it was: checked at every move of one of its nodes,
  // so they hold for its final shape too, however the moves of its three nodes combine.
  TriangleFloor floor;
  for (const auto& t : mesh.triangles) {
    const double angle = smallest_angle(mesh.x[t[0]], mesh.y[t[0]], mesh.x[t[1]], mesh.y[t[1]], mesh.x[t[2]], mesh.y[t[2]]);
    floor.angle.push_back(std::min(angle_floor, angle));
    floor.altitude.push_back(jitter_altitude_fraction * smallest_altitude(mesh, t));
  }
  for (std::size_t i = 0; i < mesh.node_count(); ++i) {
    const auto node = static_cast<std::int32_t>(i);
    if (on_boundary[i] || table.offset[i] == table.offset[i + 1]) continue;
    ++result.interior_nodes;
    if (fraction == 0.0) continue;
    // Two draws per node from a stream of its own: the same node gets the same move whatever
    // else changes in the loop.
    SplitMixUnit draws(splitmix64(seed) ^ splitmix64(static_cast<std::uint64_t>(i) + 0x51ed2701f3a5c7b9ULL));
    const double radius = fraction * local_size(mesh, table, node) * std::sqrt(draws.next());  // uniform in the disc
    const double direction = 2.0 * std::numbers::pi * draws.next();
    const double x0 = mesh.x[i], y0 = mesh.y[i];
    double scale = 1.0;
    bool accepted = false;
    for (int attempt = 0; attempt <= move_halvings && !accepted; ++attempt, scale *= 0.5) {
      mesh.x[i] = x0 + scale * radius * std::cos(direction);
      mesh.y[i] = y0 + scale * radius * std::sin(direction);
      accepted = acceptable(mesh, table, floor, node);
    }
    if (accepted) {
      ++result.moved;
    } else {
      mesh.x[i] = x0;
      mesh.y[i] = y0;
    }
  }
  result.min_angle_after = minimum_angle(mesh);
  return result;
}

}  // namespace brisance::mesh
