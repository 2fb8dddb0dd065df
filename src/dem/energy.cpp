// SPDX-License-Identifier: GPL-3.0-or-later
#include "dem/energy.hpp"

#include "dem/linear_contact.hpp"
#include "dem/pair_geometry.hpp"
#include "dem/parallel_bond.hpp"
#include "dem/smooth_joint.hpp"

namespace brisance::dem {

StrainEnergy strain_energy(const ParticleSet& particles, const PairList& pairs, const BondSet& bonds,
                           const DemParameters& parameters) {
  double contact = 0.0, bond = 0.0, joint = 0.0;
  const std::size_t count = pairs.size();
#pragma omp parallel for schedule(static) reduction(+ : contact, bond, joint) if (count > 16384)
  for (std::size_t p = 0; p < count; ++p) {
    const ParticleIndex a = pairs.particle_a[p], b = pairs.particle_b[p];
    const DiskMotion disk_a{particles.x[a], particles.y[a], 0.0, 0.0, 0.0, particles.radius[a]};
    const DiskMotion disk_b{particles.x[b], particles.y[b], 0.0, 0.0, 0.0, particles.radius[b]};
    if (pairs.joint[p] != no_joint) {
      const SmoothJointFrame frame =
          smooth_joint_frame(parameters.joint_sets.data(), pairs.joint[p], parameters.bond, disk_a.radius, disk_b.radius);
      joint += smooth_joint_strain_energy(frame, smooth_joint_facing(disk_a, disk_b, frame), pairs.joint_closure[p],
                                          pairs.contact_shear_force[p]);
      continue;
    }
    const PairGeometry geometry = pair_geometry(disk_a, disk_b);
    contact += contact_strain_energy(geometry, contact_stiffness(parameters.contact, disk_a.radius, disk_b.radius),
                                     pairs.contact_shear_force[p]);
    const BondIndex index = pairs.bond[p];
    if (index != no_bond && bonds.intact(index))
      bond += bond_strain_energy(bonds.load(index), bond_section(parameters.bond, disk_a.radius, disk_b.radius));
  }
  return {contact, bond, joint};
}

}  // namespace brisance::dem
