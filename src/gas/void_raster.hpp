// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The rock's cracks on the porous-flow grid (seed 000, section 3.4: "processed to give h̄_x, h̄_y and
/// α on the flow mesh"): the void fraction of each cell and its mean crack heights, from the open
/// cracks (segments with an aperture) of the current rock. Holes are chambers (PorousFlow), not
/// grid voids: the lubrication law of the cracks does not describe their open space.
///
/// Definitions. A cell's void fraction is α = Σ crack area inside it / A. Its mean crack heights
/// are chosen so that the seed's flux α ρ (h̄²/12μ_t) ∂p matches the cubic law of the cell's
/// cracks: a crack of aperture h along the unit tangent t conducts along itself only, with the
/// permeability tensor (h³/12)(L/A) t⊗t per cell (Witherspoon et al. 1980; Snow 1969 for parallel
/// sets), so α h̄_x² = Σ_j a_j h_j² t_xj² / A with a_j = h_j L_j the crack's area in the cell:
/// h̄_x² = Σ a_j h_j² t_xj² / Σ a_j, h̄_y likewise with t_y ("the apertures projected on the axes").
#include <cstdint>
#include <utility>
#include <vector>

#include "gas/porous_flow.hpp"

namespace brisance::gas {

/// An open crack at one instant: its current mid-line from a to b [m] and the area opened between
/// its faces [m²] (per unit thickness; the aperture is area/length).
struct CrackVoid {
  double ax, ay, bx, by;
  double area;
};

/// The cells a segment a → b crosses, each with the fraction of the segment's length inside it
/// (Liang–Barsky clipping per cell; cells are half-open, so a point on a grid line belongs to one).
/// The part outside the grid is left out.
std::vector<std::pair<std::int64_t, double>> segment_cells(const FlowGrid& grid, double ax, double ay, double bx, double by);

/// α, h̄_x, h̄_y of every cell of `grid` from the open cracks (see the file comment); α is capped
/// at 1. Each crack's area goes to the cells it crosses in proportion to its length in each.
PorousGeometry rasterise_cracks(const FlowGrid& grid, const std::vector<CrackVoid>& cracks);

}  // namespace brisance::gas
