// SPDX-License-Identifier: GPL-3.0-or-later
/// Graded meshes of a rectangle or disc with circular holes by Gmsh, and reading Gmsh files.
#include <fmt/format.h>
#include <gmsh.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <mutex>
#include <numbers>
#include <unordered_map>

#include "core/error.hpp"
#include "mesh/mesh_generator.hpp"
#include "mesh/radial_pattern.hpp"

namespace brisance::mesh {
namespace {

/// Estimated triangle count above which a request is taken for a unit mistake, not a mesh.
constexpr double max_estimated_triangles = 5.0e7;

/// Gmsh keeps one process-wide state, so at most one session may exist at a time.
std::mutex& gmsh_mutex() {
  static std::mutex mutex;
  return mutex;
}

/// One Gmsh session (initialize … finalize), quiet, single-threaded and reproducible.
/// Construct only while holding gmsh_mutex(). Gmsh applies General.NumThreads through
/// omp_set_num_threads, which would leave the whole run on one thread: the session restores the
/// caller's OpenMP thread count when it ends.
class GmshSession {
public:
  GmshSession() : caller_threads_(omp_get_max_threads()) {
    gmsh::initialize(0, nullptr, false);  // no user gmshrc: results must not depend on it
    try {
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::option::setNumber("General.Verbosity", 1);
      gmsh::option::setNumber("General.NumThreads", 1);
      gmsh::option::setNumber("Mesh.RandomSeed", 1);
      gmsh::option::setNumber("Mesh.RandomFactor", 1e-9);
    } catch (...) {
      gmsh::finalize();
      throw;
    }
  }
  ~GmshSession() {
    try {
      gmsh::finalize();
    } catch (...) {  // a destructor must not throw; nothing useful to do here
    }
    omp_set_num_threads(caller_threads_);
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

private:
  int caller_threads_;
};

/// Maps Gmsh node tags to their position in the getNodes arrays.
class NodeTagIndex {
public:
  explicit NodeTagIndex(const std::vector<std::size_t>& tags) {
    const std::size_t max_tag = tags.empty() ? 0 : *std::max_element(tags.begin(), tags.end());
    // Gmsh numbers nodes densely; fall back to a hash map for sparse numbering in foreign files.
    dense_ = max_tag <= 4 * tags.size() + 1024;
    if (dense_) {
      positions_.assign(max_tag + 1, -1);
      for (std::size_t i = 0; i < tags.size(); ++i) positions_[tags[i]] = static_cast<std::int64_t>(i);
    } else {
      sparse_.reserve(tags.size());
      for (std::size_t i = 0; i < tags.size(); ++i) sparse_[tags[i]] = static_cast<std::int64_t>(i);
    }
  }

  /// Position of `tag`, or −1 when the file defines no such node.
  std::int64_t find(std::size_t tag) const {
    if (dense_) return tag < positions_.size() ? positions_[tag] : -1;
    const auto found = sparse_.find(tag);
    return found == sparse_.end() ? -1 : found->second;
  }

private:
  bool dense_ = true;
  std::vector<std::int64_t> positions_;
  std::unordered_map<std::size_t, std::int64_t> sparse_;
};

/// Throws InputError unless every element type in `types` is `wanted` (linear triangle or line).
void require_linear(const std::vector<int>& types, int wanted, const std::string& source) {
  for (const int type : types) {
    if (type == wanted) continue;
    std::string name;
    int dim = 0, order = 0, node_count = 0, primary_count = 0;
    std::vector<double> local_coordinates;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, node_count, local_coordinates, primary_count);
    throw InputError(
        fmt::format("{}: holds {} elements (Gmsh type {}, order {}); only linear 3-node triangles and "
                    "2-node boundary lines are supported",
                    source, name, type, order));
  }
}

/// Converts the mesh of the current Gmsh model into a TriangleMesh: triangles of every 2D
/// entity, nodes used by them numbered compactly, boundary groups from the 1D physical groups.
TriangleMesh extract_model_mesh(const std::string& source) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, -1);
  require_linear(types, 2, source);
  std::size_t triangle_count = 0;
  for (const auto& tags : element_tags) triangle_count += tags.size();
  if (triangle_count == 0) throw InputError(fmt::format("{}: holds no triangles", source));
  if (triangle_count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw InputError(fmt::format("{}: {} triangles is too many for 32-bit indices", source, triangle_count));

  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(node_tags, coordinates, parametric, -1, -1, false, false);
  const NodeTagIndex tag_index(node_tags);

  TriangleMesh mesh;
  std::vector<std::int32_t> compact(node_tags.size(), -1);  // per getNodes position
  double extent = 0.0, max_abs_z = 0.0;
  // Only nodes used by triangles are kept (Gmsh also returns e.g. circle centre points).
  const auto triangle_node = [&](std::size_t tag) {
    const std::int64_t position = tag_index.find(tag);
    if (position < 0) throw InputError(fmt::format("{}: an element refers to node {}, which is not defined", source, tag));
    auto& index = compact[static_cast<std::size_t>(position)];
    if (index < 0) {
      index = static_cast<std::int32_t>(mesh.x.size());
      const double* point = &coordinates[3 * static_cast<std::size_t>(position)];
      mesh.x.push_back(point[0]);
      mesh.y.push_back(point[1]);
      extent = std::max({extent, std::abs(point[0]), std::abs(point[1])});
      max_abs_z = std::max(max_abs_z, std::abs(point[2]));
    }
    return index;
  };
  mesh.triangles.reserve(triangle_count);
  for (const auto& nodes : element_nodes)
    for (std::size_t k = 0; k + 2 < nodes.size(); k += 3)
      mesh.triangles.push_back({triangle_node(nodes[k]), triangle_node(nodes[k + 1]), triangle_node(nodes[k + 2])});
  if (max_abs_z > 1e-9 * extent)
    throw InputError(
        fmt::format("{}: nodes lie off the plane z = 0 (|z| up to {:g} m); only 2D meshes in the x-y "
                    "plane are supported",
                    source, max_abs_z));

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, group_tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, group_tag, name);
    if (name.empty()) name = fmt::format("group_{}", group_tag);
    const auto group = static_cast<std::int32_t>(mesh.boundary_names.size());
    mesh.boundary_names.push_back(name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, group_tag, entities);
    for (const int entity : entities) {
      std::vector<int> line_types;
      std::vector<std::vector<std::size_t>> line_tags, line_nodes;
      gmsh::model::mesh::getElements(line_types, line_tags, line_nodes, 1, entity);
      require_linear(line_types, 1, source);
      for (const auto& nodes : line_nodes)
        for (std::size_t k = 0; k + 1 < nodes.size(); k += 2) {
          std::array<std::int32_t, 2> edge{};
          for (std::size_t end = 0; end < 2; ++end) {
            const std::int64_t position = tag_index.find(nodes[k + end]);
            edge[end] = position < 0 ? -1 : compact[static_cast<std::size_t>(position)];
            if (edge[end] < 0)
              throw InputError(
                  fmt::format("{}: boundary group '{}' has an edge on node {}, which belongs to no "
                              "triangle",
                              source, name, nodes[k + end]));
          }
          mesh.boundary_edges.push_back(edge);
          mesh.boundary_edge_group.push_back(group);
        }
    }
  }
  orient_and_validate(mesh, source);
  renumber_morton(mesh);
  return mesh;
}

/// Distance from a circle (centre, radius) to the domain's outer boundary [m], negative when it crosses it.
double clearance_to_outer(const DomainShape& domain, double x, double y, double radius) {
  return domain.kind == DomainShape::Kind::rectangle
             ? std::min(0.5 * domain.width - std::abs(x), 0.5 * domain.height - std::abs(y)) - radius
             : 0.5 * domain.diameter - std::hypot(x, y) - radius;
}

/// Throws InputError unless the domain, sizes and holes make a meshable geometry.
void validate_request(const DomainShape& domain, const std::vector<Hole>& holes, const MeshSizing& sizing) {
  const auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (sizing.algorithm != 1 && sizing.algorithm != 5 && sizing.algorithm != 6)
    throw InputError(fmt::format("mesh algorithm {} is not one of Gmsh's 1 (MeshAdapt), 5 (Delaunay), 6 (frontal-Delaunay)",
                                 sizing.algorithm));
  double domain_area = 0.0;
  std::vector<std::string> outer_names;
  if (domain.kind == DomainShape::Kind::rectangle) {
    if (!positive(domain.width) || !positive(domain.height))
      throw InputError(
          fmt::format("mesh: the rectangle's width and height must be positive, got {:g} × {:g} m", domain.width, domain.height));
    domain_area = domain.width * domain.height;
    outer_names = {"left", "right", "bottom", "top"};
  } else {
    if (!positive(domain.diameter))
      throw InputError(fmt::format("mesh: the disc's diameter must be positive, got {:g} m", domain.diameter));
    domain_area = 0.25 * std::numbers::pi * domain.diameter * domain.diameter;
    outer_names = {"outer"};
  }
  if (!positive(sizing.size_max)) throw InputError(fmt::format("mesh: size_max must be positive, got {:g} m", sizing.size_max));
  if (!holes.empty() && (!positive(sizing.size_at_holes) || sizing.size_at_holes > sizing.size_max))
    throw InputError(fmt::format("mesh: size_at_holes must be positive and at most size_max ({:g} m), got {:g} m",
                                 sizing.size_max, sizing.size_at_holes));
  if (sizing.size_far != 0.0 && (!(sizing.size_far >= sizing.size_max) || !(sizing.refined_distance >= 0.0)))
    throw InputError(
        fmt::format("mesh: size_far must be at least size_max ({:g} m), got {:g} m, and refined_distance "
                    "not negative, got {:g} m",
                    sizing.size_max, sizing.size_far, sizing.refined_distance));
  if (domain_area / (0.433 * sizing.size_max * sizing.size_max) > max_estimated_triangles)
    throw InputError(
        fmt::format("mesh: size_max {:g} m would need over {:g} triangles for a {:g} m^2 domain; check "
                    "the units (sizes are in metres)",
                    sizing.size_max, max_estimated_triangles, domain_area));

  // A gap of one wall element keeps at least one row of triangles between neighbouring curves.
  const double gap = sizing.size_at_holes;
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const Hole& hole = holes[i];
    if (hole.name.empty()) throw InputError(fmt::format("mesh: hole {} has no name", i + 1));
    if (std::find(outer_names.begin(), outer_names.end(), hole.name) != outer_names.end())
      throw InputError(fmt::format("mesh: hole '{}' has the name of an outer boundary group", hole.name));
    if (!positive(hole.diameter))
      throw InputError(fmt::format("mesh: hole '{}' must have a positive diameter, got {:g} m", hole.name, hole.diameter));
    if (!std::isfinite(hole.x) || !std::isfinite(hole.y))
      throw InputError(fmt::format("mesh: hole '{}' has a non-finite centre", hole.name));
    const double radius = 0.5 * hole.diameter;
    const double clearance = clearance_to_outer(domain, hole.x, hole.y, radius);
    if (clearance < gap)
      throw InputError(
          fmt::format("mesh: hole '{}' (centre ({:g}, {:g}) m, diameter {:g} m) is not inside the domain "
                      "with a gap of at least size_at_holes = {:g} m to its outer boundary (gap {:g} m)",
                      hole.name, hole.x, hole.y, hole.diameter, gap, clearance));
    for (std::size_t j = 0; j < i; ++j) {
      const Hole& other = holes[j];
      if (other.name == hole.name) throw InputError(fmt::format("mesh: two holes are named '{}'", hole.name));
      const double separation = std::hypot(hole.x - other.x, hole.y - other.y) - radius - 0.5 * other.diameter;
      if (separation < 0.0) throw InputError(fmt::format("mesh: holes '{}' and '{}' overlap", other.name, hole.name));
      if (separation < gap)
        throw InputError(fmt::format("mesh: holes '{}' and '{}' are {:g} m apart, closer than size_at_holes = {:g} m", other.name,
                                     hole.name, separation, gap));
    }
  }
}

/// Throws InputError unless every radial zone lies inside the domain and clear of the others,
/// with a gap of size_at_holes (validate_request's rule for the holes themselves).
void validate_zones(const DomainShape& domain, const std::vector<Hole>& holes, const std::vector<RadialZone>& zones,
                    const MeshSizing& sizing) {
  const double gap = sizing.size_at_holes;
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const Hole& hole = holes[i];
    const double outer = zones[i].ring_radius.back();
    if (clearance_to_outer(domain, hole.x, hole.y, outer) < gap)
      throw InputError(
          fmt::format("mesh: the radial zone of hole '{}' (out to {:g} m from its centre) leaves less than "
                      "size_at_holes = {:g} m to the outer boundary; lower mesh.radial_radius",
                      hole.name, outer, gap));
    for (std::size_t j = 0; j < i; ++j)
      if (std::hypot(hole.x - holes[j].x, hole.y - holes[j].y) < outer + zones[j].ring_radius.back() + gap)
        throw InputError(fmt::format("mesh: the radial zones of holes '{}' and '{}' overlap; lower mesh.radial_radius",
                                     holes[j].name, hole.name));
  }
}

/// Adds the closed polygon through a radial zone's outer ring, each side one mesh edge, and returns its lines.
std::vector<int> add_ring_polygon(const RadialZone& zone) {
  namespace geo = gmsh::model::geo;
  std::vector<int> points, lines;
  for (const std::int32_t node : zone.outer()) points.push_back(geo::addPoint(zone.x[node], zone.y[node], 0.0));
  for (std::size_t i = 0; i < points.size(); ++i) {
    lines.push_back(geo::addLine(points[i], points[(i + 1) % points.size()]));
    geo::mesh::setTransfiniteCurve(lines.back(), 2);  // its two end points only
  }
  return lines;
}

/// Adds a full circle as four counter-clockwise arcs (Gmsh arcs must be under π) and returns them.
std::vector<int> add_circle(double centre_x, double centre_y, double radius) {
  namespace geo = gmsh::model::geo;
  const int centre = geo::addPoint(centre_x, centre_y, 0.0);
  const int east = geo::addPoint(centre_x + radius, centre_y, 0.0);
  const int north = geo::addPoint(centre_x, centre_y + radius, 0.0);
  const int west = geo::addPoint(centre_x - radius, centre_y, 0.0);
  const int south = geo::addPoint(centre_x, centre_y - radius, 0.0);
  return {geo::addCircleArc(east, centre, north), geo::addCircleArc(north, centre, west), geo::addCircleArc(west, centre, south),
          geo::addCircleArc(south, centre, east)};
}

/// Adds a named physical group of dimension 1 over `curves`.
void add_boundary_group(const std::vector<int>& curves, const std::string& name) {
  const int tag = gmsh::model::addPhysicalGroup(1, curves);
  gmsh::model::setPhysicalName(1, tag, name);
}

/// Builds the geometry, size field and physical groups of the request in the current model.
void build_model(const DomainShape& domain, const std::vector<Hole>& holes, const std::vector<RadialZone>& zones,
                 const MeshSizing& sizing) {
  namespace geo = gmsh::model::geo;
  namespace field = gmsh::model::mesh::field;
  gmsh::model::add("brisance");
  std::vector<int> loops;
  std::vector<std::pair<std::vector<int>, std::string>> groups;
  if (domain.kind == DomainShape::Kind::rectangle) {
    const double half_width = 0.5 * domain.width, half_height = 0.5 * domain.height;
    const int lower_left = geo::addPoint(-half_width, -half_height, 0.0);
    const int lower_right = geo::addPoint(half_width, -half_height, 0.0);
    const int upper_right = geo::addPoint(half_width, half_height, 0.0);
    const int upper_left = geo::addPoint(-half_width, half_height, 0.0);
    const int bottom = geo::addLine(lower_left, lower_right);
    const int right = geo::addLine(lower_right, upper_right);
    const int top = geo::addLine(upper_right, upper_left);
    const int left = geo::addLine(upper_left, lower_left);
    loops.push_back(geo::addCurveLoop({bottom, right, top, left}));
    groups = {{{left}, "left"}, {{right}, "right"}, {{bottom}, "bottom"}, {{top}, "top"}};
  } else {
    const std::vector<int> arcs = add_circle(0.0, 0.0, 0.5 * domain.diameter);
    loops.push_back(geo::addCurveLoop(arcs));
    groups = {{arcs, "outer"}};
  }
  std::vector<double> hole_curves;
  std::size_t points_per_curve = 20;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const Hole& hole = holes[h];
    // The wall circle measures the size field's distance; with a radial zone the mesh's hole is
    // the zone's outer polygon instead, and the circle stays out of the surface.
    const std::vector<int> arcs = add_circle(hole.x, hole.y, 0.5 * hole.diameter);
    if (zones.empty()) {
      loops.push_back(geo::addCurveLoop(arcs));
      groups.emplace_back(arcs, hole.name);
    } else {
      const std::vector<int> polygon = add_ring_polygon(zones[h]);
      loops.push_back(geo::addCurveLoop(polygon));
      groups.emplace_back(polygon, radial_zone_group(hole));
    }
    hole_curves.insert(hole_curves.end(), arcs.begin(), arcs.end());
    // Sample each quarter arc at a fifth of the wall size so the sampled distance is accurate.
    const double quarter_arc = 0.25 * std::numbers::pi * hole.diameter;
    points_per_curve = std::max(points_per_curve, static_cast<std::size_t>(std::ceil(5.0 * quarter_arc / sizing.size_at_holes)));
  }
  geo::addPlaneSurface(loops);
  geo::synchronize();
  for (const auto& [curves, name] : groups) add_boundary_group(curves, name);

  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  const bool far_field = !holes.empty() && sizing.size_far > sizing.size_max;
  gmsh::option::setNumber("Mesh.MeshSizeMax", far_field ? sizing.size_far : sizing.size_max);
  gmsh::option::setNumber("Mesh.Algorithm", sizing.algorithm);
  if (!holes.empty() && (sizing.size_at_holes < sizing.size_max || far_field)) {
    const int distance = field::add("Distance");
    field::setNumbers(distance, "CurvesList", hole_curves);
    field::setNumber(distance, "NumPointsPerCurve", static_cast<double>(std::min<std::size_t>(points_per_curve, 20000)));
    // size_at_holes → size_max at the growth rate; then, with a far field, size_max → size_far from
    // refined_distance on. The second ramp is size_max until the first has ended, so their sum less
    // size_max is the one ramp, then the other.
    auto ramp = [&](double size_from, double size_to, double start) {
      const int threshold = field::add("Threshold");
      field::setNumber(threshold, "InField", distance);
      field::setNumber(threshold, "SizeMin", size_from);
      field::setNumber(threshold, "SizeMax", size_to);
      field::setNumber(threshold, "DistMin", start);
      field::setNumber(threshold, "DistMax", start + (size_to - size_from) / size_growth_rate);
      return threshold;
    };
    const int near = ramp(sizing.size_at_holes, sizing.size_max, 0.0);
    if (far_field) {
      const double start = std::max(sizing.refined_distance, (sizing.size_max - sizing.size_at_holes) / size_growth_rate);
      const int far = ramp(sizing.size_max, sizing.size_far, start);
      const int both = field::add("MathEval");
      field::setString(both, "F", fmt::format("F{} + F{} - {:.17g}", near, far, sizing.size_max));
      field::setAsBackgroundMesh(both);
    } else {
      field::setAsBackgroundMesh(near);
    }
  } else {
    // Without a field every size source is off, so the size is Mesh.MeshSizeMax everywhere.
    gmsh::option::setNumber("Mesh.MeshSizeMin", sizing.size_max);
  }
}

}  // namespace

/// Graded Delaunay mesh of a rectangle or disc with circular holes, by Gmsh.
TriangleMesh generate_mesh(const DomainShape& domain, const std::vector<Hole>& holes, const MeshSizing& sizing) {
  validate_request(domain, holes, sizing);
  std::vector<RadialZone> zones;
  if (sizing.radial_radius > 0.0)
    for (const Hole& hole : holes) zones.push_back(radial_zone(hole, sizing, sizing.radial_radius));
  validate_zones(domain, holes, zones, sizing);
  TriangleMesh mesh;
  {
    const std::lock_guard lock(gmsh_mutex());
    const GmshSession session;
    try {
      build_model(domain, holes, zones, sizing);
      gmsh::model::mesh::generate(2);
      mesh = extract_model_mesh("generated mesh");
    } catch (const std::string& message) {
      throw Error(ExitCode::failure, "Gmsh failed to mesh the domain: " + message);
    }
  }
  if (zones.empty()) return mesh;
  for (std::size_t h = 0; h < holes.size(); ++h) insert_radial_zone(mesh, holes[h], zones[h]);
  orient_and_validate(mesh, "generated mesh");
  renumber_morton(mesh);
  return mesh;
}

/// Reads the linear triangles and 1D physical groups of a Gmsh .msh file.
TriangleMesh read_gmsh_file(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code status_error;
  if (!std::filesystem::is_regular_file(file, status_error))
    throw InputError(fmt::format("{}: no such mesh file (missing, or not a regular file)", source));
  if (!std::ifstream(file)) throw InputError(fmt::format("{}: the mesh file cannot be opened for reading", source));
  const std::lock_guard lock(gmsh_mutex());
  const GmshSession session;
  try {
    gmsh::open(source);
    return extract_model_mesh(source);
  } catch (const std::string& message) {
    throw InputError(fmt::format("{}: cannot read the Gmsh mesh: {}", source, message));
  }
}

}  // namespace brisance::mesh
