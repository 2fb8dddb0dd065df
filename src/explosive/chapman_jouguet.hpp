// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Chapman–Jouguet charges in a borehole (seed 001 section 2.2, eqs. 3–6), and the wall pulse
/// of the blast-hole pressure either as seed 001 gives it (eqs. 5-6) or as seed 004 does
/// (P_max = 0.125 rho_e D^2, section 4).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "explosive/pressure_history.hpp"

namespace brisance::explosive {

/// Which wall pulse a charge puts on its hole.
///  - seed001: p(t) = 4 p_m (2^(-t/t_r) - 4^(-t/t_r)) with p_m = n p_gm (seed 001 eqs. 5-6):
///    the peak factor n over the quasi-static borehole pressure, peaking at t_r.
///  - seed004: P_max = 0.125 rho_e D^2 (seed 004 eq. 6, Angooran ANFO: 985 MPa, "1 GPa"), times
///    the decoupling (d_e/d_b)^(2 gamma) of eq. 4 when the charge is narrower than the hole (1 when
///    fully coupled, as in seed 004); linear rise from 0 to P_max over t_r, then linear fall to 0
///    over the fall time (seed 004: "increased gradually ... then decreased gradually"). With
///    gamma = 3, 0.125 rho_e D^2 is the detonation pressure p_e of eq. 3: no peak factor.
enum class WallPulse { seed001, seed004 };

/// Scenario names of the wall pulses, indexed by WallPulse.
inline constexpr std::string_view wall_pulse_names[] = {"seed001", "seed004"};

/// A Chapman–Jouguet explosive charge, possibly decoupled, in a borehole.
struct ChapmanJouguetCharge {
  static constexpr std::string_view key = "chapman_jouguet";
  double density = 0.0;                  ///< ρ_e [kg/m^3]
  double detonation_velocity = 0.0;      ///< D [m/s]
  double gamma = 3.0;                    ///< adiabatic exponent of the products γ [-] (≈ 3, seed 001)
  double charge_diameter = 0.0;          ///< d_e [m]
  double borehole_diameter = 0.0;        ///< d_b [m]
  double peak_factor = 11.0;             ///< n in p_m = n p_gm, 8–11 (seed 001 uses 11)
  double rise_time = 25e-6;              ///< t_r [s], 0.02–0.03 ms (seed 001)
  WallPulse pulse = WallPulse::seed001;  ///< the shape and peak of the wall pulse
  double fall_time = 0.0;                ///< seed004: fall from P_max to 0 [s]; 0 = rise_time
  /// The wall pressure falls as the products expand, p = p_pulse(t) min(1, (V0/V)^gamma) with V
  /// the hole's current area (seed 001 eq. 7's adiabat; the products only expand). The seeds'
  /// prescribed pulses leave it out; the bonded-particle engine applies it (dem/hole_pressure.hpp).
  bool adiabatic_expansion = false;

  /// Pressure of the products as they begin to expand, p_e = ρ_e D² / (2 (1 + γ)) [Pa] (eq. 3).
  double detonation_pressure() const { return density * detonation_velocity * detonation_velocity / (2.0 * (1.0 + gamma)); }
  /// Quasi-static borehole pressure once the products fill the hole,
  /// p_gm = p_e (d_e/d_b)^(2γ) [Pa] (eq. 4).
  double borehole_pressure() const;
  /// d_e/d_b [-]: 1 when the charge diameter is not given (0: fully coupled) or fills the hole.
  double coupling_ratio() const { return charge_diameter > 0.0 ? charge_diameter / borehole_diameter : 1.0; }
  /// Decoupling factor (d_e/d_b)^(2 gamma) of eq. 4 [-] (1 when fully coupled).
  double decoupling() const;
  /// Density of the products once they fill the hole, ρ_e (d_e/d_b)² [kg/m³] (the charge's mass
  /// over the hole's area).
  double fill_density() const { return density * coupling_ratio() * coupling_ratio(); }
  /// Peak pressure on the hole wall [Pa]: seed001, p_m = n p_gm (eq. 5); seed004,
  /// P_max = 0.125 rho_e D^2 (d_e/d_b)^(2 gamma).
  double peak_pressure() const;
  /// The wall pulse: seed001, eq. 6 with this charge's p_m and t_r; seed004, the triangle
  /// 0 -> P_max at t_r -> 0 at t_r + fall time (a table, zero after).
  PressureHistory wall_pulse() const;
};

/// An explosive of the built-in library: the parameters given in the seeds.
struct LibraryExplosive {
  std::string_view name;       ///< lower case, as written in scenarios
  double density;              ///< [kg/m^3]
  double detonation_velocity;  ///< [m/s]
  std::string_view source;     ///< where the numbers come from
};

/// The built-in explosives (ANFO, emulsion, TNT, PETN, and seed 001's charge).
const std::vector<LibraryExplosive>& explosive_library();

/// Library entry by name (case-insensitive), or nullopt.
std::optional<LibraryExplosive> find_library_explosive(std::string_view name);

}  // namespace brisance::explosive
