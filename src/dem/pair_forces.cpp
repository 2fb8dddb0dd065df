// SPDX-License-Identifier: GPL-3.0-or-later
#include "dem/pair_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/linear_contact.hpp"
#include "dem/pair_geometry.hpp"
#include "dem/parallel_bond.hpp"
#include "dem/smooth_joint.hpp"

namespace brisance::dem {
namespace {

/// Pair count below which the loop runs on one thread.
constexpr std::size_t minimum_parallel_pairs = 4096;

/// Read-only views of the particle state for the kernel.
struct ParticleView {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict velocity_x;
  const double* __restrict velocity_y;
  const double* __restrict angular_velocity;
  const double* __restrict radius;

  DiskMotion disk(ParticleIndex i) const {
    return {x[i], y[i], velocity_x[i], velocity_y[i], angular_velocity[i], radius[i]};
  }
};

/// Law constants hoisted out of the loop.
struct LawConstants {
  LinearContactParameters contact;
  ParallelBondParameters bond;
  double tan_bond_friction;
  const SmoothJointSet* joint_sets;  ///< DemParameters::joint_sets, indexed by a pair's joint code
  double time_step;
  std::int64_t step;
  double time;
};

/// Where a thread adds its pair forces.
struct ForceTarget {
  double* __restrict force_x;
  double* __restrict force_y;
  double* __restrict moment;
};

/// A smooth-joint pair (it has neither a contact nor a bond); returns the pair resultant.
inline PairForce evaluate_joint_pair(const DiskMotion& a, const DiskMotion& b, const PairGeometry& geometry,
                                     const LawConstants& law, PairJoint joint, double& closure, double& shear_force) {
  const SmoothJointFrame frame = smooth_joint_frame(law.joint_sets, joint, law.bond, a.radius, b.radius);
  double displacement_x, displacement_y;
  contact_point_displacement(a, b, geometry, law.time_step, displacement_x, displacement_y);
  const double normal_force =
      smooth_joint(frame, smooth_joint_facing(a, b, frame), displacement_x, displacement_y, closure, shear_force);
  return smooth_joint_force(geometry, frame, normal_force, shear_force);
}

/// One pair: a smooth joint, or the contact then the bond (with its strength check); returns the
/// pair resultant. The branch on the joint code is a plain data test, not a virtual call.
inline PairForce evaluate_pair(const DiskMotion& a, const DiskMotion& b, const LawConstants& law,
                               double& contact_shear_force, BondIndex bond, BondSet& bonds, bool& broke,
                               PairJoint joint, double& joint_closure) {
  const PairGeometry geometry = pair_geometry(a, b);
  broke = false;
  if (joint != no_joint) return evaluate_joint_pair(a, b, geometry, law, joint, joint_closure, contact_shear_force);
  const RelativeIncrement increment = relative_increment(a, b, geometry, law.time_step);
  const ContactStiffness stiffness = contact_stiffness(law.contact, a.radius, b.radius);
  double normal_force =
      linear_contact(geometry, increment, stiffness, law.contact.friction_coefficient, contact_shear_force);
  double shear_force = contact_shear_force;
  double couple = 0.0;
  if (bond != no_bond && bonds.break_mode[bond] == BreakMode::none) {
    const BondSection section = bond_section(law.bond, a.radius, b.radius);
    BondLoad load = bonds.load(bond);
    update_bond_load(load, increment, section);
    const BreakMode mode = bond_failure(peripheral_stresses(load, section), load, section,
                                        bonds.tensile_strength[bond], bonds.shear_strength[bond],
                                        law.tan_bond_friction);
    bonds.normal_force[bond] = load.normal_force;
    bonds.shear_force[bond] = load.shear_force;
    bonds.moment[bond] = load.moment;
    if (mode == BreakMode::none) {
      normal_force += load.normal_force;
      shear_force += load.shear_force;
      couple = load.moment;
    } else {
      // The load at failure stays recorded; from now on the contact alone acts.
      bonds.break_mode[bond] = mode;
      bonds.break_step[bond] = law.step;
      bonds.break_time[bond] = law.time;
      bonds.break_x[bond] = a.x + geometry.arm_a * geometry.normal_x;
      bonds.break_y[bond] = a.y + geometry.arm_a * geometry.normal_y;
      broke = true;
    }
  }
  return pair_force(geometry, normal_force, shear_force, couple);
}

}  // namespace

void PairForces::compute(ParticleSet& particles, PairList& pairs, BondSet& bonds, const DemParameters& parameters,
                         double time_step, std::int64_t step, double time) {
  const std::size_t particle_count = particles.size();
  const std::size_t pair_count = pairs.size();
  const int threads = pair_count >= minimum_parallel_pairs ? std::max(1, omp_get_max_threads()) : 1;
  thread_forces_.resize(3 * particle_count * static_cast<std::size_t>(threads - 1));
  thread_broken_.resize(static_cast<std::size_t>(threads));
  broken_.clear();

  const ParticleView view{particles.x.data(),          particles.y.data(),
                          particles.velocity_x.data(), particles.velocity_y.data(),
                          particles.angular_velocity.data(), particles.radius.data()};
  const LawConstants law{parameters.contact,
                         parameters.bond,
                         std::tan(parameters.bond.friction_angle),
                         parameters.joint_sets.data(),
                         time_step,
                         step,
                         time};
  const ParticleIndex* pair_a = pairs.particle_a.data();
  const ParticleIndex* pair_b = pairs.particle_b.data();
  double* shear_history = pairs.contact_shear_force.data();
  const BondIndex* pair_bond = pairs.bond.data();
  const PairJoint* pair_joint_code = pairs.joint.data();
  double* joint_closure = pairs.joint_closure.data();

  // The pairs [begin, end) into `target`, bonds broken into `broken`.
  auto accumulate = [&](std::size_t begin, std::size_t end, const ForceTarget& target,
                        std::vector<BondIndex>& broken) {
    for (std::size_t p = begin; p < end; ++p) {
      const ParticleIndex a = pair_a[p], b = pair_b[p];
      bool broke = false;
      const PairForce force =
          evaluate_pair(view.disk(a), view.disk(b), law, shear_history[p], pair_bond[p], bonds, broke,
                        pair_joint_code[p], joint_closure[p]);
      if (broke) broken.push_back(pair_bond[p]);
      target.force_x[b] += force.force_x;
      target.force_y[b] += force.force_y;
      target.moment[b] += force.moment_b;
      target.force_x[a] -= force.force_x;
      target.force_y[a] -= force.force_y;
      target.moment[a] += force.moment_a;
    }
  };
  const ForceTarget own{particles.force_x.data(), particles.force_y.data(), particles.moment.data()};
  auto zero = [particle_count](const ForceTarget& target) {
    std::fill(target.force_x, target.force_x + particle_count, 0.0);
    std::fill(target.force_y, target.force_y + particle_count, 0.0);
    std::fill(target.moment, target.moment + particle_count, 0.0);
  };
  for (std::vector<BondIndex>& list : thread_broken_) list.clear();

  if (threads == 1) {  // small lists stay out of OpenMP: entering a team costs microseconds
    zero(own);
    accumulate(0, pair_count, own, thread_broken_[0]);
  } else {
#pragma omp parallel num_threads(threads)
    {
      // The team may be smaller than asked for; split by its actual size.
      const int team_size = omp_get_num_threads();
      const int thread = omp_get_thread_num();
      ForceTarget target = own;
      if (thread > 0) {
        double* block = thread_forces_.data() + 3 * particle_count * static_cast<std::size_t>(thread - 1);
        target = {block, block + particle_count, block + 2 * particle_count};
      }
      zero(target);
      // Contiguous static blocks of the pair list, one a thread.
      const std::size_t team = static_cast<std::size_t>(team_size), rank = static_cast<std::size_t>(thread);
      accumulate(pair_count * rank / team, pair_count * (rank + 1) / team, target,
                 thread_broken_[rank]);
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < particle_count; ++i) {
        double sum_x = 0.0, sum_y = 0.0, sum_moment = 0.0;
        for (int t = 1; t < team_size; ++t) {
          const double* block = thread_forces_.data() + 3 * particle_count * static_cast<std::size_t>(t - 1);
          sum_x += block[i];
          sum_y += block[particle_count + i];
          sum_moment += block[2 * particle_count + i];
        }
        own.force_x[i] += sum_x;
        own.force_y[i] += sum_y;
        own.moment[i] += sum_moment;
      }
    }
  }
  for (const std::vector<BondIndex>& list : thread_broken_) broken_.insert(broken_.end(), list.begin(), list.end());
  std::sort(broken_.begin(), broken_.end());
}

}  // namespace brisance::dem
