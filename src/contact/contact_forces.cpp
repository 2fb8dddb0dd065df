// SPDX-License-Identifier: GPL-3.0-or-later
#include "contact/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "contact/pair_forces.hpp"

namespace brisance::contact {
namespace {

/// Read-only views of the node arrays for the pair kernel.
struct NodeView {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
};

using PairForces = BasicPairForces<double>;

/// Pair count below which the loop runs on one thread.
constexpr std::int64_t minimum_parallel_pairs = 4096;

/// Pairs per chunk: the unit of work of a thread, and of the batched narrow phase.
constexpr std::int64_t chunk_pairs = 256;

/// Evaluates the pairs [begin, end), at most chunk_pairs of them, and hands the forces of each
/// pair that touches, in order, to consume(p, a_nodes, b_nodes, forces); the others have none.
/// All of it runs lane_count pairs at a time: the separating-axis test picks the pairs whose
/// triangles touch, and the potential contact and friction are evaluated for those.
template <typename Consume>
void evaluate_chunk(std::int64_t begin, std::int64_t end, const NodeView& nodes, const TrianglePair* __restrict pair_ids,
                    const std::array<std::int32_t, 3>* __restrict corners, const LawConstants& law,
                    double* __restrict history, double* __restrict energy_offsets, PairStart* __restrict starts,
                    Consume&& consume) {
  // The pairs' corners relative to A's first corner, one array per coordinate, so that the
  // separating-axis test runs lane_count pairs at a time without a branch.
  constexpr std::size_t padded = (chunk_pairs + lane_count - 1) / lane_count * lane_count;
  alignas(64) std::array<std::array<double, padded>, 14> coordinate;  // a0x a0y a1x … b2y, origin x, y
  const auto count = static_cast<std::size_t>(end - begin);
  for (std::size_t i = 0; i < padded; ++i) {
    // Lanes past the end repeat the chunk's first pair.
    const std::int64_t p = begin + static_cast<std::int64_t>(i < count ? i : 0);
    const auto& a_nodes = corners[pair_ids[p][0]];
    const auto& b_nodes = corners[pair_ids[p][1]];
    const double origin_x = nodes.x[a_nodes[0]], origin_y = nodes.y[a_nodes[0]];
    for (int k = 0; k < 3; ++k) {
      coordinate[2 * k][i] = nodes.x[a_nodes[k]] - origin_x;
      coordinate[2 * k + 1][i] = nodes.y[a_nodes[k]] - origin_y;
      coordinate[6 + 2 * k][i] = nodes.x[b_nodes[k]] - origin_x;
      coordinate[7 + 2 * k][i] = nodes.y[b_nodes[k]] - origin_y;
    }
    coordinate[12][i] = origin_x;
    coordinate[13][i] = origin_y;
  }
  std::array<std::int32_t, chunk_pairs> touching;  // positions in the chunk
  std::array<std::uint8_t, chunk_pairs> touches{};
  std::size_t touching_count = 0;
  for (std::size_t first = 0; first < count; first += lane_count) {
    std::array<Lanes, 12> lanes;
    for (int c = 0; c < 12; ++c) std::memcpy(&lanes[c], &coordinate[c][first], sizeof(Lanes));
    const Corners<Lanes> a{Vector2<Lanes>{lanes[0], lanes[1]}, {lanes[2], lanes[3]}, {lanes[4], lanes[5]}};
    const Corners<Lanes> b{Vector2<Lanes>{lanes[6], lanes[7]}, {lanes[8], lanes[9]}, {lanes[10], lanes[11]}};
    const Mask<Lanes> touch = may_touch(a, b);
    // Compaction without a branch (about half the pairs touch, unpredictably): every pair is
    // written to the next free place, which only a touching pair then keeps.
    for (int lane = 0; lane < lane_count && first + lane < count; ++lane) {
      const std::size_t i = first + static_cast<std::size_t>(lane);
      touching[touching_count] = static_cast<std::int32_t>(i);
      touches[i] = touch[lane] != 0 ? 1 : 0;
      touching_count += touches[i];
    }
  }
  // Pairs that do not touch: no force; the friction spring and the energy offset are released.
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t p = begin + static_cast<std::int64_t>(i);
    const bool keep = touches[i] != 0;
    history[p] = keep ? history[p] : 0.0;
    energy_offsets[p] = keep ? energy_offsets[p] : 0.0;
    starts[p] = keep ? starts[p] : PairStart::settled;
  }
  for (std::size_t first = 0; first < touching_count; first += lane_count) {
    // Lanes past the end repeat the batch's first pair; their results are dropped.
    Corners<Lanes> a, b;
    Vector2<Lanes> origin;
    std::array<Vector2<Lanes>, 3> velocity_a, velocity_b;
    PairHistory<Lanes> state;
    for (int lane = 0; lane < lane_count; ++lane) {
      const std::size_t i = static_cast<std::size_t>(touching[first + lane < touching_count ? first + lane : first]);
      const std::int64_t p = begin + static_cast<std::int64_t>(i);
      const auto& a_nodes = corners[pair_ids[p][0]];
      const auto& b_nodes = corners[pair_ids[p][1]];
      for (int k = 0; k < 3; ++k) {
        a[k].x[lane] = coordinate[2 * k][i], a[k].y[lane] = coordinate[2 * k + 1][i];
        b[k].x[lane] = coordinate[6 + 2 * k][i], b[k].y[lane] = coordinate[7 + 2 * k][i];
        velocity_a[k].x[lane] = nodes.vx[a_nodes[k]], velocity_a[k].y[lane] = nodes.vy[a_nodes[k]];
        velocity_b[k].x[lane] = nodes.vx[b_nodes[k]], velocity_b[k].y[lane] = nodes.vy[b_nodes[k]];
      }
      origin.x[lane] = coordinate[12][i], origin.y[lane] = coordinate[13][i];
      state.tangential_force[lane] = history[p];
      state.energy_offset[lane] = energy_offsets[p];
      state.start[lane] = static_cast<double>(starts[p]);
    }
    const BasicPairContact<Lanes> contact = prepared_contact(a, b, origin, law.penalty);
    const BasicPairForces<Lanes> forces = pair_forces(contact, a, b, origin, velocity_a, velocity_b, law, state);
    for (int lane = 0; lane < lane_count && first + lane < touching_count; ++lane) {
      const std::int64_t p = begin + touching[first + lane];
      history[p] = state.tangential_force[lane];
      energy_offsets[p] = state.energy_offset[lane];
      starts[p] = PairStart::settled;
      PairForces one;
      for (int k = 0; k < 3; ++k) {
        one.on_a[k] = {forces.on_a[k].x[lane], forces.on_a[k].y[lane]};
        one.on_b[k] = {forces.on_b[k].x[lane], forces.on_b[k].y[lane]};
      }
      one.normal_energy = forces.normal_energy[lane];
      one.tangential_energy = forces.tangential_energy[lane];
      one.dissipated = forces.dissipated[lane];
      one.handed_over = forces.handed_over[lane];
      one.active = forces.active[lane] != 0;
      consume(p, corners[pair_ids[p][0]], corners[pair_ids[p][1]], one);
    }
  }
}

}  // namespace

void ContactForces::build_slot_table(const ContactPairList& pairs,
                                     std::span<const std::array<std::int32_t, 3>> triangles, std::size_t node_count) {
  const std::size_t slot_count = 6 * pairs.pairs.size();
  std::vector<std::int32_t> count(node_count + 1, 0);
  auto slot_node = [&](std::size_t slot) {
    const TrianglePair& pair = pairs.pairs[slot / 6];
    const std::size_t corner = slot % 6;
    return corner < 3 ? triangles[pair[0]][corner] : triangles[pair[1]][corner - 3];
  };
  for (std::size_t s = 0; s < slot_count; ++s) ++count[static_cast<std::size_t>(slot_node(s)) + 1];
  // Only nodes that appear in some pair are gathered.
  gather_nodes_.clear();
  gather_offsets_.assign(1, 0);
  std::vector<std::int32_t> start(node_count, 0);
  for (std::size_t node = 0; node < node_count; ++node) {
    if (count[node + 1] == 0) continue;
    start[node] = gather_offsets_.back();
    gather_nodes_.push_back(static_cast<std::int32_t>(node));
    gather_offsets_.push_back(gather_offsets_.back() + count[node + 1]);
  }
  gather_slots_.resize(slot_count);
  for (std::size_t s = 0; s < slot_count; ++s)
    gather_slots_[static_cast<std::size_t>(start[slot_node(s)]++)] = static_cast<std::int32_t>(s);
  slot_fx_.assign(slot_count, 0.0);
  slot_fy_.assign(slot_count, 0.0);
  slot_list_ = &pairs;
  slot_generation_ = pairs.generation;
  slot_pair_count_ = pairs.pairs.size();
  slot_node_count_ = node_count;
}

void ContactForces::accumulate(std::span<const double> x, std::span<const double> y, std::span<const double> vx,
                               std::span<const double> vy, std::span<const std::array<std::int32_t, 3>> triangles,
                               ContactPairList& pairs, const ContactParameters& parameters, double time_step,
                               std::span<double> fx, std::span<double> fy) {
  const std::size_t node_count = x.size();
  if (y.size() != node_count || vx.size() != node_count || vy.size() != node_count || fx.size() != node_count ||
      fy.size() != node_count)
    throw std::invalid_argument("ContactForces::accumulate: node arrays differ in size");
  // A list assembled by hand (not by ContactSearch) gets settled pairs with no history.
  pairs.tangential_force.resize(pairs.pairs.size(), 0.0);
  pairs.energy_offset.resize(pairs.pairs.size(), 0.0);
  pairs.start.resize(pairs.pairs.size(), PairStart::settled);

  const NodeView nodes{x.data(), y.data(), vx.data(), vy.data()};
  const LawConstants law{parameters.penalty, std::tan(parameters.friction_angle), parameters.tangential_stiffness(),
                         time_step};
  const TrianglePair* __restrict pair_ids = pairs.pairs.data();
  const std::array<std::int32_t, 3>* __restrict corners = triangles.data();
  double* __restrict history = pairs.tangential_force.data();
  double* __restrict energy_offsets = pairs.energy_offset.data();
  PairStart* __restrict starts = pairs.start.data();
  const auto pair_count = static_cast<std::int64_t>(pairs.pairs.size());
  double normal_energy = 0.0, tangential_energy = 0.0, dissipated = 0.0, handed_over = 0.0;
  std::int64_t active = 0;

  // Threads only pay off beyond a few thousand pairs (waking a team costs microseconds).
  const bool parallel = pair_count >= minimum_parallel_pairs && omp_get_max_threads() > 1;

  if (strategy_ == AssemblyStrategy::pair_slots) {
    if (slot_list_ != &pairs || slot_generation_ != pairs.generation || slot_pair_count_ != pairs.pairs.size() ||
        slot_node_count_ != node_count)
      build_slot_table(pairs, triangles, node_count);
    double* __restrict slot_x = slot_fx_.data();
    double* __restrict slot_y = slot_fy_.data();
    const std::int64_t chunk_count = (pair_count + chunk_pairs - 1) / chunk_pairs;
#pragma omp parallel for if (parallel) schedule(dynamic) \
    reduction(+ : normal_energy, tangential_energy, dissipated, handed_over, active)
    for (std::int64_t chunk = 0; chunk < chunk_count; ++chunk) {
      const std::int64_t begin = chunk * chunk_pairs, end = std::min(pair_count, begin + chunk_pairs);
      std::fill(slot_x + 6 * begin, slot_x + 6 * end, 0.0);  // pairs that do not touch keep zero
      std::fill(slot_y + 6 * begin, slot_y + 6 * end, 0.0);
      evaluate_chunk(begin, end, nodes, pair_ids, corners, law,
                     history, energy_offsets, starts, [&](std::int64_t p, const auto&, const auto&, const PairForces& forces) {
                       for (int k = 0; k < 3; ++k) {
                         slot_x[6 * p + k] = forces.on_a[k].x;
                         slot_y[6 * p + k] = forces.on_a[k].y;
                         slot_x[6 * p + 3 + k] = forces.on_b[k].x;
                         slot_y[6 * p + 3 + k] = forces.on_b[k].y;
                       }
                       normal_energy += forces.normal_energy;
                       tangential_energy += forces.tangential_energy;
                       dissipated += forces.dissipated;
                       handed_over += forces.handed_over;
                       active += forces.active ? 1 : 0;
                     });
    }
    const std::int32_t* __restrict gather_nodes = gather_nodes_.data();
    const std::int32_t* __restrict offsets = gather_offsets_.data();
    const std::int32_t* __restrict slots = gather_slots_.data();
    const auto gather_count = static_cast<std::int64_t>(gather_nodes_.size());
    double* __restrict out_x = fx.data();
    double* __restrict out_y = fy.data();
#pragma omp parallel for if (parallel) schedule(static)
    for (std::int64_t g = 0; g < gather_count; ++g) {
      double sum_x = 0.0, sum_y = 0.0;
      for (std::int32_t s = offsets[g]; s < offsets[g + 1]; ++s) {
        sum_x += slot_x[slots[s]];
        sum_y += slot_y[slots[s]];
      }
      out_x[gather_nodes[g]] += sum_x;
      out_y[gather_nodes[g]] += sum_y;
    }
  } else {
    const int thread_limit = parallel ? omp_get_max_threads() : 1;
    // One thread needs no copies: scatter straight into fx, fy.
    if (thread_limit > 1) thread_forces_.resize(static_cast<std::size_t>(thread_limit) * 2 * node_count);
    double* __restrict buffers = thread_forces_.data();
    double* __restrict out_x = fx.data();
    double* __restrict out_y = fy.data();
    const auto node_total = static_cast<std::int64_t>(node_count);
#pragma omp parallel if (thread_limit > 1) \
    reduction(+ : normal_energy, tangential_energy, dissipated, handed_over, active)
    {
      const int threads = omp_get_num_threads();
      double* own_x = out_x;
      double* own_y = out_y;
      if (threads > 1) {
        own_x = buffers + static_cast<std::size_t>(omp_get_thread_num()) * 2 * node_count;
        own_y = own_x + node_count;
        std::fill(own_x, own_x + 2 * node_count, 0.0);
      }
      // Static chunks: each thread's buffer, and so the sum, is the same run to run for a given
      // thread count (dynamic scheduling would make the summation order vary).
      const std::int64_t chunk_count = (pair_count + chunk_pairs - 1) / chunk_pairs;
#pragma omp for schedule(static, 1)
      for (std::int64_t chunk = 0; chunk < chunk_count; ++chunk) {
        evaluate_chunk(chunk * chunk_pairs, std::min(pair_count, (chunk + 1) * chunk_pairs), nodes, pair_ids, corners,
                       law, history, energy_offsets, starts,
                       [&](std::int64_t, const auto& a_nodes, const auto& b_nodes, const PairForces& forces) {
                         handed_over += forces.handed_over;
                         if (!forces.active) return;
                         for (int k = 0; k < 3; ++k) {
                           own_x[a_nodes[k]] += forces.on_a[k].x;
                           own_y[a_nodes[k]] += forces.on_a[k].y;
                           own_x[b_nodes[k]] += forces.on_b[k].x;
                           own_y[b_nodes[k]] += forces.on_b[k].y;
                         }
                         normal_energy += forces.normal_energy;
                         tangential_energy += forces.tangential_energy;
                         dissipated += forces.dissipated;
                         active += 1;
                       });
      }
      // The implicit barrier above makes every copy complete before the node-wise sum.
      if (threads > 1) {
#pragma omp for schedule(static)
        for (std::int64_t i = 0; i < node_total; ++i) {
          double sum_x = 0.0, sum_y = 0.0;
          for (int t = 0; t < threads; ++t) {
            sum_x += buffers[static_cast<std::size_t>(t) * 2 * node_count + static_cast<std::size_t>(i)];
            sum_y += buffers[(static_cast<std::size_t>(t) * 2 + 1) * node_count + static_cast<std::size_t>(i)];
          }
          out_x[i] += sum_x;
          out_y[i] += sum_y;
        }
      }
    }
  }
  energies_.normal_elastic = normal_energy;
  energies_.tangential_elastic = tangential_energy;
  energies_.frictional_dissipation += dissipated;
  energies_.handed_over = handed_over;
  energies_.active_pairs = active;
}

}  // namespace brisance::contact
