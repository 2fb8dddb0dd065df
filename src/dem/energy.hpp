// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Energy bookkeeping of the bonded-particle model: kinetic energy at the integer step and the
/// elastic energy stored in the contacts, in the intact bonds and in the smooth joints [J, per the 1 m slice].
#include "dem/bond_set.hpp"
#include "dem/dem_parameters.hpp"
#include "dem/neighbour_search.hpp"
#include "dem/particle_set.hpp"

namespace brisance::dem {

/// Stored elastic energies [J].
struct StrainEnergy {
  double contact = 0.0;  ///< sum k_n delta^2 / 2 + F_s^2 / (2 k_s) over touching pairs
  double bond = 0.0;     ///< sum F_n^2 / (2 kn_bar A) + F_s^2 / (2 ks_bar A) + M^2 / (2 kn_bar I) over intact bonds
  double joint = 0.0;    ///< sum F_n^2 / (2 k_n A) + F_s^2 / (2 k_s A) over closed smooth joints
  double total() const { return contact + bond + joint; }
};

/// The strain energy of the listed pairs at the current positions and histories.
StrainEnergy strain_energy(const ParticleSet& particles, const PairList& pairs, const BondSet& bonds,
                           const DemParameters& parameters);

}  // namespace brisance::dem
