// SPDX-License-Identifier: GPL-3.0-or-later
/// The numerical laboratory tests: specimens between platens, the loading loop, and the
/// reduction of the platen forces to E, ν, UCS and BTS (seed 001 section 3; catalogue F2, F3).
#include "labtest/calibration.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/random.hpp"
#include "fdem/solver.hpp"
#include "mesh/mesh_generator.hpp"
#include "output/fracture_output.hpp"
#include "output/progress.hpp"

namespace brisance::labtest {

namespace {

/// Appends `part` to `into`, shifted by (dx, dy): its nodes and triangles get new indices (separate
/// node sets, so no joints tie the parts together), and its boundary groups are renamed by
/// `rename` (group name → new name; groups with the same new name merge).
void append_mesh(mesh::TriangleMesh& into, const mesh::TriangleMesh& part, double dx, double dy,
                 const std::function<std::string(const std::string&)>& rename) {
  const auto offset = static_cast<std::int32_t>(into.node_count());
  for (std::size_t i = 0; i < part.node_count(); ++i) {
    into.x.push_back(part.x[i] + dx);
    into.y.push_back(part.y[i] + dy);
  }
  for (const auto& t : part.triangles) into.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  std::vector<std::int32_t> group_index(part.boundary_names.size());
  for (std::size_t g = 0; g < part.boundary_names.size(); ++g) {
    const std::string name = rename(part.boundary_names[g]);
    std::int32_t found = into.find_boundary(name);
    if (found < 0) {
      found = static_cast<std::int32_t>(into.boundary_names.size());
      into.boundary_names.push_back(name);
    }
    group_index[g] = found;
  }
  for (std::size_t e = 0; e < part.boundary_edges.size(); ++e) {
    into.boundary_edges.push_back({part.boundary_edges[e][0] + offset, part.boundary_edges[e][1] + offset});
    into.boundary_edge_group.push_back(group_index[static_cast<std::size_t>(part.boundary_edge_group[e])]);
  }
}

/// Smallest interior angle of a triangle [rad]; negative when it is clockwise (inverted).
double smallest_angle(const mesh::TriangleMesh& mesh, const std::array<std::int32_t, 3>& t) {
  double smallest = M_PI;
  for (int k = 0; k < 3; ++k) {
    const std::int32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
    const double ux = mesh.x[b] - mesh.x[a], uy = mesh.y[b] - mesh.y[a];
    const double vx = mesh.x[c] - mesh.x[a], vy = mesh.y[c] - mesh.y[a];
    const double cross = ux * vy - uy * vx;
    if (cross <= 0.0) return -1.0;
    smallest = std::min(smallest, std::atan2(cross, ux * vx + uy * vy));
  }
  return smallest;
}

}  // namespace

void perturb_interior_nodes(mesh::TriangleMesh& mesh, double amplitude, std::uint64_t seed) {
  if (!(amplitude > 0.0)) return;
  std::vector<char> on_boundary(mesh.node_count(), 0);
  for (const auto& edge : mesh.boundary_edges) on_boundary[edge[0]] = on_boundary[edge[1]] = 1;
  std::vector<std::vector<std::int32_t>> around(mesh.node_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (const std::int32_t n : mesh.triangles[t]) around[n].push_back(static_cast<std::int32_t>(t));
  // Keep every triangle well shaped: a CST's accuracy and the time step both degrade with its
  // smallest angle, and a Frontal-Delaunay mesh starts near 60°.
  const double minimum_angle = 25.0 * M_PI / 180.0;
  SplitMixUnit random(seed);
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    // Uniform in a disc of radius `amplitude` (the square root spreads the radius by area).
    const double radius = amplitude * std::sqrt(random.next()), angle = 2.0 * M_PI * random.next();
    if (on_boundary[n]) continue;
    const double old_x = mesh.x[n], old_y = mesh.y[n];
    mesh.x[n] += radius * std::cos(angle);
    mesh.y[n] += radius * std::sin(angle);
    for (const std::int32_t t : around[n])
      if (smallest_angle(mesh, mesh.triangles[static_cast<std::size_t>(t)]) < minimum_angle) {
        mesh.x[n] = old_x, mesh.y[n] = old_y;  // rejected: this node keeps its place
        break;
      }
  }
}

namespace {

/// A sample mesh plus a platen above and below it, as a LabSpecimen.
LabSpecimen make_specimen(const scenario::Scenario& scenario, const LabTestOptions& options, const mesh::TriangleMesh& sample,
                          double platen_width, std::optional<contact::ContactParameters> contact) {
  const double h = options.element_size;
  if (!(options.loading_speed > 0.0))
    throw InputError(fmt::format("calibrate: the loading speed must be positive (got {})", options.loading_speed));
  LabSpecimen specimen;
  mesh::TriangleMesh& merged = specimen.setup.mesh;
  append_mesh(merged, sample, 0.0, 0.0, [](const std::string& name) { return "sample_" + name; });
  specimen.sample_triangles = merged.triangle_count();
  const double top = *std::max_element(sample.y.begin(), sample.y.end());
  const double bottom = *std::min_element(sample.y.begin(), sample.y.end());
  // One row of h-sized cells: the platens move rigidly, so their own stiffness never matters,
  // and cells of the sample's size keep the contact pairs and the time step like the sample's.
  const int cells = std::max(2, static_cast<int>(std::lround(platen_width / h)));
  const mesh::TriangleMesh platen = mesh::structured_rectangle(platen_width, h, cells, 1, mesh::Diagonal::alternating);
  const std::size_t first_top = merged.triangle_count();
  append_mesh(merged, platen, 0.0, top + 0.5 * h, [](const std::string&) { return std::string("platen_top"); });
  const std::size_t first_bottom = merged.triangle_count();
  append_mesh(merged, platen, 0.0, bottom - 0.5 * h, [](const std::string&) { return std::string("platen_bottom"); });

  fdem::ModelSetup& setup = specimen.setup;
  setup.rock = scenario.rock;
  setup.damping_ratio = scenario.damping_ratio;
  setup.fracture = scenario.fracture;
  setup.contact = contact ? contact : scenario.contact;
  if (!setup.contact)
    throw InputError("calibrate: the platens need contact; give [fracture] contact_penalty and sliding_friction_angle");
  fdem::KinematicBody top_body{"platen_top", {}, 0.0, -0.5 * options.loading_speed};
  fdem::KinematicBody bottom_body{"platen_bottom", {}, 0.0, 0.5 * options.loading_speed};
  for (std::size_t t = first_top; t < first_bottom; ++t) top_body.triangles.push_back(static_cast<std::int32_t>(t));
  for (std::size_t t = first_bottom; t < merged.triangle_count(); ++t)
    bottom_body.triangles.push_back(static_cast<std::int32_t>(t));
  setup.kinematic_bodies = {std::move(top_body), std::move(bottom_body)};
  return specimen;
}

/// Nodes of a boundary group of the solver's (split) mesh.
std::vector<std::int32_t> group_nodes(const fdem::Solver& solver, const std::string& name) {
  const mesh::TriangleMesh& mesh = solver.setup().mesh;
  const std::int32_t group = mesh.find_boundary(name);
  std::vector<std::int32_t> nodes;
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e)
    if (mesh.boundary_edge_group[e] == group)
      nodes.insert(nodes.end(), mesh.boundary_edges[e].begin(), mesh.boundary_edges[e].end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

/// Mean displacement component of a node set (x when `along_x`, else y) [m].
double mean_displacement(const fdem::NodeArrays& nodes, const std::vector<std::int32_t>& set, bool along_x) {
  double sum = 0.0;
  for (const std::int32_t i : set) sum += along_x ? nodes.x[i] - nodes.x0[i] : nodes.y[i] - nodes.y0[i];
  return set.empty() ? 0.0 : sum / static_cast<double>(set.size());
}

/// What the loading loop recorded: the curve, its peak force [N/m] and row, and the cost.
struct LoadingRun {
  LabCurve curve;
  double peak_force = 0.0;
  std::size_t peak_row = 0;
  RunCost cost;
};

/// The platen loading loop shared by both tests: steps until the load has dropped below
/// stop_fraction of its peak or the closing reaches `maximum_closing` [m], and records one curve
/// row per interval (forces averaged over the interval's steps, because a penalty contact force
/// chatters from step to step while its mean is smooth). `length` [m] is the sample's loaded
/// length (H or D); `sample_row` fills the test's own columns.
LoadingRun load_to_failure(fdem::Solver& solver, const scenario::Scenario& scenario, const LabTestOptions& options, double length,
                           double maximum_closing, const std::function<void(LabCurve&)>& sample_row) {
  const double minimum_closing = 2e-4 * length;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const auto start = std::chrono::steady_clock::now();
  solver.set_time_step(scenario.run.time_step_safety * solver.stable_time_step().critical);
  const double dt = solver.time_step();
  const double end_time = maximum_closing / options.loading_speed;
  const auto total_steps = static_cast<std::int64_t>(std::ceil(end_time / dt));
  const std::int64_t interval = std::max<std::int64_t>(1, total_steps / std::max(1, options.curve_rows));
  LoadingRun run;
  output::ProgressLine progress(options.progress, end_time);
  double force_sum = 0.0;
  std::int64_t in_interval = 0;
  while (solver.step_count() < total_steps) {
    solver.step();
    const auto& forces = solver.body_forces();
    // The sample pushes the top platen up and the bottom one down: compression is positive.
    force_sum += 0.5 * (forces[0][1] - forces[1][1]);
    if (++in_interval < interval) continue;
    run.curve.time.push_back(solver.time());
    run.curve.displacement.push_back(options.loading_speed * solver.time());
    run.curve.force.push_back(force_sum / static_cast<double>(in_interval));
    sample_row(run.curve);
    force_sum = 0.0;
    in_interval = 0;
    const double force = run.curve.force.back();
    if (force > run.peak_force) run.peak_force = force, run.peak_row = run.curve.force.size() - 1;
    progress.update(solver.time(), solver.step_count());
    // Past the peak once the load has fallen to the set fraction of it: the sample has failed.
    // Not in the first 0.02 % of closing, where the platens are still seating and a ringing
    // load could dip below a tiny early peak (rock fails at ten times that strain or more).
    if (run.curve.displacement.back() > minimum_closing && force < options.stop_fraction * run.peak_force) break;
  }
  progress.finish();
  run.cost.steps = solver.step_count();
  run.cost.time_step = dt;
  run.cost.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace

double brazilian_tensile_strength(double peak_force, double diameter, double thickness) {
  return 2.0 * peak_force / (M_PI * diameter * thickness);
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& use) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  LineFit fit;
  const std::size_t count = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (!use.empty() && !use[i]) continue;
    sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
    ++fit.points;
  }
  const double n = fit.points;
  const double spread = n * sxx - sx * sx;
  if (fit.points < 2 || !(spread > 0.0)) {
    fit.slope = fit.intercept = std::numeric_limits<double>::quiet_NaN();
    return fit;
  }
  fit.slope = (n * sxy - sx * sy) / spread;
  fit.intercept = (sy - fit.slope * sx) / n;
  return fit;
}

BreakCounts count_breaks(const fracture::JointSet& joints) {
  BreakCounts counts;
  for (const fracture::BreakRecord& record : joints.breaks) {
    switch (record.mode) {
      case fracture::FractureMode::mode_i: ++counts.mode_i; break;
      case fracture::FractureMode::mode_ii: ++counts.mode_ii; break;
      case fracture::FractureMode::mixed: ++counts.mixed; break;
    }
    counts.length += joints.length[static_cast<std::size_t>(record.joint)];
  }
  for (const fracture::CohesiveState& point : joints.state)
    counts.work_opening += point.work_opening, counts.work_slip += point.work_slip;
  return counts;
}

SplitMeasures split_measures(const fracture::JointSet& joints, double diameter) {
  SplitMeasures measures;
  double central = 0.0, band = 0.0;
  double weight = 0.0, mx = 0.0, my = 0.0;
  for (const fracture::BreakRecord& record : joints.breaks) {
    const double length = joints.length[static_cast<std::size_t>(record.joint)];
    // The central band |y| < 0.3 D leaves out the crushed wedges under the platens, which break
    // whatever the failure mode; inside it a diametral split puts its cracks at |x| < 0.15 D.
    if (std::abs(record.y) < 0.3 * diameter) {
      band += length;
      if (std::abs(record.x) < 0.15 * diameter) central += length;
    }
    weight += length, mx += length * record.x, my += length * record.y;
  }
  measures.diametral_fraction = band > 0.0 ? central / band : 0.0;
  if (weight <= 0.0) return measures;
  mx /= weight, my /= weight;
  double cxx = 0.0, cyy = 0.0, cxy = 0.0;
  for (const fracture::BreakRecord& record : joints.breaks) {
    const double length = joints.length[static_cast<std::size_t>(record.joint)];
    const double dx = record.x - mx, dy = record.y - my;
    cxx += length * dx * dx, cyy += length * dy * dy, cxy += length * dx * dy;
  }
  // Principal axes of the 2×2 second moment: angle ½ atan2(2 c_xy, c_xx − c_yy) of the major axis.
  double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  if (angle < 0.0) angle += M_PI;
  const double mean = 0.5 * (cxx + cyy), radius = std::hypot(0.5 * (cxx - cyy), cxy);
  const double major = mean + radius, minor = mean - radius;
  measures.crack_angle = angle;
  measures.crack_elongation = minor > 0.0 ? std::sqrt(major / minor) : std::numeric_limits<double>::infinity();
  return measures;
}

bool is_seed_001_rock(const scenario::Scenario& scenario) {
  auto near = [](double value, double reference) { return std::abs(value - reference) <= 1e-3 * std::abs(reference); };
  const bool rock =
      near(scenario.rock.youngs_modulus, 18e9) && near(scenario.rock.poisson_ratio, 0.17) && near(scenario.rock.density, 2825.0);
  if (!rock || !scenario.fracture) return false;
  return near(scenario.fracture->strength.tensile_strength, 6e6) && near(scenario.fracture->strength.cohesion, 19e6);
}

LabSpecimen make_uniaxial_specimen(const scenario::Scenario& scenario, const LabTestOptions& options,
                                   std::optional<contact::ContactParameters> contact) {
  const mesh::DomainShape domain{mesh::DomainShape::Kind::rectangle, options.sample_width, options.sample_height, 0.0};
  mesh::TriangleMesh sample = mesh::generate_mesh(domain, {}, {options.element_size, options.element_size});
  perturb_interior_nodes(sample, options.ucs_mesh_perturbation * options.element_size, options.mesh_seed);
  // 1.2 W: the sample widens under load and sheds fragments sideways; its ends must stay on the platens.
  return make_specimen(scenario, options, sample, 1.2 * options.sample_width, contact);
}

LabSpecimen make_brazilian_specimen(const scenario::Scenario& scenario, const LabTestOptions& options,
                                    std::optional<contact::ContactParameters> contact) {
  const mesh::DomainShape domain{mesh::DomainShape::Kind::disc, 0.0, 0.0, options.disc_diameter};
  mesh::TriangleMesh sample = mesh::generate_mesh(domain, {}, {options.element_size, options.element_size});
  perturb_interior_nodes(sample, options.brazilian_mesh_perturbation * options.element_size, options.mesh_seed);
  // Flat platens (no curved jaws, as in seed 001 Fig. 4): the contact flattens over a few
  // elements, and 0.6 D covers it and the halves' spreading after the split.
  return make_specimen(scenario, options, sample, 0.6 * options.disc_diameter, contact);
}

UniaxialResult run_uniaxial_test(const scenario::Scenario& scenario, const LabTestOptions& options) {
  return run_uniaxial_test(make_uniaxial_specimen(scenario, options), scenario, options);
}

UniaxialResult run_uniaxial_test(LabSpecimen specimen, const scenario::Scenario& scenario, const LabTestOptions& options) {
  const double width = options.sample_width, height = options.sample_height;
  const std::size_t sample_triangles = specimen.sample_triangles;
  fdem::Solver solver(std::move(specimen.setup));
  const std::vector<std::int32_t> top = group_nodes(solver, "sample_top"), bottom = group_nodes(solver, "sample_bottom");
  // Lateral strain at mid-height (|y| ≤ H/4), as a gauge would read it: near the ends the platen
  // friction holds the sample back (barrelling), which is not the material's Poisson effect.
  auto middle = [&](std::vector<std::int32_t> set) {
    std::erase_if(set, [&](std::int32_t i) { return std::abs(solver.nodes().y0[i]) > 0.25 * height; });
    return set;
  };
  const std::vector<std::int32_t> left = middle(group_nodes(solver, "sample_left"));
  const std::vector<std::int32_t> right = middle(group_nodes(solver, "sample_right"));
  // Start the sample in its steady compression ε̇ = v/H (and the matching lateral rate) rather
  // than at rest: a sample at rest hit by the platens rings with a stress wave of ρ c v/2 for
  // many transit times, which the start of the curve would show.
  {
    const double nu = scenario.rock.poisson_ratio;
    const double lateral = scenario.rock.plane == material::PlaneAssumption::strain ? nu / (1.0 - nu) : nu;
    const double rate = options.loading_speed / height;
    fdem::NodeArrays& nodes = solver.nodes();
    std::vector<char> kinematic(nodes.size(), 0);
    for (std::size_t t = sample_triangles; t < solver.triangles().size(); ++t)
      for (const std::int32_t n : solver.triangles()[t]) kinematic[n] = 1;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (!kinematic[i]) nodes.vy[i] = -rate * nodes.y0[i], nodes.vx[i] = lateral * rate * nodes.x0[i];
  }
  // The strain is measured on the sample's own end faces, not from the platens, so that the
  // compliance of the platen–sample penalty contact (a numerical spring, ~h/p per face) stays out of E.
  auto sample_row = [&](LabCurve& curve) {
    const fdem::NodeArrays& nodes = solver.nodes();
    curve.axial_strain.push_back((mean_displacement(nodes, bottom, false) - mean_displacement(nodes, top, false)) / height);
    curve.lateral_strain.push_back((mean_displacement(nodes, left, true) - mean_displacement(nodes, right, true)) / width);
  };
  LoadingRun run = load_to_failure(solver, scenario, options, height, options.maximum_axial_strain * height, sample_row);

  UniaxialResult result;
  result.curve = std::move(run.curve);
  std::vector<double> stress(result.curve.force.size());
  for (std::size_t i = 0; i < stress.size(); ++i) stress[i] = result.curve.force[i] / width;
  result.strength = run.peak_force / width;
  result.strain_at_peak = result.curve.axial_strain.empty() ? 0.0 : result.curve.axial_strain[run.peak_row];
  std::vector<bool> window(stress.size(), false);
  for (std::size_t i = 0; i <= run.peak_row && i < stress.size(); ++i)
    window[i] = stress[i] >= options.fit_from * result.strength && stress[i] <= options.fit_to * result.strength;
  const LineFit modulus = fit_line(result.curve.axial_strain, stress, window);
  const LineFit lateral = fit_line(result.curve.axial_strain, result.curve.lateral_strain, window);
  result.fit_rows = modulus.points;
  result.apparent_modulus = modulus.slope;
  // Compression-positive strains: the widening is a negative lateral strain, so ν_a = −dε_lat/dε_axial.
  result.apparent_poisson_ratio = -lateral.slope;
  if (scenario.rock.plane == material::PlaneAssumption::strain) {
    result.poisson_ratio = result.apparent_poisson_ratio / (1.0 + result.apparent_poisson_ratio);
    result.youngs_modulus = result.apparent_modulus * (1.0 - result.poisson_ratio * result.poisson_ratio);
  } else {
    result.poisson_ratio = result.apparent_poisson_ratio;
    result.youngs_modulus = result.apparent_modulus;
  }
  result.breaks = count_breaks(solver.joints());
  result.cost = run.cost;
  result.cost.triangles = sample_triangles;
  if (!options.output_folder.empty()) {
    write_uniaxial_outputs(result, scenario, options);
    if (solver.has_joints())
      output::write_cracks_png(
          solver, fmt::format("UCS test, h = {:g} mm: {} broken joints", 1e3 * options.element_size, result.breaks.total()),
          options.output_folder / "ucs_cracks.png");
  }
  return result;
}

BrazilianResult run_brazilian_test(const scenario::Scenario& scenario, const LabTestOptions& options) {
  LabSpecimen specimen = make_brazilian_specimen(scenario, options);
  const std::size_t sample_triangles = specimen.sample_triangles;
  fdem::Solver solver(std::move(specimen.setup));
  // The disc starts at rest: its contact with a flat platen is a point whose stiffness grows
  // from zero as it flattens, so the platens pick it up gently and no uniform start field fits.
  LoadingRun run = load_to_failure(solver, scenario, options, options.disc_diameter,
                                   options.maximum_disc_strain * options.disc_diameter, [](LabCurve&) {});
  BrazilianResult result;
  result.curve = std::move(run.curve);
  result.peak_force = run.peak_force;
  result.tensile_strength = brazilian_tensile_strength(run.peak_force, options.disc_diameter);
  result.displacement_at_peak = result.curve.displacement.empty() ? 0.0 : result.curve.displacement[run.peak_row];
  const SplitMeasures split = split_measures(solver.joints(), options.disc_diameter);
  result.diametral_fraction = split.diametral_fraction;
  result.crack_angle = split.crack_angle;
  result.crack_elongation = split.crack_elongation;
  result.breaks = count_breaks(solver.joints());
  result.cost = run.cost;
  result.cost.triangles = sample_triangles;
  if (!options.output_folder.empty()) {
    write_brazilian_outputs(result, scenario, options);
    if (solver.has_joints())
      output::write_cracks_png(
          solver, fmt::format("Brazilian test, h = {:g} mm: {} broken joints", 1e3 * options.element_size, result.breaks.total()),
          options.output_folder / "brazilian_cracks.png");
  }
  return result;
}

LabTestResult run_lab_tests(const scenario::Scenario& scenario, const LabTestOptions& options, LabTestSelection tests) {
  LabTestResult result;
  if (!options.output_folder.empty()) std::filesystem::create_directories(options.output_folder);
  if (tests.uniaxial) result.uniaxial = run_uniaxial_test(scenario, options);
  if (tests.brazilian) result.brazilian = run_brazilian_test(scenario, options);
  return result;
}

}  // namespace brisance::labtest
