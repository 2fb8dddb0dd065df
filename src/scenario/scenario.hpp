// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// A Brisance scenario: everything a run needs, read from a validated TOML document.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/probes.hpp"
#include "dem/dem_parameters.hpp"
#include "dem/packing.hpp"
#include "dfn/joint_network.hpp"
#include "explosive/chapman_jouguet.hpp"
#include "fdem/model_setup.hpp"
#include "insitu/far_field.hpp"
#include "mesh/mesh_generator.hpp"
#include "scenario/blast_spec.hpp"
#include "scenario/parameters.hpp"

namespace brisance::scenario {

/// How the mesh is obtained.
struct MeshSpec {
  std::string generator = "gmsh";                   ///< "gmsh" (graded) or "structured"
  mesh::MeshSizing sizing;                          ///< for gmsh
  std::optional<std::filesystem::path> file;        ///< a Gmsh 4 file, resolved against the scenario's folder
  mesh::Diagonal diagonal = mesh::Diagonal::right;  ///< structured meshes
  double jitter = 0.0;                              ///< interior nodes moved by up to this fraction of h (mesh/mesh_jitter.hpp)
  std::uint64_t seed = 1;                           ///< of the jitter
};

/// mesh.jitter when a scenario with [fracture] leaves it out on a gmsh mesh: 0.3 of the element
/// size, enough to spread the lattice's three edge directions over all angles (a 4 m single hole
/// of seed 001 at 10 MPa: fracturing radius 1.52 m on the lattice, 1.08-1.12 m jittered by 0.4,
/// the paper's 1.12 m; issue 14) while the 20 degree angle floor keeps the time step.
inline constexpr double default_fracture_jitter = 0.3;

/// Names a polygon's sides may take (a bench section's: its top, face and floor, and the far-field
/// sides around them).
inline constexpr std::string_view polygon_side_names[] = {"left", "right", "top", "bottom", "face", "floor", "back"};
/// Every outer side name [boundary] and [[load]] know: the rectangle's, the disc's and the polygon's.
inline constexpr std::string_view boundary_side_names[] = {"left", "right", "top", "bottom", "outer", "face", "floor", "back"};

/// Where a slot's charge column is initiated.
enum class Initiation { bottom, top, simultaneous };
/// Scenario names of the initiations (hole.initiation), indexed by Initiation.
inline constexpr std::string_view initiation_names[] = {"bottom", "top", "simultaneous"};

/// A hole and what loads it.
struct HoleSpec {
  mesh::Hole geometry;
  std::string charge;  ///< explosive or pressure name; empty = unloaded
  double delay = 0.0;  ///< [s]
  bool liner = false;  ///< no gas into its cracks
  /// false: the collar is open and the products vent through it (porous flow), draining a column
  /// of column_length [m]
  bool stemmed = true;
  double column_length = 0.0;  ///< a slot: its charge column from the bottom [m]
  /// A slot: the y of its collar [m] (geometry.top is the top of the cavity, below the stemming).
  double collar = 0.0;
  Initiation initiation = Initiation::bottom;  ///< a slot's
  double detonation_velocity = 0.0;            ///< a slot's, along its column [m/s] (0 with simultaneous)
};

/// The [gas] table: detonation-gas pressurisation of the holes and their cracks.
struct GasSpec {
  double front_speed = 200.0;              ///< [m/s]
  bool porous_flow = false;                ///< `model = "porous_flow"` (seed 000) instead of the front
  std::optional<double> cell_size;         ///< [m]; default 4 mesh.size_at_holes
  double eddy_viscosity = 0.0;             ///< μ_t [Pa s], with porous_flow
  double atmospheric_pressure = 101325.0;  ///< [Pa]
  bool implicit = false;                   ///< the porous flow's linearly implicit step
  double residual_aperture = 0.0;          ///< h_r of the porous flow's cracks [m]
};

/// A normal pressure on a side of the domain.
struct LoadSpec {
  std::string boundary;
  std::string pressure;
  bool tangential = false;  ///< shear traction instead of a pressure
};

/// Rows of probes.csv and energy.csv over a run when their interval is not given [-]: enough to
/// draw a wave record, few enough that a long end_time cannot fill the disk.
inline constexpr double default_probe_rows = 1000.0;

/// Time stepping and output cadence.
struct RunSpec {
  double end_time = 0.0;          ///< [s]
  double time_step_safety = 0.5;  ///< fraction of the critical step
  double output_interval = 0.0;   ///< between field snapshots [s]
  double energy_interval = 0.0;   ///< between energy.csv rows [s]
  double probe_interval = 0.0;    ///< between probes.csv rows [s] (peak velocities see every step)
  bool stop_at_arrest = false;    ///< end once the cracks have arrested (app/crack_arrest.hpp)
  bool crack_frames = false;      ///< a crack map per snapshot, frames/cracks_NNNN.png
  double arrest_time = 1e-3;      ///< without a new break, for arrest [s]
};

/// The [in_situ] table: far-field stress (compressive positive) and how dynamic relaxation runs.
struct InSituSpec {
  insitu::FarFieldStress stress;    ///< `top` is filled in from the mesh
  double velocity_ratio = 0.001;    ///< ψ of v_cr (seed 001, eq. 9)
  std::optional<double> ramp_time;  ///< [s]; default 4 L/c_p
  std::optional<double> max_time;   ///< [s]; default ramp_time + 200 L/c_p
  double damping_ratio = 1.0;       ///< ξ of the mass-proportional damping
  bool mass_scaling = true;         ///< relax with selectively scaled masses (Solver::begin_relaxation)
  bool static_solve = true;         ///< `method = "static"`: solve K u = f first (insitu/static_equilibrium.hpp)
};

/// Which engine runs the scenario ([solver] method).
enum class SolverMethod { fdem, bonded_particles };

/// Scenario names of the methods, indexed by SolverMethod.
inline constexpr std::string_view solver_method_names[] = {"fdem", "bonded_particles"};

/// The [bonded_particles] table: the packing and the micro-parameters of the bonded-particle
/// engine (src/dem, seed 004 section 3; Potyondy & Cundall 2004).
struct BondedParticleSpec {
  double radius_min = 0.0;  ///< [m]
  double radius_max = 0.0;  ///< [m]
  double porosity = 0.16;   ///< target 2D porosity [-]
  std::uint64_t seed = 4;   ///< of the packing's random draws
  /// holes = "carved": the packing is made without the holes and they are cut out after
  /// (dem/hole_carving.hpp), so that one cached packing serves every hole layout; "walls": made
  /// around rigid hole walls.
  bool carve_holes = false;
  /// Contact modulus of the genesis [Pa]; unset = the material's contact_modulus. It sets only
  /// the tiny locked-in overlaps (~2 R sigma_0 / E), so one value across a study lets one packing
  /// serve materials of different stiffness.
  std::optional<double> packing_modulus;
  /// Contact, bond, local damping; time_step_safety is [run]'s.
  dem::DemParameters parameters;
};

/// The parsed scenario.
struct Scenario {
  std::string name;         ///< from [scenario] name or the file stem
  std::string description;  ///< [scenario] description, free text (copied to summary.json)
  std::filesystem::path file;
  SolverMethod method = SolverMethod::fdem;  ///< [solver] method
  /// With method = bonded_particles: the packing and micro-parameters ([rock] gives only the density).
  std::optional<BondedParticleSpec> bonded_particles;
  BlastSpec blast;  ///< [blast]: how the bonded-particle blast metrics read the layout
  /// Tables and keys present in the file that the chosen method does not read (e.g. "mesh" and
  /// "rock.youngs_modulus" for bonded particles); summary.json lists them as "ignored".
  std::vector<std::string> ignored;
  mesh::DomainShape domain;
  std::vector<HoleSpec> holes;
  /// [[joint_set]]: joint sets cut into the rock (scenario/scenario_joints.hpp; FDEM: scenario/fdem_joints.hpp).
  std::vector<dfn::JointSetSpec> joint_sets;
  MeshSpec mesh;
  material::ElasticMaterial rock;
  double damping_ratio = 0.0;                            ///< element viscous damping k_μ
  double damping_length = 0.0;                           ///< h of the damping viscosity [m]; 0: each element's size
  std::optional<fracture::FractureParameters> fracture;  ///< cohesive joints, when enabled
  std::optional<contact::ContactParameters> contact;     ///< contact between fragments, with fracture
  std::vector<std::pair<std::string, core::BoundaryKind>> boundaries;
  std::map<std::string, explosive::PressureHistory> pressures;
  std::map<std::string, explosive::ChapmanJouguetCharge> explosives;  ///< user-defined [explosive.NAME]
  std::vector<LoadSpec> loads;
  std::optional<GasSpec> gas;         ///< detonation gas after the pulse
  std::optional<InSituSpec> in_situ;  ///< in-situ stress (static solve, dynamic relaxation) before the blast
  double gravity = 0.0;               ///< [gravity] g [m/s²] along −y; 0: none
  RunSpec run;
  std::vector<analysis::Probe> probes;
  std::string toml_text;  ///< the document with overrides, as run
  /// "file:line:column (key)" of keys checked after parsing (boundary sides, probes), for messages.
  std::map<std::string, std::string> locations;
};

/// The declarations of every scenario key (the source of `--list-parameters`).
const ParameterSchema& scenario_schema();

/// Reads and validates a scenario (throws InputError, exit code 2).
Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
/// The same from text, for tests.
Scenario parse_scenario(std::string_view text, const std::string& name, const std::vector<std::string>& overrides = {});

/// The packing of a bonded-particle scenario: its domain, holes, [bonded_particles] radii,
/// porosity, seed and contact modulus, and [rock] density.
dem::PackingParameters packing_parameters(const Scenario& scenario, const BondedParticleSpec& spec);

/// Generates or reads the mesh, then moves its interior nodes by mesh.jitter (mesh::jitter_nodes
/// with mesh.seed) when that is above 0.
mesh::TriangleMesh build_mesh(const Scenario& scenario);
/// Resolves charges and loads into a solver set-up (throws InputError for unknown names).
fdem::ModelSetup build_model(const Scenario& scenario, mesh::TriangleMesh mesh);
/// The Chapman–Jouguet charge a hole's `charge` names (user table or library), if it is one.
std::optional<explosive::ChapmanJouguetCharge> resolve_charge(const Scenario& scenario, const HoleSpec& hole);

}  // namespace brisance::scenario
