// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Contact forces of a pair list, added into node force arrays once per time step: Munjiza's
/// potential contact (contact/potential_contact.hpp) plus elastic–Coulomb friction
/// (contact/pair_forces.hpp), with the contact energies for the energy balance. The pairs go in
/// chunks of 256, and within a chunk lane_count at a time (contact/lanes.hpp): the
/// separating-axis test, then the kernel and friction for the pairs that touch.
///
/// Assembly is race-free by construction, with two strategies (FDEM-NOTES: measure which):
///  - ordered_scatter: on one thread each pair's forces go straight into fx, fy; on several,
///    each pair writes its six nodal forces into its own slots, and then each thread adds, in
///    pair order, the slots that land on its own range of nodes;
///  - pair_slots: each pair writes its six nodal forces into its own slots, and each node then
///    gathers its slots through a node → slot table rebuilt when the pair list changes.
/// Both give the same forces to round-off (the sums are taken in different orders). Each is
/// bit-identical on any number of threads: ordered_scatter adds every node's forces in pair
/// order, pair_slots in its table's order, and the energies are summed by fixed chunks of pairs
/// in chunk order (core/parallel.hpp). Measured on the fragmented blast disc (12 500 pairs,
/// joints still breaking, so the pair list changes every step), with the earlier scalar narrow
/// phase: per-thread force buffers 4.2 ms a step on one thread and 3.0 ms on two, pair_slots 4.9
/// and 4.6 ms (its serial table rebuilds); ordered_scatter replaced the per-thread buffers, whose
/// sums depended on the thread count.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "contact/contact_search.hpp"

namespace brisance::contact {

/// Contact law parameters, per metre of thickness in 2D.
struct ContactParameters {
  double penalty = 0.0;             ///< p [Pa]: scales the potential, W = p ∫(φ_A + φ_B) dA
  double friction_angle = 0.0;      ///< sliding friction angle φ_r [rad]; μ = tan φ_r
  double tangential_penalty = 0.0;  ///< k_t [Pa] (N/m per m of slip); 0 means equal to p
  /// The tangential spring stiffness k_t actually used [Pa].
  double tangential_stiffness() const { return tangential_penalty > 0.0 ? tangential_penalty : penalty; }
};

/// Contact energies per metre of thickness [J/m].
struct ContactEnergies {
  double normal_elastic = 0.0;          ///< Σ W of the potential contact at the positions of the last call
  double tangential_elastic = 0.0;      ///< Σ F_t²/(2 k_t) stored in the friction springs after the last call
  double frictional_dissipation = 0.0;  ///< Σ μ F_n × plastic slip, cumulative over all calls
  double handed_over = 0.0;             ///< Σ W of the handover pairs first evaluated in the last call
  std::int64_t active_pairs = 0;        ///< pairs that overlapped in the last call
  /// Elastic energy stored in the contacts (normal potential plus tangential springs) [J/m].
  double elastic() const { return normal_elastic + tangential_elastic; }
};

/// How the per-pair forces are summed into the node arrays without races.
enum class AssemblyStrategy {
  ordered_scatter,  ///< serial scatter, or six force slots per pair then a scatter by node range
  pair_slots,       ///< six force slots per pair, then a node-wise gather
};

/// Evaluates the contact forces of a pair list each step. Owns only scratch memory and the
/// cumulative dissipation; the friction history lives in the ContactPairList.
class ContactForces {
public:
  explicit ContactForces(AssemblyStrategy strategy = AssemblyStrategy::ordered_scatter) : strategy_(strategy) {}

  /// Adds the contact forces [N/m] at positions x^n into fx, fy, updating the friction history
  /// of each pair with the slip v^{n−½}·t Δt (velocities vx, vy [m/s], step Δt [s]).
  /// Triangles must be counter-clockwise. Updates energies().
  void accumulate(std::span<const double> x, std::span<const double> y, std::span<const double> vx, std::span<const double> vy,
                  std::span<const std::array<std::int32_t, 3>> triangles, ContactPairList& pairs,
                  const ContactParameters& parameters, double time_step, std::span<double> fx, std::span<double> fy);

  /// accumulate() in parts, for a caller that runs one parallel region for a whole time step
  /// (ordered_scatter only): prepare() on one thread outside the region; in the region every
  /// thread calls evaluate_share() (a worksharing loop without a barrier, so that the chunks even
  /// out what the threads did before), then after a barrier scatter_share() for its own node
  /// range (the ranges of the team partitioning [0, N)); then finish() on one thread, which sets
  /// energies(). With a team of one, evaluate_share adds the forces straight into fx, fy and
  /// scatter_share does nothing. The forces are bit-identical to accumulate()'s on any team.
  void prepare(std::span<const double> x, std::span<const double> y, std::span<const double> vx, std::span<const double> vy,
               std::span<const std::array<std::int32_t, 3>> triangles, ContactPairList& pairs,
               const ContactParameters& parameters, double time_step, std::span<double> fx, std::span<double> fy);
  void evaluate_share();
  void scatter_share(std::int64_t first_node, std::int64_t end_node);
  void finish();

  const ContactEnergies& energies() const { return energies_; }
  /// Sets the cumulative frictional dissipation, e.g. to zero or from a checkpoint [J/m].
  void set_frictional_dissipation(double value) { energies_.frictional_dissipation = value; }
  /// Sets all the energies, e.g. from a checkpoint: the cumulative dissipation and the last call's
  /// values (the rest of the object is scratch, rebuilt by the next accumulate()).
  void set_energies(const ContactEnergies& energies) { energies_ = energies; }
  AssemblyStrategy strategy() const { return strategy_; }
  void set_strategy(AssemblyStrategy strategy) { strategy_ = strategy; }

private:
  void build_slot_table(const ContactPairList& pairs, std::span<const std::array<std::int32_t, 3>> triangles,
                        std::size_t node_count);

  /// The energy terms of one chunk of pairs.
  struct ChunkSums {
    double normal_energy = 0.0, tangential_energy = 0.0, dissipated = 0.0, handed_over = 0.0;
    std::int64_t active = 0;
    /// The terms of a pair that overlaps (handed_over is added for every pair, apart).
    template <typename Forces>
    void add_active(const Forces& forces) {
      normal_energy += forces.normal_energy;
      tangential_energy += forces.tangential_energy;
      dissipated += forces.dissipated;
      active += 1;
    }
    ChunkSums& operator+=(const ChunkSums& other) {
      normal_energy += other.normal_energy;
      tangential_energy += other.tangential_energy;
      dissipated += other.dissipated;
      handed_over += other.handed_over;
      active += other.active;
      return *this;
    }
  };

  /// The arrays of the step in progress, from prepare() to finish().
  struct Pass {
    const double* x = nullptr;
    const double* y = nullptr;
    const double* vx = nullptr;
    const double* vy = nullptr;
    const std::array<std::int32_t, 3>* triangles = nullptr;
    ContactPairList* pairs = nullptr;
    double penalty = 0.0, friction_coefficient = 0.0, tangential_stiffness = 0.0, time_step = 0.0;  // LawConstants
    double* fx = nullptr;
    double* fy = nullptr;
    std::size_t node_count = 0;
  };

  AssemblyStrategy strategy_;
  ContactEnergies energies_;
  Pass pass_;
  std::vector<ChunkSums> chunk_sums_;                     // per chunk of pairs
  std::vector<double> pair_fx_, pair_fy_;                 // ordered_scatter on several threads: six per pair
  std::vector<std::uint8_t> pair_active_;                 // ordered_scatter on several threads: the pair overlaps
  std::vector<std::array<std::int32_t, 2>> chunk_nodes_;  // ordered_scatter on several threads: per chunk,
                                                          // the lowest and highest node its forces land on
  std::vector<double> slot_fx_, slot_fy_;                 // pair_slots: six per pair
  std::vector<std::int32_t> gather_nodes_, gather_offsets_, gather_slots_;  // node → its slots (CSR)
  const ContactPairList* slot_list_ = nullptr;
  std::uint64_t slot_generation_ = 0;
  std::size_t slot_pair_count_ = 0, slot_node_count_ = 0;
};

}  // namespace brisance::contact
