// SPDX-License-Identifier: GPL-3.0-or-later
/// The element and node loops of a step, each a thread's share inside the step's one parallel
/// region (solver_step.cpp): triangle forces (with or without viscous damping), joints, and the
/// node update. Each writes only its own force slots or nodes, so all run without atomics.
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parallel.hpp"

#include "fdem/solver.hpp"

namespace brisance::fdem {

namespace {

/// Triangles, joints and nodes per chunk of the deterministic loops: the sums are grouped by these
/// fixed chunks, never by thread. Small enough to balance many threads, large enough that the
/// per-chunk cost (a call, the vector loop's tail) is lost in the chunk's work.
constexpr std::int64_t triangle_chunk = Solver::triangle_chunk_size;
constexpr std::int64_t joint_chunk = 256;

/// The arrays of the triangle pass.
struct TriangleArrays {
  const double* x;
  const double* y;
  const double* vx;
  const double* vy;
  const std::array<std::int32_t, 3>* triangles;
  const double* references;  ///< component c of triangle t at cT + t (TriangleReference's order)
  const double* viscosity;
  double* slot_fx;  ///< corner k of triangle t at kT + t
  double* slot_fy;
  std::size_t count;  ///< T
};

/// Internal (and viscous, when `damped`) forces of triangles [begin, end) into their own slots;
/// adds their strain energy to `strain` and the viscous power to `power`. With `owned`, triangle t
/// has nodes 3t, 3t+1, 3t+2 (intrinsic FDEM), read contiguously. Everything else is stored
/// component- or corner-major, so that the loop vectorises with plain loads and stores.
template <bool damped, bool owned>
void triangle_pass(const TriangleArrays& a, double lambda, double mu, std::int64_t begin, std::int64_t end, double& strain,
                   double& power) {
  // Every array in a local, so that the stores cannot alias the struct (see joint_fast_pass).
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict vx = a.vx;
  const double* __restrict vy = a.vy;
  const auto* __restrict triangles = a.triangles;
  const double* __restrict inverse00 = a.references;
  const double* __restrict inverse01 = a.references + a.count;
  const double* __restrict inverse10 = a.references + 2 * a.count;
  const double* __restrict inverse11 = a.references + 3 * a.count;
  const double* __restrict area = a.references + 4 * a.count;
  const double* __restrict viscosity = a.viscosity;
  double* __restrict fx0 = a.slot_fx;
  double* __restrict fx1 = a.slot_fx + a.count;
  double* __restrict fx2 = a.slot_fx + 2 * a.count;
  double* __restrict fy0 = a.slot_fy;
  double* __restrict fy1 = a.slot_fy + a.count;
  double* __restrict fy2 = a.slot_fy + 2 * a.count;
  double strain_sum = 0.0, power_sum = 0.0;
#pragma omp simd reduction(+ : strain_sum, power_sum)
  for (std::int64_t t = begin; t < end; ++t) {
    const std::int64_t n0 = owned ? 3 * t : triangles[t][0], n1 = owned ? 3 * t + 1 : triangles[t][1],
                       n2 = owned ? 3 * t + 2 : triangles[t][2];
    const TriangleReference r{inverse00[t], inverse01[t], inverse10[t], inverse11[t], area[t]};
    const CornerVectors position{x[n0], y[n0], x[n1], y[n1], x[n2], y[n2]};
    TriangleForces f;
    if constexpr (damped) {
      const CornerVectors velocity{vx[n0], vy[n0], vx[n1], vy[n1], vx[n2], vy[n2]};
      f = damped_triangle_forces(position, velocity, r, lambda, mu, viscosity[t]);
    } else {
      f = triangle_forces(position, r, lambda, mu);
    }
    strain_sum += f.energy;
    power_sum += f.viscous_power;
    fx0[t] = f.fx0, fx1[t] = f.fx1, fx2[t] = f.fx2;
    fy0[t] = f.fy0, fy1[t] = f.fy1, fy2[t] = f.fy2;
  }
  strain += strain_sum;
  power += power_sum;
}

}  // namespace

template <bool damped, bool owned>
void Solver::triangle_share() {
  const TriangleArrays arrays{
      nodes_.x.data(),   nodes_.y.data(), nodes_.vx.data(), nodes_.vy.data(), triangles_.data(), reference_components_.data(),
      viscosity_.data(), slot_fx_.data(), slot_fy_.data(),  triangles_.size()};
  const double lambda = lambda_, mu = mu_;
  // Fixed chunks, one contiguous block of them per thread; each triangle writes only its own
  // three slots. The energies are summed per chunk (and the chunks in order by the caller), so
  // that they are the same on any thread count (core/parallel.hpp).
  const core::FixedChunks chunks(static_cast<std::int64_t>(triangles_.size()), triangle_chunk);
  const auto [first, last] = chunks.my_block();
  for (std::int64_t c = first; c < last; ++c) {
    double strain = 0.0, power = 0.0;
    triangle_pass<damped, owned>(arrays, lambda, mu, chunks.begin(c), chunks.end(c), strain, power);
    triangle_sums_[static_cast<std::size_t>(c)] = core::Sums<2>{{strain, power}};
  }
}

void Solver::add_to_broken_list(std::size_t first_new_break) {
  const std::size_t old_size = broken_joint_list_.size();
  for (std::size_t b = first_new_break; b < joints_.breaks.size(); ++b) broken_joint_list_.push_back(joints_.breaks[b].joint);
  // A step's breaks are ascending among themselves: one merge keeps the whole list ascending.
  std::inplace_merge(broken_joint_list_.begin(), broken_joint_list_.begin() + static_cast<std::ptrdiff_t>(old_size),
                     broken_joint_list_.end());
}

void Solver::rebuild_broken_list() {
  broken_joint_list_.clear();
  for (std::size_t j = 0; j < joints_.size(); ++j)
    if (joints_.broken[j]) broken_joint_list_.push_back(static_cast<std::int32_t>(j));
}

void Solver::prepare_shares() {
  triangle_sums_.assign(
      static_cast<std::size_t>(core::FixedChunks(static_cast<std::int64_t>(triangles_.size()), triangle_chunk).chunk_count()),
      {});
  const auto joint_chunks =
      static_cast<std::size_t>(core::FixedChunks(static_cast<std::int64_t>(joints_.size()), joint_chunk).chunk_count());
  joint_fast_stored_.assign(joint_chunks, 0.0);
  joint_slow_sums_.assign(joint_chunks, {});
  joint_slow_lists_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  if (rankine_on_) {
    rankine_work_sums_.assign(triangle_sums_.size(), 0.0);
    rankine_lists_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  }
  thread_flags_.assign(static_cast<std::size_t>(omp_get_max_threads()), ThreadFlags{});
}

namespace {

/// The arrays of the joint fast pass.
struct JointArrays {
  const double* __restrict x;
  const double* __restrict y;
  const std::array<std::int32_t, 4>* __restrict nodes;
  const double* __restrict inverse_length;
  const fracture::JointStrength* __restrict strength;
  const std::uint8_t* __restrict damaged;
  const std::uint8_t* __restrict broken;
  double* __restrict slot_fx;  ///< corner k of joint j at k·stride + j
  double* __restrict slot_fy;
  std::uint8_t* __restrict slow;
  std::size_t stride;
};

/// Penalty forces of joints [begin, end) as if intact and below their peaks; flags in `slow` those
/// that need the full law, and returns the stored energy of the others. With `uniform`, every
/// joint has the first joint's strength (a broadcast instead of three gathers).
template <bool uniform>
double joint_fast_pass(const JointArrays& a, const fracture::CohesiveConstants& constants, std::int64_t begin, std::int64_t end) {
  // Every array in a local: members read through `a` would be reloaded after each store (the
  // stores might alias `a` itself), which keeps the loop from vectorising.
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const auto* __restrict nodes = a.nodes;
  const double* __restrict inverse_length = a.inverse_length;
  const fracture::JointStrength* __restrict strength = a.strength;
  const std::uint8_t* __restrict damaged = a.damaged;
  const std::uint8_t* __restrict broken = a.broken;
  double* __restrict slot_fx = a.slot_fx;
  double* __restrict slot_fy = a.slot_fy;
  std::uint8_t* __restrict slow = a.slow;
  const std::size_t stride = a.stride;
  const fracture::JointStrength first = strength[0];
  double stored = 0.0;
#pragma omp simd reduction(+ : stored)
  for (std::int64_t j = begin; j < end; ++j) {
    double energy;
    const bool elastic = fracture::elastic_joint_forces(x, y, nodes[j], inverse_length[j], uniform ? first : strength[j],
                                                        constants, slot_fx + j, slot_fy + j, stride, energy);
    // A broken joint carries nothing: its forces are zeroed here, in the vector loop, so that the
    // slow pass sees only the joints that need the full law.
    const bool carries = broken[j] == 0;
    for (std::size_t k = 0; k < 4; ++k) {
      slot_fx[k * stride + j] = carries ? slot_fx[k * stride + j] : 0.0;
      slot_fy[k * stride + j] = carries ? slot_fy[k * stride + j] : 0.0;
    }
    const bool fast = elastic & !damaged[j] & carries;
    slow[j] = !fast & carries;
    stored += fast ? energy : 0.0;
  }
  return stored;
}

}  // namespace

void Solver::joint_share() {
  const double* __restrict x = nodes_.x.data();
  const double* __restrict y = nodes_.y.data();
  const auto joint_count = static_cast<std::int64_t>(joints_.size());
  const auto stride = static_cast<std::size_t>(joint_count);
  // Joint slots are corner-major (corner k of joint j at k·J + j), so the fast pass stores contiguously.
  double* __restrict slot_fx = slot_fx_.data() + 3 * triangles_.size();
  double* __restrict slot_fy = slot_fy_.data() + 3 * triangles_.size();
  const std::uint8_t* __restrict slow = joint_slow_.data();
  const JointArrays arrays{x,
                           y,
                           joints_.nodes.data(),
                           joints_.inverse_length.data(),
                           joints_.strength.data(),
                           joints_.damaged.data(),
                           joints_.broken.data(),
                           slot_fx,
                           slot_fy,
                           joint_slow_.data(),
                           stride};
  const fracture::CohesiveConstants constants = joints_.constants;
  const core::FixedChunks chunks(joint_count, joint_chunk);
  // One contiguous block of fixed chunks per thread. Each chunk first gets the vectorised fast
  // pass (penalty forces of every joint as if intact and below its peaks), then the full law for
  // the joints the fast pass flagged (memchr skips the long runs of fast ones; relaxation keeps
  // the fast pass's elastic forces: no damage). The damaged joints cluster in space, and so in
  // index, which loads one thread more than the other: the contact chunks that follow in the
  // step's region are dealt dynamically and even that out. The sums go by chunk, never by
  // thread, so that they are the same on any thread count (core/parallel.hpp); the flagged
  // joints of each thread, ascending, joined in thread order list them all in ascending order.
  const auto [first, last] = chunks.my_block();
  std::vector<std::int32_t>& mine = joint_slow_lists_[static_cast<std::size_t>(omp_get_thread_num())];
  mine.clear();
  for (std::int64_t c = first; c < last; ++c) {
    const std::int64_t begin = chunks.begin(c), end = chunks.end(c);
    joint_fast_stored_[static_cast<std::size_t>(c)] = uniform_joint_strength_
                                                          ? joint_fast_pass<true>(arrays, constants, begin, end)
                                                          : joint_fast_pass<false>(arrays, constants, begin, end);
    if (relaxing_) continue;
    double dissipated = 0.0, stored = 0.0;
    for (std::int64_t j = begin; j < end; ++j) {
      const void* next = std::memchr(slow + j, 1, static_cast<std::size_t>(end - j));
      if (!next) break;
      j = static_cast<const std::uint8_t*>(next) - slow;
      mine.push_back(static_cast<std::int32_t>(j));
      const fracture::JointResult r = fracture::joint_forces(x, y, joints_, static_cast<std::size_t>(j));
      dissipated += r.dissipated;
      if (!r.broken) {
        stored += r.stored_energy;
        for (std::size_t k = 0; k < 4; ++k) slot_fx[k * stride + j] = r.fx[k], slot_fy[k * stride + j] = r.fy[k];
        continue;
      }
      // A joint that breaks pressed shut loses its penalty energy: contact takes over from scratch.
      dissipated += r.stored_energy;
      joints_.broken[j] = 1;
      for (std::size_t k = 0; k < 4; ++k) slot_fx[k * stride + j] = slot_fy[k * stride + j] = 0.0;
    }
    joint_slow_sums_[static_cast<std::size_t>(c)] = core::Sums<2>{{dissipated, stored}};
  }
}

double Solver::record_joint_breaks(std::int64_t step, double time) {
  const core::Sums<2> slow_total = core::ordered_sum(joint_slow_sums_);
  joint_stored_energy_ = core::ordered_sum(joint_fast_stored_) + slow_total[1];
  // The flagged joints were all unbroken: those broken now broke in this step, in ascending order.
  const std::size_t first_new = joints_.breaks.size();
  for (const std::vector<std::int32_t>& list : joint_slow_lists_)
    for (const std::int32_t j : list) {
      if (!joints_.broken[j]) continue;
      const auto& n = joints_.nodes[j];
      // The mode is that of the damage accumulated at both ends together.
      const auto& first = joints_.state[2 * j];
      const auto& second = joints_.state[2 * j + 1];
      joints_.breaks.push_back({j, step, time, 0.5 * (nodes_.x0[n[0]] + nodes_.x0[n[1]]),
                                0.5 * (nodes_.y0[n[0]] + nodes_.y0[n[1]]),
                                fracture::classify_break(first.damage_i + second.damage_i, first.damage_ii + second.damage_ii)});
    }
  add_to_broken_list(first_new);
  return slow_total[0];
}

namespace {

/// Gathers the forces of nodes [begin, end) from their slots (`width` per node, slot-major), adds
/// contact forces, and advances velocity and position by central differences; nonzero if a speed
/// ran away. A function of its own so that the pointers keep their __restrict: in an outlined
/// OpenMP body they lose it, the gathers from the slots might then alias the contact stores, and
/// the loop cannot vectorise.
template <int width, bool with_contact>
int integrate_node_range(std::int64_t begin, std::int64_t end, std::int64_t node_count, double dt,
                         const std::int32_t* __restrict slots, const double* __restrict slot_fx, const double* __restrict slot_fy,
                         double* __restrict contact_fx, double* __restrict contact_fy, const double* __restrict inverse_mass,
                         double* __restrict x, double* __restrict y, double* __restrict vx, double* __restrict vy,
                         double speed_limit_squared) {
  int runaway = 0;
  for (std::int64_t i = begin; i < end; ++i) {
    double fx = 0.0, fy = 0.0;
    for (int s = 0; s < width; ++s) {
      const std::int32_t slot = slots[s * node_count + i];
      fx += slot_fx[slot];
      fy += slot_fy[slot];
    }
    // A compile-time branch: a run-time one becomes masked loads, which fault-suppress (slowly) on
    // the empty contact arrays of a run without contact.
    if constexpr (with_contact) {
      fx += contact_fx[i], fy += contact_fy[i];
      contact_fx[i] = contact_fy[i] = 0.0;
    }
    const double new_vx = vx[i] + dt * fx * inverse_mass[i];
    const double new_vy = vy[i] + dt * fy * inverse_mass[i];
    vx[i] = new_vx;
    vy[i] = new_vy;
    x[i] += dt * new_vx;
    y[i] += dt * new_vy;
    // NaN fails the comparison too, so this flags non-finite and runaway values alike.
    runaway |= !(new_vx * new_vx + new_vy * new_vy < speed_limit_squared);
  }
  return runaway;
}

template <bool with_contact, int... widths>
bool dispatch_integrate_nodes(int width, std::integer_sequence<int, widths...>, auto&&... arguments) {
  int runaway = 0;
  const bool found = ((width == widths && (runaway = integrate_node_range<widths, with_contact>(arguments...), true)) || ...);
  if (!found) throw std::logic_error("integrate_nodes: unsupported slot width");
  return runaway != 0;
}

}  // namespace

// Intrinsic FDEM meshes have 3 slots per node (its triangle and two joints); shared-node meshes
// as many as triangles meet at a node. Padding to a compile-time width unrolls the gather.
using GatherWidths = std::integer_sequence<int, 3, 4, 8, 12, 24>;

int Solver::padded_gather_width(int count) {
  for (const int width : {3, 4, 8, 12, 24})
    if (count <= width) return width;
  throw InputError(fmt::format("mesh: {} triangles meet at one node; at most 24 are supported", count));
}

bool Solver::integrate_node_share(std::int64_t begin, std::int64_t end, double dt, bool with_contact) {
  const auto node_count = static_cast<std::int64_t>(nodes_.size());
  const auto arguments = std::make_tuple(begin, end, node_count, dt, gather_slots_.data(), slot_fx_.data(), slot_fy_.data(),
                                         contact_fx_.data(), contact_fy_.data(), nodes_.inverse_mass.data(), nodes_.x.data(),
                                         nodes_.y.data(), nodes_.vx.data(), nodes_.vy.data(), speed_limit_squared_);
  return std::apply(
      [&](auto... values) {
        return with_contact ? dispatch_integrate_nodes<true>(gather_width_, GatherWidths{}, values...)
                            : dispatch_integrate_nodes<false>(gather_width_, GatherWidths{}, values...);
      },
      arguments);
}

template void Solver::triangle_share<true, true>();
template void Solver::triangle_share<true, false>();
template void Solver::triangle_share<false, true>();
template void Solver::triangle_share<false, false>();

}  // namespace brisance::fdem
