// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The joints of an FDEM mesh as arrays, their 4-node force kernel, and their break records.
#include <array>
#include <cstdint>
#include <vector>

#include "fracture/cohesive_law.hpp"
#include "fracture/rankine.hpp"
#include "mesh/joint_insertion.hpp"

namespace brisance::fracture {

/// Fracture mode of a break, from the damage parts when the joint broke: mode I when the
/// opening part D_I carries more than 90 % of D² = D_I² + D_II², mode II when D_II does, mixed otherwise.
enum class FractureMode : std::uint8_t { mode_i = 1, mode_ii = 2, mixed = 3 };

/// One joint that broke.
struct BreakRecord {
  std::int32_t joint;
  std::int64_t step;
  double time;  ///< [s]
  double x, y;  ///< joint midpoint in the reference configuration [m]
  FractureMode mode;
};

/// Where cracks form: in the joints by their cohesive law (Munjiza's FDEM, seed 001), or in the
/// triangles by Rankine softening, the joints then being elastic glue that an element releases
/// when it has fully softened (seed 000; fracture/rankine.hpp).
enum class FractureModel : std::uint8_t { cohesive, rankine };
inline constexpr std::string_view fracture_model_names[] = {"cohesive", "rankine"};

/// Parameters of the fracture model as a scenario gives them.
struct FractureParameters {
  FractureModel model = FractureModel::cohesive;
  RankineParameters rankine;  ///< model = rankine
  CohesiveConstants constants;
  JointStrength strength;           ///< mean strength
  double strength_variation = 0.0;  ///< coefficient of variation of f_t and c (normal, clipped)
  std::uint64_t seed = 1;           ///< for the strength variation
  /// Per joint of the split mesh (mesh::split_into_fdem_mesh's order), a factor on its f_t and c
  /// after the variation (>= 0; e.g. the joints along a weak joint set's traces, scenario/fdem_joints.hpp);
  /// empty: 1 for every joint. Its friction tan(phi) and the fracture energies stay the rock's.
  std::vector<double> joint_strength_factor;
};

/// Joint arrays (structure of arrays) and their state.
struct JointSet {
  std::vector<std::array<std::int32_t, 4>> nodes;  ///< a1, a2, b1, b2
  std::vector<std::array<std::int32_t, 2>> triangles;
  std::vector<double> length;          ///< reference length h [m]
  std::vector<double> inverse_length;  ///< 1/h [1/m]
  std::vector<JointStrength> strength;
  std::vector<CohesiveState> state;   ///< 2 per joint (integration points at a1/b1, a2/b2)
  std::vector<std::uint8_t> damaged;  ///< 1 once either point has left the elastic state
  std::vector<std::uint8_t> broken;
  CohesiveConstants constants;
  std::vector<BreakRecord> breaks;

  std::size_t size() const { return nodes.size(); }
};

/// Builds the joint set of a split mesh; strengths vary per joint when asked, reproducibly from
/// the seed (a normal variate per joint, clipped to [0.05, 3] × the mean), then take the per-joint
/// factors. Throws InputError when the factors are not one per joint, each finite and >= 0.
JointSet make_joint_set(const mesh::JointTopology& topology, const std::vector<double>& x, const std::vector<double>& y,
                        const FractureParameters& parameters);

/// Mean damage of a joint's two integration points.
inline double joint_damage(const JointSet& joints, std::size_t j) {
  return 0.5 * (joints.state[2 * j].damage() + joints.state[2 * j + 1].damage());
}

/// Mode of a break from the damage parts D_I, D_II of an integration point.
inline FractureMode classify_break(double mode_i, double mode_ii) {
  const double total = mode_i * mode_i + mode_ii * mode_ii;
  if (mode_i * mode_i >= 0.9 * total) return FractureMode::mode_i;
  if (mode_ii * mode_ii >= 0.9 * total) return FractureMode::mode_ii;
  return FractureMode::mixed;
}

/// Result of one joint evaluation.
struct JointResult {
  double fx[4], fy[4];   ///< forces on a1, a2, b1, b2 [N/m]
  double stored_energy;  ///< recoverable penalty energy [J/m]
  double dissipated;     ///< plastic work of this evaluation (softening), over the joint's length [J/m]
  bool broken;           ///< both integration points reached D = 1
};

/// Current frame of a joint: unit tangent t along the mid-line from the a1/b1 midpoint to the
/// a2/b2 one, its right normal n (from A into B), and the weight of each end, half the current length.
struct JointFrame {
  double tx, ty, nx, ny;
  double weight;  ///< [m]
};

[[gnu::always_inline]] inline JointFrame joint_frame(const double* x, const double* y, const std::array<std::int32_t, 4>& n) {
  const double ex = 0.5 * (x[n[1]] + x[n[3]] - x[n[0]] - x[n[2]]);
  const double ey = 0.5 * (y[n[1]] + y[n[3]] - y[n[0]] - y[n[2]]);
  const double current = std::sqrt(ex * ex + ey * ey);
  const double inverse_current = 1.0 / current;
  const double tx = ex * inverse_current, ty = ey * inverse_current;
  return {tx, ty, ty, -tx, 0.5 * current};
}

/// Forces of joint j at the current positions: at each end pair the relative displacement
/// d = x_b − x_a is split into opening o = d·n and slip s = d·t on the current mid-line of the
/// joint (t along a1 → a2, n its right normal, pointing from A into B); the tractions act over
/// half the current length each (Lobatto integration at the ends).
[[gnu::always_inline]] inline JointResult joint_forces(const double* x, const double* y, JointSet& joints, std::size_t j) {
  const auto& n = joints.nodes[j];
  const auto [tx, ty, nx, ny, weight] = joint_frame(x, y, n);
  // Recoverable energy per traction²: h/(2p) for each penalty, times the weight.
  const double normal_compliance = 0.5 * weight * joints.length[j] / joints.constants.normal_penalty;
  const double shear_compliance = 0.5 * weight * joints.length[j] / joints.constants.shear_penalty;
  JointResult result{};
  int broken_points = 0;
  for (int end = 0; end < 2; ++end) {
    const std::int32_t a = n[end], b = n[2 + end];
    const double dx = x[b] - x[a], dy = y[b] - y[a];
    const double opening = dx * nx + dy * ny, slip = dx * tx + dy * ty;
    // The full law (the solver's fast pass, elastic_joint_forces, has already taken the joints
    // that are undamaged and below their peaks); it leaves a pristine point's history untouched.
    CohesiveState& state = joints.state[2 * j + end];
    const CohesiveTraction t =
        cohesive_traction(opening, slip, joints.inverse_length[j], state, joints.strength[j], joints.constants);
    if (!state.pristine()) joints.damaged[j] = 1;
    broken_points += state.fully_damaged();
    // Traction on A is +(σ n + τ t): an opening pulls A towards B; B gets the opposite.
    const double fx = weight * (t.normal * nx + t.shear * tx), fy = weight * (t.normal * ny + t.shear * ty);
    result.fx[end] = fx;
    result.fy[end] = fy;
    result.fx[2 + end] = -fx;
    result.fy[2 + end] = -fy;
    result.stored_energy += normal_compliance * t.normal * t.normal + shear_compliance * t.shear * t.shear;
    result.dissipated += weight * t.dissipated;
    state.work_opening += weight * t.dissipated_opening;
    state.work_slip += weight * (t.dissipated - t.dissipated_opening);
  }
  result.broken = broken_points == 2;
  return result;
}

/// The fast path of joint_forces for an intact joint whose two integration points both lie below
/// their peaks (almost every joint, almost every step): the same penalty tractions, with no history
/// touched and no branch, so that a loop over joints vectorises. The corner forces go to
/// fx[k * stride], fy[k * stride] (a1, a2, b1, b2). Returns false, having written forces that must be
/// discarded, when the joint needs the full law (joint_forces).
[[gnu::always_inline]] inline bool elastic_joint_forces(const double* x, const double* y, const std::array<std::int32_t, 4>& n,
                                                        double inverse_length, const JointStrength& strength,
                                                        const CohesiveConstants& k, double* fx, double* fy, std::size_t stride,
                                                        double& stored_energy) {
  const auto [tx, ty, nx, ny, weight] = joint_frame(x, y, n);
  const double normal_stiffness = k.normal_penalty * inverse_length, shear_stiffness = k.shear_penalty * inverse_length;
  bool elastic = true;
  double energy = 0.0;
  for (int end = 0; end < 2; ++end) {
    const std::int32_t a = n[end], b = n[2 + end];
    const double dx = x[b] - x[a], dy = y[b] - y[a];
    const double opening = dx * nx + dy * ny, slip = dx * tx + dy * ty;
    const double normal = normal_stiffness * opening, shear = shear_stiffness * slip;
    elastic &= below_peaks(normal, shear, strength);
    const double fxe = weight * (normal * nx + shear * tx), fye = weight * (normal * ny + shear * ty);
    fx[end * stride] = fxe;
    fy[end * stride] = fye;
    fx[(2 + end) * stride] = -fxe;
    fy[(2 + end) * stride] = -fye;
    energy += normal * opening + shear * slip;  // σ²/k + τ²/k, without the divisions
  }
  // ½ σ²/k per point, times the point's weight.
  stored_energy = 0.5 * weight * energy;
  return elastic;
}

}  // namespace brisance::fracture
