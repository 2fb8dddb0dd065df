// SPDX-License-Identifier: GPL-3.0-or-later
/// Seed 000's fracture in the solver: Rankine softening in each triangle (fracture/rankine.hpp),
/// and the release of the joint along the crack of each triangle that has fully softened.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {

void Solver::build_rankine() {
  if (!setup_.fracture || setup_.fracture->model != fracture::FractureModel::rankine) return;
  rankine_on_ = true;
  // The fast pass reads triangle t's corners as nodes 3t, 3t+1, 3t+2: the split mesh's numbering.
  if (!owned_nodes_) throw std::logic_error("fdem: Rankine softening needs the split (jointed) mesh");
  const fracture::FractureParameters& parameters = *setup_.fracture;
  if (!parameters.joint_strength_factor.empty())
    throw InputError(
        "fracture: model = \"rankine\" does not take weak joint sets yet (their joints would need the cohesive law)");
  rankine_ = fracture::make_rankine_set(triangles_.size(), parameters.rankine, parameters.strength_variation, parameters.seed);
  rankine_slow_.assign(triangles_.size(), 0);
  // The joints are elastic glue: strengths no traction reaches, so that the vectorised fast pass
  // takes every one of them, always (a finite number: the summary and checkpoints stay finite).
  for (fracture::JointStrength& strength : joints_.strength) strength = {1e300, 1e300, 0.0};
  // The joint on each triangle edge k = (corner k, corner k+1), from the joints' sides: side A of
  // joint j is the edge a1–a2 of its first triangle, side B the edge b1–b2 of its second.
  edge_joint_.assign(triangles_.size(), {-1, -1, -1});
  for (std::size_t j = 0; j < joints_.size(); ++j)
    for (int side = 0; side < 2; ++side) {
      const std::int32_t t = joints_.triangles[j][side];
      const std::int32_t p = joints_.nodes[j][2 * side], q = joints_.nodes[j][2 * side + 1];
      const auto& n = triangles_[t];
      for (int k = 0; k < 3; ++k) {
        const std::int32_t a = n[k], b = n[(k + 1) % 3];
        if ((a == p && b == q) || (a == q && b == p)) edge_joint_[t][k] = static_cast<std::int32_t>(j);
      }
    }
}

namespace {

/// Stress S = λ tr(E_e) I + 2μ E_e [Pa] and energy density of the elastic strain E_e.
struct ElasticState {
  double e00, e01, e11;  ///< E_e
  PiolaStress stress;
};

inline ElasticState elastic_state(const DeformationGradient& f, double p00, double p01, double p11, double lambda, double mu) {
  const double e00 = 0.5 * (f.f00 * f.f00 + f.f10 * f.f10 - 1.0) - p00;
  const double e11 = 0.5 * (f.f01 * f.f01 + f.f11 * f.f11 - 1.0) - p11;
  const double e01 = 0.5 * (f.f00 * f.f01 + f.f10 * f.f11) - p01;
  const double trace = e00 + e11;
  return {e00,
          e01,
          e11,
          {lambda * trace + 2.0 * mu * e00, 2.0 * mu * e01, lambda * trace + 2.0 * mu * e11,
           0.5 * lambda * trace * trace + mu * (e00 * e00 + e11 * e11 + 2.0 * e01 * e01)}};
}

}  // namespace

namespace {

/// The arrays of the Rankine fast pass.
struct RankineArrays {
  const double* x;
  const double* y;
  const double* vx;
  const double* vy;
  const double* references;  ///< component c of triangle t at cT + t (TriangleReference's order)
  const double* viscosity;
  const double* plastic00;
  const double* plastic01;
  const double* plastic11;
  const double* threshold;  ///< σ_t(κ) of each triangle, or f_t before onset [Pa]
  double* slot_fx;
  double* slot_fy;
  std::uint8_t* slow;  ///< set where the trial stress exceeds the threshold
  std::size_t count;
};

/// Forces of triangles [begin, end) (nodes 3t, 3t+1, 3t+2) from their elastic strain E − E_p, as
/// if none yields; flags in `slow` those whose largest principal trial stress exceeds their
/// threshold (the return mapping then redoes them) and returns the strain energy and viscous power
/// of the others. Branch-free and component-major like the cohesive model's triangle pass, so that
/// it vectorises: a triangle that does not yield costs a square root more than an elastic one.
template <bool damped>
std::array<double, 2> rankine_fast_pass(const RankineArrays& a, double lambda, double mu, bool relaxing, std::int64_t begin,
                                        std::int64_t end) {
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict vx = a.vx;
  const double* __restrict vy = a.vy;
  const double* __restrict inverse00 = a.references;
  const double* __restrict inverse01 = a.references + a.count;
  const double* __restrict inverse10 = a.references + 2 * a.count;
  const double* __restrict inverse11 = a.references + 3 * a.count;
  const double* __restrict area = a.references + 4 * a.count;
  const double* __restrict viscosity = a.viscosity;
  const double* __restrict plastic00 = a.plastic00;
  const double* __restrict plastic01 = a.plastic01;
  const double* __restrict plastic11 = a.plastic11;
  const double* __restrict threshold = a.threshold;
  double* __restrict fx0 = a.slot_fx;
  double* __restrict fx1 = a.slot_fx + a.count;
  double* __restrict fx2 = a.slot_fx + 2 * a.count;
  double* __restrict fy0 = a.slot_fy;
  double* __restrict fy1 = a.slot_fy + a.count;
  double* __restrict fy2 = a.slot_fy + 2 * a.count;
  std::uint8_t* __restrict slow = a.slow;
  double strain_sum = 0.0, power_sum = 0.0;
#pragma omp simd reduction(+ : strain_sum, power_sum)
  for (std::int64_t t = begin; t < end; ++t) {
    const std::int64_t n0 = 3 * t, n1 = 3 * t + 1, n2 = 3 * t + 2;
    const TriangleReference r{inverse00[t], inverse01[t], inverse10[t], inverse11[t], area[t]};
    const DeformationGradient f = deformation_gradient(x[n0], y[n0], x[n1], y[n1], x[n2], y[n2], r);
    const double e00 = 0.5 * (f.f00 * f.f00 + f.f10 * f.f10 - 1.0) - plastic00[t];
    const double e11 = 0.5 * (f.f01 * f.f01 + f.f11 * f.f11 - 1.0) - plastic11[t];
    const double e01 = 0.5 * (f.f00 * f.f01 + f.f10 * f.f11) - plastic01[t];
    const double trace = e00 + e11;
    PiolaStress s{lambda * trace + 2.0 * mu * e00, 2.0 * mu * e01, lambda * trace + 2.0 * mu * e11,
                  0.5 * lambda * trace * trace + mu * (e00 * e00 + e11 * e11 + 2.0 * e01 * e01)};
    const double half = 0.5 * (s.s00 - s.s11);
    const double largest = 0.5 * (s.s00 + s.s11) + std::sqrt(half * half + s.s01 * s.s01);
    // The in-situ stage settles elastically, as the joints do while relaxing.
    const bool yields = !relaxing & (largest > threshold[t]);
    slow[t] = yields;
    double viscous_power = 0.0;
    if constexpr (damped) {
      const DeformationGradient rate = deformation_gradient(vx[n0], vy[n0], vx[n1], vy[n1], vx[n2], vy[n2], r);
      viscous_power = add_viscous_stress(f, rate, viscosity[t], r.area, s);
    }
    const TriangleForces forces = piola_forces(first_piola(f, s), r, r.area * s.energy_density, viscous_power);
    strain_sum += yields ? 0.0 : forces.energy;
    power_sum += yields ? 0.0 : forces.viscous_power;
    fx0[t] = forces.fx0, fx1[t] = forces.fx1, fx2[t] = forces.fx2;
    fy0[t] = forces.fy0, fy1[t] = forces.fy1, fy2[t] = forces.fy2;
  }
  return {strain_sum, power_sum};
}

}  // namespace

template <bool damped>
void Solver::rankine_share() {
  const double lambda = lambda_, mu = mu_, constrained = lambda_ + 2.0 * mu_;
  const auto count = static_cast<std::int64_t>(triangles_.size());
  const std::size_t stride = triangles_.size();
  const RankineArrays arrays{nodes_.x.data(),
                             nodes_.y.data(),
                             nodes_.vx.data(),
                             nodes_.vy.data(),
                             reference_components_.data(),
                             viscosity_.data(),
                             rankine_.plastic00.data(),
                             rankine_.plastic01.data(),
                             rankine_.plastic11.data(),
                             rankine_.threshold.data(),
                             slot_fx_.data(),
                             slot_fy_.data(),
                             rankine_slow_.data(),
                             stride};
  const core::FixedChunks chunks(count, triangle_chunk_size);
  const auto [first_chunk, last_chunk] = chunks.my_block();
  std::vector<std::int32_t>& separating = rankine_lists_[static_cast<std::size_t>(omp_get_thread_num())];
  separating.clear();
  const double* x = nodes_.x.data();
  const double* y = nodes_.y.data();
  const std::uint8_t* slow = rankine_slow_.data();
  for (std::int64_t c = first_chunk; c < last_chunk; ++c) {
    const std::int64_t begin = chunks.begin(c), end = chunks.end(c);
    // The vectorised pass for all, then the return mapping for those it flagged (memchr skips the
    // long runs of elastic ones).
    auto [strain, power] = rankine_fast_pass<damped>(arrays, lambda, mu, relaxing_, begin, end);
    double work = 0.0;
    for (std::int64_t t = begin; t < end; ++t) {
      const void* next = std::memchr(slow + t, 1, static_cast<std::size_t>(end - t));
      if (!next) break;
      t = static_cast<const std::uint8_t*>(next) - slow;
      const auto& n = triangles_[t];
      const TriangleReference& r = references_[t];
      const DeformationGradient f = deformation_gradient(x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]], r);
      const ElasticState trial =
          elastic_state(f, rankine_.plastic00[t], rankine_.plastic01[t], rankine_.plastic11[t], lambda, mu);
      const double kappa = rankine_.kappa[t];
      fracture::SofteningBranch branch = rankine_.branch[t];
      if (branch.ultimate <= 0.0) {
        // Onset: the characteristic length along the principal direction now, in the reference frame.
        const fracture::Principal p = fracture::principal(trial.stress.s00, trial.stress.s01, trial.stress.s11);
        const double corner_x[3] = {nodes_.x0[n[0]], nodes_.x0[n[1]], nodes_.x0[n[2]]};
        const double corner_y[3] = {nodes_.y0[n[0]], nodes_.y0[n[1]], nodes_.y0[n[2]]};
        const double length = rankine_.length == fracture::CharacteristicLength::sqrt_area
                                  ? std::sqrt(r.area)
                                  : fracture::projected_extent(corner_x, corner_y, p.cosine, p.sine);
        branch = fracture::softening_branch(rankine_.strength[t], rankine_.fracture_energy, length, constrained);
        rankine_.branch[t] = branch;
      }
      const fracture::RankineReturn back =
          fracture::rankine_return(trial.stress.s00, trial.stress.s01, trial.stress.s11, kappa, branch, lambda, mu);
      work += r.area * (branch.work(kappa + back.kappa_increment) - branch.work(kappa));
      rankine_.plastic00[t] += back.plastic00;
      rankine_.plastic01[t] += back.plastic01;
      rankine_.plastic11[t] += back.plastic11;
      rankine_.kappa[t] = kappa + back.kappa_increment;
      rankine_.threshold[t] = branch.yield(rankine_.kappa[t]);
      if (rankine_.kappa[t] >= branch.ultimate && !rankine_.separated[t]) separating.push_back(static_cast<std::int32_t>(t));
      ElasticState state = elastic_state(f, rankine_.plastic00[t], rankine_.plastic01[t], rankine_.plastic11[t], lambda, mu);
      PiolaStress& s = state.stress;
      double viscous_power = 0.0;
      if constexpr (damped) {
        const DeformationGradient rate = deformation_gradient(nodes_.vx[n[0]], nodes_.vy[n[0]], nodes_.vx[n[1]], nodes_.vy[n[1]],
                                                              nodes_.vx[n[2]], nodes_.vy[n[2]], r);
        viscous_power = add_viscous_stress(f, rate, viscosity_[t], r.area, s);
      }
      const TriangleForces forces = piola_forces(first_piola(f, s), r, r.area * s.energy_density, viscous_power);
      strain += forces.energy;
      power += forces.viscous_power;
      slot_fx_[t] = forces.fx0, slot_fx_[stride + t] = forces.fx1, slot_fx_[2 * stride + t] = forces.fx2;
      slot_fy_[t] = forces.fy0, slot_fy_[stride + t] = forces.fy1, slot_fy_[2 * stride + t] = forces.fy2;
    }
    triangle_sums_[static_cast<std::size_t>(c)] = core::Sums<2>{{strain, power}};
    rankine_work_sums_[static_cast<std::size_t>(c)] = work;
  }
}

template void Solver::rankine_share<true>();
template void Solver::rankine_share<false>();

double Solver::release_rankine_cracks(std::int64_t step, double time) {
  const double softening_work = core::ordered_sum(rankine_work_sums_);
  rankine_work_ += softening_work;
  // The crack plane of a fully softened element is normal to its principal plastic direction;
  // the element's edge closest to that plane (largest |n_edge · n_p|) is where it separates. When
  // that edge is a free surface or was released already (by the neighbour across it), the crack
  // reaches it there and nothing more is released.
  //
  // A crack pressed shut stays glued until it opens: releasing its joint under compression would
  // only swap the glue's penalty energy (large under the shock's GPa) for the softer contact's,
  // booking the difference as fracture work, and the fully softened triangle already carries no
  // tension. The triangle is listed again every step until its joint opens.
  std::vector<std::int32_t> released;
  const double* x = nodes_.x.data();
  const double* y = nodes_.y.data();
  for (const std::vector<std::int32_t>& list : rankine_lists_)
    for (const std::int32_t t : list) {
      const fracture::Principal p = fracture::principal(rankine_.plastic00[t], rankine_.plastic01[t], rankine_.plastic11[t]);
      const auto& n = triangles_[t];
      int best = 0;
      double best_alignment = -1.0;
      for (int k = 0; k < 3; ++k) {
        const double ex = nodes_.x0[n[(k + 1) % 3]] - nodes_.x0[n[k]], ey = nodes_.y0[n[(k + 1) % 3]] - nodes_.y0[n[k]];
        const double alignment = std::abs(ex * p.sine - ey * p.cosine) / std::hypot(ex, ey);
        if (alignment > best_alignment) best_alignment = alignment, best = k;
      }
      const std::int32_t j = edge_joint_[t][best];
      if (j >= 0 && !joints_.broken[j]) {
        const auto& m = joints_.nodes[j];
        const fracture::JointFrame frame = fracture::joint_frame(x, y, m);
        double opening = 0.0;
        for (int end = 0; end < 2; ++end)
          opening += (x[m[2 + end]] - x[m[end]]) * frame.nx + (y[m[2 + end]] - y[m[end]]) * frame.ny;
        if (opening < 0.0) continue;
        released.push_back(j);
      }
      rankine_.separated[t] = 1;
    }
  std::sort(released.begin(), released.end());
  released.erase(std::unique(released.begin(), released.end()), released.end());
  // A released joint's penalty energy is lost with it, as at a cohesive break (the part its faces'
  // contact stores at once is handed over in the next step).
  double lost = 0.0;
  const std::size_t first_new = joints_.breaks.size();
  for (const std::int32_t j : released) {
    double fx[4], fy[4], stored = 0.0;
    fracture::elastic_joint_forces(nodes_.x.data(), nodes_.y.data(), joints_.nodes[j], joints_.inverse_length[j],
                                   joints_.strength[j], joints_.constants, fx, fy, 1, stored);
    lost += stored;
    joints_.broken[j] = 1;
    const auto& m = joints_.nodes[j];
    joints_.breaks.push_back({j, step, time, 0.5 * (nodes_.x0[m[0]] + nodes_.x0[m[1]]), 0.5 * (nodes_.y0[m[0]] + nodes_.y0[m[1]]),
                              fracture::FractureMode::mode_i});
  }
  add_to_broken_list(first_new);
  return softening_work + lost;
}

PiolaStress Solver::rankine_elastic_stress(std::int32_t triangle, const DeformationGradient& f) const {
  return elastic_state(f, rankine_.plastic00[triangle], rankine_.plastic01[triangle], rankine_.plastic11[triangle], lambda_, mu_)
      .stress;
}

}  // namespace brisance::fdem
