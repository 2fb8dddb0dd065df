// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Mesh generation: graded Gmsh meshes of a rectangle, disc or polygon with circular holes and
/// slots, Gmsh 4 files, and structured rectangles (exact geometry for wave verification tests).
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/planar_geometry.hpp"
#include "mesh/triangle_mesh.hpp"

namespace brisance::mesh {

/// Outer shape of the rock domain: a rectangle or disc centred on the origin, or a polygon (a
/// bench section with crest, face and floor).
struct DomainShape {
  enum class Kind { rectangle, disc, polygon } kind = Kind::rectangle;
  double width = 0.0;     ///< rectangle width [m]
  double height = 0.0;    ///< rectangle height [m]
  double diameter = 0.0;  ///< disc diameter [m]
  /// Polygon: its vertices in order, either orientation [m]; side i runs from points[i] to
  /// points[i + 1] (the last back to the first).
  std::vector<Point> points{};
  /// Polygon: the boundary group of each side; sides may share a group.
  std::vector<std::string> side_names{};
};

/// A borehole (a hole in the mesh), named for its boundary group: a circle in a plan section, or
/// in an elevation section a slot, the vertical strip x ± diameter/2 from `bottom` to `top`.
struct Hole {
  std::string name;
  double x = 0.0, y = 0.0;  ///< centre [m] (a slot: its axis, and the middle of its height)
  double diameter = 0.0;    ///< [m] (a slot: its width)
  enum class Shape { circle, slot } shape = Shape::circle;
  double bottom = 0.0, top = 0.0;  ///< a slot's ends [m]
  /// A slot whose top lies on the outer boundary of a rectangle or polygon and cuts through it (an
  /// open collar): the hole is a notch of the outer boundary, its three sides the hole's group.
  bool open = false;
};

/// A hole made with its name, centre and diameter (a circle).
inline Hole circular_hole(std::string name, double x, double y, double diameter) {
  Hole hole;
  hole.name = std::move(name);
  hole.x = x, hole.y = y, hole.diameter = diameter;
  return hole;
}

/// A slot from `bottom` to `top` of `width` about the axis x.
inline Hole slot_hole(std::string name, double x, double width, double bottom, double top, bool open) {
  Hole hole = circular_hole(std::move(name), x, 0.5 * (bottom + top), width);
  hole.shape = Hole::Shape::slot, hole.bottom = bottom, hole.top = top, hole.open = open;
  return hole;
}

/// A slot's outline, counter-clockwise from its lower left corner.
inline std::vector<Point> slot_outline(const Hole& slot) {
  const double left = slot.x - 0.5 * slot.diameter, right = slot.x + 0.5 * slot.diameter;
  return {{left, slot.bottom}, {right, slot.bottom}, {right, slot.top}, {left, slot.top}};
}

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

/// Graded Delaunay mesh by Gmsh. Boundary groups: "left", "right", "bottom", "top" (rectangle),
/// "outer" (disc) or the side names (polygon), and one group per hole named after the hole. The size grows linearly
/// from `size_at_holes` at the hole walls by 15 % of the distance up to `size_max`; without
/// holes the size is `size_max` everywhere. Reproducible: the same request gives the same arrays.
/// Nodes and triangles are numbered along a Morton curve (see renumber_morton). With
/// `radial_radius`, each hole sits in a radial zone whose outer ring Gmsh's mesh meets node for
/// node; the zones must keep size_at_holes to each other and to the outer boundary.
/// Throws InputError for non-positive sizes or dimensions (size_at_holes is only needed with
/// holes, and must not exceed size_max), a polygon that crosses itself or has fewer than three
/// sides or side names other than one per side, unnamed or same-named holes, holes that overlap
/// or leave less than size_at_holes of rock to each other or to the outer boundary, and an open
/// slot whose top is not on a side of a rectangle or polygon (or whose notch meets another side).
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
