// SPDX-License-Identifier: GPL-3.0-or-later
/// Graded meshes of a rectangle, disc or polygon with circular holes and slots by Gmsh, and reading Gmsh files.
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
#include "mesh/mesh_request.hpp"
#include "mesh/radial_pattern.hpp"

namespace brisance::mesh {
namespace {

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

/// Throws InputError unless every radial zone lies inside the domain and clear of the others,
/// with a gap of size_at_holes (validate_request's rule for the holes themselves).
void validate_zones(const DomainShape& domain, const std::vector<Hole>& holes, const std::vector<RadialZone>& zones,
                    const MeshSizing& sizing) {
  const double gap = sizing.size_at_holes;
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const Hole& hole = holes[i];
    if (hole.shape != Hole::Shape::circle)
      throw InputError(fmt::format("mesh: hole '{}' is a slot; a radial pattern needs circular holes", hole.name));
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
  // Lines of each group in order of first appearance, so that the groups' order is the sides'.
  const auto add_to_group = [&groups](int line, const std::string& name) {
    auto found = std::find_if(groups.begin(), groups.end(), [&](const auto& group) { return group.second == name; });
    if (found == groups.end()) found = groups.insert(groups.end(), {{}, name});
    found->first.push_back(line);
  };
  std::vector<double> hole_curves;
  const auto add_polygon = [&](const std::vector<Point>& points, const std::vector<std::string>& names) {
    std::vector<int> corners, lines;
    for (const Point& p : points) corners.push_back(geo::addPoint(p[0], p[1], 0.0));
    for (std::size_t i = 0; i < corners.size(); ++i) {
      lines.push_back(geo::addLine(corners[i], corners[(i + 1) % corners.size()]));
      add_to_group(lines.back(), names[i]);
      const bool wall = std::any_of(holes.begin(), holes.end(), [&](const Hole& hole) { return hole.name == names[i]; });
      if (wall) hole_curves.push_back(lines.back());
    }
    loops.push_back(geo::addCurveLoop(lines));
  };
  if (domain.kind == DomainShape::Kind::disc) {
    const std::vector<int> arcs = add_circle(0.0, 0.0, 0.5 * domain.diameter);
    loops.push_back(geo::addCurveLoop(arcs));
    groups = {{arcs, "outer"}};
  } else {
    // A rectangle's groups keep the order they always had.
    if (domain.kind == DomainShape::Kind::rectangle)
      for (const char* side : {"left", "right", "bottom", "top"}) groups.emplace_back(std::vector<int>{}, side);
    OuterPolygon outer = outer_polygon(domain);
    cut_open_slots(outer, holes, sizing.size_at_holes);
    add_polygon(outer.points, outer.side_names);
  }
  std::size_t points_per_curve = 20;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const Hole& hole = holes[h];
    if (hole.shape == Hole::Shape::slot) {
      if (!hole.open) add_polygon(slot_outline(hole), std::vector<std::string>(4, hole.name));
      const double longest = std::max(hole.top - hole.bottom, hole.diameter);
      points_per_curve = std::max(points_per_curve, static_cast<std::size_t>(std::ceil(5.0 * longest / sizing.size_at_holes)));
      continue;
    }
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
