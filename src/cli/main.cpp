// SPDX-License-Identifier: GPL-3.0-or-later
/// The `brisance` command: run, check and mesh scenarios; calibrate their rock on numerical
/// laboratory tests; run parameter studies; list the scenario parameters.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>

#include <omp.h>
#include <unistd.h>

#include <cstdlib>

#include "app/calibrate_command.hpp"
#include "app/simulation.hpp"
#include "app/study.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/units.hpp"
#include "scenario/scenario.hpp"

namespace {

using brisance::ExitCode;

int code(ExitCode exit_code) { return static_cast<int>(exit_code); }

/// OpenMP threads that wait passively (sleep in the kernel) at barriers instead of spinning: a
/// spinning thread on a core another program wants made two threads 5-20x slower than one. libgomp
/// reads OMP_WAIT_POLICY once, when it is loaded, so the process starts itself again with it set
/// (unless the user chose a policy). Returns only when no restart was needed or it failed.
void ensure_passive_waiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  execv("/proc/self/exe", argv);  // only returns on failure: then run with the default policy
}

/// A positive wall time given on the command line ("600 s", or plain seconds).
double option_seconds(const std::string& option, const std::string& text) {
  std::string why;
  const auto value = brisance::parse_quantity(text, brisance::Dimension::time, why);
  if (!value || !(*value > 0.0))
    throw brisance::InputError(fmt::format("{}: '{}': {}", option, text, why.empty() ? "must be a positive time" : why));
  return *value;
}

/// The --threads check: 1 to the hardware threads of this machine.
CLI::Validator thread_count() {
  const int hardware = omp_get_num_procs();
  return CLI::Validator(
      [hardware](std::string& text) -> std::string {
        int value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc{} || end != text.data() + text.size() || value < 1 || value > hardware)
          return fmt::format("must be a whole number from 1 to {} (the hardware threads of this machine; default: all {})",
                             hardware, hardware);
        return {};
      },
      fmt::format("1..{}", hardware));
}

}  // namespace

int main(int argc, char** argv) {
  ensure_passive_waiting(argv);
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
  run->add_option("--threads", threads, "OpenMP threads (default: all hardware threads)")->check(thread_count());
  run->add_option("--set", overrides, "override a scenario key, e.g. --set run.end_time=1e-3 (repeatable)");
  bool overwrite = false;
  run->add_flag("--overwrite", overwrite,
                "replace the results of an earlier run in the output folder (without it, "
                "such a folder is refused)");
  std::string checkpoint_interval;
  run->add_option("--checkpoint-interval", checkpoint_interval,
                  "wall time between checkpoints (e.g. \"600 s\"); a checkpoint is also written when "
                  "SIGINT or SIGTERM stops the run; `brisance resume FOLDER` continues from it");

  std::string resume_folder;
  auto* resume = app.add_subcommand("resume", "continue an interrupted run from its checkpoint, bit for bit");
  resume->add_option("folder", resume_folder, "the run's output folder (holds scenario.toml and checkpoint/)")->required();
  resume->add_option("--threads", threads, "OpenMP threads (default: all hardware threads)")->check(thread_count());
  resume->add_option("--checkpoint-interval", checkpoint_interval, "wall time between further checkpoints");

  auto* check = app.add_subcommand("check", "validate a scenario without running it");
  check->add_option("scenario", scenario_file, "scenario file (.toml)")->required();
  check->add_option("--set", overrides, "override a scenario key (repeatable)");

  std::string mesh_output;
  auto* mesh = app.add_subcommand("mesh", "write the mesh only (mesh.vtu, boundary.vtu)");
  mesh->add_option("scenario", scenario_file, "scenario file (.toml)")->required();
  mesh->add_option("-o,--output", mesh_output, "output folder")->required();
  mesh->add_option("--set", overrides, "override a scenario key (repeatable)");

  brisance::app::CalibrateArguments calibration;
  auto* calibrate_command =
      app.add_subcommand("calibrate",
                         "numerical UCS and Brazilian tests of the scenario's rock (FDEM: seed 001 section 3; bonded "
                         "particles: seed 004 section 3); with --target, search the micro-parameters that reproduce the targets "
                         "(FDEM: E, nu, f_t and c, with the fracture energies as strength²; bonded particles: E_c and E_bar "
                         "together, the stiffness ratios, sigma_c and c)");
  calibrate_command
      ->add_option("scenario", scenario_file,
                   "scenario file (.toml): its [rock] and [fracture] are tested, or its [bonded_particles]")
      ->required();
  calibrate_command->add_option("-o,--output", calibration.output,
                                "output folder (default: results/<scenario name>_calibration/)");
  calibrate_command->add_option("--tests", calibration.tests, "tests to run, comma separated: ucs, brazilian")
      ->capture_default_str();
  calibrate_command->add_option("--element-size", calibration.element_size, "element size h of the samples")
      ->capture_default_str();
  calibrate_command->add_option("--speed", calibration.speed,
                                "closing speed of the platens (m/s when plain; default: FDEM 0.1, bonded particles the "
                                "speed that reaches the expected peak after 60 wave transits)");
  calibrate_command->add_option("--sample-width", calibration.sample_width,
                                "UCS sample width W and Brazilian disc diameter (default: FDEM 50 mm with H = 2 W; bonded "
                                "particles seed 004's 54 mm with H = 110/54 W)");
  calibrate_command
      ->add_option("--perturbation", calibration.perturbation,
                   "random shift of the UCS sample's interior nodes, a fraction of h (spreads the joint directions)")
      ->check(CLI::Range(0.0, 0.45))
      ->capture_default_str();
  calibrate_command->add_option("--disc-perturbation", calibration.disc_perturbation, "the same for the Brazilian disc")
      ->check(CLI::Range(0.0, 0.45))
      ->capture_default_str();
  calibrate_command->add_option("--set", overrides, "override a scenario key (repeatable)");
  calibrate_command->add_option("--target", calibration.target, "targets, e.g. E=17.1GPa,nu=0.17,UCS=122MPa,BTS=8.9MPa");
  calibrate_command
      ->add_option("--reference", calibration.reference,
                   "without --target, compare with a published table: seed_001 (Table 2: E 17.1 GPa, nu 0.17, "
                   "UCS 122 MPa, BTS 8.9 MPa; FDEM) or seed_004 (Table 1: E 11 GPa, nu 0.18, UCS 39 MPa, "
                   "BTS 5 MPa; bonded particles); default: the seed's table when the rock is exactly the seed's")
      ->check(CLI::IsMember({"seed_001", "seed_004"}));
  calibrate_command
      ->add_option("--iterations", calibration.iterations, "most runs of the search (default: FDEM 4, bonded particles 6)")
      ->check(CLI::PositiveNumber);
  calibrate_command->add_option("--threads", threads, "OpenMP threads (default: all hardware threads)")->check(thread_count());

  std::string study_file;
  auto* study_command = app.add_subcommand(
      "study",
      "run the variants of a base scenario (a study file: [study] base, metrics, [[study.vary]] axes, "
      "[study.ratio], [study.report]) in parallel; writes study.csv, study.md, plots, ratios such as seed 001's "
      "PIF and REPORT.md");
  study_command->add_option("study", study_file, "study file (.toml)")->required();
  study_command->add_option("-o,--output", output_folder, "output folder (default: results/<study name>/)");
  study_command->add_option("--threads", threads, "cores shared among the runs (default: all hardware threads)")
      ->check(thread_count());
  bool report_only = false;
  study_command->add_flag("--report-only", report_only,
                          "run nothing: rewrite the tables, plots and REPORT.md from the "
                          "runs already in the output folder (after editing [study.report])");
  study_command->add_option("--set", overrides,
                            "override a scenario key in every run, before the study's own "
                            "(repeatable; e.g. a coarser mesh for a quick look)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : code(ExitCode::bad_input);
  }

  try {
    if (list_parameters) {
      brisance::scenario::scenario_schema().print_reference(std::cout);
      return 0;
    }
    if (app.get_subcommands().empty()) {
      std::cout << app.help();
      return code(ExitCode::bad_input);
    }
    if (*study_command) {
      const brisance::app::Study study = brisance::app::load_study(study_file);
      brisance::app::StudyOptions options;
      options.output_folder =
          output_folder.empty() ? std::filesystem::path("results") / study.name : std::filesystem::path(output_folder);
      options.executable = std::filesystem::read_symlink("/proc/self/exe");
      options.cores = threads;
      options.overrides = overrides;
      options.report_only = report_only;
      const int failed = brisance::app::run_study(study, options);
      fmt::print("study written to {} ({} of {} runs failed)\n", options.output_folder.string(), failed,
                 brisance::app::study_runs(study).size());
      return failed == 0 ? 0 : code(ExitCode::failure);
    }
    if (*resume) {
      brisance::app::RunOptions options;
      options.output_folder = resume_folder;
      options.threads = threads;
      options.progress = true;
      if (!checkpoint_interval.empty())
        options.checkpoint_interval = option_seconds("--checkpoint-interval", checkpoint_interval);
      brisance::install_interrupt_handlers();
      brisance::app::resume_simulation(options);
      fmt::print("results written to {}\n", options.output_folder.string());
      return 0;
    }
    const brisance::scenario::Scenario scenario = brisance::scenario::load_scenario(scenario_file, overrides);
    const bool particles = scenario.method == brisance::scenario::SolverMethod::bonded_particles;
    if (*check && particles) {
      const auto setup = brisance::app::check_setup(scenario);
      fmt::print("{}: valid (bonded particles: about {} disks)\n", scenario_file, setup.particles);
      for (const std::string& warning : setup.warnings) fmt::print("warning: {}\n", warning);
      return 0;
    }
    if (*calibrate_command && particles) {
      calibration.fdem_only_options = calibrate_command->count("--element-size") + calibrate_command->count("--perturbation") +
                                          calibrate_command->count("--disc-perturbation") >
                                      0;
      return brisance::app::run_calibrate(scenario, calibration, threads);
    }
    if (*check) {
      const auto setup = brisance::app::check_setup(scenario);
      fmt::print("{}: valid ({} triangles, {} nodes, {} joints, time step {:.3g} s)\n", scenario_file, setup.triangles,
                 setup.nodes, setup.joints, setup.time_step);
      fmt::print(
          "run: {} steps, at least {:.3g} s of wall time on {} thread(s) (timed on the intact rock; fracture and "
          "contact slow the steps), about {:.3g} MB of output\n",
          setup.steps, setup.estimated_seconds, omp_get_max_threads(), setup.output_bytes / 1e6);
      if (setup.relaxation_steps > 0)
        fmt::print("in-situ stress first: {}about {} relaxation steps of {:.3g} s (scaled masses), about {:.3g} s of wall time\n",
                   scenario.in_situ->static_solve ? "a static solve, then " : "", setup.relaxation_steps,
                   setup.relaxation_time_step, setup.relaxation_seconds);
      for (const std::string& warning : setup.warnings) fmt::print("warning: {}\n", warning);
      return 0;
    }
    if (*calibrate_command) return brisance::app::run_calibrate(scenario, calibration, threads);
    if (*mesh) {
      brisance::app::write_mesh_only(scenario, mesh_output);
      fmt::print("mesh written to {}/mesh.vtu\n", mesh_output);
      return 0;
    }
    brisance::app::RunOptions options;
    options.output_folder =
        output_folder.empty() ? std::filesystem::path("results") / scenario.name : std::filesystem::path(output_folder);
    options.threads = threads;
    options.progress = true;
    options.overwrite = overwrite;
    if (!checkpoint_interval.empty()) options.checkpoint_interval = option_seconds("--checkpoint-interval", checkpoint_interval);
    brisance::install_interrupt_handlers();
    brisance::app::run_simulation(scenario, options);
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
