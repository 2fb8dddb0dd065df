// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Random perturbation of a mesh's interior nodes, which removes the lattice bias of a
/// frontal-Delaunay mesh for fracture.
///
/// Cohesive cracks in FDEM run only along element edges. Gmsh's frontal-Delaunay triangles are
/// near-equilateral and their edges lie in three directions almost everywhere, so cracks follow
/// those lattice rows (long straight parallel families) instead of the stress field. Moving each
/// interior node by a random vector of up to a fraction of its local element size breaks the
/// lattice: edge directions spread over all angles, and the crack paths become mesh-objective
/// in the statistical sense (the same blast on meshes of different seeds, or rotated, gives the
/// same fracturing radius within the scatter). Boundary nodes (hole walls, sides) keep their
/// place, so the geometry and the boundary groups are exact.
///
/// Quality is kept triangle by triangle: a move is accepted only if every triangle around the node
/// stays counter-clockwise, its smallest angle stays at or above min(angle_floor, its smallest
/// angle in the mesh as given), and its smallest altitude at or above jitter_altitude_fraction of
/// its altitude as given; otherwise the move is halved, up to three times, and else dropped. Both
/// floors matter: slivers make poor stresses, and the stable time step scales with the smallest
/// altitude (two neighbours moving towards each other by 0.3 h each would otherwise shorten an
/// edge to 0.4 h and cut the time step by as much, as a first version did).
#include <cstdint>
#include <numbers>
#include <span>

#include "mesh/triangle_mesh.hpp"

namespace brisance::mesh {

/// Smallest angle accepted by a jitter move unless the mesh had smaller angles there already:
/// 20°, well above a sliver and about two thirds of a frontal-Delaunay mesh's worst angle, so the
/// stable time step drops by less than half.
inline constexpr double default_jitter_angle_floor = 20.0 * std::numbers::pi / 180.0;

/// Each triangle keeps at least this fraction of its smallest altitude: the stable time step, set
/// by the smallest altitude (the continuum's P wave) or by a node's mass over the joint penalty,
/// falls by about a quarter at most.
inline constexpr double jitter_altitude_fraction = 0.75;

/// What jitter_nodes did.
struct JitterResult {
  std::size_t interior_nodes = 0;  ///< nodes not on a boundary edge
  std::size_t moved = 0;           ///< of those, the nodes that moved (a full or a halved move)
  double min_angle_before = 0.0;   ///< smallest triangle angle of the mesh before [rad]
  double min_angle_after = 0.0;    ///< ... and after [rad]
};

/// Moves every interior node of `mesh` by a random vector uniform in the disc of radius
/// `fraction` × h, h the mean length of the node's edges, in node order, each move checked as the
/// file comment says. The draws come from SplitMix64 (core/random.hpp) seeded by `seed` and the
/// node index, so the result depends only on the mesh, `fraction` and `seed`.
/// Throws InputError unless 0 ≤ fraction < 1 (a node may not reach its neighbours).
/// Nodes flagged in `pinned` (one flag per node, or empty for none) stay where they are, like
/// boundary nodes: e.g. the rings and rays of a radial zone (mesh/radial_pattern.hpp).
JitterResult jitter_nodes(TriangleMesh& mesh, double fraction, std::uint64_t seed,
                          double angle_floor = default_jitter_angle_floor, std::span<const std::uint8_t> pinned = {});

/// Smallest interior angle of the triangle (a, b, c) [rad]; 0 when it is degenerate.
double smallest_angle(double ax, double ay, double bx, double by, double cx, double cy);

/// Smallest interior angle over all triangles of `mesh` [rad].
double minimum_angle(const TriangleMesh& mesh);

}  // namespace brisance::mesh
