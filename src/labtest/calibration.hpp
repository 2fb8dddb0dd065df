// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Numerical laboratory tests that calibrate the FDEM micro-parameters against macroscopic rock
/// properties (seed 001 section 3, Fig. 4, Tables 1–2; catalogue F2, F3): a uniaxial compression
/// test of a 50 mm × 100 mm sample and a Brazilian test of a 50 mm disc, each squeezed between two
/// rigid platens (kinematic bodies) in penalty contact with the sample, and the fixed-point search
/// that adjusts E, ν, f_t and c until the tests reproduce target values of E, ν, UCS and BTS.
///
/// Everything is per metre of thickness (2D). Stresses are positive in compression here.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fdem/model_setup.hpp"
#include "fracture/joint_set.hpp"
#include "mesh/triangle_mesh.hpp"
#include "report/lab_report.hpp"
#include "scenario/scenario.hpp"

namespace brisance::labtest {

/// Geometry, loading and stopping rules of the laboratory tests. Defaults are seed 001's
/// (section 3: h = 1 mm, 0.1 m/s, 50 × 100 mm sample, 50 mm disc).
struct LabTestOptions {
  double element_size = 1.0e-3;         ///< nominal element size h of the sample [m]
  double loading_speed = 0.1;           ///< closing speed of the platens v [m/s]; each moves at v/2
  double sample_width = 0.05;           ///< UCS sample width W [m]
  double sample_height = 0.10;          ///< UCS sample height H [m]
  double disc_diameter = 0.05;          ///< Brazilian disc diameter D [m]
  double stop_fraction = 0.5;           ///< stop once the load has fallen below this fraction of its peak [-]
  double maximum_axial_strain = 0.03;   ///< UCS: stop at this platen closing / H in any case [-]
  double maximum_disc_strain = 0.03;    ///< Brazilian: stop at this platen closing / D in any case [-]
  double fit_from = 0.1, fit_to = 0.5;  ///< UCS: pre-peak stress window of the E and ν fits, fractions of the peak
  /// Random displacement of the UCS sample's interior nodes, as a fraction of h (see
  /// perturb_interior_nodes). Gmsh's Frontal-Delaunay mesh of a uniform size is close to an
  /// equilateral lattice whose joints run in three directions only (e.g. 30°, 90°, 150°), and FDEM
  /// cracks run along joints: in uniaxial compression no joint lies near the Coulomb plane
  /// (45° + φ/2 = 65° from the horizontal), the lattice cannot fail in shear, and the stress
  /// climbs without bound. Shifting the nodes by up to 0.3 h spreads the joint directions over
  /// all angles (the rarest direction then holds a fifth as many joints as the commonest).
  double ucs_mesh_perturbation = 0.3;
  /// The same for the Brazilian disc. None by default: the lattice splits the disc along its
  /// loaded diameter with a BTS that stays within ±4 % from h = 2.5 mm to 1 mm, while perturbed
  /// coarse discs (20–30 elements across) scatter by ±15 % from one random mesh to the next;
  /// at h = 1 mm a 0.3 h perturbation changes the BTS by about 1 %.
  double brazilian_mesh_perturbation = 0.0;
  std::uint64_t mesh_seed = 1;                   ///< seed of the perturbations
  int curve_rows = 4000;                         ///< rows of the load curve over the maximum run time (forces averaged per row)
  bool progress = false;                         ///< progress line on stderr (only when it is a terminal)
  int threads = 0;                               ///< OpenMP threads, 0 = the OpenMP default
  std::filesystem::path output_folder;           ///< where the runs write their curves and crack maps; empty = nowhere
  std::optional<double> target_ucs, target_bts;  ///< drawn dashed on the plots [Pa] (default: seed 001's for its rock)
};

/// A platen load history, one row per recording interval.
struct LabCurve {
  std::vector<double> time;            ///< [s]
  std::vector<double> displacement;    ///< platen closing u = v t [m]
  std::vector<double> force;           ///< mean of the two platen forces over the interval, compression > 0 [N/m]
  std::vector<double> axial_strain;    ///< UCS: shortening of the sample between its end faces / H [-]
  std::vector<double> lateral_strain;  ///< UCS: widening at mid-height / W (negative when it widens) [-]
};

/// Broken joints by mode and their total length.
struct BreakCounts {
  std::int64_t mode_i = 0, mode_ii = 0, mixed = 0;
  double length = 0.0;  ///< Σ reference lengths of the broken joints [m]
  /// Plastic work of every joint (broken or not) by its opening (mode I) and its slip (mode II)
  /// [J/m]: which mode the fracture energy went into, more telling than the counts.
  double work_opening = 0.0, work_slip = 0.0;
  std::int64_t total() const { return mode_i + mode_ii + mixed; }
};

/// What a run cost.
struct RunCost {
  std::size_t triangles = 0;  ///< in the sample (platens excluded)
  std::int64_t steps = 0;
  double time_step = 0.0;     ///< [s]
  double wall_seconds = 0.0;  ///< [s]
};

/// Result of the numerical uniaxial compression test.
///
/// The slopes are least-squares fits over the pre-peak rows whose stress lies between
/// fit_from and fit_to of the peak (10 %–50 %: the linear part, above the seating of the platens
/// and below the onset of damage): apparent modulus E_a = dσ/dε_axial and apparent ratio
/// ν_a = −dε_lat/dε_axial. In plane strain these are E′ = E/(1−ν²) and ν′ = ν/(1−ν) (catalogue
/// F3); the 3D values follow as ν = ν′/(1+ν′), E = E′(1−ν²). In plane stress they are E and ν.
struct UniaxialResult {
  LabCurve curve;
  double apparent_modulus = 0.0;        ///< E_a, the in-plane slope [Pa]
  double apparent_poisson_ratio = 0.0;  ///< ν_a [-]
  double youngs_modulus = 0.0;          ///< E from E_a and ν_a (see above) [Pa]
  double poisson_ratio = 0.0;           ///< ν [-]
  double strength = 0.0;                ///< UCS = peak axial stress [Pa]
  double strain_at_peak = 0.0;          ///< axial strain at the peak [-]
  int fit_rows = 0;                     ///< rows in the fit window
  BreakCounts breaks;
  RunCost cost;
};

/// Result of the numerical Brazilian test.
struct BrazilianResult {
  LabCurve curve;
  double peak_force = 0.0;            ///< P, peak platen force per metre [N/m]
  double tensile_strength = 0.0;      ///< BTS = 2P/(πDt), t = 1 m [Pa]
  double displacement_at_peak = 0.0;  ///< [m]
  /// Fraction of the broken-joint length within |y| < 0.3 D that lies within |x| < 0.15 D: near 1
  /// when the disc split along the loaded (vertical) diameter.
  double diametral_fraction = 0.0;
  double crack_angle = 0.0;       ///< principal direction of the break positions from the x axis [rad], π/2 = vertical
  double crack_elongation = 0.0;  ///< √(λ_max/λ_min) of their second moment (length-weighted) [-]
  BreakCounts breaks;
  RunCost cost;
};

/// Results of the laboratory tests that were run.
struct LabTestResult {
  std::optional<UniaxialResult> uniaxial;
  std::optional<BrazilianResult> brazilian;
};

/// A test sample between two platens, ready for the solver: sample triangles first, then the
/// top platen's, then the bottom platen's; boundary groups "sample_<side>", "platen_top",
/// "platen_bottom"; kinematic bodies "platen_top" (v_y = −v/2) and "platen_bottom" (+v/2).
struct LabSpecimen {
  fdem::ModelSetup setup;
  std::size_t sample_triangles = 0;
};

/// Moves every node that is not on a boundary edge by a random offset uniform in a disc of radius
/// `amplitude` [m], reproducibly from `seed`; a move is undone if a triangle around the node would
/// get an angle below 25°. Boundaries stay exact (flat platen faces, the disc's circle).
void perturb_interior_nodes(mesh::TriangleMesh& mesh, double amplitude, std::uint64_t seed);

/// Sample (a Gmsh rectangle or disc with element size h, its interior nodes perturbed by
/// options.mesh_perturbation) plus two platens: thin structured rectangles of one row of h-sized
/// cells, just touching the sample's highest and lowest nodes, 1.2 W wide for the UCS sample and
/// 0.6 D for the disc. Rock, damping, joints and contact
/// (penalty and friction from [fracture]) come from the scenario; `contact` overrides the
/// scenario's contact (the elastic check uses frictionless platens without fracture).
LabSpecimen make_uniaxial_specimen(const scenario::Scenario& scenario, const LabTestOptions& options,
                                   std::optional<contact::ContactParameters> contact = std::nullopt);
/// The same for the Brazilian disc.
LabSpecimen make_brazilian_specimen(const scenario::Scenario& scenario, const LabTestOptions& options,
                                    std::optional<contact::ContactParameters> contact = std::nullopt);

/// Runs the uniaxial test to stop_fraction past the peak or maximum_axial_strain; writes
/// ucs_curve.csv, ucs_curve.png and ucs_cracks.png when options.output_folder is set.
/// Throws NumericalError on blow-up, InputError for unusable parameters.
UniaxialResult run_uniaxial_test(const scenario::Scenario& scenario, const LabTestOptions& options);
/// The uniaxial test of a prepared specimen (used by the elastic check).
UniaxialResult run_uniaxial_test(LabSpecimen specimen, const scenario::Scenario& scenario, const LabTestOptions& options);

/// Runs the Brazilian test to stop_fraction past the peak or maximum_disc_strain; writes
/// brazilian_curve.csv, brazilian_curve.png and brazilian_cracks.png when an output folder is set.
BrazilianResult run_brazilian_test(const scenario::Scenario& scenario, const LabTestOptions& options);

/// Writes ucs_curve.csv (time, axial_strain, axial_stress, lateral_strain, platen_strain) and
/// ucs_curve.png (stress–strain, dashed at the target UCS, or at seed 001's 122 MPa for its rock).
void write_uniaxial_outputs(const UniaxialResult& result, const scenario::Scenario& scenario, const LabTestOptions& options);
/// Writes brazilian_curve.csv (time, displacement, force, stress) and brazilian_curve.png
/// (load–displacement, dashed at the force of the target BTS, or of seed 001's 8.9 MPa).
void write_brazilian_outputs(const BrazilianResult& result, const scenario::Scenario& scenario, const LabTestOptions& options);

/// Brazilian tensile strength BTS = 2P/(πDt) [Pa] of a peak force P [N], diameter D [m] and
/// thickness t [m] (per metre in 2D: P in N/m, t = 1 m); catalogue F2.
double brazilian_tensile_strength(double peak_force, double diameter, double thickness = 1.0);

/// Least-squares straight line y = slope x + intercept.
struct LineFit {
  double slope = 0.0, intercept = 0.0;
  int points = 0;
};
/// Fits the rows i with use[i] (all of them when use is empty); slope NaN with fewer than 2 points.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& use = {});

/// The split measures of BrazilianResult (diametral_fraction, crack_angle, crack_elongation)
/// from a joint set's breaks, for a disc of diameter D centred on the origin, loaded along y.
struct SplitMeasures {
  double diametral_fraction = 0.0, crack_angle = 0.0, crack_elongation = 0.0;
};
SplitMeasures split_measures(const fracture::JointSet& joints, double diameter);

/// Counts broken joints by mode.
BreakCounts count_breaks(const fracture::JointSet& joints);

/// True when the rock and joints are seed 001's Table 1 (E 18 GPa, ν 0.17, ρ 2825, f_t 6 MPa,
/// c 19 MPa), so that its Table 2 results are the fitting references.
bool is_seed_001_rock(const scenario::Scenario& scenario);

// ---- calibration (calibration_search.cpp) ----

/// Macroscopic targets (report/lab_report.hpp); unset ones are not fitted (their micro-parameter stays as given).
using CalibrationTargets = report::MacroProperties;

/// Parses "E=17.1GPa,nu=0.17,UCS=122MPa,BTS=8.9MPa" (keys case-insensitive; values with units
/// or plain SI); throws InputError naming the bad entry.
CalibrationTargets parse_calibration_targets(const std::string& text);

/// Seed 001 Table 2 (numerical row): E 17.1 GPa, ν 0.17, UCS 122 MPa, BTS 8.9 MPa.
CalibrationTargets seed_001_results();

/// One iteration of the search: the micro-parameters it ran with and what they gave.
struct CalibrationIteration {
  scenario::Scenario scenario;  ///< rock and fracture parameters of this iteration
  LabTestResult result;
  double worst_error = 0.0;  ///< max relative |measured − target|/target over the targets
};

/// Which tests run.
struct LabTestSelection {
  bool uniaxial = true, brazilian = true;
};

/// Runs the selected tests (each writes into options.output_folder when set).
LabTestResult run_lab_tests(const scenario::Scenario& scenario, const LabTestOptions& options, LabTestSelection tests);

/// Fixed-point search of E, ν, f_t and c reproducing the targets (see calibration_search.cpp for
/// when it converges): E ← E·E*/E_m (joint penalties scaled alike, p/E fixed), ν ← ν + (ν* − ν_m)
/// clamped to [0, 0.45], f_t ← f_t·BTS*/BTS_m, c ← c·UCS*/UCS_m, until every target is within
/// `tolerance` (relative) or after `iterations` runs. `each` sees every iteration as it ends.
/// Returns all iterations; the last one holds the final parameters.
std::vector<CalibrationIteration> calibrate(const scenario::Scenario& scenario, const LabTestOptions& options,
                                            const CalibrationTargets& targets, LabTestSelection tests, int iterations,
                                            double tolerance = 0.02,
                                            const std::function<void(int, const CalibrationIteration&)>& each = {});

/// E, nu, UCS and BTS of the tests that were run.
report::MacroProperties measured_properties(const LabTestResult& result);

/// Largest relative deviation max |measured − target|/target over the set targets (0 if none).
double worst_relative_error(const LabTestResult& result, const CalibrationTargets& targets);

/// The [rock] and [fracture] tables of a scenario as TOML, ready to paste into a scenario.
std::string calibrated_toml(const scenario::Scenario& scenario);

/// The comparison table (markdown): E, ν, UCS, BTS measured, target (if any; its column is headed
/// `reference_name`, e.g. "seed 001 Table 2"), deviation.
std::string calibration_markdown(const LabTestResult& result, const CalibrationTargets& targets, const LabTestOptions& options,
                                 const std::string& reference_name = "target");

/// Writes calibration.json and calibration.md into the folder.
void write_calibration_report(const std::filesystem::path& folder, const LabTestResult& result, const CalibrationTargets& targets,
                              const LabTestOptions& options, const std::vector<CalibrationIteration>& iterations = {},
                              const std::string& reference_name = "target");

}  // namespace brisance::labtest
