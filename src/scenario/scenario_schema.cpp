// SPDX-License-Identifier: GPL-3.0-or-later
/// Every scenario key, declared once: type, unit, default and meaning.
#include <string>
#include <vector>

#include "explosive/chapman_jouguet.hpp"
#include "explosive/pressure_history.hpp"
#include "fdem/model_setup.hpp"
#include "fracture/joint_set.hpp"
#include "fracture/softening.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_joints.hpp"

namespace brisance::scenario {
namespace {

std::vector<std::string> boundary_choices() {
  return {std::begin(core::boundary_kind_names), std::end(core::boundary_kind_names)};
}

ParameterSchema make_schema() {
  ParameterSchema s;
  using K = ValueKind;
  using D = Dimension;
  auto number = [&s](std::string path, D dimension, std::optional<std::string> default_value, std::string doc) {
    s.declare({std::move(path), K::number, dimension, std::move(default_value), std::move(doc), {}});
  };
  auto text = [&s](std::string path, std::optional<std::string> default_value, std::string doc,
                   std::vector<std::string> choices = {}) {
    s.declare({std::move(path), K::string, D::dimensionless, std::move(default_value), std::move(doc), std::move(choices)});
  };

  text("scenario.name", std::nullopt, "name of the run (default: the file name without .toml); names the output folder");
  text("scenario.description", "", "free text, copied to summary.json");

  text("solver.method", "fdem",
       "engine: fdem (finite-discrete elements on a triangle mesh) or bonded_particles "
       "(PFC2D-style bonded disks, seed 004; reads [bonded_particles], ignores [mesh] and "
       "[fracture]; see docs/bonded_particles.md)",
       {std::begin(solver_method_names), std::end(solver_method_names)});

  text("domain.shape", "rectangle",
       "outer shape of the rock: a rectangle or disc centred on the origin, or a polygon (a bench section in plan or "
       "elevation: crest, face, floor)",
       {"rectangle", "disc", "polygon"});
  number("domain.width", D::length, std::nullopt, "rectangle width (shape = \"rectangle\")");
  number("domain.height", D::length, std::nullopt, "rectangle height (shape = \"rectangle\")");
  number("domain.diameter", D::length, std::nullopt, "disc diameter (shape = \"disc\")");
  s.declare({"domain.points",
             K::point_array,
             D::length,
             std::nullopt,
             "shape = \"polygon\": the vertices [[x, y], ...] in order, either way round (side i runs from point i to "
             "point i + 1, the last side back to the first point); it must not cross itself",
             {}});
  s.declare({"domain.sides",
             K::string_array,
             D::dimensionless,
             std::nullopt,
             "shape = \"polygon\": the name of each side, one per point (side i from point i to i + 1); sides may share "
             "a name; [boundary] and [[load]] refer to them",
             {std::begin(polygon_side_names), std::end(polygon_side_names)}});

  text("hole[].name", std::nullopt, "hole name; also the name of its wall's boundary group");
  text("hole[].shape", "circle",
       "circle: a borehole in a plan section (x, y, diameter); slot: a borehole in an elevation section, the vertical "
       "strip x ± width/2 from bottom to top (the collar), its charge column from the bottom up",
       {"circle", "slot"});
  number("hole[].x", D::length, "0", "centre x (a slot: its axis)");
  number("hole[].y", D::length, "0", "centre y (circle)");
  number("hole[].diameter", D::length, std::nullopt, "borehole diameter d_b (circle)");
  number("hole[].width", D::length, std::nullopt, "shape = \"slot\": its width, the borehole diameter d_b");
  number("hole[].bottom", D::length, std::nullopt, "shape = \"slot\": y of the hole's bottom (toe)");
  number("hole[].top", D::length, std::nullopt,
         "shape = \"slot\": y of the collar; an unstemmed slot's collar must lie on a side of the domain, which it "
         "cuts open");
  number("hole[].stemming_length", D::length, "0",
         "shape = \"slot\", stemmed: the stemming below the collar, modelled as the rock itself (seed 000's perfect "
         "stemming): the hole is cut from the bottom to top - stemming_length");
  text("hole[].initiation", "bottom",
       "shape = \"slot\": where the charge column is initiated; the pulse travels along it at detonation_velocity "
       "(bottom, top), or loads the whole column at once (simultaneous: infinite VOD, seed 000 Fig. 6)",
       {std::begin(initiation_names), std::end(initiation_names)});
  number("hole[].detonation_velocity", D::velocity, std::nullopt,
         "shape = \"slot\": the speed of the detonation along the column (default: the charge's detonation_velocity; "
         "required for a [[pressure]] charge unless initiation = \"simultaneous\")");
  text("hole[].charge", "",
       "an [explosive.NAME], a built-in explosive (anfo, emulsion, tnt, petn, anfo_angooran, "
       "seed001) or a [[pressure]] name; empty = unloaded hole");
  number("hole[].delay", D::time, "0", "detonation time of the hole's charge");
  s.declare({"hole[].stemmed",
             K::boolean,
             D::dimensionless,
             "true",
             "false: the hole's collar is open (no stemming) and, with [gas] model = \"porous_flow\", its products vent "
             "through it to the atmosphere as an isentropic (choked, then subsonic) flow out of the hole's cross-section, "
             "draining its column_length; true: they leave only through the cracks (seed 000's perfect stemming)",
             {}});
  number("hole[].column_length", D::length, std::nullopt,
         "circle, stemmed = false, required: the length of the charge column the open collar drains (the plan section "
         "is a slice of it; seed 000's bench: 9 m); slot: the charge column's length from the bottom (default: the whole "
         "hole below the stemming), the hole above it empty");
  s.declare({"hole[].liner",
             K::boolean,
             D::dimensionless,
             "false",
             "the hole is lined: no detonation gas enters its cracks and its wall carries the shock pulse only "
             "(seed 001's runs without gas pressurisation)",
             {}});

  text("mesh.generator", "gmsh",
       "graded Delaunay mesh by Gmsh, or a structured mesh of right triangles "
       "(rectangle without holes; cell size = size_max)",
       {"gmsh", "structured"});
  text("mesh.algorithm", "frontal_delaunay",
       "Gmsh's 2D algorithm: frontal_delaunay (best-shaped triangles, the most regular lattice), "
       "delaunay or meshadapt",
       {"frontal_delaunay", "delaunay", "meshadapt"});
  number("mesh.size_at_holes", D::length, std::nullopt, "element size on hole walls (default: size_max)");
  number("mesh.size_max", D::length, std::nullopt, "largest element size, reached away from the holes");
  number("mesh.size_far", D::length, std::nullopt,
         "optional coarser far field: beyond refined_distance from the hole "
         "walls the size grows again, from size_max to size_far (keep "
         "size_max below E G_I/f_t^2 where cracks run)");
  number("mesh.refined_distance", D::length, std::nullopt,
         "distance from the hole walls within which size_max holds "
         "(with size_far)");
  text("mesh.file", std::nullopt,
       "Gmsh 4 .msh file (relative to the scenario); its physical curves name the "
       "boundaries (left/right/top/bottom/outer) and the holes");
  text("mesh.diagonal", "right", "diagonals of a structured mesh", {"right", "alternating", "crossed"});
  number("mesh.jitter", D::dimensionless, std::nullopt,
         "interior nodes moved randomly by up to this fraction of their element size, each triangle keeping "
         "its smallest angle above 20 degrees and 75 % of its smallest altitude (mesh/mesh_jitter.hpp): cracks no longer follow "
         "the rows of the mesh "
         "lattice. 0 <= jitter < 1; default 0.3 for a gmsh mesh with [fracture], else 0");
  s.declare({"mesh.seed", K::integer, D::dimensionless, "1", "random seed of the mesh jitter", {}});
  text("mesh.pattern", "unstructured",
       "unstructured: Gmsh's mesh everywhere; radial: an actinomorphic zone around every hole (rings of nodes on "
       "straight radial rays, mesh/radial_pattern.hpp) out to radial_radius, never jittered, so that radial cracks open "
       "along edges in pure mode I, as seed 001 meshes its holes; Gmsh's mesh beyond",
       {"unstructured", "radial"});
  number("mesh.radial_radius", D::length, std::nullopt,
         "with pattern = radial: how far from each hole's centre the radial zone reaches (default: 10 diameters of the "
         "largest hole)");

  number("rock.density", D::density, std::nullopt, "rock density ρ");
  number("rock.youngs_modulus", D::pressure, std::nullopt, "Young's modulus E");
  number("rock.poisson_ratio", D::dimensionless, std::nullopt, "Poisson's ratio ν");
  text("rock.plane", "strain",
       "2D idealisation: plane strain, plane stress, or axisymmetric (x the radius, the axis at x = 0, the rock at "
       "x >= 0; forces and energies per radian; a continuum for now: no [fracture] or [gas])",
       {std::begin(material::plane_assumption_names), std::end(material::plane_assumption_names)});

  number("rock.damping", D::dimensionless, "0",
         "element viscous damping ratio k_mu (seed 001 Table 1: 1.0): viscosity "
         "k_mu 2 h sqrt(E rho), critical for each element's highest mode at 1");
  number("rock.damping_length", D::length, std::nullopt,
         "the length h of the damping viscosity, one for every element (as Munjiza's Y code reads it): "
         "a wave of angular frequency w is then damped at zeta = k_mu w h sqrt(E rho)/(lambda + 2 mu) "
         "on any mesh (default: each element's own size sqrt(2 A), which makes the damping mesh-dependent)");

  s.declare({"gas.enabled",
             K::boolean,
             D::dimensionless,
             "true",
             "detonation gas (seed 001 eq. 7): after the pulse, each Chapman-Jouguet hole's products, p = p_gm (V0/V)^gamma, "
             "fill the hole and flow into its broken joints; without a [gas] table there is no gas",
             {}});
  text("gas.model", "front",
       "front: seed 001's gas, a front at front_speed filling the connected cracks with one adiabatic pressure per "
       "network (eq. 7); porous_flow: seed 000's flow of the products through the rock's voids on a finite-volume grid "
       "(eqs. 3.1-3.10: lubrication flow with an eddy viscosity, upstream faces, vents at free sides)",
       {"front", "porous_flow"});
  number("gas.front_speed", D::velocity, "200 m/s",
         "speed of the gas front along the cracks (seed 001: 200 m/s, "
         "measured 196-279 m/s); model = front");
  number("gas.cell_size", D::length, std::nullopt,
         "model = porous_flow: size of the flow grid's square cells, which covers the mesh and one ring of vent cells "
         "beyond each free side (default: 4 mesh.size_at_holes)");
  number("gas.eddy_viscosity", D::viscosity, std::nullopt,
         "model = porous_flow, required: the turbulent eddy viscosity mu_t of v = -(h^2/12 mu_t) grad p (seed 000 eqs. "
         "3.6-3.7; the seed gives no value; the validation catalogue's worked case assumes 0.1 Pa s)");
  number("gas.atmospheric_pressure", D::pressure, "101.325 kPa", "model = porous_flow: the pressure vent cells hold");
  number("gas.residual_aperture", D::length, "0",
         "model = porous_flow: h_r, the aperture a broken crack keeps however closed (rough faces), for its gas volume and "
         "permeability; also bounds the gas's spring stiffness gamma p L/h on freshly opened cracks, which at nanometre "
         "apertures and hundreds of MPa outruns the explicit step (10-100 um for rock cracks)");
  text("gas.time_integration", "explicit",
       "model = porous_flow: explicit (forward Euler sub-steps at the flow's stability limit, as seed 000) or implicit "
       "(one linearly implicit backward-Euler step per mechanical step, for small eddy viscosities, whose explicit limit "
       "in wide cracks falls to nanoseconds)",
       {"explicit", "implicit"});

  s.declare({"fracture.enabled",
             K::boolean,
             D::dimensionless,
             "true",
             "cohesive joints between all triangles (Munjiza FDEM); without a [fracture] table the rock is a continuum",
             {}});
  text("fracture.model", "cohesive",
       "where cracks form: cohesive (in the joints between triangles, by their mode I/II cohesive law; Munjiza FDEM, "
       "seed 001) or rankine (in the triangles, by Rankine softening plasticity regularised by the element length, the "
       "joints being elastic glue that a fully softened triangle releases along its crack; seed 000 eq. 2.1; reads "
       "tensile_strength and fracture_energy_mode_i as f_t and G_f)",
       {std::begin(fracture::fracture_model_names), std::end(fracture::fracture_model_names)});
  text("fracture.characteristic_length", "projected",
       "model = rankine: the length l_c of the softening modulus H = f_t^2 l_c/(2 G_f): projected (the triangle's "
       "extent along the principal stress direction at onset, Oliver 1989: a crack one element wide dissipates G_f per "
       "length on any mesh) or sqrt_area (seed 000's sqrt(A))",
       {std::begin(fracture::characteristic_length_names), std::end(fracture::characteristic_length_names)});
  number("fracture.tensile_strength", D::pressure, std::nullopt, "joint tensile strength f_t (model = rankine: the rock's)");
  number("fracture.cohesion", D::pressure, std::nullopt, "joint cohesion c (shear strength c + sigma_n tan(phi))");
  number("fracture.friction_angle", D::angle, std::nullopt, "joint internal friction angle phi (plain numbers are degrees)");
  number("fracture.fracture_energy_mode_i", D::energy_per_area, std::nullopt, "mode I fracture energy G_I");
  number("fracture.fracture_energy_mode_ii", D::energy_per_area, std::nullopt, "mode II fracture energy G_II");
  number("fracture.joint_normal_penalty", D::pressure, std::nullopt,
         "joint normal penalty p_fn (stress per unit "
         "relative opening; seed 001: 540 GPa)");
  number("fracture.joint_shear_penalty", D::pressure, std::nullopt, "joint shear penalty p_fs (seed 001: 540 GPa)");
  text("fracture.softening", "munjiza", "post-peak curve z(D): Munjiza's (2004) fit or linear",
       {std::begin(fracture::softening_curve_names), std::end(fracture::softening_curve_names)});
  number("fracture.strength_variation", D::dimensionless, "0",
         "coefficient of variation of f_t and c between joints "
         "(normal, clipped to 0.05..3 times the mean)");
  number("fracture.contact_penalty", D::pressure, std::nullopt,
         "penalty of Munjiza's potential contact between "
         "fragments (seed 001: 78.2 GPa)");
  number("fracture.sliding_friction_angle", D::angle, std::nullopt,
         "Coulomb friction angle phi_r of contacts "
         "(plain numbers are degrees; seed 001: 40)");
  s.declare({"fracture.seed", K::integer, D::dimensionless, "1", "random seed of the strength variation", {}});

  // The bonded-particle engine (src/dem): defaults are seed 004's Table 3 (Angooran limestone).
  number("bonded_particles.radius_min", D::length, std::nullopt,
         "smallest disk radius R_min (seed 004: 0.5 mm); radii "
         "are drawn uniformly in [R_min, R_max]");
  number("bonded_particles.radius_max", D::length, std::nullopt,
         "largest disk radius R_max (seed 004: 1 mm), at least "
         "R_min");
  number("bonded_particles.porosity", D::dimensionless, "0.16",
         "target 2D porosity n of the packing (sets the disk "
         "count; the assembly settles where it jams, ~0.16)");
  s.declare({"bonded_particles.seed",
             K::integer,
             D::dimensionless,
             "4",
             "random seed of the packing's radii and positions (the packing is cached by a hash of its inputs)",
             {}});
  text("bonded_particles.holes", "walls",
       "how holes enter the packing: walls, packed around rigid hole walls (smooth "
       "walls, a packing per hole layout); carved, the disks inside each hole deleted "
       "from a packing of the whole domain (PFC practice: one cached packing serves "
       "every layout of a study)",
       {"walls", "carved"});
  number("bonded_particles.packing_modulus", D::pressure, std::nullopt,
         "contact modulus during the packing's genesis (default: contact_modulus); it sets only the locked-in "
         "overlaps, so giving one value across a study or calibration lets one cached packing serve them all");
  number("bonded_particles.contact_modulus", D::pressure, "54 GPa",
         "effective modulus of the linear contacts E_c: "
         "k_n = 2 min(R_A,R_B) t E_c/(R_A+R_B) (Table 3)");
  number("bonded_particles.contact_stiffness_ratio", D::dimensionless, "1", "contact k_n/k_s (Table 3: 1)");
  number("bonded_particles.friction_coefficient", D::dimensionless, "0.7",
         "Coulomb friction coefficient mu between "
         "disks (Table 3: 0.7)");
  number("bonded_particles.bond_modulus", D::pressure, "54 GPa",
         "parallel-bond modulus E_bar: kn_bar = E_bar/(R_A+R_B) "
         "(Table 3)");
  number("bonded_particles.bond_stiffness_ratio", D::dimensionless, "1", "bond kn_bar/ks_bar (Table 3: 1)");
  number("bonded_particles.bond_radius_multiplier", D::dimensionless, "1",
         "lambda: bond half-width R_bar = lambda "
         "min(R_A, R_B)");
  number("bonded_particles.bond_tensile_strength", D::pressure, "4.9 MPa",
         "bond tensile strength sigma_c: breaks in "
         "tension when -F_n/A + |M| R_bar/I reaches it "
         "(Table 3)");
  number("bonded_particles.bond_shear_strength", D::pressure, "8 MPa",
         "bond shear strength c: breaks in shear when "
         "|F_s|/A reaches it (Table 3)");
  number("bonded_particles.damping", D::dimensionless, "0",
         "PFC local damping alpha in [0, 1): 0 for blasts (waves), "
         "0.7 for quasi-static loading");

  declare_joint_set_keys(s);

  for (const std::string_view side : boundary_side_names)
    text(std::string("boundary.") + std::string(side), "free",
         "condition on the " + std::string(side) + " side (non_reflecting = Lysmer–Kuhlemeyer dashpots)", boundary_choices());

  text("pressure[].name", std::nullopt, "name of the pressure history (used by hole.charge and load.pressure)");
  text("pressure[].shape", std::nullopt,
       "table: linear in time; exponential_pulse: 4 p_m (2^(-t/t_r) - 4^(-t/t_r)) "
       "(seed 001 eq. 6); power_exponential: P (b t/n)^n e^(n - b t), peak P at "
       "t = n/b (seed 000); step: linear ramp then constant",
       {std::begin(explosive::pressure_shape_names), std::end(explosive::pressure_shape_names)});
  s.declare({"pressure[].time", K::number_array, D::time, std::nullopt, "table: times, increasing", {}});
  // `value` is an array for a table and a single number for a step (a scalar reads as one entry).
  s.declare({"pressure[].value",
             K::number_array,
             D::pressure,
             std::nullopt,
             "table: pressures at those times; step: the final pressure",
             {}});
  number("pressure[].peak", D::pressure, std::nullopt, "exponential_pulse: peak p_m");
  number("pressure[].rise_time", D::time, std::nullopt, "exponential_pulse: time to peak t_r");
  number("pressure[].amplitude", D::pressure, std::nullopt, "power_exponential: PEAK pressure (P0 normalised to the peak)");
  number("pressure[].exponent", D::dimensionless, std::nullopt, "power_exponential: n");
  number("pressure[].decay_rate", D::frequency, std::nullopt, "power_exponential: b");
  number("pressure[].ramp_time", D::time, "0", "step: duration of the linear ramp");

  text("explosive.*.base", std::nullopt, "built-in explosive whose density and detonation velocity are the defaults");
  number("explosive.*.density", D::density, std::nullopt, "explosive density ρ_e");
  number("explosive.*.detonation_velocity", D::velocity, std::nullopt, "detonation velocity D");
  s.declare({"explosive.*.adiabatic_expansion",
             K::boolean,
             D::dimensionless,
             "false",
             "bonded particles: the wall pressure falls as the hole widens, p = p_pulse(t) min(1, (V0/V)^gamma) with V "
             "the hole's area from its lining disks' mean radial displacement (the products' adiabat, seed 001 eq. 7); "
             "false applies the pulse as given, whatever the hole does (seed 004)",
             {}});
  number("explosive.*.gamma", D::dimensionless, "3", "adiabatic exponent of the products γ (seed 001 eq. 3)");
  number("explosive.*.charge_diameter", D::length, std::nullopt,
         "charge diameter d_e (default: the hole diameter, fully coupled); decoupling (d_e/d_b)^(2γ), eq. 4");
  number("explosive.*.peak_factor", D::dimensionless, "11", "n in p_m = n p_gm (seed 001 eq. 5: 8 to 11)");
  number("explosive.*.rise_time", D::time, "25 us", "rise time t_r of the wall pulse (seed 001: 0.02-0.03 ms)");
  text("explosive.*.pulse", "seed001",
       "wall pulse: seed001, 4 p_m (2^(-t/t_r) - 4^(-t/t_r)) with p_m = n p_gm (eqs. "
       "5-6); seed004, P_max = 0.125 rho_e D^2 (d_e/d_b)^(2 gamma) (seed 004, 1 GPa "
       "for its ANFO), linear rise over t_r and linear fall over fall_time, no peak factor",
       {std::begin(explosive::wall_pulse_names), std::end(explosive::wall_pulse_names)});
  number("explosive.*.fall_time", D::time, std::nullopt,
         "pulse = \"seed004\": time of the linear fall from P_max to 0 "
         "(default: rise_time)");

  text("load[].boundary", std::nullopt, "side of the domain the pressure acts on",
       {std::begin(boundary_side_names), std::end(boundary_side_names)});
  text("load[].pressure", std::nullopt, "name of a [[pressure]]; positive pressure pushes into the rock");
  text("load[].direction", "normal",
       "normal: pressure; tangential: shear traction along the side, "
       "counter-clockwise around the domain",
       {"normal", "tangential"});

  // In-situ stress: compressive positive at this boundary (rock mechanics); Brisance itself is tension positive.
  number("in_situ.horizontal", D::pressure, std::nullopt,
         "in-situ horizontal stress sigma_h along x, COMPRESSIVE "
         "POSITIVE (\"30 MPa\" squeezes the rock)");
  number("in_situ.vertical", D::pressure, std::nullopt,
         "in-situ vertical stress sigma_v along y at the top of the "
         "domain, COMPRESSIVE POSITIVE");
  number("in_situ.shear", D::pressure, "0",
         "in-situ shear stress tau_xy in the same compressive-positive convention "
         "(the tension-positive sigma_xy is -tau_xy)");
  number("in_situ.vertical_gradient", D::stress_gradient, "0",
         "growth of sigma_v with depth below the top of the domain "
         "(e.g. rho g = 27 kPa/m), balanced by an equal downward "
         "body force kept on during the blast");
  text("in_situ.method", "static",
       "static: solve the equilibrium K u = f of the intact mesh directly (CHOLMOD), then confirm it by dynamic "
       "relaxation held for one transit L/c_p; relaxation: dynamic relaxation from rest alone (seed 001 section 2.3), "
       "which static falls back to when joints are already broken",
       {"static", "relaxation"});
  number("in_situ.velocity_ratio", D::dimensionless, "0.001",
         "psi of the relaxation criterion v_cr = psi "
         "min(sigma_1, sigma_2)/(rho c_p) (seed 001 eq. 9)");
  number("in_situ.ramp_time", D::time, std::nullopt,
         "time over which the boundary tractions rise linearly before "
         "they are held (default: 4 L/c_p, L the largest domain extent)");
  number("in_situ.max_time", D::time, std::nullopt,
         "relaxation time after which the run stops with exit code 3 if the "
         "speeds are still above v_cr (default: ramp_time + 200 L/c_p)");
  number("in_situ.damping_ratio", D::dimensionless, "1",
         "relaxation mass damping c = 2 xi omega_1 as a fraction xi "
         "of critical for the lowest-mode estimate omega_1 = pi c_s/(2 L)");
  s.declare({"in_situ.mass_scaling",
             K::boolean,
             D::dimensionless,
             "true",
             "relax with scaled masses: triangles faster than the area-weighted median critical step get "
             "heavier so that the fine mesh at holes steps like the far field; the static state is unchanged and the "
             "blast runs with the true masses",
             {}});

  number("run.end_time", D::time, std::nullopt, "simulated time");
  number("run.time_step_safety", D::dimensionless, "0.5", "time step as a fraction of the critical step");
  number("run.output_interval", D::time, std::nullopt, "time between field snapshots (default: end_time/20)");
  number("run.energy_interval", D::time, std::nullopt, "time between energy.csv rows (default: end_time/1000)");
  s.declare({"run.stop_at_arrest",
             K::boolean,
             D::dimensionless,
             "false",
             "end the run (before end_time, which stays the cap) once the cracks have stopped: no joint has "
             "broken for arrest_time since the last hole fired, and every hole's gas pressure is below the "
             "smallest in-situ principal stress there (atmospheric without [in_situ]); FDEM",
             {}});
  s.declare({"run.crack_frames",
             K::boolean,
             D::dimensionless,
             "false",
             "with fracture: also draw the crack map at every field snapshot, frames/cracks_NNNN.png (the frames of "
             "an animation of the cracks' growth, numbered as fields/fields_NNNN.vtu)",
             {}});
  number("run.arrest_time", D::time, "1 ms", "time without a new break after which the cracks count as arrested");
  number("run.probe_interval", D::time, std::nullopt,
         "time between probes.csv rows (default: end_time/1000; the peak "
         "velocities in summary.json see every step)");

  // Blast metrics of either engine (analysis/blast_metrics.hpp, docs/bonded_particles.md).
  number("gravity.g", D::acceleration, "9.81 m/s2",
         "[gravity]: the rock's weight, an acceleration g along -y on every node from the start of the blast (heave, "
         "throw and the muckpile: fragments fall back and stack on the floor); fdem only, not with [in_situ] (whose "
         "vertical_gradient stands for the overburden's weight)");
  text("blast.free_face", std::nullopt,
       "side that is the free face, the burden measured square to it (its [boundary] must be free; a rectangle's "
       "default: the free side nearest the charged holes; a polygon's must be named, e.g. \"face\")",
       {std::begin(polygon_side_names), std::end(polygon_side_names)});
  number("blast.powder_size", D::length, std::nullopt,
         "fragments of a smaller equivalent diameter sqrt(4 A/pi), A "
         "their rock area, are powder (default: 3 mean disk diameters, "
         "FDEM: 3 mean triangle sizes)");
  number("blast.oversize_size", D::length, std::nullopt,
         "fragments of a larger equivalent diameter are oversize "
         "(default: half the burden)");

  text("probe[].name", std::nullopt, "probe name (column prefix in probes.csv)");
  number("probe[].x", D::length, std::nullopt, "x of the material point");
  number("probe[].y", D::length, std::nullopt, "y of the material point");
  return s;
}

}  // namespace

const ParameterSchema& scenario_schema() {
  static const ParameterSchema schema = make_schema();
  return schema;
}

}  // namespace brisance::scenario
