// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The flow grid of `[gas] model = "porous_flow"` (seed 000) for a scenario's mesh.
#include "gas/porous_flow_gas.hpp"
#include "mesh/triangle_mesh.hpp"
#include "scenario/scenario.hpp"

namespace brisance::scenario {

/// Square cells of gas.cell_size (default 4 mesh.size_at_holes, or a hundredth of the mesh's
/// extent for a mesh without that size) over the mesh's bounding box,
/// plus one ring of vent cells beyond each side whose boundary is free (all around for a free
/// `outer` side): there the products meet the atmosphere. `products` is the adiabat of the charges.
gas::PorousFlowParameters porous_flow_parameters(const Scenario& scenario, const mesh::TriangleMesh& mesh,
                                                 const gas::PolytropicGas& products);

}  // namespace brisance::scenario
