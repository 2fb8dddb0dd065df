// SPDX-License-Identifier: GPL-3.0-or-later
/// The search for micro-parameters that reproduce macroscopic targets, the targets' parsing, and
/// the calibrated [rock] and [fracture] tables as TOML.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "labtest/calibration.hpp"

namespace brisance::labtest {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// A measured value that an update divides by must be a positive number.
double usable(double measured, const char* name) {
  if (!(measured > 0.0) || !std::isfinite(measured))
    throw Error(ExitCode::failure,
                fmt::format("calibrate: the test gave no usable {} ({}); check the run's curves", name, measured));
  return measured;
}

}  // namespace

CalibrationTargets parse_calibration_targets(const std::string& text) {
  CalibrationTargets targets;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string entry = trim(text.substr(start, end - start));
    start = end + 1;
    if (entry.empty()) continue;
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos)
      throw InputError(fmt::format("--target: '{}' is not KEY=VALUE (keys: E, nu, UCS, BTS)", entry));
    const std::string key = lower(trim(entry.substr(0, equals))), value = trim(entry.substr(equals + 1));
    const bool ratio = key == "nu" || key == "poisson_ratio" || key == "v";
    std::optional<double>* slot = key == "e" || key == "youngs_modulus" ? &targets.youngs_modulus
                                  : ratio                               ? &targets.poisson_ratio
                                  : key == "ucs"                        ? &targets.ucs
                                  : key == "bts"                        ? &targets.bts
                                                                        : nullptr;
    if (!slot) throw InputError(fmt::format("--target: unknown property '{}' (use E, nu, UCS, BTS)", entry.substr(0, equals)));
    std::string why;
    const auto parsed = parse_quantity(value, ratio ? Dimension::dimensionless : Dimension::pressure, why);
    if (!parsed || !(*parsed > 0.0) || (ratio && *parsed >= 0.5))
      throw InputError(fmt::format("--target: '{}': {}", entry, why.empty() ? "the value must be positive (nu below 0.5)" : why));
    *slot = *parsed;
  }
  return targets;
}

CalibrationTargets seed_001_results() { return {17.1e9, 0.17, 122e6, 8.9e6}; }

// Why the iteration converges. Each update is a Newton step in logarithms with slopes measured
// once (below) or exact by similarity.
//  * E_measured = E·g(p/E, mesh): the joints add a compliance ∝ h/p in series with the elements'
//    h/E, so with the penalties scaled along with E (p/E fixed) E_measured/E is a constant
//    (0.945 for seed 001's mesh and penalties) and E ← E·E*/E_m is exact in one step; ν barely
//    enters (it shifts E by the (1−ν²) conversion).
//  * ν_measured ≈ ν + offset, the offset (the joints' compliance, −0.007 here) independent of ν
//    to first order, so ν ← ν + (ν* − ν_m) is a Newton step with unit slope.
//  * Strengths: scaling f_t and c by s and both fracture energies by s² (so that every softening
//    length, and the displacement at any stress, scale by s) maps a quasi-static test onto itself
//    with all stresses times s, at fixed E and p, as long as the contact geometry does not change:
//    the UCS is close to proportional to s; the BTS has a log-slope of 1.19 (measured, s = 1.5),
//    the excess from the disc's Hertzian contact width, √(P R/E), which does not scale with the
//    load (tests/verification/brazilian). A unit slope is assumed. The second control is r = c/f_t at fixed f_t and G, with measured
//    slopes d ln UCS/d ln r ≈ 0.8 (the sample fails along shear bands of strength c + σ_n tan φ)
//    and d ln BTS/d ln r ≈ 0.4 (seed 001's rock, 0.5 m/s, h = 1–2.5 mm: the disc's diametral path
//    fails in shear or mixed mode, and d ln BTS/d ln f_t at fixed c is only 0–0.17, so updating
//    f_t alone cannot move the BTS; a secant update of (f_t, c) amplified the few-per-cent mesh
//    noise of the BTS into factor-of-two jumps, because that pair's Jacobian is nearly singular).
//    In (ln s, ln r) the Jacobian [[1, 0.8], [1, 0.4]] is well conditioned. With one strength
//    target only, s alone is updated. Measured: from seed 001's parameters to targets E 15 GPa,
//    ν 0.2, UCS 100 MPa, BTS 7 MPa (h = 2.5 mm, 0.5 m/s), worst deviation 28 %, 6.5 %, 0.9 % in
//    three runs. The iteration stops at the tolerance or after the
//    given number of runs, and the caller keeps the best tested parameters.
namespace {

constexpr double ucs_slope_on_ratio = 0.8;  ///< d ln UCS / d ln (c/f_t), measured
constexpr double bts_slope_on_ratio = 0.4;  ///< d ln BTS / d ln (c/f_t), measured

/// Applies the strength updates: f_t and c times `scale`, G_I and G_II times scale², then c times `ratio`.
void scale_strengths(fracture::FractureParameters& fracture, double scale, double ratio) {
  fracture.strength.tensile_strength *= scale;
  fracture.strength.cohesion *= scale * ratio;
  fracture.constants.fracture_energy_mode_i *= scale * scale;
  fracture.constants.fracture_energy_mode_ii *= scale * scale;
}

}  // namespace

std::vector<CalibrationIteration> calibrate(const scenario::Scenario& scenario, const LabTestOptions& options,
                                            const CalibrationTargets& targets, LabTestSelection tests, int iterations,
                                            double tolerance, const std::function<void(int, const CalibrationIteration&)>& each) {
  if ((targets.youngs_modulus || targets.poisson_ratio || targets.ucs) && !tests.uniaxial)
    throw InputError("calibrate: targets E, nu and UCS need the ucs test (--tests ucs,...)");
  if (targets.bts && !tests.brazilian) throw InputError("calibrate: target BTS needs the brazilian test (--tests ...,brazilian)");
  if ((targets.ucs || targets.bts) && !scenario.fracture)
    throw InputError("calibrate: UCS and BTS targets fit the joint strengths, and the scenario has no [fracture]");
  if (iterations < 1) throw InputError("calibrate: --iterations must be at least 1");
  std::vector<CalibrationIteration> history;
  scenario::Scenario current = scenario;
  for (int iteration = 1; iteration <= iterations; ++iteration) {
    LabTestOptions run_options = options;
    if (!options.output_folder.empty())
      run_options.output_folder = options.output_folder / fmt::format("iteration_{}", iteration);
    CalibrationIteration step{current, run_lab_tests(current, run_options, tests), 0.0};
    step.worst_error = worst_relative_error(step.result, targets);
    history.push_back(step);
    if (each) each(iteration, history.back());
    if (step.worst_error <= tolerance || iteration == iterations) break;

    const LabTestResult& r = step.result;
    if (targets.youngs_modulus) {
      const double factor = *targets.youngs_modulus / usable(r.uniaxial->youngs_modulus, "Young's modulus");
      current.rock.youngs_modulus *= factor;
      if (current.fracture) {
        // p/E fixed: the joints' share of the compliance stays what it was.
        current.fracture->constants.normal_penalty *= factor;
        current.fracture->constants.shear_penalty *= factor;
      }
    }
    if (targets.poisson_ratio) {
      if (!std::isfinite(r.uniaxial->poisson_ratio)) usable(r.uniaxial->poisson_ratio, "Poisson's ratio");
      current.rock.poisson_ratio =
          std::clamp(current.rock.poisson_ratio + (*targets.poisson_ratio - r.uniaxial->poisson_ratio), 0.0, 0.45);
    }
    if (targets.ucs && targets.bts) {
      // Newton step in (ln s, ln r): Δ ln UCS = Δu + a Δw, Δ ln BTS = Δu + b Δw.
      const double ucs_change = std::log(*targets.ucs / usable(r.uniaxial->strength, "UCS"));
      const double bts_change = std::log(*targets.bts / usable(r.brazilian->tensile_strength, "BTS"));
      const double ratio_change = (ucs_change - bts_change) / (ucs_slope_on_ratio - bts_slope_on_ratio);
      scale_strengths(*current.fracture, std::exp(bts_change - bts_slope_on_ratio * ratio_change), std::exp(ratio_change));
    } else if (targets.ucs) {
      scale_strengths(*current.fracture, *targets.ucs / usable(r.uniaxial->strength, "UCS"), 1.0);
    } else if (targets.bts) {
      scale_strengths(*current.fracture, *targets.bts / usable(r.brazilian->tensile_strength, "BTS"), 1.0);
    }
  }
  return history;
}

std::string calibrated_toml(const scenario::Scenario& scenario) {
  const material::ElasticMaterial& rock = scenario.rock;
  std::string text = "[rock]\n";
  text += fmt::format("density = \"{:.6g} kg/m3\"\n", rock.density);
  text += fmt::format("youngs_modulus = \"{:.6g} GPa\"\n", rock.youngs_modulus / 1e9);
  text += fmt::format("poisson_ratio = {:.6g}\n", rock.poisson_ratio);
  text += fmt::format("plane = \"{}\"\n", material::plane_assumption_names[static_cast<int>(rock.plane)]);
  text += fmt::format("damping = {:.6g}\n", scenario.damping_ratio);
  if (!scenario.fracture) return text;
  const fracture::FractureParameters& f = *scenario.fracture;
  const double degrees = 180.0 / M_PI;
  text += "\n[fracture]\n";
  text += fmt::format("tensile_strength = \"{:.6g} MPa\"\n", f.strength.tensile_strength / 1e6);
  text += fmt::format("cohesion = \"{:.6g} MPa\"\n", f.strength.cohesion / 1e6);
  text += fmt::format("friction_angle = {:.6g}\n", std::atan(f.strength.tan_friction) * degrees);
  text += fmt::format("fracture_energy_mode_i = \"{:.6g} J/m2\"\n", f.constants.fracture_energy_mode_i);
  text += fmt::format("fracture_energy_mode_ii = \"{:.6g} J/m2\"\n", f.constants.fracture_energy_mode_ii);
  text += fmt::format("joint_normal_penalty = \"{:.6g} GPa\"\n", f.constants.normal_penalty / 1e9);
  text += fmt::format("joint_shear_penalty = \"{:.6g} GPa\"\n", f.constants.shear_penalty / 1e9);
  text += fmt::format("softening = \"{}\"\n", fracture::softening_curve_names[static_cast<int>(f.constants.curve)]);
  if (f.strength_variation > 0.0) text += fmt::format("strength_variation = {:.6g}\nseed = {}\n", f.strength_variation, f.seed);
  if (scenario.contact) {
    text += fmt::format("contact_penalty = \"{:.6g} GPa\"\n", scenario.contact->penalty / 1e9);
    text += fmt::format("sliding_friction_angle = {:.6g}\n", scenario.contact->friction_angle * degrees);
  }
  return text;
}

}  // namespace brisance::labtest
