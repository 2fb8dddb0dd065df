// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// An actinomorphic (radially arranged) mesh around a borehole, as seed 001 meshes its holes.
///
/// Cracks in FDEM run only along element edges. A tensile crack that must follow edges inclined
/// by β to its opening also slips, and at seed 001's cohesion (3.2 f_t) an edge 30° off costs
/// 2.4 G_I (docs/models.md, Fracture mode). Around a blasthole the cracks run radially, so a
/// mesh with exactly radial rows of edges lets them open in pure mode I.
///
/// Rings of nodes at radii r_0 = a (the wall), r_{k+1} = r_k + t_k, with N_k nodes at the angles
/// 2π i/N_k (N_0 the wall's node count, rounded up to a multiple of 4 so that rays run along both
/// axes) and t_k = 2π r_k/N_k the ring's node spacing, so that the cells are about square. When
/// t_k exceeds 1.4 times the graded size h(r) = min(size_max, size_at_holes + 0.15 (r − a)) of
/// the unstructured mesh, the next ring has twice the nodes: its even nodes continue the rays, its
/// odd ones start new rays between them. Between two rings of equal count each quadrilateral cell
/// is split by a diagonal, the diagonals alternating like a chessboard (no preferred hoop
/// direction); a doubling ring is joined by three triangles per inner segment. Every ray of nodes
/// is a straight line of radial edges from where it starts to the outermost ring.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh_generator.hpp"

namespace brisance::mesh {

/// The radial zone of one hole: its nodes, triangles and rings.
struct RadialZone {
  std::vector<double> x, y;                            ///< node coordinates [m]
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< counter-clockwise
  std::vector<std::vector<std::int32_t>> rings;        ///< per ring, its nodes counter-clockwise from +x
  std::vector<double> ring_radius;                     ///< per ring [m]
  const std::vector<std::int32_t>& wall() const { return rings.front(); }
  const std::vector<std::int32_t>& outer() const { return rings.back(); }
};

/// The rings around `hole` out to at least `radius` from its centre [m] (the last ring is the first
/// at or beyond it), with the sizes of `sizing`. Throws InputError unless radius exceeds the hole's
/// radius by at least size_at_holes.
RadialZone radial_zone(const Hole& hole, const MeshSizing& sizing, double radius);

/// The boundary group name under which the unstructured mesh holds a zone's outer ring before
/// insert_radial_zone fills it.
std::string radial_zone_group(const Hole& hole);

/// Fills the polygonal hole that `mesh` leaves for `zone` (its edges in the group
/// radial_zone_group(hole), through the zone's outer-ring nodes): adds the zone's other nodes and
/// its triangles, and turns the group into the hole's wall group (named after the hole, same
/// index) with the wall ring's edges. Throws Error when an outer-ring node has no node of the
/// group at its place.
void insert_radial_zone(TriangleMesh& mesh, const Hole& hole, const RadialZone& zone);

}  // namespace brisance::mesh
