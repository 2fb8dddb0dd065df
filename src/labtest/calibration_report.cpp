// SPDX-License-Identifier: GPL-3.0-or-later
/// Outputs of the laboratory tests: load curves as CSV and PNG, and the comparison of the measured
/// E, ν, UCS and BTS with their targets as calibration.json and calibration.md.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "labtest/calibration.hpp"

namespace brisance::labtest {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open_for_writing(const std::filesystem::path& file) {
  File out(std::fopen(file.c_str(), "w"), &std::fclose);
  if (!out) throw Error(ExitCode::failure, fmt::format("cannot write {}", file.string()));
  return out;
}

/// The UCS reference line: the target when given, else seed 001's numerical UCS for its rock.
std::optional<std::pair<std::string, double>> reference_ucs(const scenario::Scenario& scenario, const LabTestOptions& options) {
  if (options.target_ucs) return std::pair{fmt::format("target UCS {:.4g} MPa", *options.target_ucs / 1e6), *options.target_ucs};
  if (is_seed_001_rock(scenario)) return std::pair{std::string("UCS 122 MPa (seed 001 Table 2)"), 122e6};
  return std::nullopt;
}

std::optional<std::pair<std::string, double>> reference_bts(const scenario::Scenario& scenario, const LabTestOptions& options) {
  if (options.target_bts) return std::pair{fmt::format("target BTS {:.4g} MPa", *options.target_bts / 1e6), *options.target_bts};
  if (is_seed_001_rock(scenario)) return std::pair{std::string("BTS 8.9 MPa (seed 001 Table 2)"), 8.9e6};
  return std::nullopt;
}

nlohmann::json breaks_json(const BreakCounts& b) {
  return {{"broken_joints", b.total()}, {"mode_I", b.mode_i},       {"mode_II", b.mode_ii},
          {"mixed", b.mixed},           {"crack_length", b.length}, {"work_opening", b.work_opening},
          {"work_slip", b.work_slip}};
}

nlohmann::json cost_json(const RunCost& c) {
  return {{"triangles", c.triangles}, {"steps", c.steps}, {"time_step", c.time_step}, {"wall_seconds", c.wall_seconds}};
}

nlohmann::json result_json(const LabTestResult& result) {
  nlohmann::json j = nlohmann::json::object();
  if (const auto& u = result.uniaxial) {
    j["ucs_test"] = {{"youngs_modulus", u->youngs_modulus},
                     {"poisson_ratio", u->poisson_ratio},
                     {"apparent_modulus", u->apparent_modulus},
                     {"apparent_poisson_ratio", u->apparent_poisson_ratio},
                     {"ucs", u->strength},
                     {"strain_at_peak", u->strain_at_peak},
                     {"fit_rows", u->fit_rows},
                     {"breaks", breaks_json(u->breaks)},
                     {"cost", cost_json(u->cost)}};
  }
  if (const auto& b = result.brazilian) {
    j["brazilian_test"] = {
        {"peak_force", b->peak_force},
        {"bts", b->tensile_strength},
        {"displacement_at_peak", b->displacement_at_peak},
        {"diametral_fraction", b->diametral_fraction},
        {"crack_angle_degrees", b->crack_angle * 180.0 / M_PI},
        {"crack_elongation", std::isfinite(b->crack_elongation) ? nlohmann::json(b->crack_elongation) : nlohmann::json()},
        {"breaks", breaks_json(b->breaks)},
        {"cost", cost_json(b->cost)}};
  }
  return j;
}

}  // namespace

void write_uniaxial_outputs(const UniaxialResult& result, const scenario::Scenario& scenario, const LabTestOptions& options) {
  const LabCurve& c = result.curve;
  {
    File out = open_for_writing(options.output_folder / "ucs_curve.csv");
    fmt::print(out.get(), "time,axial_strain,axial_stress,lateral_strain,platen_strain\n");
    for (std::size_t i = 0; i < c.time.size(); ++i)
      fmt::print(out.get(), "{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", c.time[i], c.axial_strain[i],
                 c.force[i] / options.sample_width, c.lateral_strain[i], c.displacement[i] / options.sample_height);
  }
  std::vector<double> stress(c.force.size());
  for (std::size_t i = 0; i < stress.size(); ++i) stress[i] = c.force[i] / options.sample_width;
  report::write_stress_strain_png(
      options.output_folder / "ucs_curve.png",
      fmt::format("Uniaxial compression, {:g} x {:g} mm, h = {:g} mm, {:g} m/s: E = {:.3g} GPa, nu = {:.3f}, UCS = {:.4g} MPa",
                  1e3 * options.sample_width, 1e3 * options.sample_height, 1e3 * options.element_size, options.loading_speed,
                  result.youngs_modulus / 1e9, result.poisson_ratio, result.strength / 1e6),
      c.axial_strain, c.lateral_strain, stress, "axial strain (end faces)", "lateral strain (mid-height)",
      reference_ucs(scenario, options));
}

void write_brazilian_outputs(const BrazilianResult& result, const scenario::Scenario& scenario, const LabTestOptions& options) {
  const LabCurve& c = result.curve;
  {
    File out = open_for_writing(options.output_folder / "brazilian_curve.csv");
    fmt::print(out.get(), "time,displacement,force,stress\n");
    for (std::size_t i = 0; i < c.time.size(); ++i)
      fmt::print(out.get(), "{:.9e},{:.9e},{:.9e},{:.9e}\n", c.time[i], c.displacement[i], c.force[i],
                 brazilian_tensile_strength(c.force[i], options.disc_diameter));
  }
  report::write_load_displacement_png(
      options.output_folder / "brazilian_curve.png",
      fmt::format("Brazilian test, D = {:g} mm, h = {:g} mm, {:g} m/s: P = {:.4g} kN/m, BTS = {:.3g} MPa",
                  1e3 * options.disc_diameter, 1e3 * options.element_size, options.loading_speed, result.peak_force / 1e3,
                  result.tensile_strength / 1e6),
      c.displacement, c.force, reference_bts(scenario, options), options.disc_diameter);
}

report::MacroProperties measured_properties(const LabTestResult& result) {
  return report::measured_properties(result.uniaxial, result.brazilian);
}

double worst_relative_error(const LabTestResult& result, const CalibrationTargets& targets) {
  return report::worst_relative_error(measured_properties(result), targets);
}

std::string calibration_markdown(const LabTestResult& result, const CalibrationTargets& targets, const LabTestOptions& options,
                                 const std::string& reference_name) {
  std::string text = fmt::format(
      "Numerical laboratory tests, h = {:g} mm, platen speed {:g} m/s, interior nodes shifted by "
      "up to {:g} h (UCS) and {:g} h (disc); E and nu converted from the in-plane (plane-strain) "
      "slopes\n\n",
      1e3 * options.element_size, options.loading_speed, options.ucs_mesh_perturbation, options.brazilian_mesh_perturbation);
  text += report::comparison_table(measured_properties(result), targets, reference_name);
  if (const auto& u = result.uniaxial)
    text += fmt::format(
        "\nUCS test: in-plane slope E' = {:.4g} GPa, nu' = {:.4f} ({} rows between {:.0f} % and {:.0f} % of the "
        "peak); {} broken joints (I {}, II {}, mixed {}); {} triangles, {} steps, {:.1f} s\n",
        u->apparent_modulus / 1e9, u->apparent_poisson_ratio, u->fit_rows, 100.0 * options.fit_from, 100.0 * options.fit_to,
        u->breaks.total(), u->breaks.mode_i, u->breaks.mode_ii, u->breaks.mixed, u->cost.triangles, u->cost.steps,
        u->cost.wall_seconds);
  if (const auto& b = result.brazilian)
    text += fmt::format(
        "\nBrazilian test: P = {:.4g} kN/m at {:.3f} mm; {:.0f} % of the broken length in the central band lies on "
        "the loaded diameter, crack direction {:.0f} deg; {} broken joints (I {}, II {}, mixed {}); {} triangles, "
        "{} steps, {:.1f} s\n",
        b->peak_force / 1e3, 1e3 * b->displacement_at_peak, 100.0 * b->diametral_fraction, b->crack_angle * 180.0 / M_PI,
        b->breaks.total(), b->breaks.mode_i, b->breaks.mode_ii, b->breaks.mixed, b->cost.triangles, b->cost.steps,
        b->cost.wall_seconds);
  return text;
}

void write_calibration_report(const std::filesystem::path& folder, const LabTestResult& result, const CalibrationTargets& targets,
                              const LabTestOptions& options, const std::vector<CalibrationIteration>& iterations,
                              const std::string& reference_name) {
  nlohmann::json j;
  j["element_size"] = options.element_size;
  j["loading_speed"] = options.loading_speed;
  j["mesh_perturbation"] = {
      {"ucs", options.ucs_mesh_perturbation}, {"brazilian", options.brazilian_mesh_perturbation}, {"seed", options.mesh_seed}};
  j["results"] = result_json(result);
  j["targets"] = report::properties_json(targets);
  j["targets_from"] = reference_name;
  if (!targets.empty()) j["worst_relative_error"] = worst_relative_error(result, targets);
  nlohmann::json steps = nlohmann::json::array();
  for (const CalibrationIteration& it : iterations) {
    nlohmann::json parameters = {{"youngs_modulus", it.scenario.rock.youngs_modulus},
                                 {"poisson_ratio", it.scenario.rock.poisson_ratio}};
    if (it.scenario.fracture) {
      parameters["tensile_strength"] = it.scenario.fracture->strength.tensile_strength;
      parameters["cohesion"] = it.scenario.fracture->strength.cohesion;
      parameters["joint_normal_penalty"] = it.scenario.fracture->constants.normal_penalty;
      parameters["joint_shear_penalty"] = it.scenario.fracture->constants.shear_penalty;
    }
    steps.push_back({{"parameters", parameters}, {"results", result_json(it.result)}, {"worst_relative_error", it.worst_error}});
  }
  if (!iterations.empty()) j["iterations"] = steps;
  std::ofstream json_file(folder / "calibration.json");
  json_file << j.dump(2) << "\n";
  std::ofstream markdown(folder / "calibration.md");
  markdown << "# Calibration\n\n" << calibration_markdown(result, targets, options, reference_name);
  if (!json_file || !markdown)
    throw Error(ExitCode::failure, fmt::format("cannot write the calibration report in {}", folder.string()));
}

}  // namespace brisance::labtest
