// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Fracture-reach metrics of a blast (seed 001 sections 4.1.1 and 4.2), measured on the broken
/// joints in the reference configuration (where the cracks lie in the undeformed rock).
///
///  * The main cracks of a hole: the broken joints connected to its wall through broken joints
///    (cracks meeting at a mesh vertex connect). This keeps the crushed zone and the radial cracks
///    that grow out of it, and leaves out isolated cracks (spalling at a free surface, damage
///    near a boundary) that seed 001's reach does not count.
///  * Equivalent fracturing radius: r = √(A/π), A the area of the convex hull of the main
///    cracks' end points and the hole wall (seed 001: "connecting the main crack tips results in
///    a closed convex polygon"); a hole without cracks has its own radius.
///  * Directional reach along ±x, ±y: the largest distance from the hole centre of a main-crack
///    point within ±45° of the direction (at least the hole radius).
///  * Axial reach along ±x, ±y (for rows of holes, whose joined crack networks give each hole its
///    neighbours' cracks): the deepest main-crack point along the direction, |dx| (or |dy|), among
///    the points within d of the hole's axis line in that direction (|dy| ≤ d for ±x, |dx| ≤ d for
///    ±y) that are nearer to this hole's centre than to any other's; d is half the distance to the
///    nearest other hole (unbounded for a single hole). At least the hole radius.
///  * Crushed-zone radius: the outer radius of the rings around the hole, one wall-element size
///    wide each, from the wall outwards, in which at least half of the joint length is broken.
///  * Radius of 90 % of the cracks: the smallest r such that the main cracks whose midpoints lie
///    within r of the centre hold at least 90 % of the main-crack length. Unlike the hull radius,
///    which one long crack can set, it follows the bulk of the crack network (a robust companion
///    for comparing meshes and runs).
///  * Crack rose: the main-crack length beyond the crushed zone in each of 12 sectors of 30°
///    around the hole (by the joint midpoint's polar angle, counter-clockwise from +x), and the
///    angular harmonics H_m = |Σ L_j e^{i m θ_j}| / Σ L_j over the same joints (θ_j each
///    midpoint's own angle, not its sector's): H_2 and its direction ½ arg(Σ L_j e^{2iθ_j}) say
///    whether and where cracks prefer one axis (anisotropic in-situ stress); H_6 is the signature
///    of a mesh whose edges run in three directions (0 for an isotropic crack pattern, whatever its
///    orientation; a few random cracks leave a floor of about 1/√(number of cracks)).
///  * Damage depth from a free surface (seed 001 section 4.2: "the furthest distance of crack
///    propagation in the direction vertical to the free surface"): the largest distance from the
///    surface of a point of a crack connected to a hole or to the surface.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace brisance::analysis {

/// The joints as segments between mesh vertices, in the reference configuration.
struct JointLayout {
  std::int32_t vertex_count = 0;
  std::vector<std::array<std::int32_t, 2>> vertices;  ///< per joint: its two mesh vertices
  std::vector<std::array<double, 4>> segment;         ///< per joint: x₀, y₀, x₁, y₁ [m]
};

/// A circular hole: centre and radius [m], and the mesh vertices of its wall.
struct HoleOutline {
  double centre_x = 0.0, centre_y = 0.0, radius = 0.0;
  std::vector<std::int32_t> wall_vertices;
};

/// A free surface: its boundary edges as segments [m] and its mesh vertices.
struct SurfaceOutline {
  std::vector<std::array<double, 4>> edges;
  std::vector<std::int32_t> vertices;
};

/// Reach metrics of one hole [m].
struct HoleReach {
  double equivalent_radius = 0.0;
  double reach_plus_x = 0.0, reach_minus_x = 0.0, reach_plus_y = 0.0, reach_minus_y = 0.0;
  double axial_plus_x = 0.0, axial_minus_x = 0.0, axial_plus_y = 0.0, axial_minus_y = 0.0;
  double crushed_radius = 0.0;
  std::int64_t main_cracks = 0;    ///< broken joints connected to the wall
  double main_crack_length = 0.0;  ///< their total length [m]
  double radius_90 = 0.0;          ///< radius holding 90 % of the main-crack length (the hole's radius without cracks) [m]
  static constexpr int sectors = 12;
  std::array<double, sectors> sector_length{};  ///< main-crack length beyond the crushed zone per 30° sector [m]
  double harmonic_2 = 0.0;                      ///< H_2 of those cracks [-]
  double harmonic_2_direction = 0.0;            ///< the axis they prefer, in [0, π) from +x [rad]
  double harmonic_6 = 0.0;                      ///< H_6 of those cracks [-]
};

/// Reach of each hole, from the joints' broken flags.
std::vector<HoleReach> hole_reach(const JointLayout& joints, std::span<const std::uint8_t> broken,
                                  std::span<const HoleOutline> holes);

/// Per joint, 1 if its midpoint lies within the crushed radius of its nearest hole (`reach` from
/// hole_reach on the same holes), else 0.
std::vector<std::uint8_t> in_crushed_zone(const JointLayout& joints, std::span<const HoleOutline> holes,
                                          std::span<const HoleReach> reach);

/// Damage depth [m] below each free surface: cracks connected to any hole or to that surface count.
std::vector<double> damage_depth(const JointLayout& joints, std::span<const std::uint8_t> broken,
                                 std::span<const HoleOutline> holes, std::span<const SurfaceOutline> surfaces);

}  // namespace brisance::analysis
