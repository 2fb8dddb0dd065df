// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Mesh generation: graded Gmsh meshes of a rectangle or disc with circular holes, Gmsh 4 files,
/// and structured rectangles (exact geometry for wave verification tests).
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace brisance::mesh {

/// Outer shape of the rock domain, centred on the origin.
struct DomainShape {
  enum class Kind { rectangle, disc } kind = Kind::rectangle;
  double width = 0.0;     ///< rectangle width [m]
  double height = 0.0;    ///< rectangle height [m]
  double diameter = 0.0;  ///< disc diameter [m]
};

/// A circular borehole (a hole in the mesh), named for its boundary group.
struct Hole {
  std::string name;
  double x = 0.0, y = 0.0;  ///< centre [m]
  double diameter = 0.0;    ///< [m]
};

/// Growth of a graded mesh's element size per metre of distance from a hole wall (about 15 % per
/// element): Gmsh's size field and the radial zones' ring doubling both use it.
inline constexpr double size_growth_rate = 0.15;

/// Element sizes: `size_at_holes` on hole walls, growing with distance to `size_max`.
struct MeshSizing {
  double size_at_holes = 0.0;  ///< [m]
  double size_max = 0.0;       ///< [m]
  /// Optional coarser far field [m] (0: none): beyond `refined_distance` from the nearest hole wall
  /// the size grows again at the same rate, from size_max to size_far. It keeps the crack region
  /// fine (cohesive cracks need elements below the cohesive zone length E G/f_t²) while the far
  /// field, which only carries waves out to the boundaries, stays cheap.
  double size_far = 0.0;
  double refined_distance = 0.0;  ///< [m] from the hole walls, where size_max holds
  /// Gmsh's 2D algorithm (Mesh.Algorithm): 6 frontal-Delaunay (the default: the best-shaped
  /// triangles, and the most regular lattice), 5 Delaunay, 1 MeshAdapt.
  int algorithm = 6;
  /// > 0: an actinomorphic zone of rings and rays around every hole out to this radius from its
  /// centre (mesh/radial_pattern.hpp), the unstructured mesh beyond it [m]; 0: none.
  double radial_radius = 0.0;
};

/// Graded Delaunay mesh by Gmsh. Boundary groups: "left", "right", "bottom", "top" (rectangle)
/// or "outer" (disc), and one group per hole named after the hole. The size grows linearly
/// from `size_at_holes` at the hole walls by 15 % of the distance up to `size_max`; without
/// holes the size is `size_max` everywhere. Reproducible: the same request gives the same arrays.
/// Nodes and triangles are numbered along a Morton curve (see renumber_morton). With
/// `radial_radius`, each hole sits in a radial zone whose outer ring Gmsh's mesh meets node for
/// node; the zones must keep size_at_holes to each other and to the outer boundary.
/// Throws InputError for non-positive sizes or dimensions (size_at_holes is only needed with
/// holes, and must not exceed size_max), unnamed or same-named holes, and holes that overlap or
/// leave less than size_at_holes of rock to each other or to the outer boundary.
TriangleMesh generate_mesh(const DomainShape& domain, const std::vector<Hole>& holes, const MeshSizing& sizing);

/// Reads a Gmsh 4 .msh file: triangles of every 2D element block, boundary groups from the
/// physical groups of dimension 1 (their names; "group_<tag>" when unnamed). Only nodes used by
/// triangles are kept; numbering follows a Morton curve; triangles are made counter-clockwise.
/// Throws InputError naming the file when it cannot be read or holds no triangles, when it holds
/// other elements than linear triangles and lines (quadratic, quads), when nodes lie off z = 0,
/// or when a physical curve runs through the inside of the mesh rather than along its boundary.
TriangleMesh read_gmsh_file(const std::filesystem::path& file);

/// Diagonal pattern of a structured mesh.
enum class Diagonal { right, alternating, crossed_union_jack };

/// Structured mesh of a width × height rectangle centred on the origin, nx × ny cells each split
/// into two right triangles; boundary groups "left", "right", "bottom", "top".
/// Diagonal::right: every diagonal rises (lower-left to upper-right); alternating: rising and
/// falling in a checkerboard; crossed_union_jack: diagonals radiate from the centre (rising in
/// the lower-left and upper-right quadrants), mirror-symmetric about both axes for even nx, ny.
/// Throws InputError for non-positive sizes or cell counts.
TriangleMesh structured_rectangle(double width, double height, int nx, int ny, Diagonal diagonal = Diagonal::right);

}  // namespace brisance::mesh
