// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Flow of the detonation products through broken rock on a finite-volume grid (seed 000,
/// Minchinton and Lynch, section 3.3, after Paine and Please 1994), per unit thickness.
///
///  * Mass: ∂(αρ)/∂t + ∂(αρ v_x)/∂x + ∂(αρ v_y)/∂y = 0 (eq. 3.5), α the cell's void fraction (open
///    crack and hole area over the cell's area) and ρ the products' density in the voids.
///  * Momentum, lubrication flow with a turbulent eddy viscosity μ_t (eqs. 3.6–3.7):
///    v_x = −(h̄_x²/12μ_t) ∂p/∂x, v_y = −(h̄_y²/12μ_t) ∂p/∂y, h̄_x, h̄_y the mean crack heights.
///  * Polytropic products p = c ρ^γ (eq. 3.1).
///  * Staggered grid (Fig. 3): ρ and p at cell centres, velocities at face midpoints, differenced
///    across the face (eqs. 3.9–3.10); α, ρ and h̄ on a face take their upstream (higher-pressure)
///    cell's values, for stability (section 3.3). The mass update is conservative (eq. 3.8): the
///    flux leaving one cell enters its neighbour.
///  * Forward Euler in time, as the seed, sub-cycled to the flow's own limit (stable_time_step).
///  * Vent cells (open to the atmosphere) hold atmospheric pressure; what flows into them is counted
///    as vented. Rock cells with α = 0 (no open void) take no part.
#include <cstdint>
#include <vector>

namespace brisance::gas {

/// A uniform grid of nx × ny cells of dx × dy from the corner (x0, y0) [m]; cell (i, j) has index
/// i + nx j and its centre at (x0 + (i + ½) dx, y0 + (j + ½) dy).
struct FlowGrid {
  double x0 = 0.0, y0 = 0.0, dx = 0.0, dy = 0.0;
  std::int32_t nx = 0, ny = 0;
  std::int64_t size() const { return static_cast<std::int64_t>(nx) * ny; }
  std::int64_t index(std::int32_t i, std::int32_t j) const { return i + static_cast<std::int64_t>(nx) * j; }
};

/// Polytropic detonation products p = c ρ^γ (seed 000, eq. 3.1).
struct PolytropicGas {
  double coefficient = 0.0;  ///< c [Pa (m³/kg)^γ]
  double exponent = 0.0;     ///< γ [-] (seed 000's generic explosive: 2.87)
  double pressure(double density) const;
  double density(double pressure) const;
};

/// What a cell is.
enum class CellKind : std::uint8_t {
  rock,  ///< flows, with its void fraction and crack heights
  vent,  ///< open to the atmosphere: holds atmospheric pressure and takes what flows in
};

/// The rock's voids on the grid at one instant (seed 000, section 3.4: from the discrete
/// elements after each step): per cell its void fraction α ∈ [0, 1] and mean crack heights
/// h̄_x, h̄_y [m] (the apertures of the open cracks projected on the axes).
struct PorousGeometry {
  std::vector<double> void_fraction, height_x, height_y;
};

/// The seed 000 gas flow; see the file comment.
class PorousFlow {
public:
  /// Throws std::invalid_argument on a grid without cells, non-positive sizes, c, γ, μ_t or
  /// atmospheric pressure.
  PorousFlow(FlowGrid grid, PolytropicGas gas, double eddy_viscosity, double atmospheric_pressure);

  const FlowGrid& grid() const { return grid_; }
  /// Makes a cell rock or vent; a rock cell that becomes a vent releases its gas as vented.
  void set_kind(std::int64_t cell, CellKind kind);
  /// New void geometry (the rock moved): each rock cell keeps its mass αρA, so its density and
  /// pressure follow its new void volume (seed 000, Fig. 4: "re-evaluate the pressure at t_n due
  /// to the change in geometry"). A cell whose void closes (α = 0) while it holds gas keeps that
  /// gas at the smallest void fraction `closed_void_fraction`, where its pressure drives it out.
  void set_geometry(const PorousGeometry& geometry);
  /// Puts gas of pressure p into a rock cell (e.g. a charged hole at its fill pressure) [Pa].
  void set_pressure(std::int64_t cell, double pressure);
  /// Adds gas mass to a rock cell with a void [kg/m] (a hole releasing its products).
  void add_mass(std::int64_t cell, double mass);
  /// Restores the cells' and chambers' masses, the cells' chambers and the vented mass of a saved
  /// state (checkpoints).
  void restore(std::vector<double> mass, const std::vector<double>& chamber_mass, std::vector<std::int32_t> owner, double vented);
  /// Chamber of each cell, −1 for none.
  const std::vector<std::int32_t>& owner() const { return owner_; }

  /// Chambers: lumped voids with one well-mixed pressure p = c (M/V)^γ, a blasthole whose open
  /// space the lubrication law of thin cracks does not describe. A chamber holds its hole and the
  /// cells its wall crosses: their crack voids share its pressure (so the gas stands at the mouth
  /// of every crack that meets the wall, as in seed 000's grid, where the hole's cells hold the
  /// hole's gas), and it exchanges gas with the other cells across their faces as a cell does,
  /// with its cells' cracks and its own density upstream. Adds a chamber without gas.
  std::size_t add_chamber();
  /// The chamber's hole area [m²] and the cells its wall crosses now (a vent cell, or a cell another
  /// chamber holds, stays out): cells it leaves take their share of its gas, cells it joins bring
  /// theirs. Call after set_geometry; its pressure follows its new volume.
  void set_chamber(std::size_t chamber, double hole_volume, const std::vector<std::int64_t>& cells);
  /// Adds gas mass to a chamber [kg/m] (the charge's products at t_h).
  void add_chamber_mass(std::size_t chamber, double mass);
  /// Opens a chamber to the atmosphere through an unstemmed collar: per unit thickness of the
  /// section it loses `opening` × G(p, ρ) [kg/(m s)], G the collar's mass flux
  /// (gas/collar_vent.hpp) and `opening` = A_hole/L_column [m] (the hole's cross-section over the
  /// length of the column it drains: the well-mixed column's share per unit depth). What leaves
  /// counts as vented. 0 closes it (a stemmed hole).
  void set_collar_opening(std::size_t chamber, double opening);
  double chamber_pressure(std::size_t chamber) const { return chambers_.at(chamber).pressure; }
  double chamber_mass(std::size_t chamber) const { return chambers_.at(chamber).mass; }

  /// The largest stable forward-Euler step [s] for the current state (infinite when nothing
  /// flows). Linearised about the state, the update of a cell's pressure is
  /// dp_i/dt = −(γ p_i/M_i) Σ_f K_f (p_i − p_f) with M_i = α_i ρ_i A its mass per unit thickness
  /// and K_f = α_u ρ_u h̄_u² L_f/(12 μ_t d_f) the face's conductance (u the upstream cell, L_f
  /// the face length, d_f the centre distance). Forward Euler keeps every new pressure a weighted
  /// mean of the old ones (no new extrema: monotone and stable) when Δt (γ p_i/M_i) Σ_f K_f ≤ 1
  /// for every cell; on a uniform grid this is the classical limit Δx²/(2D) of explicit diffusion
  /// in 1D, D = γ p h̄²/(12 μ_t).
  double stable_time_step() const;
  /// Advances the flow by `time_step` [s] in the fewest equal forward-Euler sub-steps that each
  /// respect `safety` × stable_time_step() (re-evaluated at every sub-step); returns their count.
  std::int64_t advance(double time_step, double safety = 0.9);
  /// One forward-Euler step of exactly `time_step` [s], stable or not (for tests of the limit).
  void euler_step(double time_step);
  /// Advances the flow by `time_step` [s] by a linearly implicit (backward-Euler) step, for small
  /// eddy viscosities, where the explicit limit falls to nanoseconds in wide cracks: with the
  /// faces' conductances K at the start (upstream as ever) and each node's pressure linearised in
  /// its mass, p ≈ pⁿ + p'(Mⁿ) ΔM with p' = γ p/M, the masses solve
  ///   (I + Δt L P') ΔM = −Δt L pⁿ  (L the K-weighted graph Laplacian of the nodes, vents held at
  ///   p_a, P' = diag p'),
  /// an M-matrix by columns (iterative solve, BiCGSTAB to 1e-12). The masses are then updated by
  /// the faces' fluxes at the linearised pressures, so the step conserves mass to round-off as
  /// the explicit one does. A node that neighbours higher pressure is linearised by the secant to
  /// that pressure (an empty cell's tangent is 0, which would let it take any mass), so that it
  /// fills without overshoot. A step that would leave a negative mass or a new pressure maximum is
  /// redone as two halves (recursively). Returns the number of implicit steps taken.
  std::int64_t advance_implicit(double time_step);

  /// Pressure of each cell [Pa] (atmospheric in vent cells, its chamber's in a chamber's cells, 0 in
  /// rock cells without gas).
  const std::vector<double>& pressure() const { return pressure_; }
  /// Gas mass per unit thickness in each cell, α ρ A [kg/m] (vent cells and a chamber's cells hold
  /// none: the chamber holds it).
  const std::vector<double>& mass() const { return mass_; }
  /// Σ mass over the rock cells and chambers [kg/m].
  double total_mass() const;
  /// Mass that has flowed into vent cells so far [kg/m].
  double vented_mass() const { return vented_; }

private:
  struct Chamber {
    double hole_volume = 0.0;  ///< the hole's area [m²]
    double volume = 0.0;       ///< the hole and its cells' crack voids [m²]
    double mass = 0.0, pressure = 0.0;
    double collar_opening = 0.0;  ///< A_hole/L_column of an unstemmed hole [m]; 0 stemmed
  };
  /// Mass per unit thickness and time chamber `c` loses through its collar [kg/(m s)].
  double collar_outflow(const Chamber& c) const;
  /// Density of the gas a cell holds, its chamber's if it has one [kg/m³].
  double node_density(std::int64_t cell) const;
  /// K of the face between cell a and its neighbour b (length `length`, centre distance
  /// `distance`, heights `heights` per cell): the mass flux from a to b is K (p_a − p_b) [kg/(m Pa s)].
  double face_conductance(std::int64_t a, std::int64_t b, const std::vector<double>& heights, double length,
                          double distance) const;
  /// K of every face at the current state into conductance_x_ (face of cell c to c + 1) and
  /// conductance_y_ (to c + nx); 0 where closed.
  void compute_conductances() const;
  /// The stable step from the conductances compute_conductances() left (see stable_time_step).
  double limit_from_conductances() const;
  /// One forward-Euler step of the masses with those conductances, then the new pressures.
  void apply_fluxes(double time_step);
  /// One linearly implicit step with the conductances compute_conductances() left; false (state
  /// unchanged) when it would leave a negative mass or a new pressure maximum.
  bool implicit_step(double time_step);
  void update_pressures();

  FlowGrid grid_;
  PolytropicGas gas_;
  double eddy_viscosity_;
  double atmospheric_pressure_;
  double closed_void_fraction_ = 1e-6;
  std::vector<CellKind> kind_;
  std::vector<double> void_fraction_, height_x_, height_y_;
  std::vector<double> mass_, pressure_, change_;
  std::vector<Chamber> chambers_;
  std::vector<std::int32_t> owner_;                            ///< per cell: its chamber, −1 for none
  mutable std::vector<double> scratch_sum_, scratch_high_;     ///< of limit_from_conductances
  mutable std::vector<double> conductance_x_, conductance_y_;  ///< of compute_conductances
  double vented_ = 0.0;
};

}  // namespace brisance::gas
