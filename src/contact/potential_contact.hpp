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
/// Both terms need only line integrals and the area and first moment of each region C ∩ S_k,
/// which Green's theorem gives from the regions' boundaries (immerse): the overlap polygon is
/// never built or clipped. tests/unit/contact/polygon_contact_reference.hpp keeps the clipping
/// evaluation as an independent check.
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

/// Where the corners of one triangle lie relative to the edge lines of another:
/// sides[m][k] = (e_{k+1} − e_k) × (p_m − e_k), twice the signed area of (e_k, e_{k+1}, p_m),
/// positive when corner m lies left of (inside) edge k.
using EdgeSides = std::array<std::array<double, 3>, 3>;

inline EdgeSides edge_sides(const TriangleCorners& points, const TriangleCorners& edges) {
  EdgeSides sides;
  for (int k = 0; k < 3; ++k) {
    const Point origin = edges[k], direction = edges[(k + 1) % 3] - edges[k];
    for (int m = 0; m < 3; ++m) sides[m][k] = cross(direction, points[m] - origin);
  }
  return sides;
}

/// True when some edge line of the triangle whose sides these are leaves all three points on or
/// outside it (touching counts as separated).
inline bool separated_by_an_edge(const EdgeSides& sides) {
  for (int k = 0; k < 3; ++k)
    if (sides[0][k] <= 0.0 && sides[1][k] <= 0.0 && sides[2][k] <= 0.0) return true;
  return false;
}

namespace detail {

/// A straight piece p → q of the boundary of a region, oriented with the region on its left.
struct BoundarySegment {
  Point p, q;
};

/// The boundary pieces of the three regions C ∩ S_k, one list per region: at most one per
/// contactor edge, the part of target edge k, and the parts of the two lines G t_k, G t_{k+1}.
struct RegionBoundaries {
  std::array<std::array<BoundarySegment, 6>, 3> segment;
  std::array<int, 3> count{};
  void add(Point p, Point q, int region) { segment[region][count[region]++] = {p, q}; }
};

/// The contactor edge p0 → p1 in the target's potential, with f_k(u) = 3 a_k(P(u))/A the three
/// linear functions whose lower envelope is φ_T on the edge (clipped where any is negative,
/// outside T; a point on T's boundary counts as inside). Returns ∫φ_T N dΓ with N = 1 − u and u
/// the edge's linear shape functions, as ∫φ(1 − u) du and ∫φ u du. The edge splits into at most
/// three pieces, one per line of the envelope; the piece where f_k is lowest lies in the
/// sub-triangle S_k and bounds C ∩ S_k. An edge on a line G t_i, where two tie all along, goes to
/// the sub-triangle that C extends into: the smaller slope `inward_slope(k)` of f_k along the
/// edge's inward normal.
template <typename InwardSlope>
[[gnu::always_inline]] inline std::array<double, 2> contactor_edge(const std::array<double, 3>& start_value,
                                                                   const std::array<double, 3>& end_value,
                                                                   const InwardSlope& inward_slope, Point p0, Point p1,
                                                                   RegionBoundaries& boundaries) {
  double low = 0.0, high = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double f0 = start_value[k], f1 = end_value[k];
    if (f0 < 0.0 && f1 < 0.0) return {0.0, 0.0};
    if (f0 < 0.0) low = std::max(low, f0 / (f0 - f1));
    if (f1 < 0.0) high = std::min(high, f0 / (f0 - f1));
  }
  if (!(low < high)) return {0.0, 0.0};

  auto value = [&](int k, double u) { return start_value[k] + (end_value[k] - start_value[k]) * u; };
  // The line that is lowest just inside the interval from u, going forwards (direction +1) or
  // backwards (−1): the smallest value, then the smallest slope that way, then into C.
  auto lowest = [&](double u, double direction) {
    int best = 0;
    for (int k = 1; k < 3; ++k) {
      const double v = value(k, u), w = value(best, u);
      const double slope = direction * (end_value[k] - start_value[k]), best_slope = direction * (end_value[best] - start_value[best]);
      if (v < w || (v == w && (slope < best_slope || (slope == best_slope && inward_slope(k) < inward_slope(best))))) best = k;
    }
    return best;
  };
  auto crossing = [&](int a, int b, double low_end, double high_end) {
    const double g0 = start_value[a] - start_value[b], g1 = end_value[a] - end_value[b];
    return std::clamp(g0 / (g0 - g1), low_end, high_end);
  };
  // The lower envelope of three lines meets each of them at most once: one piece when the same
  // line is lowest at both ends, else two, or three when the third line dips below the crossing.
  std::array<double, 4> breaks{low, high, high, high};
  std::array<int, 3> line{lowest(low, 1.0), 0, 0};
  int pieces = 1;
  if (const int last = lowest(high, -1.0); last != line[0]) {
    const int first = line[0], third = 3 - first - last;
    const double meeting = crossing(first, last, low, high);
    if (value(third, meeting) < value(first, meeting)) {
      const double enter = crossing(first, third, low, high);
      breaks = {low, enter, crossing(third, last, enter, high), high};
      line = {first, third, last};
      pieces = 3;
    } else {
      breaks[1] = meeting;
      line[1] = last;
      pieces = 2;
    }
  }
  const Point edge = p1 - p0;
  // φ N is quadratic in u on each piece (φ = f_k there, linear): Simpson's rule is exact.
  double integral_start = 0.0, integral_end = 0.0;
  for (int piece = 0; piece < pieces; ++piece) {
    const double u0 = breaks[piece], u1 = breaks[piece + 1];
    if (!(u1 > u0)) continue;
    const int region = line[piece];
    const double phi0 = value(region, u0), phi1 = value(region, u1);
    const double middle = 0.5 * (u0 + u1), phi_middle = 0.5 * (phi0 + phi1);
    const double weight = (u1 - u0) / 6.0;
    const double moment_u = weight * (phi0 * u0 + 4.0 * phi_middle * middle + phi1 * u1);
    integral_end += moment_u;
    integral_start += weight * (phi0 + 4.0 * phi_middle + phi1) - moment_u;
    boundaries.add(p0 + u0 * edge, p0 + u1 * edge, region);
  }
  return {integral_start, integral_end};
}

/// Adds the terms of the region C ∩ S_k, with area and first moment `region`, to the immersion:
/// its area and moment, its energy and its part of the target gradient. `ta`, `tb` are the
/// corners t_k, t_{k+1} in the frame of the region's moment; φ = scale · a_k on S_k.
inline void add_sub_triangle_terms(ImmersionTerms& terms, int k, const AreaMoment& region, Point ta, Point tb,
                                   double scale) {
  terms.overlap_area += region.area;
  terms.overlap_moment += region.moment;
  // a_k(P) = ½ (tb − ta) × (P − ta) is linear in P, so ∫ a_k dA = ½ (tb − ta) × (M − A ta).
  terms.energy += scale * 0.5 * cross(tb - ta, region.moment - region.area * ta);
  // ∂a_k/∂ta = ½ (tb_y − P_y, P_x − tb_x) and ∂a_k/∂tb = ½ (P_y − ta_y, ta_x − P_x), integrated.
  const double half_scale = 0.5 * scale;
  terms.target_gradient[k] += half_scale * Point{region.area * tb.y - region.moment.y, region.moment.x - region.area * tb.x};
  terms.target_gradient[(k + 1) % 3] +=
      half_scale * Point{region.moment.y - region.area * ta.y, region.area * ta.x - region.moment.x};
}

/// φ carries 1/A_T: ∂φ/∂t_i ⊃ −(φ/A_T) ∂A_T/∂t_i, with ∂A_T/∂t_i = ½ (y_{i+1} − y_{i+2}, x_{i+2} − x_{i+1});
/// added to the target gradient once the energy is complete.
inline void add_area_change_terms(ImmersionTerms& terms, const TriangleCorners& target) {
  const double area_factor = terms.energy / twice_signed_area(target);
  for (int i = 0; i < 3; ++i) {
    const Point next = target[(i + 1) % 3], after = target[(i + 2) % 3];
    terms.target_gradient[i] -= area_factor * Point{next.y - after.y, after.x - next.x};
  }
}

/// The part [low, high] of the segment from parameter 0 to 1 strictly inside the contactor, from
/// the contactor's three edge functions at its ends (g > 0 inside); false when none is.
inline bool strictly_inside(const std::array<double, 3>& start_side, const std::array<double, 3>& end_side, double& low,
                            double& high) {
  low = 0.0, high = 1.0;
  for (int e = 0; e < 3; ++e) {
    const double g0 = start_side[e], g1 = end_side[e];
    if (!(g0 > 0.0) && !(g1 > 0.0)) return false;
    if (!(g0 > 0.0)) low = std::max(low, g0 / (g0 - g1));
    if (!(g1 > 0.0)) high = std::min(high, g0 / (g0 - g1));
  }
  return low < high;
}

}  // namespace detail

/// Energy ∫_{C∩T} φ_T dA of contactor C in target T's potential and its gradient with respect to
/// the six corners (see the file comment). `contactor_sides` are C's corners against T's edges,
/// `target_sides` T's corners against C's edges (edge_sides). Both triangles counter-clockwise
/// and of positive area, and not separated.
///
/// The area A_k and first moment M_k of each region C ∩ S_k come from Green's theorem over its
/// boundary, with no polygon clipped: the pieces of C's edges inside S_k (found by the edge
/// integrals), the part of T's edge k inside C, and the parts of the lines G t_k and G t_{k+1}
/// inside C. Each region's sums are taken about a point of its own boundary, so that round-off
/// scales with the region's size, as it would for a polygon clipped in place (about the centroid,
/// a sliver's energy lost six digits). T's lines count only where
/// strictly inside C, C's edges where inside or on T, so that an edge of C lying on a line of T
/// (a closed crack) bounds its region once.
inline ImmersionTerms immerse(const TriangleCorners& contactor, const TriangleCorners& target,
                              const EdgeSides& contactor_sides, const EdgeSides& target_sides) {
  ImmersionTerms terms;
  const double target_area = 0.5 * twice_signed_area(target);
  const double scale = 3.0 / target_area;  // φ = scale · a_k on S_k
  const Point centroid = (1.0 / 3.0) * (target[0] + target[1] + target[2]);
  detail::RegionBoundaries boundaries;

  // Contactor edges inside T: ∫ φ_T N_m n ds, where n ds = (e_y, −e_x) du (outward, CCW); and
  // their pieces in each S_k. f_k at contactor corner m is scale · a_k = scale · ½ sides[m][k].
  std::array<std::array<double, 3>, 3> corner_value;
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < 3; ++k) corner_value[m][k] = 0.5 * scale * contactor_sides[m][k];
  for (int m = 0; m < 3; ++m) {
    const int next = (m + 1) % 3;
    const Point edge = contactor[next] - contactor[m];
    const Point inward{-edge.y, edge.x};
    // The slope of f_k into C, wanted only to break an exact tie on a line G t_i.
    auto inward_slope = [&](int k) { return cross(target[(k + 1) % 3] - target[k], inward); };
    const auto [start, end] =
        detail::contactor_edge(corner_value[m], corner_value[next], inward_slope, contactor[m], contactor[next], boundaries);
    if (start == 0.0 && end == 0.0) continue;
    const Point normal_length{edge.y, -edge.x};
    terms.contactor_gradient[m] += start * normal_length;
    terms.contactor_gradient[next] += end * normal_length;
  }
  // T's edge k inside C bounds C ∩ S_k; the line from G to t_i bounds S_i (outwards from G) and
  // S_{i−1} (inwards). C's edge functions are linear, so at G they are the mean of the corners'.
  std::array<double, 3> centroid_side;
  for (int e = 0; e < 3; ++e) centroid_side[e] = (target_sides[0][e] + target_sides[1][e] + target_sides[2][e]) / 3.0;
  for (int k = 0; k < 3; ++k) {
    const int next = (k + 1) % 3;
    double low, high;
    if (detail::strictly_inside(target_sides[k], target_sides[next], low, high)) {
      const Point edge = target[next] - target[k];
      boundaries.add(target[k] + low * edge, target[k] + high * edge, k);
    }
    if (detail::strictly_inside(centroid_side, target_sides[k], low, high)) {
      const Point ray = target[k] - centroid;
      const Point p = centroid + low * ray, q = centroid + high * ray;
      boundaries.add(p, q, k);
      boundaries.add(q, p, (k + 2) % 3);
    }
  }
  // Green's theorem about a point O_k of each region, its first boundary point:
  // A_k = ½ Σ p × q and M_k = Σ (p × q)(p + q)/6, with p, q relative to O_k.
  for (int k = 0; k < 3; ++k) {
    if (boundaries.count[k] == 0) continue;
    const Point origin = boundaries.segment[k][0].p;
    AreaMoment region;
    for (int s = 0; s < boundaries.count[k]; ++s) {
      const Point p = boundaries.segment[k][s].p - origin, q = boundaries.segment[k][s].q - origin;
      const double twice = cross(p, q);
      region.area += 0.5 * twice;
      region.moment += (twice / 6.0) * (p + q);
    }
    detail::add_sub_triangle_terms(terms, k, region, target[k] - origin, target[(k + 1) % 3] - origin, scale);
    terms.overlap_moment += region.area * origin;  // back to the caller's frame
  }
  detail::add_area_change_terms(terms, target);
  return terms;
}

/// True when two triangles (counter-clockwise) are separated by one of their six edge lines
/// (separating-axis theorem for convex polygons); touching counts as separated.
inline bool triangles_separated(const TriangleCorners& a, const TriangleCorners& b) {
  return separated_by_an_edge(edge_sides(b, a)) || separated_by_an_edge(edge_sides(a, b));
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

/// A triangle's corners relative to `origin`.
inline TriangleCorners shifted(const TriangleCorners& corners, Point origin) {
  return {corners[0] - origin, corners[1] - origin, corners[2] - origin};
}

/// The pair's contact from its two directions, A in B's potential and B in A's, with penalty p
/// [Pa], the immersion terms taken in a frame shifted by −origin: W = p (W_AB + W_BA), forces
/// −p ∂W/∂x, and the overlap (inactive when neither direction finds one).
inline PairContact combine_directions(const ImmersionTerms& a_in_b, const ImmersionTerms& b_in_a, double penalty,
                                      Point origin) {
  PairContact result;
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

/// Munjiza's potential contact force both ways (A in B's potential, then B in A's), with penalty
/// p [Pa]. Coordinates are taken relative to A's first corner so that round-off scales with the
/// triangles' size, not with their distance from the origin.
inline PairContact potential_contact(const TriangleCorners& a_absolute, const TriangleCorners& b_absolute,
                                     double penalty) {
  const Point origin = a_absolute[0];
  const TriangleCorners a = shifted(a_absolute, origin), b = shifted(b_absolute, origin);
  if (!(twice_signed_area(a) > 0.0) || !(twice_signed_area(b) > 0.0)) return {};
  // The 18 side values serve the separating-axis test and both directions' integrals; the
  // second nine are not needed when the first already separate the pair.
  const EdgeSides b_against_a = edge_sides(b, a);
  if (separated_by_an_edge(b_against_a)) return {};
  const EdgeSides a_against_b = edge_sides(a, b);
  if (separated_by_an_edge(a_against_b)) return {};
  const ImmersionTerms a_in_b = immerse(a, b, a_against_b, b_against_a);
  const ImmersionTerms b_in_a = immerse(b, a, b_against_a, a_against_b);
  return combine_directions(a_in_b, b_in_a, penalty, origin);
}

}  // namespace brisance::contact
