// SPDX-License-Identifier: GPL-3.0-or-later
#include "contact/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "contact/pair_forces.hpp"
#include "core/parallel.hpp"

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
                    const std::array<std::int32_t, 3>* __restrict corners, const LawConstants& law, double* __restrict history,
                    double* __restrict energy_offsets, PairStart* __restrict starts, Consume&& consume) {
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

/// Adds, in pair order, the forces of the touching pairs [begin, end) (`touching`, six slots per
/// pair: a's corners then b's) on the nodes [first_node, end_node) into fx, fy; other nodes are
/// left alone, so threads with disjoint node ranges never write the same place. Each node gets
/// exactly the additions, in exactly the order, of a serial scatter of the pairs.
void scatter_owned_nodes(std::int64_t begin, std::int64_t end, const TrianglePair* __restrict pair_ids,
                         const std::array<std::int32_t, 3>* __restrict corners, const std::uint8_t* __restrict touching,
                         const double* __restrict slot_x, const double* __restrict slot_y, std::int64_t first_node,
                         std::int64_t end_node, double* __restrict fx, double* __restrict fy) {
  // One unsigned comparison tests first_node ≤ node < end_node.
  const auto width = static_cast<std::uint64_t>(end_node - first_node);
  auto owned = [&](std::int32_t node) { return static_cast<std::uint64_t>(node - first_node) < width; };
  for (std::int64_t p = begin; p < end; ++p) {
    if (!touching[p]) continue;
    const auto& a_nodes = corners[pair_ids[p][0]];
    const auto& b_nodes = corners[pair_ids[p][1]];
    for (int k = 0; k < 3; ++k) {
      if (owned(a_nodes[k])) fx[a_nodes[k]] += slot_x[6 * p + k], fy[a_nodes[k]] += slot_y[6 * p + k];
      if (owned(b_nodes[k])) fx[b_nodes[k]] += slot_x[6 * p + 3 + k], fy[b_nodes[k]] += slot_y[6 * p + 3 + k];
    }
  }
}

}  // namespace

void ContactForces::build_slot_table(const ContactPairList& pairs, std::span<const std::array<std::int32_t, 3>> triangles,
                                     std::size_t node_count) {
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

void ContactForces::prepare(std::span<const double> x, std::span<const double> y, std::span<const double> vx,
                            std::span<const double> vy, std::span<const std::array<std::int32_t, 3>> triangles,
                            ContactPairList& pairs, const ContactParameters& parameters, double time_step, std::span<double> fx,
                            std::span<double> fy) {
  const std::size_t node_count = x.size();
  if (y.size() != node_count || vx.size() != node_count || vy.size() != node_count || fx.size() != node_count ||
      fy.size() != node_count)
    throw std::invalid_argument("ContactForces: node arrays differ in size");
  // A list assembled by hand (not by ContactSearch) gets settled pairs with no history.
  pairs.tangential_force.resize(pairs.pairs.size(), 0.0);
  pairs.energy_offset.resize(pairs.pairs.size(), 0.0);
  pairs.start.resize(pairs.pairs.size(), PairStart::settled);
  const auto pair_count = static_cast<std::int64_t>(pairs.pairs.size());
  const core::FixedChunks chunks(pair_count, chunk_pairs);
  // The energies are summed per chunk of pairs and the chunks in order (core/parallel.hpp), so
  // that they are the same on any thread count.
  chunk_sums_.assign(static_cast<std::size_t>(chunks.chunk_count()), ChunkSums{});
  if (strategy_ == AssemblyStrategy::ordered_scatter) {
    pair_fx_.resize(static_cast<std::size_t>(6 * pair_count));
    pair_fy_.resize(static_cast<std::size_t>(6 * pair_count));
    pair_active_.resize(static_cast<std::size_t>(pair_count));
    chunk_nodes_.resize(static_cast<std::size_t>(chunks.chunk_count()));
  }
  pass_ = Pass{x.data(),
               y.data(),
               vx.data(),
               vy.data(),
               triangles.data(),
               &pairs,
               parameters.penalty,
               std::tan(parameters.friction_angle),
               parameters.tangential_stiffness(),
               time_step,
               fx.data(),
               fy.data(),
               node_count};
}

void ContactForces::evaluate_share() {
  if (strategy_ != AssemblyStrategy::ordered_scatter)
    throw std::logic_error("ContactForces::evaluate_share: ordered_scatter only");
  const NodeView nodes{pass_.x, pass_.y, pass_.vx, pass_.vy};
  const LawConstants law{pass_.penalty, pass_.friction_coefficient, pass_.tangential_stiffness, pass_.time_step};
  ContactPairList& pairs = *pass_.pairs;
  const TrianglePair* __restrict pair_ids = pairs.pairs.data();
  const std::array<std::int32_t, 3>* __restrict corners = pass_.triangles;
  double* __restrict history = pairs.tangential_force.data();
  double* __restrict energy_offsets = pairs.energy_offset.data();
  PairStart* __restrict starts = pairs.start.data();
  const core::FixedChunks chunks(static_cast<std::int64_t>(pairs.pairs.size()), chunk_pairs);
  ChunkSums* __restrict chunk_sums = chunk_sums_.data();
  if (omp_get_num_threads() == 1) {
    // Ordered scatter on one thread: each touching pair's forces straight into fx, fy, in pair order.
    double* __restrict out_x = pass_.fx;
    double* __restrict out_y = pass_.fy;
    for (std::int64_t chunk = 0; chunk < chunks.chunk_count(); ++chunk) {
      ChunkSums sums;
      evaluate_chunk(chunks.begin(chunk), chunks.end(chunk), nodes, pair_ids, corners, law, history, energy_offsets, starts,
                     [&](std::int64_t, const auto& a_nodes, const auto& b_nodes, const PairForces& forces) {
                       sums.handed_over += forces.handed_over;
                       if (!forces.active) return;
                       for (int k = 0; k < 3; ++k) {
                         out_x[a_nodes[k]] += forces.on_a[k].x;
                         out_y[a_nodes[k]] += forces.on_a[k].y;
                         out_x[b_nodes[k]] += forces.on_b[k].x;
                         out_y[b_nodes[k]] += forces.on_b[k].y;
                       }
                       sums.add_active(forces);
                     });
      chunk_sums[chunk] = sums;
    }
    return;
  }
  // On several threads the chunks' pair forces go to per-pair slots, scattered by scatter_share.
  // Dynamic: the chunks cost very different amounts (half their pairs touch, unpredictably), and
  // in a step's region they also even out what the threads did before.
  std::array<std::int32_t, 2>* __restrict chunk_nodes = chunk_nodes_.data();
  double* __restrict pair_x = pair_fx_.data();
  double* __restrict pair_y = pair_fy_.data();
  std::uint8_t* __restrict pair_active = pair_active_.data();
#pragma omp for schedule(dynamic) nowait
  for (std::int64_t chunk = 0; chunk < chunks.chunk_count(); ++chunk) {
    const std::int64_t begin = chunks.begin(chunk), end = chunks.end(chunk);
    std::fill(pair_active + begin, pair_active + end, std::uint8_t{0});
    ChunkSums sums;
    std::int32_t lowest = std::numeric_limits<std::int32_t>::max(), highest = -1;
    evaluate_chunk(begin, end, nodes, pair_ids, corners, law, history, energy_offsets, starts,
                   [&](std::int64_t p, const auto& a_nodes, const auto& b_nodes, const PairForces& forces) {
                     sums.handed_over += forces.handed_over;
                     if (!forces.active) return;
                     pair_active[p] = 1;
                     for (int k = 0; k < 3; ++k) {
                       pair_x[6 * p + k] = forces.on_a[k].x;
                       pair_y[6 * p + k] = forces.on_a[k].y;
                       pair_x[6 * p + 3 + k] = forces.on_b[k].x;
                       pair_y[6 * p + 3 + k] = forces.on_b[k].y;
                       lowest = std::min({lowest, a_nodes[k], b_nodes[k]});
                       highest = std::max({highest, a_nodes[k], b_nodes[k]});
                     }
                     sums.add_active(forces);
                   });
    chunk_sums[chunk] = sums;
    chunk_nodes[chunk] = {lowest, highest};
  }
}

void ContactForces::scatter_share(std::int64_t first_node, std::int64_t end_node) {
  if (omp_get_num_threads() == 1) return;  // evaluate_share added the forces already
  // A thread skips the chunks that touch none of its nodes: with the nodes numbered along a
  // space-filling curve, most chunks lie within one thread's range.
  const ContactPairList& pairs = *pass_.pairs;
  const core::FixedChunks chunks(static_cast<std::int64_t>(pairs.pairs.size()), chunk_pairs);
  for (std::int64_t chunk = 0; chunk < chunks.chunk_count(); ++chunk)
    if (chunk_nodes_[chunk][1] >= first_node && chunk_nodes_[chunk][0] < end_node)
      scatter_owned_nodes(chunks.begin(chunk), chunks.end(chunk), pairs.pairs.data(), pass_.triangles, pair_active_.data(),
                          pair_fx_.data(), pair_fy_.data(), first_node, end_node, pass_.fx, pass_.fy);
}

void ContactForces::finish() {
  const ChunkSums total = core::ordered_sum(chunk_sums_);
  energies_.normal_elastic = total.normal_energy;
  energies_.tangential_elastic = total.tangential_energy;
  energies_.frictional_dissipation += total.dissipated;
  energies_.handed_over = total.handed_over;
  energies_.active_pairs = total.active;
  pass_ = Pass{};
}

void ContactForces::accumulate(std::span<const double> x, std::span<const double> y, std::span<const double> vx,
                               std::span<const double> vy, std::span<const std::array<std::int32_t, 3>> triangles,
                               ContactPairList& pairs, const ContactParameters& parameters, double time_step,
                               std::span<double> fx, std::span<double> fy) {
  prepare(x, y, vx, vy, triangles, pairs, parameters, time_step, fx, fy);
  const auto pair_count = static_cast<std::int64_t>(pairs.pairs.size());
  // Threads only pay off beyond a few thousand pairs (waking a team costs microseconds).
  const bool parallel = pair_count >= minimum_parallel_pairs && omp_get_max_threads() > 1;
  if (strategy_ == AssemblyStrategy::ordered_scatter) {
#pragma omp parallel if (parallel)
    {
      evaluate_share();
      // Every slot complete before the scatter.
#pragma omp barrier
      const std::int64_t threads = omp_get_num_threads(), thread = omp_get_thread_num();
      const auto node_total = static_cast<std::int64_t>(x.size());
      scatter_share(node_total * thread / threads, node_total * (thread + 1) / threads);
    }
    finish();
    return;
  }
  const std::size_t node_count = x.size();
  const NodeView nodes{x.data(), y.data(), vx.data(), vy.data()};
  const TrianglePair* __restrict pair_ids = pairs.pairs.data();
  const std::array<std::int32_t, 3>* __restrict corners = triangles.data();
  double* __restrict history = pairs.tangential_force.data();
  double* __restrict energy_offsets = pairs.energy_offset.data();
  PairStart* __restrict starts = pairs.start.data();
  const core::FixedChunks chunks(pair_count, chunk_pairs);
  ChunkSums* __restrict chunk_sums = chunk_sums_.data();
  const LawConstants law{pass_.penalty, pass_.friction_coefficient, pass_.tangential_stiffness, pass_.time_step};
  if (slot_list_ != &pairs || slot_generation_ != pairs.generation || slot_pair_count_ != pairs.pairs.size() ||
      slot_node_count_ != node_count)
    build_slot_table(pairs, triangles, node_count);
  double* __restrict slot_x = slot_fx_.data();
  double* __restrict slot_y = slot_fy_.data();
#pragma omp parallel for if (parallel) schedule(dynamic)
  for (std::int64_t chunk = 0; chunk < chunks.chunk_count(); ++chunk) {
    const std::int64_t begin = chunks.begin(chunk), end = chunks.end(chunk);
    std::fill(slot_x + 6 * begin, slot_x + 6 * end, 0.0);  // pairs that do not touch keep zero
    std::fill(slot_y + 6 * begin, slot_y + 6 * end, 0.0);
    ChunkSums sums;
    evaluate_chunk(begin, end, nodes, pair_ids, corners, law, history, energy_offsets, starts,
                   [&](std::int64_t p, const auto&, const auto&, const PairForces& forces) {
                     for (int k = 0; k < 3; ++k) {
                       slot_x[6 * p + k] = forces.on_a[k].x;
                       slot_y[6 * p + k] = forces.on_a[k].y;
                       slot_x[6 * p + 3 + k] = forces.on_b[k].x;
                       slot_y[6 * p + 3 + k] = forces.on_b[k].y;
                     }
                     sums.normal_energy += forces.normal_energy;
                     sums.tangential_energy += forces.tangential_energy;
                     sums.dissipated += forces.dissipated;
                     sums.handed_over += forces.handed_over;
                     sums.active += forces.active ? 1 : 0;
                   });
    chunk_sums[chunk] = sums;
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
  finish();
}

}  // namespace brisance::contact
