// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Narrow phase: the potential contact force between two triangles (Munjiza 2004, sections
/// 2.3–2.6), written as the exact gradient of one energy so that it conserves energy, linear and
/// angular momentum.
///
/// Potential of a point P in triangle T: φ_T(P) = min_k 3 a_k(P)/A_T, a_k the area of the
/// sub-triangle (P, t_k, t_{k+1}) on edge k; 1 at the centroid G, 0 on the boundary, and linear
/// on each sub-triangle S_k = (t_k, t_{k+1}, G). Munjiza's elemental force
/// df = p [grad φ_C − grad φ_T] dA over the overlap (his eq. 2.17) is, for rigid motion, minus the
/// gradient of the pair energy
///
///     W = p (∫_{C∩T} φ_T dA + ∫_{C∩T} φ_C dA)          [J/m per metre of thickness]
///
/// (C in T's potential, then T in C's: "both ways"). We take the nodal forces as −∂W/∂x of
/// this W for deformable triangles too. By the transport theorem, and because φ vanishes on
/// each triangle's boundary and is continuous inside it,
///   ∂/∂c_m ∫_{C∩T} φ_T dA = ∫_{∂C ∩ T} φ_T N_m n_C ds        (contactor edges inside the target),
///   ∂/∂t_i ∫_{C∩T} φ_T dA = Σ_k ∫_{C∩S_k} ∂(3 a_k/A_T)/∂t_i dA (the target potential's change).
/// The first term is exactly Munjiza's edge integral of p φ_T along the edge normal, shared by
/// the edge's end nodes with the linear shape functions N_m; the second is its reaction on the
/// target's three nodes. Because W is invariant under translation and rotation, the forces sum
/// to zero and carry no net torque (to round-off), and energy is conserved up to the
/// integrator's O(Δt²) error.
///
/// The force grows with penetration up to about a quarter of the triangle height (then the
/// potential flattens towards the centroid); the energy grows until full overlap. Choose the
/// penalty so that overlaps stay a small fraction of the element size.
///
/// Triangles must be counter-clockwise; a triangle of non-positive area produces no force.
#include <algorithm>

#include "contact/geometry.hpp"

namespace brisance::contact {

/// One direction of the potential contact: the contactor C immersed in the potential of target T.
struct ImmersionTerms {
  double energy = 0.0;                     ///< ∫_{C∩T} φ_T dA [m²] (times p gives J/m)
  double overlap_area = 0.0;               ///< |C ∩ T| [m²]
  Point overlap_moment{};                  ///< ∫_{C∩T} P dA [m³]
  std::array<Point, 3> contactor_gradient{};  ///< ∂energy/∂c_m [m]
  std::array<Point, 3> target_gradient{};     ///< ∂energy/∂t_i [m]
};

namespace detail {

/// ∫ φ_T N dΓ along the contactor edge p0 → p1 over the part inside T, with N = 1 − u and u the
/// linear shape functions of the edge (u ∈ [0, 1]), returned as ∫φ(1 − u) du and ∫φ u du.
/// φ_T restricted to the edge is the lower envelope of the three linear functions
/// f_k(u) = 3 a_k(P(u))/A, clipped where any is negative (outside T). Between the envelope's
/// breakpoints φ N is quadratic in u, so Simpson's rule on each piece is exact.
inline std::array<double, 2> edge_potential_integrals(const std::array<double, 3>& start_value,
                                                      const std::array<double, 3>& end_value) {
  double low = 0.0, high = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double f0 = start_value[k], f1 = end_value[k];
    if (f0 < 0.0 && f1 < 0.0) return {0.0, 0.0};
    if (f0 < 0.0) low = std::max(low, f0 / (f0 - f1));
    if (f1 < 0.0) high = std::min(high, f0 / (f0 - f1));
  }
  if (!(low < high)) return {0.0, 0.0};

  std::array<double, 5> breaks{low, 0.0, 0.0, 0.0, 0.0};
  int count = 1;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const double g0 = start_value[a] - start_value[b], g1 = end_value[a] - end_value[b];
    if ((g0 > 0.0) == (g1 > 0.0)) continue;  // no crossing of the two linear functions
    const double root = g0 / (g0 - g1);
    if (!(root > low && root < high)) continue;
    int slot = count++;  // insertion sort of at most three roots
    for (; slot > 1 && breaks[slot - 1] > root; --slot) breaks[slot] = breaks[slot - 1];
    breaks[slot] = root;
  }
  breaks[count++] = high;

  auto potential = [&](double u) {
    double value = start_value[0] + (end_value[0] - start_value[0]) * u;
    for (int k = 1; k < 3; ++k) value = std::min(value, start_value[k] + (end_value[k] - start_value[k]) * u);
    return value;
  };
  // φ is linear on each piece, so its midpoint value is the mean of the ends: Simpson needs only
  // the breakpoint values, each shared by two pieces.
  double integral_start = 0.0, integral_end = 0.0;
  double u0 = breaks[0], phi0 = potential(u0);
  for (int piece = 1; piece < count; ++piece) {
    const double u1 = breaks[piece], middle = 0.5 * (u0 + u1);
    const double phi1 = potential(u1), phi_middle = 0.5 * (phi0 + phi1);
    const double weight = (u1 - u0) / 6.0;
    const double moment_u = weight * (phi0 * u0 + 4.0 * phi_middle * middle + phi1 * u1);
    integral_end += moment_u;
    integral_start += weight * (phi0 + 4.0 * phi_middle + phi1) - moment_u;
    u0 = u1;
    phi0 = phi1;
  }
  return {integral_start, integral_end};
}

}  // namespace detail

/// The overlap C ∩ T of two counter-clockwise triangles (fewer than 3 vertices when they do not
/// overlap); a clip is skipped when the line leaves every vertex inside (the common shallow case).
inline SmallPolygon triangle_overlap(const TriangleCorners& contactor, const TriangleCorners& target) {
  SmallPolygon overlap = polygon_of(contactor);
  for (int k = 0; k < 3; ++k) {
    const Point origin = target[k], direction = target[(k + 1) % 3] - target[k];
    bool all_inside = true;
    for (int v = 0; v < overlap.count; ++v) all_inside = all_inside && cross(direction, overlap.vertex[v] - origin) >= 0.0;
    if (!all_inside) overlap = clip_left(overlap, origin, direction);
    if (overlap.count < 3) return {};
  }
  return overlap;
}

/// Energy ∫_{C∩T} φ_T dA of contactor C in target T's potential and its gradient with respect to
/// the six corners (see the file comment), given their overlap (triangle_overlap, which is the
/// same region both ways). Both triangles counter-clockwise and of positive area.
inline ImmersionTerms immerse(const TriangleCorners& contactor, const TriangleCorners& target, const SmallPolygon& overlap) {
  ImmersionTerms terms;
  const double target_area = 0.5 * twice_signed_area(target);
  const double scale = 3.0 / target_area;  // φ = scale · a_k on S_k
  // Split C ∩ T among the sub-triangles S_k = {s_{k+1} ≥ 0, s_k ≤ 0}, with s_i(P) = (G − t_i) × (P − t_i)
  // the side of the line from G to corner i. Vertices are classified once; a piece is clipped
  // only where a line cuts it.
  const Point centroid = (1.0 / 3.0) * (target[0] + target[1] + target[2]);
  std::array<bool, 3> any_positive{}, any_negative{};
  for (int i = 0; i < 3; ++i)
    for (int v = 0; v < overlap.count; ++v) {
      const double side = cross(centroid - target[i], overlap.vertex[v] - target[i]);
      any_positive[i] = any_positive[i] || side > 0.0;
      any_negative[i] = any_negative[i] || side < 0.0;
    }
  for (int k = 0; k < 3; ++k) {
    const int next = (k + 1) % 3;
    if (!any_positive[next] || !any_negative[k]) continue;  // entirely outside S_k (up to a null set)
    const Point ta = target[k], tb = target[next];
    // Clip only where a line cuts the overlap, without copying it otherwise.
    SmallPolygon first_cut, second_cut;
    const SmallPolygon* piece = &overlap;
    if (any_negative[next]) first_cut = clip_left(*piece, tb, centroid - tb), piece = &first_cut;
    if (any_positive[k]) second_cut = clip_left(*piece, centroid, ta - centroid), piece = &second_cut;
    const AreaMoment moments = area_moment(*piece);
    if (!(moments.area > 0.0)) continue;
    terms.overlap_area += moments.area;
    terms.overlap_moment += moments.moment;
    // a_k(P) = ½ (tb − ta) × (P − ta) is linear in P, so ∫ a_k dA = ½ (tb − ta) × (M − A ta).
    terms.energy += scale * 0.5 * cross(tb - ta, moments.moment - moments.area * ta);
    // ∂a_k/∂ta = ½ (tb_y − P_y, P_x − tb_x) and ∂a_k/∂tb = ½ (P_y − ta_y, ta_x − P_x), integrated.
    const double half_scale = 0.5 * scale;
    terms.target_gradient[k] +=
        half_scale * Point{moments.area * tb.y - moments.moment.y, moments.moment.x - moments.area * tb.x};
    terms.target_gradient[next] +=
        half_scale * Point{moments.moment.y - moments.area * ta.y, moments.area * ta.x - moments.moment.x};
  }
  // φ carries 1/A_T: ∂φ/∂t_i ⊃ −(φ/A_T) ∂A_T/∂t_i, with ∂A_T/∂t_i = ½ (y_{i+1} − y_{i+2}, x_{i+2} − x_{i+1}).
  const double area_factor = 0.5 * terms.energy / target_area;
  for (int i = 0; i < 3; ++i) {
    const Point next = target[(i + 1) % 3], after = target[(i + 2) % 3];
    terms.target_gradient[i] -= area_factor * Point{next.y - after.y, after.x - next.x};
  }

  // Contactor edges inside T: ∫ φ_T N_m n ds, where n ds = (e_y, −e_x) du (outward, CCW).
  std::array<std::array<double, 3>, 3> corner_value{};  // f_k at each contactor corner
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < 3; ++k) {
      const Point ta = target[k], tb = target[(k + 1) % 3];
      corner_value[m][k] = scale * 0.5 * cross(tb - ta, contactor[m] - ta);
    }
  for (int m = 0; m < 3; ++m) {
    const int next = (m + 1) % 3;
    const auto [start, end] = detail::edge_potential_integrals(corner_value[m], corner_value[next]);
    if (start == 0.0 && end == 0.0) continue;
    const Point edge = contactor[next] - contactor[m];
    const Point normal_length{edge.y, -edge.x};
    terms.contactor_gradient[m] += start * normal_length;
    terms.contactor_gradient[next] += end * normal_length;
  }
  return terms;
}

/// True when two triangles (counter-clockwise) are separated by one of their six edge lines
/// (separating-axis theorem for convex polygons); touching counts as separated.
inline bool triangles_separated(const TriangleCorners& a, const TriangleCorners& b) {
  auto separated_by_edges_of = [](const TriangleCorners& owner, const TriangleCorners& other) {
    for (int k = 0; k < 3; ++k) {
      const Point origin = owner[k], edge = owner[(k + 1) % 3] - owner[k];
      if (cross(edge, other[0] - origin) <= 0.0 && cross(edge, other[1] - origin) <= 0.0 &&
          cross(edge, other[2] - origin) <= 0.0)
        return true;
    }
    return false;
  };
  return separated_by_edges_of(a, b) || separated_by_edges_of(b, a);
}

/// Potential contact between triangles A and B: nodal forces −∂W/∂x [N/m], the energy W [J/m],
/// and the overlap area and centroid (where friction acts).
struct PairContact {
  std::array<Point, 3> force_a{};  ///< on A's corners [N/m]
  std::array<Point, 3> force_b{};  ///< on B's corners [N/m]
  double energy = 0.0;             ///< W = p(∫_{A∩B} φ_B + ∫_{A∩B} φ_A) dA [J/m]
  double overlap_area = 0.0;       ///< |A ∩ B| [m²]
  Point overlap_centroid{};        ///< centroid of A ∩ B [m]
  bool active = false;             ///< the triangles overlap
};

/// Munjiza's potential contact force both ways (A in B's potential, then B in A's), with penalty
/// p [Pa]. Coordinates are taken relative to A's first corner so that round-off scales with the
/// triangles' size, not with their distance from the origin.
inline PairContact potential_contact(const TriangleCorners& a_absolute, const TriangleCorners& b_absolute,
                                     double penalty) {
  PairContact result;
  const Point origin = a_absolute[0];
  TriangleCorners a, b;
  for (int i = 0; i < 3; ++i) {
    a[i] = a_absolute[i] - origin;
    b[i] = b_absolute[i] - origin;
  }
  if (!(twice_signed_area(a) > 0.0) || !(twice_signed_area(b) > 0.0) || triangles_separated(a, b)) return result;
  const SmallPolygon overlap = triangle_overlap(a, b);
  if (overlap.count < 3) return result;
  const ImmersionTerms a_in_b = immerse(a, b, overlap);
  const ImmersionTerms b_in_a = immerse(b, a, overlap);
  if (!(a_in_b.overlap_area > 0.0) && !(b_in_a.overlap_area > 0.0)) return result;
  result.active = true;
  for (int i = 0; i < 3; ++i) {
    result.force_a[i] = -penalty * (a_in_b.contactor_gradient[i] + b_in_a.target_gradient[i]);
    result.force_b[i] = -penalty * (a_in_b.target_gradient[i] + b_in_a.contactor_gradient[i]);
  }
  result.energy = penalty * (a_in_b.energy + b_in_a.energy);
  // Both directions split the same region; take the larger sum against round-off slivers.
  const ImmersionTerms& region = a_in_b.overlap_area >= b_in_a.overlap_area ? a_in_b : b_in_a;
  result.overlap_area = region.overlap_area;
  result.overlap_centroid = (1.0 / region.overlap_area) * region.overlap_moment + origin;
  return result;
}

}  // namespace brisance::contact
