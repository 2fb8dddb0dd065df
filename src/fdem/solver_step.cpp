// SPDX-License-Identifier: GPL-3.0-or-later
/// One time step of the FDEM solver, and how its work is shared among threads.
///
/// The force and node loops of a step run in one OpenMP parallel region with one barrier:
/// each thread computes its block of triangles and of joints, then takes chunks of contact
/// pairs as they come (dynamic, which evens out the joints' uneven cost); after the barrier it
/// adds the contact forces on its own range of nodes and advances those nodes. Every
/// synchronisation point wakes a sleeping thread (OpenMP threads wait passively here, see
/// cli/main.cpp), which costs 15-20 µs on a virtual machine's idle vCPU, so a step has three
/// (fork, barrier, join) instead of one region per loop (about ten). What has to be serial
/// (gas, loads, the contact search, the breaks' bookkeeping, boundary conditions) runs before or
/// after the region. Consequence: a joint that breaks in a step gets its faces' contact pair in
/// the next one (the search runs before the region), as in Munjiza's codes, whose contact
/// detection runs once at the start of a step (Munjiza 2004, ch. 2).
#include <omp.h>

#include "fdem/solver.hpp"

namespace brisance::fdem {

void Solver::lap(double& phase) {
  const double now = omp_get_wtime();
  phase += now - phase_clock_;
  phase_clock_ = now;
}

bool Solver::prepare_contact() {
  if (!contact_search_) return false;
  // The breaks of the last step are in the list already (contact_after_breaks); the motion since
  // the last search was checked in the last step's node loop, unless something else has moved
  // the nodes since (then every node is checked now).
  if (motion_checked_)
    contact_search_->update_after_check(contact_moved_, nodes_.x, nodes_.y, triangles_, contact_active_);
  else
    contact_search_->update(nodes_.x, nodes_.y, triangles_, contact_active_);
  contact_moved_ = false;
  motion_checked_ = false;
  lap(phase_times_.contact_search);
  bool with_contact = !contact_search_->pair_list().pairs.empty();
  if (with_contact)
    contact_forces_.prepare(nodes_.x, nodes_.y, nodes_.vx, nodes_.vy, triangles_, contact_search_->pair_list(), *setup_.contact,
                            time_step_, contact_fx_, contact_fy_);
  // Crack-face gas forces ride on the contact arrays.
  if (gas_ && add_gas_forces()) with_contact = true;
  lap(phase_times_.contact_forces);
  return with_contact;
}

bool Solver::force_region(double dt, bool with_contact) {
  const bool damped = setup_.damping_ratio > 0.0;
  const bool pairs = contact_search_ && !contact_search_->pair_list().pairs.empty();
  const bool jointed = !joints_.nodes.empty();
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  prepare_shares();
#pragma omp parallel
  {
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    const bool first = thread == 0;  // only the first thread keeps the phase times
    if (!triangle_radius_.empty())
      axisymmetric_triangle_share();
    else if (rankine_on_)
      damped ? rankine_share<true>() : rankine_share<false>();
    else if (damped)
      owned_nodes_ ? triangle_share<true, true>() : triangle_share<true, false>();
    else
      owned_nodes_ ? triangle_share<false, true>() : triangle_share<false, false>();
    if (first) lap(phase_times_.triangles);
    if (jointed) joint_share();
    if (first) lap(phase_times_.joints);
    if (pairs) contact_forces_.evaluate_share();
    if (first) lap(phase_times_.contact_forces);
      // Every force slot and contact pair complete before any node gathers them.
#pragma omp barrier
    if (first) lap(phase_times_.wait);
    const std::int64_t begin = node_count * thread / threads, end = node_count * (thread + 1) / threads;
    if (pairs) contact_forces_.scatter_share(begin, end);
    if (first) lap(phase_times_.contact_forces);
    ThreadFlags& flags = thread_flags_[static_cast<std::size_t>(thread)];
    flags.runaway = integrate_node_share(begin, end, dt, with_contact);
    if (contact_search_) flags.moved = contact_search_->moved_in_range(nodes_.x.data(), nodes_.y.data(), begin, end);
    if (first) lap(phase_times_.integrate);
  }
  lap(phase_times_.wait);
  bool runaway = false;
  for (const ThreadFlags& flags : thread_flags_) {
    runaway |= flags.runaway;
    contact_moved_ |= flags.moved;
  }
  motion_checked_ = contact_search_ != nullptr;
  return runaway;
}

void Solver::step() {
  const double dt = time_step_;
  const bool energy_step = energy_requested_;
  energy_requested_ = false;
  if (!started_) {
    // The energy the model starts with: its kinematic bodies' velocity and any velocity field given
    // before the first step (the lab tests start their sample in its compression rate).
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      initial_kinetic_ += 0.5 * nodes_.mass[i] * (nodes_.vx[i] * nodes_.vx[i] + nodes_.vy[i] * nodes_.vy[i]);
    started_ = true;
  }
  phase_clock_ = omp_get_wtime();
  update_gas();
  lap(phase_times_.gas);
  apply_external_loads();
  save_velocities(energy_step);
  lap(phase_times_.other);

  const bool with_contact = prepare_contact();
  const bool runaway = force_region(dt, with_contact);

  const std::size_t breaks_before = joints_.breaks.size();
  if (!joints_.nodes.empty()) joint_dissipated_ += record_joint_breaks(step_count_, time_);
  if (rankine_on_) joint_dissipated_ += release_rankine_cracks(step_count_, time_);
  lap(phase_times_.joints);
  if (contact_search_ && !contact_search_->pair_list().pairs.empty()) {
    contact_forces_.finish();
    // A joint that broke pressed shut booked its penalty energy as dissipated; the part that its
    // faces' contact stores at its first evaluation was handed over, not lost.
    joint_dissipated_ -= contact_forces_.energies().handed_over;
  }
  contact_after_breaks(breaks_before);
  lap(phase_times_.contact_search);
  const core::Sums<2> triangle_total = core::ordered_sum(triangle_sums_);
  double damping_power = triangle_total[1];
  // The strain energy costs nothing extra to sum; it is reported only on energy steps.
  const double strain = energy_step ? triangle_total[0] : 0.0;
  const double joint_stored = energy_step && !joints_.nodes.empty() ? joint_stored_energy_ : 0.0;

  const double body_power = apply_boundary_velocities(dt, damping_power);
  if (relaxing_) motion_checked_ = false;  // relaxation damping moved every node after the check
  const BoundaryPower power = boundary_power(body_power);
  if (energy_step) record_energies(dt, strain, joint_stored, damping_power, power);
  damping_total_ -= dt * damping_power;
  work_total_ += 0.5 * dt * (power.work_before + power.work_after);
  absorbed_total_ += 0.5 * dt * (power.absorbed_before + power.absorbed_after);
  time_ += dt;
  ++step_count_;
  lap(phase_times_.other);
  if (runaway) report_blow_up();
}

}  // namespace brisance::fdem
