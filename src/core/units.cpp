// SPDX-License-Identifier: GPL-3.0-or-later
/// Unit parsing of scenario values: "18 GPa" -> 1.8e10 Pa. Plain numbers are SI, except angles,
/// which are written in degrees (a friction angle of 40 means 40 deg) and held in radians.
#include "core/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <system_error>

#include <fmt/format.h>

namespace brisance {
namespace {

/// One accepted unit symbol: its dimension, factor to SI, and whether it is listed in messages.
struct UnitSymbol {
  std::string_view symbol;
  Dimension dimension;
  double factor;
  bool listed;
};

constexpr double degree = std::numbers::pi / 180.0;

// "\xC2\xB5" is MICRO SIGN (U+00B5), "\xCE\xBC" GREEK SMALL LETTER MU (U+03BC), "\xC2\xB0" DEGREE SIGN.
constexpr std::array<UnitSymbol, 43> unit_symbols{{
    {"m", Dimension::length, 1.0, true},
    {"mm", Dimension::length, 1e-3, true},
    {"cm", Dimension::length, 1e-2, true},
    {"km", Dimension::length, 1e3, true},
    {"um", Dimension::length, 1e-6, true},
    {"\xC2\xB5m", Dimension::length, 1e-6, true},
    {"\xCE\xBCm", Dimension::length, 1e-6, false},
    {"s", Dimension::time, 1.0, true},
    {"ms", Dimension::time, 1e-3, true},
    {"us", Dimension::time, 1e-6, true},
    {"\xC2\xB5s", Dimension::time, 1e-6, true},
    {"\xCE\xBCs", Dimension::time, 1e-6, false},
    {"ns", Dimension::time, 1e-9, true},
    {"Pa", Dimension::pressure, 1.0, true},
    {"kPa", Dimension::pressure, 1e3, true},
    {"MPa", Dimension::pressure, 1e6, true},
    {"GPa", Dimension::pressure, 1e9, true},
    {"kg/m3", Dimension::density, 1.0, true},
    {"kg/m^3", Dimension::density, 1.0, true},
    {"g/cm3", Dimension::density, 1e3, true},
    {"g/cm^3", Dimension::density, 1e3, true},
    {"t/m3", Dimension::density, 1e3, true},
    {"m/s", Dimension::velocity, 1.0, true},
    {"km/s", Dimension::velocity, 1e3, true},
    {"mm/s", Dimension::velocity, 1e-3, true},
    {"rad", Dimension::angle, 1.0, true},
    {"deg", Dimension::angle, degree, true},
    {"\xC2\xB0", Dimension::angle, degree, true},
    {"J/m2", Dimension::energy_per_area, 1.0, true},
    {"J/m^2", Dimension::energy_per_area, 1.0, true},
    {"N/m", Dimension::energy_per_area, 1.0, true},
    {"Hz", Dimension::frequency, 1.0, true},
    {"kHz", Dimension::frequency, 1e3, true},
    {"1/s", Dimension::frequency, 1.0, true},
    {"t/m^3", Dimension::density, 1e3, false},
    {"Pa/m", Dimension::stress_gradient, 1.0, true},
    {"kPa/m", Dimension::stress_gradient, 1e3, true},
    {"MPa/m", Dimension::stress_gradient, 1e6, true},
    {"GPa/m", Dimension::stress_gradient, 1e9, true},  // joint stiffnesses
    {"Pa s", Dimension::viscosity, 1.0, true},
    {"mPa s", Dimension::viscosity, 1e-3, false},
    {"m/s2", Dimension::acceleration, 1.0, true},
    {"m/s^2", Dimension::acceleration, 1.0, false},
}};

/// Removes leading and trailing blanks.
std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

/// The entry of a unit symbol, or nullptr.
const UnitSymbol* find_symbol(std::string_view symbol) {
  for (const auto& unit : unit_symbols) {
    if (unit.symbol == symbol) {
      return &unit;
    }
  }
  return nullptr;
}

/// The listed symbol that equals `symbol` ignoring ASCII case ("Mpa" -> "MPa"), or nullptr.
const UnitSymbol* find_symbol_ignoring_case(std::string_view symbol, Dimension dimension) {
  const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  for (const auto& unit : unit_symbols) {
    if (unit.dimension != dimension || !unit.listed || unit.symbol.size() != symbol.size()) {
      continue;
    }
    bool same = true;
    for (std::size_t i = 0; i < symbol.size() && same; ++i) {
      same = lower(unit.symbol[i]) == lower(symbol[i]);
    }
    if (same) {
      return &unit;
    }
  }
  return nullptr;
}

/// "a pressure such as \"18 GPa\"", "an angle such as \"40 deg\"", "a plain number such as \"0.25\"".
std::string expectation(Dimension dimension) {
  if (dimension == Dimension::dimensionless) {
    return fmt::format("expected a plain number such as \"{}\"", quantity_example(dimension));
  }
  const std::string_view name = dimension_name(dimension);
  const bool vowel = name.find_first_of("aeiou") == 0;
  return fmt::format("expected {} {} such as \"{}\"", vowel ? "an" : "a", name, quantity_example(dimension));
}

}  // namespace

std::string_view si_unit(Dimension dimension) {
  switch (dimension) {
    case Dimension::dimensionless: return "-";
    case Dimension::length: return "m";
    case Dimension::time: return "s";
    case Dimension::pressure: return "Pa";
    case Dimension::density: return "kg/m^3";
    case Dimension::velocity: return "m/s";
    case Dimension::angle: return "rad";
    case Dimension::energy_per_area: return "J/m^2";
    case Dimension::frequency: return "1/s";
    case Dimension::stress_gradient: return "Pa/m";
    case Dimension::viscosity: return "Pa s";
    case Dimension::acceleration: return "m/s^2";
  }
  return "?";
}

std::string_view dimension_name(Dimension dimension) {
  switch (dimension) {
    case Dimension::dimensionless: return "dimensionless";
    case Dimension::length: return "length";
    case Dimension::time: return "time";
    case Dimension::pressure: return "pressure";
    case Dimension::density: return "density";
    case Dimension::velocity: return "velocity";
    case Dimension::angle: return "angle";
    case Dimension::energy_per_area: return "energy per area";
    case Dimension::frequency: return "frequency";
    case Dimension::stress_gradient: return "stress gradient";
    case Dimension::viscosity: return "viscosity";
    case Dimension::acceleration: return "acceleration";
  }
  return "?";
}

std::string_view quantity_example(Dimension dimension) {
  switch (dimension) {
    case Dimension::dimensionless: return "0.25";
    case Dimension::length: return "100 mm";
    case Dimension::time: return "25 us";
    case Dimension::pressure: return "18 GPa";
    case Dimension::density: return "2650 kg/m3";
    case Dimension::velocity: return "4500 m/s";
    case Dimension::angle: return "40 deg";
    case Dimension::energy_per_area: return "50 J/m2";
    case Dimension::frequency: return "10 kHz";
    case Dimension::stress_gradient: return "27 kPa/m";
    case Dimension::viscosity: return "0.1 Pa s";
    case Dimension::acceleration: return "9.81 m/s2";
  }
  return "?";
}

std::string accepted_units(Dimension dimension) {
  std::string list;
  for (const auto& unit : unit_symbols) {
    if (unit.dimension == dimension && unit.listed) {
      list += list.empty() ? "" : ", ";
      list += unit.symbol;
    }
  }
  return list;
}

double plain_number_to_si(double value, Dimension dimension) { return dimension == Dimension::angle ? value * degree : value; }

std::optional<double> parse_quantity(std::string_view text, Dimension dimension, std::string& why) {
  const std::string_view trimmed = trim(text);
  if (trimmed.empty()) {
    why = expectation(dimension) + "; got an empty string";
    return std::nullopt;
  }
  // std::from_chars takes no leading '+'; it does take "inf" and "nan", rejected below.
  const bool plus = trimmed.front() == '+';
  const char* begin = trimmed.data() + (plus ? 1 : 0);
  const char* end = trimmed.data() + trimmed.size();
  double number = 0.0;
  const auto [stop, error] = std::from_chars(begin, end, number);
  if (error == std::errc::result_out_of_range) {
    why = fmt::format("{}; \"{}\" is out of range", expectation(dimension), trimmed);
    return std::nullopt;
  }
  if (error != std::errc{} || (plus && begin < end && *begin == '-')) {
    why = fmt::format("{}; \"{}\" does not start with a number", expectation(dimension), trimmed);
    return std::nullopt;
  }
  if (!std::isfinite(number)) {
    why = fmt::format("{}; \"{}\" is not a finite number", expectation(dimension), trimmed);
    return std::nullopt;
  }
  const std::string_view symbol = trim(std::string_view(stop, static_cast<std::size_t>(end - stop)));
  if (symbol.empty()) {
    return plain_number_to_si(number, dimension);
  }
  const UnitSymbol* unit = find_symbol(symbol);
  if (unit != nullptr && unit->dimension == dimension) {
    return number * unit->factor;
  }
  if (unit != nullptr) {
    why = fmt::format("{}; \"{}\" is a{} {} unit", expectation(dimension), symbol,
                      dimension_name(unit->dimension).find_first_of("aeiou") == 0 ? "n" : "", dimension_name(unit->dimension));
  } else if (dimension == Dimension::dimensionless) {
    why = fmt::format("{}; \"{}\" has a unit \"{}\" but this value takes none", expectation(dimension), trimmed, symbol);
  } else if (const UnitSymbol* near = find_symbol_ignoring_case(symbol, dimension); near != nullptr) {
    why = fmt::format("{}; unknown unit \"{}\", did you mean \"{}\"?", expectation(dimension), symbol, near->symbol);
  } else {
    why = fmt::format("{}; unknown unit \"{}\" ({} units: {})", expectation(dimension), symbol, dimension_name(dimension),
                      accepted_units(dimension));
  }
  return std::nullopt;
}

}  // namespace brisance
