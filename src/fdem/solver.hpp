// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Explicit central-difference solver for 2D constant-strain triangles with lumped mass.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contact/contact_search.hpp"
#include "core/checkpoint_archive.hpp"
#include "core/parallel.hpp"
#include "fdem/model_setup.hpp"
#include "fdem/triangle_kernel.hpp"
#include "fracture/joint_set.hpp"
#include "mesh/joint_insertion.hpp"

namespace brisance::fdem {

/// Node arrays (structure of arrays). Positions are current; x0/y0 the reference.
struct NodeArrays {
  std::vector<double> x, y, x0, y0, vx, vy, mass, inverse_mass;
  std::size_t size() const { return x.size(); }
};

/// Energies per metre of thickness [J/m] at the time t^n of the last step that sampled them.
struct Energies {
  double kinetic = 0.0;            ///< ½ v^{n−½}·M v^{n+½}
  double strain = 0.0;             ///< Σ A₀ W(E) at x^n
  double external_work = 0.0;      ///< ∫ f_ext · v dt of the pressure loads and kinematic bodies up to t^n
  double boundary_absorbed = 0.0;  ///< ∫ v · C v dt of the non-reflecting dashpots up to t^n
  double joint_stored = 0.0;       ///< recoverable penalty energy of the joints at t^n
  double fracture = 0.0;           ///< dissipated by the joints (cohesive softening) up to t^n
  double damping = 0.0;            ///< dissipated by element viscous damping up to t^n
  double contact_elastic = 0.0;    ///< stored in the contact penalty and friction springs at t^n
  double friction = 0.0;           ///< dissipated by Coulomb sliding up to t^n
  double initial = 0.0;            ///< kinetic energy before the first step (moving platens, a given start)
  /// Balance error: initial + external work − kinetic − strain − absorbed − … (0 for an exact integrator).
  double balance_error() const {
    return initial + external_work - kinetic - strain - boundary_absorbed - joint_stored - fracture - damping - contact_elastic -
           friction;
  }
};

/// The critical time step and what limits it.
struct StableTimeStep {
  double critical = 0.0;       ///< 2/ω_max over the element eigenvalue bound [s]
  std::int32_t triangle = -1;  ///< the triangle that sets it
  std::string limited_by;      ///< e.g. "continuum P wave in triangle 17"
};

/// A nodal velocity constraint: v·direction = 0, or v = 0 when `fixed`.
struct NodeConstraint {
  std::int32_t node;
  bool fixed;
  double dx, dy;  ///< unit constrained direction when not fixed
};

/// A node on a non-reflecting boundary with its lumped dashpot matrix C (symmetric) [N s/m per m].
struct DashpotNode {
  std::int32_t node;
  double cxx, cxy, cyy;
};

/// A constant force on one node, scaled by the solver's static-force scale [N/m] (in-situ tractions
/// and the body force that balances a stress gradient).
struct StaticNodalForce {
  std::int32_t node;
  double fx, fy;
};

/// Explicit dynamics of a triangle mesh: v^{n+½} = v^{n−½} + Δt M⁻¹ f(x^n, t^n), x^{n+1} = x^n + Δt v^{n+½}
/// (central difference, Belytschko et al. 2014, section 6.2). Dashpots are integrated
/// semi-implicitly (centred in time), which keeps them stable at any Δt.
///
/// Forces are assembled race-free: each triangle writes its three nodal forces to its own slots,
/// and each node then gathers from its slots (FDEM-NOTES: ownership makes assembly race-free).
/// Every sum is taken in an order fixed by the data, never by the threads (core/parallel.hpp), so
/// a run gives bit-identical results on any number of OpenMP threads.
class Solver {
public:
  explicit Solver(ModelSetup setup);

  /// The element-eigenvalue bound of the critical step (Irons' theorem: ω_max ≤ max_e ω_e).
  const StableTimeStep& stable_time_step() const { return stable_; }
  void set_time_step(double time_step) { time_step_ = time_step; }
  double time_step() const { return time_step_; }

  /// Advances one step. Throws NumericalError (step, time, triangle) on non-finite or runaway
  /// velocities, leaving the state as it was computed.
  void step();
  /// Asks the next step() to sample the energies at its start time t^n (otherwise they keep old values).
  void request_energy() { energy_requested_ = true; }

  /// Writes every piece of state that evolves, between steps, as the sections "fdem.solver",
  /// "fdem.joints", "fdem.contact" and "fdem.gas" (those the model has); fdem/solver_checkpoint.cpp.
  void save_state(core::CheckpointWriter& writer) const;
  /// Reads what save_state wrote into a solver built from the same scenario (same ModelSetup;
  /// stepped or not: everything that evolves is overwritten, the time step and static forces
  /// included); stepping on then gives the bits of the run that was saved. Throws InputError when
  /// the checkpoint is not one of this scenario; the solver must then be rebuilt.
  void load_state(core::CheckpointReader& reader);

  double time() const { return time_; }
  std::int64_t step_count() const { return step_count_; }
  /// Wall time spent in each phase of step() so far [s] (omp_get_wtime; for benchmarks and the
  /// run summary): where a step's time goes, and what threads do to each part.
  struct PhaseTimes {
    double gas = 0.0, triangles = 0.0, joints = 0.0, contact_search = 0.0, contact_forces = 0.0, integrate = 0.0, other = 0.0;
    /// The first thread waiting for the others in the step's parallel region (their share took longer).
    double wait = 0.0;
    PhaseTimes& operator+=(const PhaseTimes& more) {
      gas += more.gas, triangles += more.triangles, joints += more.joints, contact_search += more.contact_search;
      contact_forces += more.contact_forces, integrate += more.integrate, other += more.other, wait += more.wait;
      return *this;
    }
  };
  const PhaseTimes& phase_times() const { return phase_times_; }
  const NodeArrays& nodes() const { return nodes_; }
  /// The nodes to change: the next step checks the contact list against every node's motion.
  NodeArrays& nodes() {
    motion_checked_ = false;
    return nodes_;
  }
  const std::vector<std::array<std::int32_t, 3>>& triangles() const { return triangles_; }
  const std::vector<TriangleReference>& references() const { return references_; }
  const material::ElasticMaterial& rock() const { return setup_.rock; }
  const ModelSetup& setup() const { return setup_; }
  /// Mesh vertex of each triangle corner before the FDEM split (cracks meeting at a vertex connect).
  const std::vector<std::array<std::int32_t, 3>>& original_triangles() const { return original_triangles_; }
  const Energies& energies() const { return energies_; }
  /// Force [N/m] the rest of the model exerted on each kinematic body in the last step (its
  /// reaction: Σ m (v_free − v_prescribed)/Δt over its nodes), in set-up order.
  const std::vector<std::array<double, 2>>& body_forces() const { return body_forces_; }
  /// The cohesive joints (empty for a continuum run).
  const fracture::JointSet& joints() const { return joints_; }
  bool has_joints() const { return !joints_.nodes.empty(); }
  /// Breaks the given joints now, before the run (pre-existing cracks, notches) or during it: they
  /// carry no cohesion from then on and their faces interact by contact only; the penalty energy
  /// they stored counts as dissipated, less what their faces' contact takes over.
  void pre_break_joints(const std::vector<std::int32_t>& joints);
  /// The contact search (pair list, number of searches), when contact is on.
  const contact::ContactSearch* contact_search() const { return contact_search_.get(); }
  /// The detonation-gas model, when the setup has gas (pressures at the last step).
  const gas::GasModel* gas() const { return gas_.get(); }
  /// The hole areas and crack openings the gas model saw at its last update [m²] (gas holes, joints).
  std::span<const double> gas_hole_volume() const { return gas_hole_volume_; }
  std::span<const double> gas_joint_volume() const { return joint_volume_; }
  /// Contact energies and the number of overlapping pairs at the last step.
  const contact::ContactEnergies& contact_energies() const { return contact_forces_.energies(); }

  /// Static nodal forces that stay on for the rest of the run (replacing earlier ones), each scaled by
  /// `static_force_scale` (0 to 1 while dynamic relaxation ramps them up). Their work counts as external work.
  void set_static_forces(std::vector<StaticNodalForce> forces);
  void set_static_force_scale(double scale) { static_force_scale_ = scale; }
  const std::vector<StaticNodalForce>& static_forces() const { return static_forces_; }
  /// Starts a dynamic-relaxation phase: pressure loads are off, intact joints stay elastic (no
  /// damage, no breaking), and every node feels the mass-proportional damping force −c m v, integrated
  /// centred in time, v⁺ = ((1 − cΔt/2) v⁻ + Δt f/m)/(1 + cΔt/2) (Underwood 1983, "Dynamic relaxation"), with
  /// `mass_damping_rate` c [1/s]. Its dissipation counts in Energies::damping.
  ///
  /// With `scale_masses`, the static state is reached in fewer steps by element mass scaling, which
  /// leaves it unchanged (K u = f holds whatever the masses; Underwood 1983 chooses DR's fictitious
  /// masses for speed in the same way): every triangle whose critical step is below the area-weighted
  /// median of all triangles' steps gets its nodal masses raised by (Δt_median/Δt_t)², so the fine
  /// elements at holes step as fast as the coarse far field, and the time step is recomputed with
  /// the scaled masses. end_relaxation restores the true masses and time step.
  void begin_relaxation(double mass_damping_rate, bool scale_masses = false);
  /// Ends the relaxation: time and step count restart at 0, pressure loads and joints act normally,
  /// the true masses and their time step are back.
  void end_relaxation();
  /// Puts the nodes at rest at positions a static solve found (insitu/static_equilibrium.hpp), with
  /// the static forces fully on: the forces' work Σ f·Δx counts as external work, and what the new
  /// state does not store (strain and joint penalty energy) as relaxation damping, which is what a
  /// dynamic relaxation that reached the same state would have dissipated; the balance holds.
  void place_at_rest(const std::vector<double>& x, const std::vector<double>& y);
  /// The nodal velocity constraints of the fixed and roller sides.
  const std::vector<NodeConstraint>& constraints() const { return constraints_; }
  /// The nodes of each kinematic body (their velocities are prescribed).
  const std::vector<std::vector<std::int32_t>>& body_nodes() const { return body_nodes_; }
  /// Penalty energy the intact joints store at the current positions [J/m].
  double joint_penalty_energy() const;
  /// Largest relaxation mass scale factor in use (1 when none).
  double largest_mass_scale() const;
  bool relaxing() const { return relaxing_; }
  /// Largest nodal speed |v| at the last step [m/s].
  double max_speed() const;

  /// Cauchy stress of one triangle at the current positions.
  CauchyStress triangle_stress(std::int32_t triangle) const;
  /// The Rankine softening state of the triangles (fracture.model = rankine), else null.
  const fracture::RankineSet* rankine() const { return rankine_on_ ? &rankine_ : nullptr; }
  /// Plastic work of the triangles' Rankine softening so far [J/m] (part of Energies::fracture).
  double rankine_work() const { return rankine_work_; }
  /// Triangles per fixed chunk of the triangle loops (core/parallel.hpp).
  static constexpr std::int64_t triangle_chunk_size = 256;
  /// Cauchy stresses of all triangles (for output), in parallel.
  void stresses(std::vector<double>& xx, std::vector<double>& yy, std::vector<double>& xy) const;
  /// Hoop Cauchy stress σ_θθ of each triangle of an axisymmetric model [Pa] (zeros otherwise).
  std::vector<double> hoop_stresses() const;
  /// True for rock.plane = "axisymmetric": x is the radius, forces, masses and energies per radian.
  bool axisymmetric() const { return !triangle_radius_.empty(); }
  /// Total strain energy at the current positions [J/m].
  double strain_energy() const;

private:
  /// Nodes or triangles per chunk of the energy sums outside the force loops (core/parallel.hpp).
  static constexpr std::int64_t energy_chunk = 1024;
  void build_nodes_and_triangles();
  void build_boundary_conditions();
  void compute_stable_time_step();
  void build_joints();
  // A step's shares of work (solver_loops.cpp), run by every thread of the step's region.
  /// Sizes the per-chunk sums and per-thread lists of the shares below (outside the region).
  void prepare_shares();
  // Rankine softening of the triangles (solver_rankine.cpp).
  /// The elements' softening state and the joint of each triangle edge; the joints made elastic glue.
  void build_rankine();
  /// Like triangle_share, with Rankine plasticity in every triangle; lists the ones that fully
  /// softened this step (rankine_lists_) and their plastic work per chunk (rankine_work_sums_).
  template <bool damped>
  void rankine_share();
  /// After the region: releases the joint along the crack of each triangle that fully softened
  /// (as breaks of mode I); returns the energy dissipated this step (softening and the released
  /// joints' penalty energy) [J/m].
  double release_rankine_cracks(std::int64_t step, double time);
  /// S of the elastic strain E − E_p of a Rankine triangle at F.
  PiolaStress rankine_elastic_stress(std::int32_t triangle, const DeformationGradient& f) const;
  /// Forces of this thread's block of triangle chunks into their slots; energies into triangle_sums_.
  template <bool damped, bool owned>
  void triangle_share();
  /// The axisymmetric triangle pass (solver_axisymmetric.cpp), in triangle_share's slots and sums.
  void axisymmetric_triangle_share();
  /// Per-radian masses and dashpots and the radially held axis of an axisymmetric model; throws
  /// InputError for nodes at negative radius, or fracture, contact or gas (not supported yet).
  void build_axisymmetry();
  /// The weight of every node as static nodal forces, with setup().gravity (solver_relaxation.cpp).
  void build_gravity();
  /// Cohesive forces of this thread's block of joint chunks into their slots; marks the joints
  /// that break (joints_.broken) and lists the flagged ones (joint_slow_lists_).
  void joint_share();
  /// After the region: the joints that broke this step into joints_.breaks (ascending), the
  /// stored energy into joint_stored_energy_; returns the energy the joints dissipated [J/m].
  double record_joint_breaks(std::int64_t step, double time);
  /// Adds the joints of joints_.breaks[first_new_break…] to broken_joint_list_, keeping it ascending.
  void add_to_broken_list(std::size_t first_new_break);
  /// broken_joint_list_ from joints_.broken (after pre-breaking or loading).
  void rebuild_broken_list();
  /// Gathers the forces of nodes [begin, end) and advances their velocities and positions; true
  /// if a speed ran away.
  bool integrate_node_share(std::int64_t begin, std::int64_t end, double dt, bool with_contact);
  static int padded_gather_width(int count);
  void apply_external_loads();
  // The parts of one step, in order (step()).
  /// Power of the boundary loads and dashpots at v^{n−½} (before) and v^{n+½} (after) [W/m].
  struct BoundaryPower {
    double work_before, work_after, absorbed_before, absorbed_after;
  };
  /// Keeps v^{n−½} of the loaded, dashpot and statically loaded nodes (and of all nodes on an energy step).
  void save_velocities(bool energy_step);
  /// The contact list brought up to date (searching when a node moved far enough since the last
  /// search), its forces prepared and the crack-face gas forces added; true if any contact or
  /// gas force acts this step.
  bool prepare_contact();
  /// The step's one parallel region: triangle, joint and contact forces, then (after one barrier)
  /// each thread's range of nodes advanced; true if a speed ran away (solver_step.cpp).
  bool force_region(double dt, bool with_contact);
  /// Adds the wall time since the last lap (or the step's start) to `phase`.
  void lap(double& phase);
  /// Sets a node's velocity and moves its position by Δt times the velocity change.
  void set_velocity(std::int32_t node, double new_vx, double new_vy);
  /// Loads, static forces, relaxation damping, dashpots, constraints and kinematic bodies on the
  /// explicit velocities; returns the kinematic bodies' power [W/m].
  double apply_boundary_velocities(double dt, double& damping_power);
  BoundaryPower boundary_power(double body_power) const;
  /// The energies at t^n (energies()).
  void record_energies(double dt, double strain, double joint_stored, double damping_power, const BoundaryPower& power);
  // Detonation gas (solver_gas.cpp).
  void build_gas();
  /// Current area of gas hole `hole` [m²]: the triangles from its reference centre to its wall edges.
  double hole_area(std::size_t hole) const;
  /// Updates the gas model at x^n and sets the wall pressures and crack-face forces it gives.
  void update_gas();
  /// Adds the crack-face forces to the contact force arrays; true if there were any.
  bool add_gas_forces();
  /// Power of the crack-face forces with v^{n−½} and v^{n+½}, added to `before` and `after` [W/m].
  void gas_power(double& before, double& after) const;
  /// Relaxation damping of every node: from the explicit v (in vx, vy) and v⁻; returns its dissipation [J/m].
  double apply_mass_damping(double dt);
  [[noreturn]] void report_blow_up() const;

  ModelSetup setup_;
  NodeArrays nodes_;
  std::vector<std::array<std::int32_t, 3>> triangles_;
  std::vector<TriangleReference> references_;
  /// The references again, component-major (inverse00 of every triangle, then inverse01, …, area),
  /// so that the triangle loop loads each component contiguously.
  std::vector<double> reference_components_;
  double lambda_ = 0.0, mu_ = 0.0;

  void build_contact();
  void contact_after_breaks(std::size_t first_new_break);
  fracture::JointSet joints_;
  // Contact: search with a buffer, forces into dense node arrays, and which triangles take part.
  std::unique_ptr<contact::ContactSearch> contact_search_;
  // Ordered scatter, not pair slots: the slot table would be rebuilt every step that joints break.
  contact::ContactForces contact_forces_{contact::AssemblyStrategy::ordered_scatter};
  std::vector<double> contact_fx_, contact_fy_;
  std::vector<std::uint8_t> contact_active_;                     ///< per triangle: has a broken joint or a boundary edge
  std::vector<std::array<std::int32_t, 3>> triangle_joints_;     ///< joints on each triangle's edges, −1 none
  std::vector<std::int32_t> triangle_body_;                      ///< kinematic body of each triangle, −1 none
  std::vector<std::array<std::int32_t, 3>> original_triangles_;  ///< shared-node ids before the FDEM split
  /// The triangles around each mesh vertex (its fan): those of vertex v at
  /// fan_triangles_[fan_first_[v]] … [fan_first_[v + 1] − 1].
  std::vector<std::int32_t> fan_first_, fan_triangles_;
  /// Per fan entry: its triangle's component in the fan over intact joints (a function of
  /// joints_.broken; relabelled at each break of a joint on the vertex).
  std::vector<std::int32_t> fan_component_;
  void label_fans();
  void label_fan(std::int32_t vertex);
  /// True if corner neighbours a and b (one shared mesh vertex v) are joined around v: a chain of
  /// intact joints through the triangles of v's fan leads from a to b.
  bool joined_around_vertex(std::int32_t a, std::int32_t b, std::int32_t vertex) const;
  /// The pairs a break of `joint` may let touch: its two faces (into `faces`) and every pair of
  /// triangles around its edge's two vertices (into `corners`, for the exclusion rule to sift).
  /// (relabelling the two fans first).
  void add_freed_pairs(std::int32_t joint, std::vector<contact::TrianglePair>& faces,
                       std::vector<contact::TrianglePair>& corners);
  /// Inserts `faces` as handover pairs and `corners` as fresh ones (the faces win a duplicate).
  void insert_freed_pairs(std::vector<contact::TrianglePair>& faces, const std::vector<contact::TrianglePair>& corners);
  std::vector<double> viscosity_;  ///< η per triangle when damped [Pa s]
  bool rankine_on_ = false;
  fracture::RankineSet rankine_;
  std::vector<std::array<std::int32_t, 3>> edge_joint_;   ///< Rankine: joint on edge k = (corner k, k+1), −1 none
  std::vector<std::vector<std::int32_t>> rankine_lists_;  ///< per thread: triangles fully softened this step (scratch)
  std::vector<double> rankine_work_sums_;                 ///< per fixed chunk: softening work this step (scratch)
  std::vector<std::uint8_t> rankine_slow_;                ///< per triangle: yields this step (scratch)
  double rankine_work_ = 0.0;                             ///< softening work to t^n [J/m]

  // Force slots, 3 per triangle then 4 per joint, both corner-major (corner k of triangle t at
  // kT + t, of joint j at 3T + kJ + j), and the node → slot gather table.
  std::vector<double> slot_fx_, slot_fy_;
  std::vector<double> triangle_radius_;                      ///< axisymmetric: R̄, each triangle's reference centroid radius [m]
  bool uniform_joint_strength_ = false;                      ///< every joint has the same strength (no variation)
  std::vector<std::uint8_t> joint_slow_;                     ///< per joint: needs the full cohesive law this step (scratch)
  std::vector<double> joint_fast_stored_;                    ///< per fixed chunk: the fast pass's stored energy (scratch)
  std::vector<std::vector<std::int32_t>> joint_slow_lists_;  ///< per thread: its flagged joints, ascending (scratch)
  std::vector<core::Sums<2>> joint_slow_sums_;               ///< per fixed chunk: the full law's dissipated, stored (scratch)
  std::vector<core::Sums<2>> triangle_sums_;                 ///< per fixed chunk: strain energy, viscous power (scratch)
  /// What one thread of the step's region found; a cache line each, written once per step.
  struct alignas(64) ThreadFlags {
    bool runaway = false;  ///< a speed in its node range ran away
    bool moved = false;    ///< a node of its range moved far enough to need a new contact search
  };
  std::vector<ThreadFlags> thread_flags_;
  bool contact_moved_ = false;              ///< a node moved far enough for a new search (valid when motion_checked_)
  bool motion_checked_ = false;             ///< contact_moved_ covers every change of position since the last search check
  bool owned_nodes_ = false;                ///< triangle t has nodes 3t, 3t+1, 3t+2 (a jointed mesh)
  int gather_width_ = 3;                    ///< slots per node in the padded gather table
  std::vector<std::int32_t> gather_slots_;  ///< slot s of node i at s·N + i (padding: the last, zero slot)

  // Sparse boundary data.
  std::vector<NodeConstraint> constraints_;
  std::vector<std::vector<std::int32_t>> body_nodes_;  ///< nodes of each kinematic body
  std::vector<std::array<double, 2>> body_forces_;
  std::vector<DashpotNode> dashpots_;
  std::vector<std::int32_t> loaded_nodes_;                            ///< nodes under any pressure load
  std::vector<std::int32_t> node_to_loaded_;                          ///< node → index in loaded_nodes_, or −1
  std::vector<std::vector<std::array<std::int32_t, 2>>> load_edges_;  ///< per load, edges as loaded-node indices
  std::vector<std::vector<double>> load_edge_arrival_;  ///< per load with a column, per edge: the pulse's start [s] (+∞: none)
  std::vector<double> load_fx_, load_fy_;               ///< per loaded node, at the current step
  std::vector<double> saved_vx_, saved_vy_;             ///< v^{n−½} of loaded then dashpot nodes
  std::vector<double> previous_vx_, previous_vy_;       ///< v^{n−½} of all nodes, on energy steps and while relaxing
  std::vector<StaticNodalForce> static_forces_;
  std::unique_ptr<gas::GasModel> gas_;
  std::vector<std::int32_t> gas_hole_load_;                               ///< per gas hole: its load
  std::vector<std::vector<std::array<std::int32_t, 2>>> gas_hole_edges_;  ///< per gas hole: wall edges
  std::vector<std::array<double, 2>> gas_hole_centre_;                    ///< per gas hole: reference wall centre
  std::vector<std::array<std::int32_t, 2>> gas_hole_open_ends_;           ///< per gas hole: an open wall's end nodes, or −1
  std::vector<double> gas_hole_volume_;                                   ///< per gas hole: area at the last update
  std::vector<double> load_gas_pressure_;                                 ///< per load: gas pressure on it [Pa]
  std::vector<double> joint_volume_;                                      ///< opened area of each broken joint [m²]
  std::vector<std::int32_t> broken_joint_list_;  ///< the broken joints, ascending (what the gas visits each step)
  std::vector<std::int32_t> gas_force_node_;     ///< crack-face forces this step
  std::vector<double> gas_force_x_, gas_force_y_, gas_saved_vx_, gas_saved_vy_;
  std::vector<double> static_saved_vx_, static_saved_vy_;  ///< v^{n−½} of the static-force nodes
  double static_force_scale_ = 1.0;
  bool relaxing_ = false;
  double mass_damping_rate_ = 0.0;         ///< c of the relaxation [1/s]
  std::vector<double> mass_scale_;         ///< per triangle while relaxing with scaled masses, else empty
  std::vector<double> unscaled_mass_;      ///< the true nodal masses while they are scaled
  std::vector<double> triangle_critical_;  ///< per-triangle critical step, filled on request

  StableTimeStep stable_;
  double time_step_ = 0.0;
  double time_ = 0.0;
  std::int64_t step_count_ = 0;
  PhaseTimes phase_times_;
  double phase_clock_ = 0.0;  ///< omp_get_wtime() at the end of the last timed phase [s]
  double speed_limit_squared_ = 0.0;
  bool energy_requested_ = false;
  double work_total_ = 0.0, absorbed_total_ = 0.0;  ///< cumulative to the end of the last step
  double joint_dissipated_ = 0.0;                   ///< plastic work of the joints to t^n
  double damping_total_ = 0.0;                      ///< viscous dissipation to the last step
  double initial_kinetic_ = 0.0;                    ///< ½ Σ m v² before the first step [J/m]
  bool started_ = false;                            ///< the first step has been taken
  double joint_stored_energy_ = 0.0;                ///< at the last joint evaluation
  Energies energies_;                               ///< sampled at the start of the last energy step
};

}  // namespace brisance::fdem
