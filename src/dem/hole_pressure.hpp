// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Pressure on the wall of a hole in a packing (a blast hole, seed 004 section 4: the pressure is
/// "applied to the inner walls" of the holes): the disks that lined the hole's vessel wall at the
/// end of genesis (dem/packing.hpp) share its circumference, and each gets the force of the
/// pressure on its share,
///     F_i = p s_i t e_i,   s_i = a (theta_{i+1} - theta_{i-1}) / 2,
/// with theta the disks' angles about the hole centre (sorted, cyclic), a the hole radius and e_i
/// the unit vector from the hole centre to the disk's current centre. The shares sum to 2 pi a, so
/// the radial forces sum to p 2 pi a t; the shares stay those of genesis while the disks move.
#include <vector>

#include "dem/packing.hpp"
#include "dem/particle_set.hpp"

namespace brisance::dem {

/// The disks lining one hole, with their shares of its wall.
struct HoleLining {
  double centre_x = 0.0, centre_y = 0.0;  ///< hole centre [m]
  double radius = 0.0;                    ///< a [m]
  std::vector<ParticleIndex> particles;   ///< by ascending angle about the centre
  std::vector<double> share;              ///< s_i [m], summing to 2 pi a
  std::vector<double> initial_distance;   ///< r_i: each disk's centre distance from the hole centre at genesis [m]
};

/// The hole's current radius from its lining, a' = a + sum_i s_i (r_i' - r_i) / (2 pi a): the
/// share-weighted mean radial displacement of the lining disks added to the nominal radius [m].
double current_hole_radius(const HoleLining& lining, const ParticleSet& particles);

/// The adiabatic factor of the products in a widened hole, min(1, (a / a')^(2 gamma)) = min(1,
/// (V0/V)^gamma) (seed 001 eq. 7): 1 while the hole has not widened (the products only expand).
double adiabatic_factor(const HoleLining& lining, const ParticleSet& particles, double gamma);

/// The lining of hole `hole` (0-based) of a packing. Throws InputError for a hole it does not
/// have or one that no disk lines.
HoleLining hole_lining(const Packing& packing, std::size_t hole);

/// Adds the pressure forces p s_i t e_i [N] of pressure p [Pa] (>= 0 pushes into the rock) to the
/// lining disks' force arrays; call from the model's external-force hook.
void apply_hole_pressure(const HoleLining& lining, ParticleSet& particles, double pressure);

}  // namespace brisance::dem
