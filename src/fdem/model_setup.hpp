// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// What the explicit solver is built from: mesh, rock, boundary conditions and pressure loads.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "contact/contact_forces.hpp"
#include "core/boundary_kind.hpp"
#include "explosive/pressure_history.hpp"
#include "fracture/joint_set.hpp"
#include "gas/constant_front_gas.hpp"
#include "gas/porous_flow_gas.hpp"
#include "material/elastic.hpp"
#include "mesh/triangle_mesh.hpp"

namespace brisance::fdem {

/// A charge column along which the detonation travels (a slot in an elevation section): the pulse
/// reaches a wall edge at start_time + s/detonation_velocity, s the distance of the edge's
/// midpoint (in the reference configuration) from `origin` along `direction`; an edge beyond the
/// column (s outside [0, length]) carries no pulse, only the gas.
struct ChargeColumn {
  double origin_x = 0.0, origin_y = 0.0;        ///< the initiation point [m]
  double direction_x = 0.0, direction_y = 1.0;  ///< unit vector along the column, away from the initiation
  double length = 0.0;                          ///< [m]
  double detonation_velocity = 0.0;             ///< [m/s]; 0: the whole column at once (infinite VOD)
};

/// A traction p(t − start_time) on a boundary group (a hole wall or a side), following
/// the deformed geometry. Normal: a pressure pushing into the rock. Tangential: a shear traction
/// along the boundary, counter-clockwise around the rock (along each edge a→b).
struct PressureLoad {
  std::string boundary;  ///< boundary group loaded (a hole or a side)
  explosive::PressureHistory history;
  double start_time = 0.0;  ///< delay [s]
  bool tangential = false;  ///< shear instead of normal pressure
  /// A travelling detonation along a charge column; none: every edge from start_time.
  std::optional<ChargeColumn> column{};
};

/// A hole whose detonation gas pressurises it and its cracks (gas/constant_front_gas.hpp).
struct GasHole {
  std::string boundary;       ///< the hole wall's boundary group; must also carry a PressureLoad
  gas::HoleCharge charge;     ///< p_gm, the time the products start to flow, liner
  double fill_density = 0.0;  ///< ρ_fill = ρ_e (d_e/d_b)² of its products in the hole [kg/m³] (porous flow)
};

/// Detonation-gas pressurisation of holes and connected cracks; needs joints and contact.
struct GasSetup {
  std::vector<GasHole> holes;
  gas::ConstantFrontParameters parameters;  ///< the front model (seed 001 eq. 7)
  /// With a value, seed 000's porous flow instead of the front (gas/porous_flow_gas.hpp): its
  /// grid, products and vent cells.
  std::optional<gas::PorousFlowParameters> porous_flow;
};

/// A set of triangles moved rigidly at a prescribed velocity (a loading platen): their nodes are
/// driven, and the solver reports the force the rest of the model exerts on them.
struct KinematicBody {
  std::string name;
  std::vector<std::int32_t> triangles;
  double velocity_x = 0.0, velocity_y = 0.0;  ///< [m/s]
};

/// Everything the solver needs at set-up.
struct ModelSetup {
  mesh::TriangleMesh mesh;
  material::ElasticMaterial rock;
  std::vector<std::pair<std::string, core::BoundaryKind>> boundaries;  ///< per boundary group name
  std::vector<PressureLoad> loads;
  /// Cohesive joints between all triangles (Munjiza's intrinsic FDEM); none = a continuum.
  std::optional<fracture::FractureParameters> fracture;
  /// Element viscous damping ratio k_μ (seed 001 Table 1): viscosity η = k_μ 2 h √(E ρ), which
  /// damps each element's highest mode at k_μ times critical (Munjiza 2004, section 4.8).
  double damping_ratio = 0.0;
  /// The length h of η [m]: 0 takes each element's size √(2 A₀); a positive value is one length
  /// for every element, as Munjiza's Y code reads η (one viscosity per material, documented as
  /// 2 h β √(E ρ) with h the typical element size), so that the damping of a wave no longer
  /// depends on the mesh: ζ(ω) = η ω / (2 (λ + 2μ)) for a P wave of angular frequency ω.
  double damping_length = 0.0;
  std::vector<KinematicBody> kinematic_bodies;
  /// The rock's weight: an acceleration g [m/s²] along −y on every node (a static nodal force m g,
  /// its work −ΔE_pot in the external work); 0: none.
  double gravity = 0.0;
  /// Penalty contact with Coulomb friction between separate bodies and across broken joints.
  std::optional<contact::ContactParameters> contact;
  /// Detonation gas in the holes and their cracks; the wall of a gas hole carries the larger of
  /// its load's pulse and the gas pressure.
  std::optional<GasSetup> gas;
};

}  // namespace brisance::fdem
