// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Physical quantities in scenario files: SI numbers, or strings with a unit ("18 GPa").
#include <optional>
#include <string>
#include <string_view>

namespace brisance {

/// What a scenario value measures; selects which unit symbols are accepted.
enum class Dimension {
  dimensionless,    ///< [-]
  length,           ///< [m]      m, mm, cm, km, um, µm
  time,             ///< [s]      s, ms, us, µs, ns
  pressure,         ///< [Pa]     Pa, kPa, MPa, GPa
  density,          ///< [kg/m^3] kg/m3, kg/m^3, g/cm3, g/cm^3, t/m3
  velocity,         ///< [m/s]    m/s, km/s, mm/s
  angle,            ///< [rad]    rad, deg, °  (a number without a unit is in DEGREES: friction 40)
  energy_per_area,  ///< [J/m^2]  J/m2, J/m^2, N/m
  frequency,        ///< [1/s]    Hz, kHz, 1/s
  stress_gradient,  ///< [Pa/m]   Pa/m, kPa/m, MPa/m, GPa/m (a stress growing with depth; a joint stiffness)
  viscosity,        ///< [Pa s]   Pa s, mPa s
  acceleration,     ///< [m/s^2]  m/s2, m/s^2
};

/// SI unit symbol of a dimension, as printed by `--list-parameters` ("Pa", "m", "rad", "-").
/// Values are held in these units; angles are held in radians although plain numbers are degrees.
std::string_view si_unit(Dimension dimension);

/// Name of a dimension without article, as used in messages ("pressure", "energy per area").
std::string_view dimension_name(Dimension dimension);

/// A typical written value of a dimension, as used in messages ("18 GPa", "40 deg").
std::string_view quantity_example(Dimension dimension);

/// Accepted unit symbols of a dimension, comma separated ("Pa, kPa, MPa, GPa"; "" if dimensionless).
std::string accepted_units(Dimension dimension);

/// A number written without a unit, in SI: unchanged, except angles (degrees to radians).
double plain_number_to_si(double value, Dimension dimension);

/// Parses "18 GPa", "100mm", "25 us", "-3 MPa", "1e-3" into an SI value of the given dimension.
/// A plain number is SI, except for angles, where it is in degrees ("40" = 40 deg).
/// Returns std::nullopt and sets `why` (e.g. "expected a pressure such as \"18 GPa\"; \"mm\" is a
/// length unit") when the text is not a finite number with a unit of that dimension.
std::optional<double> parse_quantity(std::string_view text, Dimension dimension, std::string& why);

}  // namespace brisance
