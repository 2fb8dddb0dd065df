// SPDX-License-Identifier: GPL-3.0-or-later
/// Seed 000's fracture in the solver: Rankine softening in each triangle (fracture/rankine.hpp),
/// and the release of the joint along the crack of each triangle that has fully softened.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "fdem/solver.hpp"

namespace brisance::fdem {

void Solver::build_rankine() {
  if (!setup_.fracture || setup_.fracture->model != fracture::FractureModel::rankine) return;
  rankine_on_ = true;
  const fracture::FractureParameters& parameters = *setup_.fracture;
  if (!parameters.joint_strength_factor.empty())
    throw InputError(
        "fracture: model = \"rankine\" does not take weak joint sets yet (their joints would need the cohesive law)");
  rankine_ = fracture::make_rankine_set(triangles_.size(), parameters.rankine, parameters.strength_variation, parameters.seed);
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

template <bool damped>
void Solver::rankine_share() {
  const double lambda = lambda_, mu = mu_, constrained = lambda_ + 2.0 * mu_;
  const auto count = static_cast<std::int64_t>(triangles_.size());
  const std::size_t stride = triangles_.size();
  const core::FixedChunks chunks(count, triangle_chunk_size);
  const auto [first_chunk, last_chunk] = chunks.my_block();
  std::vector<std::int32_t>& separating = rankine_lists_[static_cast<std::size_t>(omp_get_thread_num())];
  separating.clear();
  const double* x = nodes_.x.data();
  const double* y = nodes_.y.data();
  for (std::int64_t c = first_chunk; c < last_chunk; ++c) {
    double strain = 0.0, power = 0.0, work = 0.0;
    for (std::int64_t t = chunks.begin(c); t < chunks.end(c); ++t) {
      const auto& n = triangles_[t];
      const TriangleReference& r = references_[t];
      const DeformationGradient f = deformation_gradient(x[n[0]], y[n[0]], x[n[1]], y[n[1]], x[n[2]], y[n[2]], r);
      ElasticState state = elastic_state(f, rankine_.plastic00[t], rankine_.plastic01[t], rankine_.plastic11[t], lambda, mu);
      PiolaStress& s = state.stress;
      const double kappa = rankine_.kappa[t];
      fracture::SofteningBranch branch = rankine_.branch[t];
      const bool started = branch.ultimate > 0.0;
      const double largest = 0.5 * (s.s00 + s.s11) + std::hypot(0.5 * (s.s00 - s.s11), s.s01);
      // The in-situ stage settles elastically, as the joints do while relaxing.
      if (!relaxing_ && largest > (started ? branch.yield(kappa) : rankine_.strength[t])) {
        if (!started) {
          // Onset: the characteristic length along the principal direction now, in the reference frame.
          const fracture::Principal p = fracture::principal(s.s00, s.s01, s.s11);
          const double corner_x[3] = {nodes_.x0[n[0]], nodes_.x0[n[1]], nodes_.x0[n[2]]};
          const double corner_y[3] = {nodes_.y0[n[0]], nodes_.y0[n[1]], nodes_.y0[n[2]]};
          const double length = rankine_.length == fracture::CharacteristicLength::sqrt_area
                                    ? std::sqrt(r.area)
                                    : fracture::projected_extent(corner_x, corner_y, p.cosine, p.sine);
          branch = fracture::softening_branch(rankine_.strength[t], rankine_.fracture_energy, length, constrained);
          rankine_.branch[t] = branch;
        }
        const fracture::RankineReturn back = fracture::rankine_return(s.s00, s.s01, s.s11, kappa, branch, lambda, mu);
        work += r.area * (branch.work(kappa + back.kappa_increment) - branch.work(kappa));
        rankine_.plastic00[t] += back.plastic00;
        rankine_.plastic01[t] += back.plastic01;
        rankine_.plastic11[t] += back.plastic11;
        rankine_.kappa[t] = kappa + back.kappa_increment;
        state = elastic_state(f, rankine_.plastic00[t], rankine_.plastic01[t], rankine_.plastic11[t], lambda, mu);
        if (rankine_.kappa[t] >= branch.ultimate && !rankine_.separated[t]) separating.push_back(static_cast<std::int32_t>(t));
      }
      const double energy = r.area * s.energy_density;
      double viscous_power = 0.0;
      if constexpr (damped) {
        // The viscous stress of damped_triangle_forces, on the Green strain rate.
        const DeformationGradient rate = deformation_gradient(nodes_.vx[n[0]], nodes_.vy[n[0]], nodes_.vx[n[1]], nodes_.vy[n[1]],
                                                              nodes_.vx[n[2]], nodes_.vy[n[2]], r);
        const double rate00 = f.f00 * rate.f00 + f.f10 * rate.f10;
        const double rate11 = f.f01 * rate.f01 + f.f11 * rate.f11;
        const double rate01 = 0.5 * (rate.f00 * f.f01 + rate.f10 * f.f11 + f.f00 * rate.f01 + f.f10 * rate.f11);
        const double eta = viscosity_[t];
        viscous_power = -r.area * eta * (rate00 * rate00 + rate11 * rate11 + 2.0 * rate01 * rate01);
        s.s00 += eta * rate00;
        s.s11 += eta * rate11;
        s.s01 += eta * rate01;
      }
      const TriangleForces forces = piola_forces(first_piola(f, s), r, energy, viscous_power);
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
