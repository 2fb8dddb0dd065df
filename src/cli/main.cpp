// SPDX-License-Identifier: GPL-3.0-or-later
/// The `brisance` command: run, check and mesh scenarios; calibrate their rock on numerical
/// laboratory tests; run parameter studies; list the scenario parameters.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/bonded_calibration.hpp"
#include "io/calibration.hpp"
#include "io/scenario.hpp"
#include "io/simulation.hpp"
#include "io/study.hpp"

namespace {

using brisance::ExitCode;

int code(ExitCode exit_code) { return static_cast<int>(exit_code); }

/// What `brisance calibrate` was asked for, as written on the command line.
struct CalibrateArguments {
  std::string output, tests = "ucs,brazilian", element_size = "1 mm", speed, target, sample_width;
  int iterations = 0;  ///< 0: the engine's default (FDEM 4, bonded particles 6)
  bool fdem_only_options = false;  ///< --element-size or a perturbation given
  double perturbation = brisance::io::LabTestOptions{}.ucs_mesh_perturbation;
  double disc_perturbation = brisance::io::LabTestOptions{}.brazilian_mesh_perturbation;
};

/// A command-line quantity such as "1mm" or "0.1" (SI when plain), or InputError naming the option.
double option_quantity(const std::string& option, const std::string& text, brisance::Dimension dimension) {
  std::string why;
  const auto value = brisance::parse_quantity(text, dimension, why);
  if (!value || !(*value > 0.0)) throw brisance::InputError(fmt::format("{}: '{}': {}", option, text, why.empty() ? "must be positive" : why));
  return *value;
}

/// The tests named by --tests ("ucs,brazilian").
brisance::io::LabTestSelection test_selection(const std::string& text) {
  brisance::io::LabTestSelection tests{false, false};
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, end - start);
    start = end + 1;
    if (name == "ucs") tests.uniaxial = true;
    else if (name == "brazilian") tests.brazilian = true;
    else if (!name.empty()) throw brisance::InputError(fmt::format("--tests: unknown test '{}' (ucs, brazilian)", name));
  }
  if (!tests.uniaxial && !tests.brazilian) throw brisance::InputError("--tests: name at least one of ucs, brazilian");
  return tests;
}

/// `brisance calibrate` of a bonded-particle scenario: the tests of src/dem/lab_tests.hpp once
/// with its micro-parameters, or the search for --target (io/bonded_calibration.hpp).
int calibrate_particles(const brisance::io::Scenario& scenario, const CalibrateArguments& arguments, int threads);

/// `brisance calibrate`: run the laboratory tests once, or search the micro-parameters for --target.
int calibrate(const brisance::io::Scenario& scenario, const CalibrateArguments& arguments, int threads) {
  namespace io = brisance::io;
  io::LabTestOptions options;
  options.element_size = option_quantity("--element-size", arguments.element_size, brisance::Dimension::length);
  options.loading_speed = option_quantity("--speed", arguments.speed.empty() ? "0.1" : arguments.speed, brisance::Dimension::velocity);
  if (!arguments.sample_width.empty()) {
    options.sample_width = options.disc_diameter = option_quantity("--sample-width", arguments.sample_width, brisance::Dimension::length);
    options.sample_height = 2.0 * options.sample_width;
  }
  options.ucs_mesh_perturbation = arguments.perturbation;
  options.brazilian_mesh_perturbation = arguments.disc_perturbation;
  options.threads = threads;
  options.progress = true;
  options.output_folder = arguments.output.empty() ? std::filesystem::path("results") / (scenario.name + "_calibration")
                                                   : std::filesystem::path(arguments.output);
  const io::LabTestSelection tests = test_selection(arguments.tests);
  const io::CalibrationTargets targets = io::parse_calibration_targets(arguments.target);
  options.target_ucs = targets.ucs;
  options.target_bts = targets.bts;
  if (targets.empty()) {
    const io::LabTestResult result = io::run_lab_tests(scenario, options, tests);
    const io::CalibrationTargets reference = io::is_seed_001_rock(scenario) ? io::seed_001_results() : io::CalibrationTargets{};
    const std::string reference_name = reference.empty() ? "target" : "seed 001 Table 2";
    io::write_calibration_report(options.output_folder, result, reference, options, {}, reference_name);
    fmt::print("{}", io::calibration_markdown(result, reference, options, reference_name));
    fmt::print("results written to {}\n", options.output_folder.string());
    return 0;
  }
  const auto history = io::calibrate(scenario, options, targets, tests, arguments.iterations > 0 ? arguments.iterations : 4, 0.02,
                                     [&](int iteration, const io::CalibrationIteration& step) {
                                       fmt::print("\n## iteration {}: E = {:.4g} GPa, nu = {:.4g}", iteration,
                                                  step.scenario.rock.youngs_modulus / 1e9, step.scenario.rock.poisson_ratio);
                                       if (step.scenario.fracture)
                                         fmt::print(", f_t = {:.4g} MPa, c = {:.4g} MPa",
                                                    step.scenario.fracture->strength.tensile_strength / 1e6,
                                                    step.scenario.fracture->strength.cohesion / 1e6);
                                       fmt::print(" (worst deviation {:.1f} %)\n\n", 100.0 * step.worst_error);
                                       fmt::print("{}", io::calibration_markdown(step.result, targets, options));
                                       std::fflush(stdout);
                                     });
  // The best tested parameters: the last iteration when it converged.
  const auto best = std::min_element(history.begin(), history.end(),
                                     [](const auto& a, const auto& b) { return a.worst_error < b.worst_error; });
  io::write_calibration_report(options.output_folder, best->result, targets, options, history);
  std::ofstream snippet(options.output_folder / "calibrated.toml");
  snippet << fmt::format("# brisance calibrate, iteration {} of {} (h = {:g} mm, {:g} m/s): worst deviation {:.1f} % from the "
                         "targets {}\n",
                         best - history.begin() + 1, history.size(), 1e3 * options.element_size, options.loading_speed,
                         100.0 * best->worst_error, arguments.target)
          << io::calibrated_toml(best->scenario);
  if (!snippet) throw brisance::Error(ExitCode::failure, "cannot write calibrated.toml");
  fmt::print("\n{} within {:.0f} % after {} iteration(s); parameters in {}/calibrated.toml\n",
             best->worst_error <= 0.02 ? "converged" : "NOT converged", 2.0, history.size(), options.output_folder.string());
  return best->worst_error <= 0.02 ? 0 : code(ExitCode::failure);
}

int calibrate_particles(const brisance::io::Scenario& scenario, const CalibrateArguments& arguments, int threads) {
  namespace io = brisance::io;
  if (arguments.fdem_only_options)
    throw brisance::InputError("--element-size, --perturbation and --disc-perturbation are FDEM options; the disks' sizes "
                               "come from [bonded_particles] radius_min and radius_max (e.g. --set bonded_particles.radius_min=1mm)");
  io::BondedLabOptions options;
  options.threads = threads;
  if (!arguments.speed.empty()) options.closing_speed = option_quantity("--speed", arguments.speed, brisance::Dimension::velocity);
  if (!arguments.sample_width.empty()) {
    options.sample_width = options.disc_diameter = option_quantity("--sample-width", arguments.sample_width, brisance::Dimension::length);
    options.sample_height = options.sample_width * 110.0 / 54.0;  // seed 004's aspect ratio
  }
  const io::LabTestSelection tests = test_selection(arguments.tests);
  options.uniaxial = tests.uniaxial;
  options.brazilian = tests.brazilian;
  options.progress = true;
  const std::filesystem::path folder = arguments.output.empty() ? std::filesystem::path("results") / (scenario.name + "_calibration")
                                                                : std::filesystem::path(arguments.output);
  options.output_folder = folder;
  const io::CalibrationTargets targets = io::parse_calibration_targets(arguments.target);
  if ((targets.youngs_modulus || targets.poisson_ratio || targets.ucs) && !tests.uniaxial)
    throw brisance::InputError("calibrate: targets E, nu and UCS need the ucs test (--tests ucs,...)");
  if (targets.bts && !tests.brazilian) throw brisance::InputError("calibrate: target BTS needs the brazilian test (--tests ...,brazilian)");
  // Seed 004 Table 1 is the reference of its limestone (density 2500 kg/m3), whatever micro-parameters it is tried with.
  const bool seed_004 = std::abs(scenario.rock.density - 2500.0) < 1e-6 * 2500.0;
  options.reference = !targets.empty() ? targets : seed_004 ? io::seed_004_properties() : io::MacroProperties{};
  options.reference_name = !targets.empty() ? "target" : seed_004 ? "seed 004 Table 1" : "reference";
  const io::BondedParticleSpec& spec = *scenario.bonded_particles;
  const io::BondedLabSamples samples = io::bonded_lab_samples(scenario, options);

  if (targets.empty()) {
    const io::BondedLabResult result = io::run_bonded_lab_tests(samples, spec.parameters, options);
    io::write_bonded_calibration_report(folder, result, spec.parameters, options.reference, options.reference_name);
    fmt::print("{}", io::bonded_calibration_markdown(result, options.reference, options.reference_name));
    fmt::print("results written to {}\n", folder.string());
    return 0;
  }
  // Each iteration writes into iteration_N/; the best one's results are the report's.
  std::vector<io::BondedLabResult> results;
  auto measure = [&](const brisance::dem::DemParameters& parameters) {
    io::BondedLabOptions run_options = options;
    run_options.output_folder = folder / fmt::format("iteration_{}", results.size() + 1);
    results.push_back(io::run_bonded_lab_tests(samples, parameters, run_options));
    return io::measured_properties(results.back());
  };
  constexpr double tolerance = 0.02;
  const auto history = io::search_bonded_parameters(
      spec.parameters, targets, arguments.iterations > 0 ? arguments.iterations : 6, tolerance, measure,
      [&](int iteration, const io::BondedIteration& step) {
        const brisance::dem::DemParameters& p = step.parameters;
        fmt::print("\n## iteration {}: E_c = {:.4g} GPa, E_bar = {:.4g} GPa, kratio = {:.4g}, sigma_c = {:.4g} MPa, c = {:.4g} MPa "
                   "(worst deviation {:.1f} %)\n\n",
                   iteration, p.contact.youngs_modulus / 1e9, p.bond.youngs_modulus / 1e9, p.contact.stiffness_ratio,
                   p.bond.tensile_strength / 1e6, p.bond.shear_strength / 1e6, 100.0 * step.worst_error);
        fmt::print("{}", io::bonded_calibration_markdown(results.back(), targets, "target"));
        std::fflush(stdout);
      });
  const auto best = std::min_element(history.begin(), history.end(),
                                     [](const auto& a, const auto& b) { return a.worst_error < b.worst_error; });
  const io::BondedLabResult& best_result = results[static_cast<std::size_t>(best - history.begin())];
  io::write_bonded_calibration_report(folder, best_result, best->parameters, targets, "target", history);
  // The best iteration's curves and pictures beside its report.
  const std::filesystem::path best_folder = folder / fmt::format("iteration_{}", best - history.begin() + 1);
  for (const auto& entry : std::filesystem::directory_iterator(best_folder))
    std::filesystem::copy_file(entry.path(), folder / entry.path().filename(), std::filesystem::copy_options::overwrite_existing);
  std::ofstream snippet(folder / "calibrated.toml");
  snippet << fmt::format("# brisance calibrate (bonded particles), iteration {} of {} ({:g} x {:g} mm sample, {:g} mm disc): "
                         "worst deviation {:.1f} % from the targets {}\n",
                         best - history.begin() + 1, history.size(), 1e3 * options.sample_width, 1e3 * options.sample_height,
                         1e3 * options.disc_diameter, 100.0 * best->worst_error, arguments.target)
          << io::calibrated_bonded_toml(spec, best->parameters);
  if (!snippet) throw brisance::Error(ExitCode::failure, "cannot write calibrated.toml");
  const bool converged = best->worst_error <= tolerance;
  fmt::print("\n{} within {:.0f} % after {} iteration(s); parameters in {}/calibrated.toml\n",
             converged ? "converged" : "NOT converged", 100.0 * tolerance, history.size(), folder.string());
  return converged ? 0 : code(ExitCode::failure);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Brisance: rock blasting simulator (2D finite-discrete elements)", "brisance"};
  app.set_version_flag("--version", std::string("brisance ") + BRISANCE_VERSION);
  bool list_parameters = false;
  app.add_flag("--list-parameters", list_parameters, "print every scenario key with type, unit, default and meaning");
  app.require_subcommand(0, 1);

  std::string scenario_file, output_folder;
  int threads = 0;
  std::vector<std::string> overrides;
  auto* run = app.add_subcommand("run", "run a simulation");
  run->add_option("scenario", scenario_file, "scenario file (.toml)")->required();
  run->add_option("-o,--output", output_folder, "output folder (default: results/<scenario name>/)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run->add_option("--set", overrides, "override a scenario key, e.g. --set run.end_time=1e-3 (repeatable)");

  auto* check = app.add_subcommand("check", "validate a scenario without running it");
  check->add_option("scenario", scenario_file, "scenario file (.toml)")->required();
  check->add_option("--set", overrides, "override a scenario key (repeatable)");

  std::string mesh_output;
  auto* mesh = app.add_subcommand("mesh", "write the mesh only (mesh.vtu, boundary.vtu)");
  mesh->add_option("scenario", scenario_file, "scenario file (.toml)")->required();
  mesh->add_option("-o,--output", mesh_output, "output folder")->required();
  mesh->add_option("--set", overrides, "override a scenario key (repeatable)");

  CalibrateArguments calibration;
  auto* calibrate_command = app.add_subcommand(
      "calibrate", "numerical UCS and Brazilian tests of the scenario's rock (FDEM: seed 001 section 3; bonded "
                   "particles: seed 004 section 3); with --target, search the micro-parameters that reproduce the targets "
                   "(FDEM: E, nu, f_t and c, with the fracture energies as strength²; bonded particles: E_c and E_bar "
                   "together, the stiffness ratios, sigma_c and c)");
  calibrate_command->add_option("scenario", scenario_file,
                                "scenario file (.toml): its [rock] and [fracture] are tested, or its [bonded_particles]")->required();
  calibrate_command->add_option("-o,--output", calibration.output, "output folder (default: results/<scenario name>_calibration/)");
  calibrate_command->add_option("--tests", calibration.tests, "tests to run, comma separated: ucs, brazilian")->capture_default_str();
  calibrate_command->add_option("--element-size", calibration.element_size, "element size h of the samples")->capture_default_str();
  calibrate_command->add_option("--speed", calibration.speed,
                                "closing speed of the platens (m/s when plain; default: FDEM 0.1, bonded particles the "
                                "speed that reaches the expected peak after 60 wave transits)");
  calibrate_command->add_option("--sample-width", calibration.sample_width,
                                "UCS sample width W and Brazilian disc diameter (default: FDEM 50 mm with H = 2 W; bonded "
                                "particles seed 004's 54 mm with H = 110/54 W)");
  calibrate_command->add_option("--perturbation", calibration.perturbation,
                                "random shift of the UCS sample's interior nodes, a fraction of h (spreads the joint directions)")
      ->check(CLI::Range(0.0, 0.45))->capture_default_str();
  calibrate_command->add_option("--disc-perturbation", calibration.disc_perturbation,
                                "the same for the Brazilian disc")
      ->check(CLI::Range(0.0, 0.45))->capture_default_str();
  calibrate_command->add_option("--set", overrides, "override a scenario key (repeatable)");
  calibrate_command->add_option("--target", calibration.target, "targets, e.g. E=17.1GPa,nu=0.17,UCS=122MPa,BTS=8.9MPa");
  calibrate_command->add_option("--iterations", calibration.iterations,
                                "most runs of the search (default: FDEM 4, bonded particles 6)")->check(CLI::PositiveNumber);
  calibrate_command->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);

  std::string study_file;
  auto* study_command = app.add_subcommand(
      "study", "run the variants of a base scenario (a study file: [study] base, metrics, [[study.vary]] axes, "
               "[study.ratio], [study.report]) in parallel; writes study.csv, study.md, plots, ratios such as seed 001's "
               "PIF and REPORT.md");
  study_command->add_option("study", study_file, "study file (.toml)")->required();
  study_command->add_option("-o,--output", output_folder, "output folder (default: results/<study name>/)");
  study_command->add_option("--threads", threads, "cores shared among the runs (default: all)")->check(CLI::PositiveNumber);
  bool report_only = false;
  study_command->add_flag("--report-only", report_only, "run nothing: rewrite the tables, plots and REPORT.md from the "
                                                        "runs already in the output folder (after editing [study.report])");
  study_command->add_option("--set", overrides, "override a scenario key in every run, before the study's own "
                                                "(repeatable; e.g. a coarser mesh for a quick look)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : code(ExitCode::bad_input);
  }

  try {
    if (list_parameters) {
      brisance::io::scenario_schema().print_reference(std::cout);
      return 0;
    }
    if (app.get_subcommands().empty()) {
      std::cout << app.help();
      return code(ExitCode::bad_input);
    }
    if (*study_command) {
      const brisance::io::Study study = brisance::io::load_study(study_file);
      brisance::io::StudyOptions options;
      options.output_folder = output_folder.empty() ? std::filesystem::path("results") / study.name : std::filesystem::path(output_folder);
      options.executable = std::filesystem::read_symlink("/proc/self/exe");
      options.cores = threads;
      options.overrides = overrides;
      options.report_only = report_only;
      const int failed = brisance::io::run_study(study, options);
      fmt::print("study written to {} ({} of {} runs failed)\n", options.output_folder.string(), failed,
                 brisance::io::study_runs(study).size());
      return failed == 0 ? 0 : code(ExitCode::failure);
    }
    const brisance::io::Scenario scenario = brisance::io::load_scenario(scenario_file, overrides);
    const bool particles = scenario.method == brisance::io::SolverMethod::bonded_particles;
    if (*check && particles) {
      const auto setup = brisance::io::check_setup(scenario);
      fmt::print("{}: valid (bonded particles: about {} disks)\n", scenario_file, setup.particles);
      return 0;
    }
    if (*calibrate_command && particles) {
      calibration.fdem_only_options = calibrate_command->count("--element-size") + calibrate_command->count("--perturbation") +
                                      calibrate_command->count("--disc-perturbation") > 0;
      return calibrate_particles(scenario, calibration, threads);
    }
    if (*check) {
      const auto setup = brisance::io::check_setup(scenario);
      fmt::print("{}: valid ({} triangles, {} nodes, {} joints, time step {:.3g} s)\n", scenario_file, setup.triangles,
                 setup.nodes, setup.joints, setup.time_step);
      return 0;
    }
    if (*calibrate_command) return calibrate(scenario, calibration, threads);
    if (*mesh) {
      brisance::io::write_mesh_only(scenario, mesh_output);
      fmt::print("mesh written to {}/mesh.vtu\n", mesh_output);
      return 0;
    }
    brisance::io::RunOptions options;
    options.output_folder = output_folder.empty() ? std::filesystem::path("results") / scenario.name : std::filesystem::path(output_folder);
    options.threads = threads;
    options.progress = true;
    brisance::io::run_simulation(scenario, options);
    fmt::print("results written to {}\n", options.output_folder.string());
    return 0;
  } catch (const brisance::Error& error) {
    fmt::print(stderr, "brisance: error: {}\n", error.what());
    return code(error.code());
  } catch (const std::exception& error) {
    fmt::print(stderr, "brisance: internal error: {}\n", error.what());
    return code(ExitCode::failure);
  }
}
