// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The geometry of a mesh request, checked before Gmsh sees it: the outer boundary as a polygon
/// with the notches of open slots, and the clearances between holes and boundaries.
#include <string>
#include <vector>

#include "mesh/mesh_generator.hpp"

namespace brisance::mesh {

/// The outer boundary of a rectangle or polygon domain as a closed counter-clockwise polygon, one
/// boundary group per side (side i from points[i] to points[i + 1]).
struct OuterPolygon {
  std::vector<Point> points;
  std::vector<std::string> side_names;
};

/// The domain's outer polygon: a rectangle from its lower left corner (sides "bottom", "right",
/// "top", "left"), a polygon turned counter-clockwise if given clockwise. Not for discs.
OuterPolygon outer_polygon(const DomainShape& domain);

/// Cuts each open slot into the outer polygon as a notch: the side through the slot's top (x, top)
/// is split where the slot's walls meet it, and the walls and bottom (the hole's group) are
/// spliced in. Throws InputError when no side passes through the top, the side does not span the
/// slot with `gap` to spare, or a wall comes closer than `gap` to another side.
void cut_open_slots(OuterPolygon& outer, const std::vector<Hole>& holes, double gap);

/// Distance from a circle (centre, radius) to the domain's outer boundary [m], negative when it
/// is not inside.
double clearance_to_outer(const DomainShape& domain, double x, double y, double radius);

/// Throws InputError unless the domain, sizes and holes make a meshable geometry (the rules of
/// generate_mesh).
void validate_request(const DomainShape& domain, const std::vector<Hole>& holes, const MeshSizing& sizing);

}  // namespace brisance::mesh
