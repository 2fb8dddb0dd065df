// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The flow grid of `[gas] model = "porous_flow"` (seed 000) for a scenario's mesh.
#include "fdem/model_setup.hpp"
#include "gas/porous_flow_gas.hpp"
#include "mesh/triangle_mesh.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {

/// Square cells of gas.cell_size (default 4 mesh.size_at_holes, or a hundredth of the mesh's
/// extent for a mesh without that size) over the mesh's bounding box,
/// plus one ring of vent cells beyond each side whose boundary is free (all around for a free
/// `outer` side): there the products meet the atmosphere. The products' adiabat p = c ρ^γ passes
/// through each charged hole's fill state (p_gm, ρ_fill), c = p_gm/ρ_fill^γ (seed 001 eq. 4); one
/// for all charges, or InputError.
gas::PorousFlowParameters porous_flow_parameters(const Scenario& scenario, const mesh::TriangleMesh& mesh,
                                                 const std::vector<fdem::GasHole>& holes, double gamma);

}  // namespace brisance::scenario
