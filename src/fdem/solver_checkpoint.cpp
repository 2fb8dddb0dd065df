// SPDX-License-Identifier: GPL-3.0-or-later
/// Checkpoints of the solver (core/checkpoint_archive.hpp): the state that evolves, written
/// between steps, and read back into a solver rebuilt from the same scenario, after which the
/// run goes on bit for bit as if it had never stopped.
#include <cstdint>

#include "fdem/solver.hpp"

namespace brisance::fdem {

namespace {

/// Fingerprint of what the rebuilt model must share with the saved one: the reference mesh of
/// the split model and the joints' nodes and strengths (a different mesh or strength variation
/// with the same counts would otherwise load silently).
std::uint64_t model_fingerprint(const NodeArrays& nodes, const std::vector<std::array<std::int32_t, 3>>& triangles,
                                const fracture::JointSet& joints) {
  std::uint64_t hash = core::checkpoint_fingerprint(nodes.x0);
  hash = core::checkpoint_fingerprint(nodes.y0, hash);
  hash = core::checkpoint_fingerprint(triangles, hash);
  hash = core::checkpoint_fingerprint(joints.nodes, hash);
  return core::checkpoint_fingerprint(joints.strength, hash);
}

}  // namespace

// What is saved, member by member (solver.hpp), and why the rest need not be:
//  saved, evolving: nodes_.x, y, vx, vy, and mass, inverse_mass (relaxation scales them);
//    time_step_, time_, step_count_, stable_ (recomputed by begin/end_relaxation, whose safety
//    factor reads it); energy_requested_, started_, work_total_, absorbed_total_,
//    joint_dissipated_, damping_total_, initial_kinetic_, joint_stored_energy_, energies_;
//    body_forces_ (the last step's reactions); static_forces_, static_force_scale_ (set by the
//    in-situ stage, which a resumed run does not repeat); relaxing_, mass_damping_rate_,
//    mass_scale_, unscaled_mass_; load_gas_pressure_, joint_volume_ (rewritten by every step's
//    update_gas, saved anyway: small); joints_.state, damaged, broken, breaks; the Rankine state
//    (rankine_: plastic strains, κ, branches, separation flags; rankine_work_); contact_active_,
//    motion_checked_, contact_moved_; the contact search (pair list, friction and energy-offset history,
//    positions at the last search, search count, validity; contact_search_checkpoint.cpp); the
//    contact energies (cumulative friction and the last call's values); the gas model's state.
//  derived from the set-up, rebuilt identically by the constructor: setup_, nodes_.x0, y0,
//    triangles_, references_, reference_components_, lambda_, mu_, original_triangles_,
//    triangle_joints_, triangle_body_, viscosity_, uniform_joint_strength_, owned_nodes_,
//    gather_width_, gather_slots_, constraints_, body_nodes_, dashpots_, loaded_nodes_,
//    node_to_loaded_, load_edges_, gas_hole_load_, gas_hole_edges_, gas_hole_centre_,
//    speed_limit_squared_, the joints' nodes, triangles, lengths, strengths and constants, the
//    contact search's buffer and exclusion predicate; checked by counts and a fingerprint.
//  scratch, written before being read within every step: slot_fx_, slot_fy_ (all slots but the
//    zero padding slot), joint_slow_, joint_fast_stored_, joint_slow_lists_,
//    joint_slow_sums_, triangle_sums_, thread_flags_, contact_fx_, contact_fy_ (zeroed again by the node update), load_fx_,
//    load_fy_, saved_vx_, saved_vy_, static_saved_vx_, static_saved_vy_ (resized on load),
//    previous_vx_, previous_vy_ (copied from v on energy steps and while relaxing, before use),
//    gas_force_node_, gas_force_x_, gas_force_y_, gas_saved_vx_, gas_saved_vy_,
//    triangle_critical_ (emptied after each use), the contact forces' slot tables.
//  caches: fan_component_ and broken_joint_list_ (functions of joints_.broken, rebuilt on load); the contact forces' slot tables (keyed by the pair list's generation): load_state
//    starts them afresh.
// load_state overwrites all of it, so the solver it loads into may have been stepped already.
void Solver::save_state(core::CheckpointWriter& writer) const {
  writer.begin_section("fdem.solver");
  writer.write(static_cast<std::uint64_t>(nodes_.size()));
  writer.write(static_cast<std::uint64_t>(triangles_.size()));
  writer.write(static_cast<std::uint64_t>(joints_.size()));
  writer.write(static_cast<std::uint64_t>(setup_.loads.size()));
  writer.write(static_cast<std::uint64_t>(body_nodes_.size()));
  writer.write(contact_search_ != nullptr);
  writer.write(gas_ != nullptr);
  writer.write(model_fingerprint(nodes_, triangles_, joints_));

  writer.write(nodes_.x);
  writer.write(nodes_.y);
  writer.write(nodes_.vx);
  writer.write(nodes_.vy);
  writer.write(nodes_.mass);
  writer.write(nodes_.inverse_mass);
  writer.write(time_step_);
  writer.write(time_);
  writer.write(step_count_);
  writer.write(stable_.critical);
  writer.write(stable_.triangle);
  writer.write(std::string_view(stable_.limited_by));
  writer.write(energy_requested_);
  writer.write(started_);
  writer.write(work_total_);
  writer.write(absorbed_total_);
  writer.write(joint_dissipated_);
  writer.write(damping_total_);
  writer.write(initial_kinetic_);
  writer.write(joint_stored_energy_);
  for (const double value :
       {energies_.kinetic, energies_.strain, energies_.external_work, energies_.boundary_absorbed, energies_.joint_stored,
        energies_.fracture, energies_.damping, energies_.contact_elastic, energies_.friction, energies_.initial})
    writer.write(value);
  writer.write(body_forces_);
  std::vector<std::int32_t> static_node;
  std::vector<double> static_fx, static_fy;
  for (const StaticNodalForce& force : static_forces_) {
    static_node.push_back(force.node);
    static_fx.push_back(force.fx);
    static_fy.push_back(force.fy);
  }
  writer.write(static_node);
  writer.write(static_fx);
  writer.write(static_fy);
  writer.write(static_force_scale_);
  writer.write(relaxing_);
  writer.write(mass_damping_rate_);
  writer.write(mass_scale_);
  writer.write(unscaled_mass_);
  writer.write(load_gas_pressure_);
  writer.write(joint_volume_);
  writer.end_section();

  if (!joints_.nodes.empty()) {
    writer.begin_section("fdem.joints");
    writer.write(joints_.state);
    writer.write(joints_.damaged);
    writer.write(joints_.broken);
    // The break records field by field: the struct has padding.
    std::vector<std::int32_t> joint;
    std::vector<std::int64_t> step;
    std::vector<double> time, x, y;
    std::vector<fracture::FractureMode> mode;
    for (const fracture::BreakRecord& record : joints_.breaks) {
      joint.push_back(record.joint);
      step.push_back(record.step);
      time.push_back(record.time);
      x.push_back(record.x);
      y.push_back(record.y);
      mode.push_back(record.mode);
    }
    writer.write(joint);
    writer.write(step);
    writer.write(time);
    writer.write(x);
    writer.write(y);
    writer.write(mode);
    writer.end_section();
  }

  if (contact_search_) {
    writer.begin_section("fdem.contact");
    writer.write(contact_active_);
    // Whether the next step searches: the last step's motion check, saved so that a resumed run
    // searches exactly when the uninterrupted one would.
    writer.write(static_cast<std::uint64_t>(motion_checked_ ? 1 : 0) | static_cast<std::uint64_t>(contact_moved_ ? 2 : 0));
    contact_search_->save_state(writer);
    const contact::ContactEnergies& energies = contact_forces_.energies();
    writer.write(energies.normal_elastic);
    writer.write(energies.tangential_elastic);
    writer.write(energies.frictional_dissipation);
    writer.write(energies.handed_over);
    writer.write(energies.active_pairs);
    writer.end_section();
  }

  if (gas_) {
    writer.begin_section("fdem.gas");
    gas_->save_state(writer);
    writer.end_section();
  }

  if (rankine_on_) {
    writer.begin_section("fdem.rankine");
    writer.write(rankine_.plastic00);
    writer.write(rankine_.plastic01);
    writer.write(rankine_.plastic11);
    writer.write(rankine_.kappa);
    writer.write(rankine_.branch);
    writer.write(rankine_.separated);
    writer.write(rankine_work_);
    writer.end_section();
  }
}

void Solver::load_state(core::CheckpointReader& reader) {
  reader.expect_section("fdem.solver");
  // Everything that tells whether the checkpoint belongs to this model comes first, so that a
  // mismatch is refused before any state is overwritten.
  const std::size_t node_count = nodes_.size(), triangle_count = triangles_.size(), joint_count = joints_.size();
  reader.expect_count(reader.read<std::uint64_t>("node count"), node_count, "nodes");
  reader.expect_count(reader.read<std::uint64_t>("triangle count"), triangle_count, "triangles");
  reader.expect_count(reader.read<std::uint64_t>("joint count"), joint_count, "joints");
  reader.expect_count(reader.read<std::uint64_t>("load count"), setup_.loads.size(), "pressure loads");
  reader.expect_count(reader.read<std::uint64_t>("kinematic body count"), body_nodes_.size(), "kinematic bodies");
  reader.expect_count(reader.read<bool>("contact flag") ? 1 : 0, contact_search_ ? 1 : 0, "contact models");
  reader.expect_count(reader.read<bool>("gas flag") ? 1 : 0, gas_ ? 1 : 0, "gas models");
  if (reader.read<std::uint64_t>("model fingerprint") != model_fingerprint(nodes_, triangles_, joints_))
    reader.fail("does not match this scenario: the mesh or the joints' strengths differ from those it was saved with");

  reader.read(nodes_.x, node_count, "node x");
  reader.read(nodes_.y, node_count, "node y");
  reader.read(nodes_.vx, node_count, "node vx");
  reader.read(nodes_.vy, node_count, "node vy");
  reader.read(nodes_.mass, node_count, "node mass");
  reader.read(nodes_.inverse_mass, node_count, "node inverse mass");
  reader.read(time_step_, "time step");
  reader.read(time_, "time");
  reader.read(step_count_, "step count");
  reader.read(stable_.critical, "critical time step");
  reader.read(stable_.triangle, "critical triangle");
  reader.read(stable_.limited_by, "critical time step limit");
  reader.read(energy_requested_, "energy request");
  reader.read(started_, "started flag");
  reader.read(work_total_, "external work");
  reader.read(absorbed_total_, "absorbed energy");
  reader.read(joint_dissipated_, "joint dissipation");
  reader.read(damping_total_, "damping dissipation");
  reader.read(initial_kinetic_, "initial kinetic energy");
  reader.read(joint_stored_energy_, "joint stored energy");
  for (double* value :
       {&energies_.kinetic, &energies_.strain, &energies_.external_work, &energies_.boundary_absorbed, &energies_.joint_stored,
        &energies_.fracture, &energies_.damping, &energies_.contact_elastic, &energies_.friction, &energies_.initial})
    reader.read(*value, "energies");
  reader.read(body_forces_, body_nodes_.size(), "kinematic body forces");
  std::vector<std::int32_t> static_node;
  std::vector<double> static_fx, static_fy;
  reader.read(static_node, "static force nodes");
  reader.read(static_fx, static_node.size(), "static forces x");
  reader.read(static_fy, static_node.size(), "static forces y");
  static_forces_.clear();
  for (std::size_t k = 0; k < static_node.size(); ++k) {
    if (static_node[k] < 0 || static_cast<std::size_t>(static_node[k]) >= node_count)
      reader.fail("static forces: a node outside the model");
    static_forces_.push_back({static_node[k], static_fx[k], static_fy[k]});
  }
  static_saved_vx_.assign(static_forces_.size(), 0.0);
  static_saved_vy_.assign(static_forces_.size(), 0.0);
  reader.read(static_force_scale_, "static force scale");
  reader.read(relaxing_, "relaxation flag");
  reader.read(mass_damping_rate_, "relaxation damping rate");
  reader.read(mass_scale_, "relaxation mass scales");
  if (!mass_scale_.empty()) reader.expect_count(mass_scale_.size(), triangle_count, "relaxation mass scales");
  reader.read(unscaled_mass_, "unscaled masses");
  if (!unscaled_mass_.empty()) reader.expect_count(unscaled_mass_.size(), node_count, "unscaled masses");
  reader.read(load_gas_pressure_, gas_ ? setup_.loads.size() : 0, "gas pressures of the loads");
  reader.read(joint_volume_, gas_ ? joint_count : 0, "gas volumes of the joints");
  triangle_critical_.clear();
  reader.end_section();

  if (!joints_.nodes.empty()) {
    reader.expect_section("fdem.joints");
    reader.read(joints_.state, 2 * joint_count, "joint states");
    reader.read(joints_.damaged, joint_count, "joint damage flags");
    reader.read(joints_.broken, joint_count, "joint broken flags");
    std::vector<std::int32_t> joint;
    std::vector<std::int64_t> step;
    std::vector<double> time, x, y;
    std::vector<fracture::FractureMode> mode;
    reader.read(joint, "break joints");
    reader.read(step, joint.size(), "break steps");
    reader.read(time, joint.size(), "break times");
    reader.read(x, joint.size(), "break x");
    reader.read(y, joint.size(), "break y");
    reader.read(mode, joint.size(), "break modes");
    joints_.breaks.clear();
    for (std::size_t b = 0; b < joint.size(); ++b) {
      if (joint[b] < 0 || static_cast<std::size_t>(joint[b]) >= joint_count || !joints_.broken[joint[b]])
        reader.fail("break records: a joint outside the model or not broken");
      joints_.breaks.push_back({joint[b], step[b], time[b], x[b], y[b], mode[b]});
    }
    reader.end_section();
  }
  rebuild_broken_list();  // a function of joints_.broken
  if (contact_search_) {
    label_fans();  // a function of joints_.broken
    reader.expect_section("fdem.contact");
    reader.read(contact_active_, triangle_count, "contact activity flags");
    std::uint64_t motion = 0;
    reader.read(motion, "contact motion flags");
    contact_search_->load_state(reader, triangle_count, node_count);
    motion_checked_ = (motion & 1) != 0;
    contact_moved_ = (motion & 2) != 0;
    contact::ContactEnergies energies;
    // A fresh object: its slot tables are keyed by the pair list's generation, which the loaded
    // list may share with the one a stepped solver had.
    contact_forces_ = contact::ContactForces(contact_forces_.strategy());
    reader.read(energies.normal_elastic, "contact normal energy");
    reader.read(energies.tangential_elastic, "contact tangential energy");
    reader.read(energies.frictional_dissipation, "contact friction dissipation");
    reader.read(energies.handed_over, "contact handed-over energy");
    reader.read(energies.active_pairs, "contact active pairs");
    contact_forces_.set_energies(energies);
    reader.end_section();
  }

  if (gas_) {
    reader.expect_section("fdem.gas");
    gas_->load_state(reader);
    reader.end_section();
  }

  if (rankine_on_) {
    const std::size_t count = triangles_.size();
    reader.expect_section("fdem.rankine");
    reader.read(rankine_.plastic00, count, "Rankine plastic strain xx");
    reader.read(rankine_.plastic01, count, "Rankine plastic strain xy");
    reader.read(rankine_.plastic11, count, "Rankine plastic strain yy");
    reader.read(rankine_.kappa, count, "Rankine kappa");
    reader.read(rankine_.branch, count, "Rankine softening branches");
    reader.read(rankine_.separated, count, "Rankine separation flags");
    reader.read(rankine_work_, "Rankine softening work");
    reader.end_section();
    // Each triangle's yield threshold follows from its branch and κ (or its strength before onset).
    for (std::size_t t = 0; t < count; ++t)
      rankine_.threshold[t] =
          rankine_.branch[t].ultimate > 0.0 ? rankine_.branch[t].yield(rankine_.kappa[t]) : rankine_.strength[t];
  }
}

}  // namespace brisance::fdem
