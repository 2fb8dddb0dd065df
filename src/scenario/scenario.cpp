// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "mesh/mesh_jitter.hpp"
#include "mesh/radial_pattern.hpp"
#include "scenario/fdem_joints.hpp"
#include "scenario/porous_flow_setup.hpp"
#include "scenario/scenario_geometry.hpp"
#include "scenario/scenario_joints.hpp"

namespace brisance::scenario {
namespace {

explosive::PressureHistory read_pressure(const Section& p) {
  const std::string shape = p.string("shape");
  if (shape == explosive::TablePressure::key) {
    explosive::TablePressure table{p.numbers("time"), p.numbers("value")};
    if (table.time.empty() || table.time.size() != table.value.size())
      p.fail("value", fmt::format("'time' and 'value' need the same number of entries (got {} and {})", table.time.size(),
                                  table.value.size()));
    for (std::size_t i = 1; i < table.time.size(); ++i)
      if (!(table.time[i] > table.time[i - 1])) p.fail("time", "'time' must be strictly increasing");
    return table;
  }
  if (shape == explosive::ExponentialPulse::key) return explosive::ExponentialPulse{p.number("peak"), p.positive("rise_time")};
  if (shape == explosive::PowerExponentialPulse::key)
    return explosive::PowerExponentialPulse{p.number("amplitude"), p.positive("exponent"), p.positive("decay_rate")};
  const std::vector<double> value = p.numbers("value");
  if (value.size() != 1) p.fail("value", "a step pressure takes one 'value' (the final pressure)");
  const double ramp = p.number("ramp_time");
  if (ramp < 0.0) p.fail("ramp_time", "'ramp_time' must not be negative");
  return explosive::StepPressure{value[0], ramp};
}

explosive::ChapmanJouguetCharge read_explosive(const Section& e) {
  explosive::ChapmanJouguetCharge charge;
  if (auto base = e.optional_string("base")) {
    const auto entry = explosive::find_library_explosive(*base);
    if (!entry) {
      std::string names;
      for (const auto& known : explosive::explosive_library())
        names += fmt::format("{}{}", names.empty() ? "" : ", ", known.name);
      e.fail("base", fmt::format("unknown explosive '{}'; built-in explosives are: {}", *base, names));
    }
    charge.density = entry->density;
    charge.detonation_velocity = entry->detonation_velocity;
  }
  if (e.has("density") || charge.density == 0.0) charge.density = e.positive("density");
  if (e.has("detonation_velocity") || charge.detonation_velocity == 0.0)
    charge.detonation_velocity = e.positive("detonation_velocity");
  charge.gamma = e.positive("gamma");
  charge.adiabatic_expansion = e.boolean("adiabatic_expansion");
  charge.charge_diameter = e.optional_number("charge_diameter").value_or(0.0);
  charge.peak_factor = e.positive("peak_factor");
  charge.rise_time = e.positive("rise_time");
  const std::string pulse = e.string("pulse");
  charge.pulse = pulse == explosive::wall_pulse_names[1] ? explosive::WallPulse::seed004 : explosive::WallPulse::seed001;
  if (e.has("fall_time")) {
    if (charge.pulse != explosive::WallPulse::seed004) e.fail("fall_time", "'fall_time' applies to pulse = \"seed004\" only");
    charge.fall_time = e.positive("fall_time");
  }
  return charge;
}

/// The [bonded_particles] table, checked key by key, and the packing it makes checked against the
/// domain and the holes (a hole without room around it is reported at its [[hole]]).
BondedParticleSpec read_bonded_particles(const ScenarioDocument& document, const Scenario& scenario) {
  const Section b = document.section("bonded_particles");
  BondedParticleSpec spec;
  spec.radius_min = b.positive("radius_min");
  spec.radius_max = b.positive("radius_max");
  if (spec.radius_min > spec.radius_max)
    b.fail("radius_min",
           fmt::format("'radius_min' ({} m) must not exceed 'radius_max' ({} m)", spec.radius_min, spec.radius_max));
  spec.porosity = b.number("porosity");
  if (!(spec.porosity > 0.0 && spec.porosity < 1.0))
    b.fail("porosity", fmt::format("'porosity' must lie in (0, 1) (got {})", spec.porosity));
  const std::int64_t seed = b.integer("seed");
  if (seed < 0) b.fail("seed", "'seed' must not be negative");
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.carve_holes = b.string("holes") == "carved";
  if (b.has("packing_modulus")) spec.packing_modulus = b.positive("packing_modulus");
  dem::DemParameters& parameters = spec.parameters;
  parameters.contact.youngs_modulus = b.positive("contact_modulus");
  parameters.contact.stiffness_ratio = b.positive("contact_stiffness_ratio");
  parameters.contact.friction_coefficient = b.number("friction_coefficient");
  if (parameters.contact.friction_coefficient < 0.0)
    b.fail("friction_coefficient", "'friction_coefficient' must not be negative");
  parameters.bond.youngs_modulus = b.positive("bond_modulus");
  parameters.bond.stiffness_ratio = b.positive("bond_stiffness_ratio");
  parameters.bond.radius_multiplier = b.positive("bond_radius_multiplier");
  parameters.bond.tensile_strength = b.positive("bond_tensile_strength");
  parameters.bond.shear_strength = b.positive("bond_shear_strength");
  parameters.damping = b.number("damping");
  if (!(parameters.damping >= 0.0 && parameters.damping < 1.0))
    b.fail("damping", fmt::format("'damping' must lie in [0, 1) (got {})", parameters.damping));
  parameters.time_step_safety = scenario.run.time_step_safety;

  // The packing's own checks, hole by hole so that a hole without room is named.
  dem::PackingParameters packing = packing_parameters(scenario, spec);
  const std::vector<dem::PackingHole> holes = packing.holes;
  const auto hole_tables = document.array("hole");
  for (std::size_t h = 0; h <= holes.size(); ++h) {
    packing.holes.assign(holes.begin(), holes.begin() + static_cast<std::ptrdiff_t>(h));
    try {
      dem::validate(packing);
    } catch (const InputError& error) {
      if (h == 0) b.fail("radius_max", error.what());
      hole_tables[h - 1].fail("diameter", fmt::format("{} (hole '{}')", error.what(), scenario.holes[h - 1].geometry.name));
    }
  }
  return spec;
}

Scenario read_scenario(const ScenarioDocument& document, const std::filesystem::path& file) {
  Scenario scenario;
  scenario.file = file;
  const Section head = document.section("scenario");
  scenario.name = head.optional_string("name").value_or(file.stem().string());
  scenario.description = head.optional_string("description").value_or("");
  if (scenario.name.empty() || scenario.name.find_first_of("/\\") != std::string::npos)
    head.fail("name", "the scenario name must be non-empty and contain no slash");
  scenario.method =
      document.section("solver").string("method") == solver_method_names[1] ? SolverMethod::bonded_particles : SolverMethod::fdem;
  const bool particles = scenario.method == SolverMethod::bonded_particles;
  if (particles) {
    // The bonded-particle engine has no mesh, and its bonds are its fracture model.
    for (const char* name : {"mesh", "fracture"})
      if (document.has_section(name)) scenario.ignored.push_back(name);
    for (const char* key : {"youngs_modulus", "poisson_ratio", "plane", "damping"})
      if (document.section("rock").has(key)) scenario.ignored.push_back(std::string("rock.") + key);
    // What it does not model is an error rather than silently left out.
    const bool gas = document.has_section("gas") && document.section("gas").boolean("enabled");
    for (const char* name : {"gas", "in_situ"})
      if (document.has_section(name) && (gas || std::string_view(name) != "gas"))
        throw InputError(
            fmt::format("{}: [{}] is not modelled by [solver] method = \"bonded_particles\"; remove it "
                        "or use method = \"fdem\"",
                        document.section(name).where(""), name));
    for (const char* name : {"load", "probe"})
      if (const auto tables = document.array(name); !tables.empty())
        throw InputError(
            fmt::format("{}: [[{}]] is not supported by [solver] method = \"bonded_particles\"", tables.front().where(""), name));
  }

  // With a mesh file the domain's size comes from the file; [domain] then only names the shape.
  const bool from_file = !particles && document.section("mesh").optional_string("file").has_value();
  const Section domain = document.section("domain");
  const std::string shape = domain.string("shape");
  if (shape == "rectangle") {
    scenario.domain = {mesh::DomainShape::Kind::rectangle, from_file ? 0.0 : domain.positive("width"),
                       from_file ? 0.0 : domain.positive("height"), 0.0};
  } else if (shape == "disc") {
    scenario.domain = {mesh::DomainShape::Kind::disc, 0.0, 0.0, from_file ? 0.0 : domain.positive("diameter")};
  } else {
    scenario.domain = read_polygon(domain, from_file || particles);
  }

  std::set<std::string> hole_names;
  for (const Section& h : document.array("hole")) scenario.holes.push_back(read_hole(document, h, scenario, hole_names));

  scenario.joint_sets = read_joint_sets(document);
  // [fracture] on: cohesive joints between all triangles (FDEM only).
  const bool fractures = !particles && document.has_section("fracture") && document.section("fracture").boolean("enabled");
  check_joint_sets(document, particles, fractures, scenario.ignored);

  const Section m = document.section("mesh");
  if (!particles) {
    scenario.mesh.generator = m.string("generator");
    if (auto file_name = m.optional_string("file")) {
      scenario.mesh.file = file.parent_path() / *file_name;
    } else {
      scenario.mesh.sizing.size_max = m.positive("size_max");
      scenario.mesh.sizing.size_at_holes = m.has("size_at_holes") ? m.positive("size_at_holes") : scenario.mesh.sizing.size_max;
      if (scenario.mesh.sizing.size_at_holes > scenario.mesh.sizing.size_max)
        m.fail("size_at_holes", "'size_at_holes' must not exceed 'size_max'");
      if (m.has("size_far")) {
        scenario.mesh.sizing.size_far = m.positive("size_far");
        if (scenario.mesh.sizing.size_far < scenario.mesh.sizing.size_max)
          m.fail("size_far", "'size_far' must not be below 'size_max'");
        if (!m.has("refined_distance"))
          m.fail("size_far", "'size_far' needs 'refined_distance' (how far from the holes size_max holds)");
        scenario.mesh.sizing.refined_distance = m.number("refined_distance");
        if (scenario.mesh.sizing.refined_distance < 0.0) m.fail("refined_distance", "'refined_distance' must not be negative");
      }
    }
    const std::string algorithm = m.string("algorithm");
    scenario.mesh.sizing.algorithm = algorithm == "delaunay" ? 5 : algorithm == "meshadapt" ? 1 : 6;
    const std::string diagonal = m.string("diagonal");
    scenario.mesh.diagonal = diagonal == "right"         ? mesh::Diagonal::right
                             : diagonal == "alternating" ? mesh::Diagonal::alternating
                                                         : mesh::Diagonal::crossed_union_jack;
    if (scenario.mesh.generator == "structured" &&
        (scenario.domain.kind != mesh::DomainShape::Kind::rectangle || !scenario.holes.empty() || scenario.mesh.file))
      m.fail("generator", "a structured mesh needs a rectangle without holes and no mesh file");
    const bool generated = !scenario.mesh.file && scenario.mesh.generator == "gmsh";
    scenario.mesh.jitter = m.has("jitter") ? m.number("jitter") : (fractures && generated ? default_fracture_jitter : 0.0);
    if (!(scenario.mesh.jitter >= 0.0 && scenario.mesh.jitter < 1.0))
      m.fail("jitter",
             fmt::format("'jitter' is a fraction of the element size, at least 0 and below 1 (got {})", scenario.mesh.jitter));
    if (m.string("pattern") == "radial") {
      if (!generated || scenario.holes.empty())
        m.fail("pattern", "a radial pattern needs a gmsh mesh (no mesh file, not structured) and at least one hole");
      double largest = 0.0;
      for (const HoleSpec& hole : scenario.holes) largest = std::max(largest, hole.geometry.diameter);
      scenario.mesh.sizing.radial_radius = m.has("radial_radius") ? m.positive("radial_radius") : 10.0 * largest;
      for (const HoleSpec& hole : scenario.holes)
        if (scenario.mesh.sizing.radial_radius < 0.5 * hole.geometry.diameter + scenario.mesh.sizing.size_at_holes)
          m.fail("radial_radius", fmt::format("'radial_radius' must reach at least size_at_holes beyond the wall of hole '{}'",
                                              hole.geometry.name));
    } else if (m.has("radial_radius")) {
      m.fail("radial_radius", "'radial_radius' needs pattern = \"radial\"");
    }
    const std::int64_t mesh_seed = m.integer("seed");
    if (mesh_seed < 0) m.fail("seed", "'seed' must not be negative");
    scenario.mesh.seed = static_cast<std::uint64_t>(mesh_seed);
  }

  const Section rock = document.section("rock");
  scenario.rock.density = rock.positive("density");
  if (!particles) {
    scenario.rock.youngs_modulus = rock.positive("youngs_modulus");
    scenario.rock.poisson_ratio = rock.number("poisson_ratio");
    const std::string plane = rock.string("plane");  // one of the names (the schema's choices)
    scenario.rock.plane = static_cast<material::PlaneAssumption>(
        std::find(std::begin(material::plane_assumption_names), std::end(material::plane_assumption_names), plane) -
        std::begin(material::plane_assumption_names));
    if (scenario.rock.plane == material::PlaneAssumption::axisymmetric)
      for (const char* name : {"fracture", "gas", "in_situ"})
        if (document.has_section(name) && (std::string_view(name) == "in_situ" || document.section(name).boolean("enabled")))
          rock.fail("plane",
                    fmt::format("plane = \"axisymmetric\" models a continuum for now; [{}] is not supported with it", name));
    if (const auto problem = material::elastic_material_problem(scenario.rock); !problem.empty())
      rock.fail("poisson_ratio", std::string(problem));

    scenario.damping_ratio = rock.number("damping");
    if (scenario.damping_ratio < 0.0) rock.fail("damping", "'damping' must not be negative");
    if (rock.has("damping_length")) scenario.damping_length = rock.positive("damping_length");
  }

  if (document.has_section("gas") && document.section("gas").boolean("enabled")) {
    const Section g = document.section("gas");
    GasSpec gas;
    gas.front_speed = g.positive("front_speed");
    gas.porous_flow = g.string("model") == "porous_flow";
    if (gas.porous_flow) {
      if (!g.has("eddy_viscosity"))
        g.fail("model",
               "[gas] model = \"porous_flow\" needs 'eddy_viscosity' (the turbulent mu_t of seed 000 eqs. 3.6-3.7, "
               "e.g. \"0.1 Pa s\"; the seed gives no value)");
      gas.eddy_viscosity = g.positive("eddy_viscosity");
      if (g.has("cell_size")) gas.cell_size = g.positive("cell_size");
      gas.atmospheric_pressure = g.positive("atmospheric_pressure");
      gas.implicit = g.string("time_integration") == "implicit";
      gas.residual_aperture = g.number("residual_aperture");
      if (gas.residual_aperture < 0.0) g.fail("residual_aperture", "'residual_aperture' must not be negative");
    }
    scenario.gas = gas;
    scenario.locations["gas"] = g.where("enabled");
  }

  if (fractures) {
    const Section f = document.section("fracture");
    fracture::FractureParameters parameters;
    if (f.string("model") == "rankine") {
      // Seed 000: cracks form in the triangles; the joints are elastic glue until one is released.
      parameters.model = fracture::FractureModel::rankine;
      parameters.rankine.tensile_strength = f.positive("tensile_strength");
      parameters.rankine.fracture_energy = f.positive("fracture_energy_mode_i");
      parameters.rankine.length = f.string("characteristic_length") == "sqrt_area" ? fracture::CharacteristicLength::sqrt_area
                                                                                   : fracture::CharacteristicLength::projected;
      parameters.strength = {parameters.rankine.tensile_strength, parameters.rankine.tensile_strength, 0.0};
      parameters.constants.fracture_energy_mode_i = parameters.constants.fracture_energy_mode_ii =
          parameters.rankine.fracture_energy;
      for (const char* key : {"cohesion", "friction_angle", "fracture_energy_mode_ii", "softening"})
        if (f.has(key)) scenario.ignored.push_back(std::string("fracture.") + key);
    } else {
      parameters.strength = {f.positive("tensile_strength"), f.positive("cohesion"), std::tan(f.number("friction_angle"))};
      if (!(f.number("friction_angle") >= 0.0 && f.number("friction_angle") < M_PI / 2))
        f.fail("friction_angle", "'friction_angle' must lie in [0, 90) degrees");
      parameters.constants.fracture_energy_mode_i = f.positive("fracture_energy_mode_i");
      parameters.constants.fracture_energy_mode_ii = f.positive("fracture_energy_mode_ii");
      if (f.has("characteristic_length")) scenario.ignored.push_back("fracture.characteristic_length");
    }
    parameters.constants.normal_penalty = f.positive("joint_normal_penalty");
    parameters.constants.shear_penalty = f.positive("joint_shear_penalty");
    parameters.constants.curve =
        f.string("softening") == "linear" ? fracture::SofteningCurve::linear : fracture::SofteningCurve::munjiza;
    parameters.constants.softening_area = fracture::softening_integral(parameters.constants.curve);
    parameters.strength_variation = f.number("strength_variation");
    if (parameters.strength_variation < 0.0) f.fail("strength_variation", "'strength_variation' must not be negative");
    parameters.seed = static_cast<std::uint64_t>(f.integer("seed"));
    scenario.fracture = parameters;
    contact::ContactParameters contact;
    contact.penalty = f.positive("contact_penalty");
    contact.friction_angle = f.number("sliding_friction_angle");
    if (!(contact.friction_angle >= 0.0 && contact.friction_angle < M_PI / 2))
      f.fail("sliding_friction_angle", "'sliding_friction_angle' must lie in [0, 90) degrees");
    scenario.contact = contact;
  }

  const Section boundary = document.section("boundary");
  const auto domain_kind = scenario.domain.kind;
  const bool rectangle = domain_kind == mesh::DomainShape::Kind::rectangle;
  const std::vector<std::string>& polygon_sides = scenario.domain.side_names;
  for (const std::string_view side_view : boundary_side_names) {
    const std::string side(side_view);
    const bool rectangle_side = side == "left" || side == "right" || side == "top" || side == "bottom";
    const bool applies =
        scenario.mesh.file || (domain_kind == mesh::DomainShape::Kind::polygon
                                   ? std::find(polygon_sides.begin(), polygon_sides.end(), side) != polygon_sides.end()
                                   : (rectangle ? rectangle_side : side == "outer"));
    if (!applies) {
      if (boundary.has(side))
        boundary.fail(side, fmt::format("a {} has no '{}' side",
                                        rectangle                                      ? "rectangle"
                                        : domain_kind == mesh::DomainShape::Kind::disc ? "disc"
                                                                                       : "polygon with these 'sides'",
                                        side));
      continue;
    }
    const std::string condition = boundary.string(side);
    scenario.locations["boundary." + side] = boundary.where(side);
    const auto* found = std::find(std::begin(core::boundary_kind_names), std::end(core::boundary_kind_names), condition);
    scenario.boundaries.emplace_back(side, static_cast<core::BoundaryKind>(found - std::begin(core::boundary_kind_names)));
  }

  for (const Section& p : document.array("pressure")) {
    const std::string name = p.string("name");
    if (!scenario.pressures.emplace(name, read_pressure(p)).second)
      p.fail("name", fmt::format("a pressure named '{}' already exists", name));
  }
  for (const auto& [name, e] : document.named_tables("explosive")) {
    if (scenario.pressures.count(name)) e.fail("density", fmt::format("'{}' names both a [[pressure]] and an [explosive]", name));
    scenario.explosives.emplace(name, read_explosive(e));
  }
  for (const Section& l : document.array("load")) {
    LoadSpec load{l.string("boundary"), l.string("pressure"), l.string("direction") == "tangential"};
    if (!scenario.pressures.count(load.pressure)) l.fail("pressure", fmt::format("no [[pressure]] is named '{}'", load.pressure));
    scenario.loads.push_back(std::move(load));
  }
  for (const HoleSpec& hole : scenario.holes) {
    if (hole.charge.empty() || scenario.pressures.count(hole.charge) || scenario.explosives.count(hole.charge) ||
        explosive::find_library_explosive(hole.charge))
      continue;
    const auto holes = document.array("hole");
    const auto index = static_cast<std::size_t>(&hole - scenario.holes.data());
    holes[index].fail("charge",
                      fmt::format("'{}' is neither an [explosive.NAME], a built-in explosive nor a [[pressure]]", hole.charge));
  }

  if (document.has_section("in_situ")) {
    const Section s = document.section("in_situ");
    InSituSpec in_situ;
    in_situ.stress = {s.number("horizontal"), s.number("vertical"), s.number("shear"), s.number("vertical_gradient"), 0.0};
    in_situ.velocity_ratio = s.positive("velocity_ratio");
    if (s.has("ramp_time")) {
      in_situ.ramp_time = s.number("ramp_time");
      if (*in_situ.ramp_time < 0.0) s.fail("ramp_time", "'ramp_time' must not be negative");
    }
    if (s.has("max_time")) in_situ.max_time = s.positive("max_time");
    if (in_situ.ramp_time && in_situ.max_time && *in_situ.max_time <= *in_situ.ramp_time)
      s.fail("max_time", "'max_time' must exceed 'ramp_time'");
    in_situ.mass_scaling = s.boolean("mass_scaling");
    in_situ.static_solve = s.string("method") == "static";
    in_situ.damping_ratio = s.number("damping_ratio");
    if (in_situ.damping_ratio < 0.0) s.fail("damping_ratio", "'damping_ratio' must not be negative");
    scenario.locations["in_situ"] = s.where("horizontal");
    scenario.in_situ = in_situ;
  }

  const Section run = document.section("run");
  scenario.run.end_time = run.positive("end_time");
  scenario.run.time_step_safety = run.positive("time_step_safety");
  if (scenario.run.time_step_safety > 1.0) run.fail("time_step_safety", "'time_step_safety' must not exceed 1");
  scenario.run.output_interval = run.has("output_interval") ? run.positive("output_interval") : scenario.run.end_time / 20.0;
  scenario.run.energy_interval = run.has("energy_interval") ? run.positive("energy_interval") : scenario.run.end_time / 1000.0;
  scenario.run.probe_interval =
      run.has("probe_interval") ? run.positive("probe_interval") : scenario.run.end_time / default_probe_rows;
  scenario.run.stop_at_arrest = run.boolean("stop_at_arrest");
  scenario.run.arrest_time = run.positive("arrest_time");
  scenario.run.crack_frames = run.boolean("crack_frames");
  if (run.has("crack_frames") && (particles || !fractures)) scenario.ignored.push_back("run.crack_frames");  // no joints to draw
  if (scenario.run.stop_at_arrest && particles)
    run.fail("stop_at_arrest", "'stop_at_arrest' is read by [solver] method = \"fdem\" only (it watches joints and gas)");

  for (const Section& p : document.array("probe")) {
    const std::string name = p.string("name");
    // Two probes of one name would give probes.csv two columns of one name, and the summary one PPV.
    for (const analysis::Probe& earlier : scenario.probes)
      if (earlier.name == name) p.fail("name", fmt::format("probe name '{}' is used twice; probe names must be unique", name));
    scenario.probes.push_back({name, p.number("x"), p.number("y")});
    scenario.locations[p.path()] = p.where("x");
  }
  if (particles) {
    scenario.bonded_particles = read_bonded_particles(document, scenario);
    scenario.locations["bonded_particles"] = document.section("bonded_particles").where("radius_min");
    scenario.locations["solver.method"] = document.section("solver").where("method");
    for (const auto& [side, kind] : scenario.boundaries)
      if (kind == core::BoundaryKind::roller && !rectangle)
        boundary.fail(side,
                      "a roller on the outer circle of a disc is not supported by bonded_particles (use "
                      "fixed, free or non_reflecting)");
  }
  if (document.has_section("gravity")) {
    const Section gravity = document.section("gravity");
    scenario.gravity = gravity.positive("g");
    if (particles) gravity.fail("g", "[gravity] is modelled by [solver] method = \"fdem\" only");
    if (scenario.in_situ)
      gravity.fail("g", "[gravity] with [in_situ] is not supported yet: the in-situ vertical_gradient carries the rock's weight");
  }
  scenario.blast = read_blast_spec(document, scenario);
  scenario.toml_text = document.to_toml();
  return scenario;
}

}  // namespace

dem::PackingParameters packing_parameters(const Scenario& scenario, const BondedParticleSpec& spec) {
  dem::PackingParameters packing;
  const bool rectangle = scenario.domain.kind == mesh::DomainShape::Kind::rectangle;
  packing.shape = {rectangle ? dem::PackingShape::Kind::rectangle : dem::PackingShape::Kind::disc, scenario.domain.width,
                   scenario.domain.height, scenario.domain.diameter};
  for (const HoleSpec& hole : scenario.holes) packing.holes.push_back({hole.geometry.x, hole.geometry.y, hole.geometry.diameter});
  packing.radius_min = spec.radius_min;
  packing.radius_max = spec.radius_max;
  packing.porosity = spec.porosity;
  packing.density = scenario.rock.density;
  packing.contact_modulus = spec.packing_modulus.value_or(spec.parameters.contact.youngs_modulus);
  packing.seed = spec.seed;
  return packing;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return read_scenario(ScenarioDocument::load(file, scenario_schema(), overrides), file);
}

Scenario parse_scenario(std::string_view text, const std::string& name, const std::vector<std::string>& overrides) {
  return read_scenario(ScenarioDocument::parse(text, name, scenario_schema(), overrides), std::filesystem::path(name));
}

namespace {

mesh::TriangleMesh unjittered_mesh(const Scenario& scenario) {
  if (scenario.mesh.file) return mesh::read_gmsh_file(*scenario.mesh.file);
  if (scenario.mesh.generator == "structured") {
    const double size = scenario.mesh.sizing.size_max;
    const int nx = std::max(1, static_cast<int>(std::lround(scenario.domain.width / size)));
    const int ny = std::max(1, static_cast<int>(std::lround(scenario.domain.height / size)));
    return mesh::structured_rectangle(scenario.domain.width, scenario.domain.height, nx, ny, scenario.mesh.diagonal);
  }
  std::vector<mesh::Hole> holes;
  for (const HoleSpec& hole : scenario.holes) holes.push_back(hole.geometry);
  return mesh::generate_mesh(scenario.domain, holes, scenario.mesh.sizing);
}

}  // namespace

mesh::TriangleMesh build_mesh(const Scenario& scenario) {
  mesh::TriangleMesh mesh = unjittered_mesh(scenario);
  if (!(scenario.mesh.jitter > 0.0)) return mesh;
  // Radial zones keep their rings and rays: only the mesh beyond them is jittered.
  std::vector<std::uint8_t> pinned;
  if (scenario.mesh.sizing.radial_radius > 0.0) {
    pinned.assign(mesh.node_count(), 0);
    for (const HoleSpec& hole : scenario.holes) {
      const double outer =
          mesh::radial_zone(hole.geometry, scenario.mesh.sizing, scenario.mesh.sizing.radial_radius).ring_radius.back();
      for (std::size_t n = 0; n < mesh.node_count(); ++n)
        if (std::hypot(mesh.x[n] - hole.geometry.x, mesh.y[n] - hole.geometry.y) <= outer * (1.0 + 1e-9)) pinned[n] = 1;
    }
  }
  mesh::jitter_nodes(mesh, scenario.mesh.jitter, scenario.mesh.seed, mesh::default_jitter_angle_floor, pinned);
  return mesh;
}

std::optional<explosive::ChapmanJouguetCharge> resolve_charge(const Scenario& scenario, const HoleSpec& hole) {
  std::optional<explosive::ChapmanJouguetCharge> charge;
  if (auto user = scenario.explosives.find(hole.charge); user != scenario.explosives.end()) {
    charge = user->second;
  } else if (auto entry = explosive::find_library_explosive(hole.charge)) {
    charge = explosive::ChapmanJouguetCharge{};
    charge->density = entry->density;
    charge->detonation_velocity = entry->detonation_velocity;
  }
  if (charge) {
    charge->borehole_diameter = hole.geometry.diameter;
    if (charge->charge_diameter > hole.geometry.diameter)
      throw InputError(fmt::format("{}: hole '{}': the charge diameter {} m exceeds the hole diameter {} m",
                                   scenario.file.string(), hole.geometry.name, charge->charge_diameter, hole.geometry.diameter));
  }
  return charge;
}

namespace {

/// The charge column of a slot: from its bottom up (initiated at the bottom, or simultaneous) or
/// from the column's top down, at the hole's detonation_velocity or else its explosive's.
fdem::ChargeColumn charge_column(const Scenario& scenario, const HoleSpec& hole,
                                 const std::optional<explosive::ChapmanJouguetCharge>& charge) {
  fdem::ChargeColumn column;
  column.length = hole.column_length;
  column.origin_x = hole.geometry.x;
  column.origin_y = hole.geometry.bottom;
  if (hole.initiation == Initiation::top) {
    column.origin_y = hole.geometry.bottom + hole.column_length;
    column.direction_y = -1.0;
  }
  if (hole.initiation == Initiation::simultaneous) return column;
  column.detonation_velocity = hole.detonation_velocity > 0.0 ? hole.detonation_velocity
                               : charge                       ? charge->detonation_velocity
                                                              : 0.0;
  if (!(column.detonation_velocity > 0.0) && !hole.charge.empty())
    throw InputError(fmt::format(
        "{}: hole '{}': its charge '{}' is a [[pressure]] history without a detonation velocity; "
        "give the hole a 'detonation_velocity' or initiation = \"simultaneous\"",
        scenario.locations.at(fmt::format("hole[{}]", &hole - scenario.holes.data())), hole.geometry.name, hole.charge));
  return column;
}

}  // namespace

fdem::ModelSetup build_model(const Scenario& scenario, mesh::TriangleMesh mesh) {
  fdem::ModelSetup setup;
  setup.rock = scenario.rock;
  setup.damping_ratio = scenario.damping_ratio;
  setup.damping_length = scenario.damping_length;
  setup.gravity = scenario.gravity;
  setup.fracture = scenario.fracture;
  setup.contact = scenario.contact;
  auto check_group = [&mesh, &scenario](const std::string& group_name) {
    if (mesh.find_boundary(group_name) < 0)
      throw InputError(fmt::format("{}: the mesh has no boundary group '{}'", scenario.file.string(), group_name));
    return group_name;
  };
  for (const auto& [side, kind] : scenario.boundaries) {
    if (mesh.find_boundary(side) >= 0) {
      setup.boundaries.emplace_back(side, kind);
    } else if (kind != core::BoundaryKind::free) {
      throw InputError(fmt::format("{}: boundary '{}' is \"{}\" but the mesh has no boundary group of that name",
                                   scenario.locations.at("boundary." + side), side,
                                   core::boundary_kind_names[static_cast<int>(kind)]));
    }
  }
  std::optional<double> gas_gamma;
  if (scenario.gas) setup.gas = fdem::GasSetup{{}, {scenario.gas->front_speed, 3.0}, std::nullopt};
  for (const HoleSpec& hole : scenario.holes) {
    const auto charge = hole.charge.empty() ? std::nullopt : resolve_charge(scenario, hole);
    if (hole.charge.empty() && !scenario.gas) continue;
    // With gas, an uncharged (relief) hole gets a zero load so that gas reaching it presses its wall.
    fdem::PressureLoad load{check_group(hole.geometry.name), explosive::StepPressure{0.0, 0.0}, hole.delay};
    if (charge) {
      load.history = charge->wall_pulse();
    } else if (!hole.charge.empty()) {
      load.history = scenario.pressures.at(hole.charge);
    }
    const bool slot = hole.geometry.shape == mesh::Hole::Shape::slot;
    if (slot) load.column = charge_column(scenario, hole, charge);
    // A slot's products fill the whole hole, the empty part above a short column too: expanded
    // isentropically from the column (well mixed), ρ and p_gm fall by (V_column/V_hole) and its γ-th power.
    const double filled = slot ? hole.column_length / (hole.geometry.top - hole.geometry.bottom) : 1.0;
    // The products start to flow once the detonation has run the whole column.
    const double run_time =
        slot && load.column->detonation_velocity > 0.0 ? load.column->length / load.column->detonation_velocity : 0.0;
    if (setup.gas) {
      // Products of a Chapman–Jouguet charge at p_gm (eq. 4) start to flow once the pulse, past its
      // peak, has fallen to p_gm; a hole loaded by a [[pressure]] history releases no gas.
      gas::HoleCharge gas_charge{0.0, hole.delay, hole.liner};
      if (charge) {
        if (gas_gamma && *gas_gamma != charge->gamma)
          throw InputError(fmt::format("{}: hole '{}': all charges must share one gamma for the gas model (found {} and {})",
                                       scenario.locations.at("gas"), hole.geometry.name, *gas_gamma, charge->gamma));
        gas_gamma = charge->gamma;
        gas_charge.fill_pressure = charge->borehole_pressure() * std::pow(filled, charge->gamma);
        gas_charge.start_time = hole.delay + explosive::time_to_fall_below(load.history, charge->borehole_pressure()) + run_time;
      }
      // The products' density in the hole: the charge's mass over the hole's area.
      const double fill_density = charge ? charge->fill_density() * filled : 0.0;
      setup.gas->holes.push_back({load.boundary, gas_charge, fill_density});
    }
    setup.loads.push_back(std::move(load));
  }
  if (setup.gas && gas_gamma) setup.gas->parameters.adiabatic_exponent = *gas_gamma;
  if (setup.gas && scenario.gas->porous_flow)
    setup.gas->porous_flow = porous_flow_parameters(scenario, mesh, setup.gas->holes, gas_gamma.value_or(3.0));
  if (setup.gas && (!setup.fracture || !setup.contact))
    throw InputError(fmt::format("{}: [gas] needs [fracture] (with its contact keys): the gas flows through broken joints",
                                 scenario.locations.at("gas")));
  for (const LoadSpec& load : scenario.loads)
    setup.loads.push_back({check_group(load.boundary), scenario.pressures.at(load.pressure), 0.0, load.tangential});
  // [[joint_set]]: the cohesive joints along the traces keep their sets' strength factors; the
  // open ones (factor 0) are broken once the solver exists (scenario/fdem_joints.hpp, apply_fdem_joint_sets).
  if (!scenario.joint_sets.empty() && setup.fracture)
    setup.fracture->joint_strength_factor = fdem_joint_network(scenario, mesh).strength_factor;
  setup.mesh = std::move(mesh);
  return setup;
}

}  // namespace brisance::scenario
