// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The pair loop of the bonded-particle model: one pass over the pair list that evaluates the
/// linear contact and, where the pair has an intact bond, the parallel bond (both inlined
/// kernels, dem/linear_contact.hpp and dem/parallel_bond.hpp), checks the bond's strength and
/// sums the pair's force and moments into the particles. A smooth-joint pair (PairList::joint)
/// takes the smooth-joint kernel instead (dem/smooth_joint.hpp), chosen by a data test.
///
/// Assembly is race-free by construction (FDEM-NOTES): the loop is split statically over the
/// OpenMP threads; thread 0 adds into the particle arrays, every other thread into its own
/// zeroed copy of fx, fy and M, and the copies are then summed particle by particle. The sum is
/// deterministic for a given thread count. Each bond belongs to one pair, so its history and
/// break record are written by one thread only.
#include <cstdint>
#include <vector>

#include "dem/bond_set.hpp"
#include "dem/dem_parameters.hpp"
#include "dem/neighbour_search.hpp"
#include "dem/particle_set.hpp"

namespace brisance::dem {

/// Evaluates the pair forces each step; owns only scratch memory.
class PairForces {
public:
  /// Sets the particles' force_x, force_y and moment to the sum of the pair forces at the
  /// current positions, first advancing the contact and bond histories by the relative motion
  /// of the half-step velocities over time_step [s] (0: no increment, forces from the
  /// overlaps and the stored history only). Bonds that fail are marked broken with this
  /// `step` and `time` [s] and act no more, from this evaluation on.
  void compute(ParticleSet& particles, PairList& pairs, BondSet& bonds, const DemParameters& parameters,
               double time_step, std::int64_t step, double time);

  /// The bonds that broke in the last compute(), ascending.
  const std::vector<BondIndex>& broken_bonds() const { return broken_; }

private:
  std::vector<double> thread_forces_;  // threads 1..T-1: fx, fy, M of every particle
  std::vector<std::vector<BondIndex>> thread_broken_;
  std::vector<BondIndex> broken_;
};

}  // namespace brisance::dem
