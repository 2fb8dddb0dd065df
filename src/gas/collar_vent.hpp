// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Venting of an unstemmed blasthole through its open collar: the isentropic flow of the products
/// out of the hole's cross-section into the atmosphere (the quasi-steady nozzle, e.g. Anderson,
/// "Modern compressible flow", 3rd ed., section 5.4), for a polytropic gas p = c ρ^γ.
#include <algorithm>
#include <cmath>

namespace brisance::gas {

/// Mass flux [kg/(m² s)] through an opening from a reservoir at pressure p and density ρ into
/// ambient pressure p_a, for the exponent γ, with a = √(γ p/ρ) the reservoir's sound speed:
///  * choked (p_a/p ≤ (2/(γ+1))^(γ/(γ−1))): G = ρ a (2/(γ+1))^((γ+1)/(2(γ−1)));
///  * subsonic: G = ρ a √(2/(γ−1) [r^(2/γ) − r^((γ+1)/γ)]) with r = p_a/p;
///  * 0 when p ≤ p_a (the atmosphere does not flow in: the products fill the hole).
inline double collar_mass_flux(double pressure, double density, double exponent, double ambient) {
  if (!(pressure > ambient) || !(density > 0.0)) return 0.0;
  const double sound = std::sqrt(exponent * pressure / density);
  const double critical = std::pow(2.0 / (exponent + 1.0), exponent / (exponent - 1.0));
  const double ratio = ambient / pressure;
  if (ratio <= critical) return density * sound * std::pow(2.0 / (exponent + 1.0), (exponent + 1.0) / (2.0 * (exponent - 1.0)));
  const double bracket = std::pow(ratio, 2.0 / exponent) - std::pow(ratio, (exponent + 1.0) / exponent);
  return density * sound * std::sqrt(std::max(0.0, 2.0 / (exponent - 1.0) * bracket));
}

}  // namespace brisance::gas
