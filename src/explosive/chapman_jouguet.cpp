// SPDX-License-Identifier: GPL-3.0-or-later
#include "explosive/chapman_jouguet.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace brisance::explosive {

double ChapmanJouguetCharge::decoupling() const { return std::pow(coupling_ratio(), 2.0 * gamma); }

double ChapmanJouguetCharge::borehole_pressure() const { return detonation_pressure() * decoupling(); }

double ChapmanJouguetCharge::peak_pressure() const {
  if (pulse == WallPulse::seed004) return 0.125 * density * detonation_velocity * detonation_velocity * decoupling();
  return peak_factor * borehole_pressure();
}

PressureHistory ChapmanJouguetCharge::wall_pulse() const {
  if (pulse == WallPulse::seed004) {
    const double fall = fall_time > 0.0 ? fall_time : rise_time;
    return TablePressure{{0.0, rise_time, rise_time + fall}, {0.0, peak_pressure(), 0.0}};
  }
  return ExponentialPulse{peak_pressure(), rise_time};
}

const std::vector<LibraryExplosive>& explosive_library() {
  static const std::vector<LibraryExplosive> library = {
      {"anfo", 931.0, 4160.0, "seed 002, Table 4 (ANFO)"},
      {"emulsion", 1180.0, 5122.0, "seed 002, Table 6 (emulsion)"},
      {"tnt", 1630.0, 6930.0, "seed 002, Table 6 (TNT)"},
      {"petn", 1320.0, 6690.0, "seed 002, Table 2 (PETN)"},
      {"anfo_angooran", 820.0, 3100.0, "seed 004 (ANFO at the Angooran mine)"},
      {"seed001", 1000.0, 3500.0, "seed 001, section 2.2 (decoupled charge of the PIF study)"},
  };
  return library;
}

std::optional<LibraryExplosive> find_library_explosive(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& entry : explosive_library())
    if (entry.name == lower) return entry;
  return std::nullopt;
}

}  // namespace brisance::explosive
