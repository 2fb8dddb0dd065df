// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The rock's voids on the porous-flow grid (seed 000, section 3.4: "processed to give h̄_x, h̄_y and
/// α on the flow mesh"): the void fraction of each cell and its mean crack heights, from the open
/// cracks (segments with an aperture) and the holes (polygons) of the current rock.
///
/// Definitions. A cell's void fraction is α = (Σ crack area + hole area inside it)/A. Its mean
/// crack heights are chosen so that the seed's flux α ρ (h̄²/12μ_t) ∂p matches the cubic law of the
/// cell's cracks: a crack of aperture h along the unit tangent t conducts along itself only, with
/// the permeability tensor (h³/12)(L/A) t⊗t per cell (Witherspoon et al. 1980; Snow 1969 for
/// parallel sets), so α h̄_x² = Σ_j a_j h_j² t_xj² / A with a_j = h_j L_j the crack's area in the
/// cell: h̄_x² = Σ a_j h_j² t_xj² / Σ a_j, h̄_y likewise with t_y ("the apertures projected on the
/// axes"). A hole's void is open space, not a crack: it adds to α with the height of the cell's
/// own size (dx for h̄_x, dy for h̄_y) in the same weighted mean, so gas crosses a hole freely.
#include <array>
#include <vector>

#include "gas/porous_flow.hpp"

namespace brisance::gas {

/// An open crack at one instant: its current mid-line from a to b [m] and the area opened between
/// its faces [m²] (per unit thickness; the aperture is area/length).
struct CrackVoid {
  double ax, ay, bx, by;
  double area;
};

/// The voids of the rock: open cracks and holes (each a simple polygon of its current wall,
/// either orientation) [m].
struct RockVoids {
  std::vector<CrackVoid> cracks;
  std::vector<std::vector<std::array<double, 2>>> holes;
};

/// Area of the part of a simple polygon inside the rectangle [x0, x1] × [y0, y1] [m²]
/// (Sutherland–Hodgman clipping against the rectangle's four sides, exact for any simple polygon).
double clipped_area(const std::vector<std::array<double, 2>>& polygon, double x0, double y0, double x1, double y1);

/// α, h̄_x, h̄_y of every cell of `grid` from `voids` (see the file comment); α is capped at 1.
/// Each crack's area goes to the cells it crosses in proportion to its length in each.
PorousGeometry rasterise_voids(const FlowGrid& grid, const RockVoids& voids);

}  // namespace brisance::gas
