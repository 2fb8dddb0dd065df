// SPDX-License-Identifier: GPL-3.0-or-later
#include "contact/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "contact/coulomb_friction.hpp"
#include "contact/potential_contact.hpp"

namespace brisance::contact {
namespace {

/// Read-only views of the node arrays for the pair kernel.
struct NodeView {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
};

/// Forces on the six corners of one pair and its energy terms.
struct PairForces {
  std::array<Point, 3> on_a{}, on_b{};
  double normal_energy = 0.0, tangential_energy = 0.0, dissipated = 0.0;
  double handed_over = 0.0;  ///< W at the first evaluation of a handover pair
  bool active = false;
};

/// A triangle's corners from the node arrays.
inline TriangleCorners corners_of(const NodeView& nodes, const std::array<std::int32_t, 3>& corner_nodes) {
  return {Point{nodes.x[corner_nodes[0]], nodes.y[corner_nodes[0]]}, Point{nodes.x[corner_nodes[1]], nodes.y[corner_nodes[1]]},
          Point{nodes.x[corner_nodes[2]], nodes.y[corner_nodes[2]]}};
}

/// Pair count below which the loop runs on one thread.
constexpr std::int64_t minimum_parallel_pairs = 4096;

/// Law constants hoisted out of the loop.
struct LawConstants {
  double penalty, friction_coefficient, tangential_stiffness, time_step;
};

/// The pair potential U(W) for an energy offset W₀ ≥ 0, and its slope dU/dW: U = W when W₀ = 0;
/// otherwise 0 up to W₀, then a soft start (W − W₀)²/(2W₀) up to 2W₀, then W − 3W₀/2. U and the
/// force U′(W) ∇W are continuous, so a pair that starts overlapping neither releases its energy
/// nor gets a sudden preloaded force (which would chatter, and gain energy, in an explicit step).
struct OffsetPotential {
  double energy;  ///< U [J/m]
  double slope;   ///< dU/dW
};

inline OffsetPotential offset_potential(double energy, double offset) {
  if (!(offset > 0.0)) return {energy, 1.0};
  const double excess = energy - offset;
  if (excess <= 0.0) return {0.0, 0.0};
  if (excess < offset) return {0.5 * excess * excess / offset, excess / offset};
  return {excess - 0.5 * offset, 1.0};
}

/// One pair's forces from its potential contact `contact` (zero when the triangles do not touch):
/// the energy offset, then friction at the overlap centroid P along the tangent of the total
/// normal force. The friction force acts on A at P and, reversed, on B at the same P,
/// distributed by each triangle's shape functions: momentum and angular momentum balance.
inline PairForces pair_forces(const NodeView& nodes, const std::array<std::int32_t, 3>& a_nodes,
                              const std::array<std::int32_t, 3>& b_nodes, const LawConstants& law,
                              const PairContact& contact, double& tangential_force, double& energy_offset,
                              PairStart& start) {
  PairForces out;
  // The energy offset W₀ (see ContactPairList): set at the first evaluation, cleared once apart.
  if (start != PairStart::settled) {
    if (start == PairStart::handover) out.handed_over = contact.energy;
    energy_offset = start == PairStart::fresh ? contact.energy : 0.0;
    start = PairStart::settled;
  }
  if (!contact.active) energy_offset = 0.0;
  const OffsetPotential potential = offset_potential(contact.energy, energy_offset);
  if (!contact.active || !(potential.slope > 0.0)) {
    tangential_force = 0.0;  // separated (or within the offset): the friction spring is released
    return out;
  }
  out.active = true;
  for (int k = 0; k < 3; ++k) {
    out.on_a[k] = potential.slope * contact.force_a[k];
    out.on_b[k] = potential.slope * contact.force_b[k];
  }
  out.normal_energy = potential.energy;
  const Point total = out.on_a[0] + out.on_a[1] + out.on_a[2];
  const double normal_force = std::sqrt(dot(total, total));
  if (!(law.friction_coefficient > 0.0) || !(normal_force > 0.0)) {
    tangential_force = 0.0;
    return out;
  }
  const Point normal = (1.0 / normal_force) * total;  // pushes A away from B
  const Point tangent{-normal.y, normal.x};
  const TriangleCorners a = corners_of(nodes, a_nodes), b = corners_of(nodes, b_nodes);
  const std::array<double, 3> weight_a = barycentric(a, contact.overlap_centroid);
  const std::array<double, 3> weight_b = barycentric(b, contact.overlap_centroid);
  Point relative{};
  for (int k = 0; k < 3; ++k) {
    relative += weight_a[k] * Point{nodes.vx[a_nodes[k]], nodes.vy[a_nodes[k]]};
    relative -= weight_b[k] * Point{nodes.vx[b_nodes[k]], nodes.vy[b_nodes[k]]};
  }
  const TangentialUpdate update = coulomb_return_mapping(tangential_force, dot(relative, tangent) * law.time_step,
                                                         normal_force, law.friction_coefficient,
                                                         law.tangential_stiffness);
  tangential_force = update.force;
  out.tangential_energy = update.elastic_energy;
  out.dissipated = update.dissipated;
  for (int k = 0; k < 3; ++k) {
    out.on_a[k] += (update.force * weight_a[k]) * tangent;
    out.on_b[k] -= (update.force * weight_b[k]) * tangent;
  }
  return out;
}

/// Pairs per chunk: the unit of work of a thread, and of the batched narrow phase.
constexpr std::int64_t chunk_pairs = 256;

/// Evaluates the pairs [begin, end), at most chunk_pairs of them, and hands the forces of each
/// pair that touches, in order, to consume(p, a_nodes, b_nodes, forces); the others have none.
/// The narrow phase runs batched: the separating-axis test picks the pairs whose triangles
/// touch, lane_count at a time, and touching_contacts evaluates those, lane_count at a time.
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
  std::array<TouchingPair, chunk_pairs> touching;
  std::array<PairContact, chunk_pairs> contacts;
  std::array<std::int32_t, chunk_pairs> touching_index;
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
      TouchingPair& pair = touching[touching_count];
      for (int k = 0; k < 3; ++k) {
        pair.a[k] = {coordinate[2 * k][i], coordinate[2 * k + 1][i]};
        pair.b[k] = {coordinate[6 + 2 * k][i], coordinate[7 + 2 * k][i]};
      }
      pair.origin = {coordinate[12][i], coordinate[13][i]};
      touching_index[touching_count] = static_cast<std::int32_t>(i);
      touching_count += touch[lane] != 0 ? 1 : 0;
    }
  }
  touching_contacts(std::span(touching.data(), touching_count), law.penalty, std::span(contacts.data(), touching_count));
  // Pairs that do not touch: no force; the friction spring and the energy offset are released.
  std::array<std::uint8_t, chunk_pairs> touches{};
  for (std::size_t t = 0; t < touching_count; ++t) touches[static_cast<std::size_t>(touching_index[t])] = 1;
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t p = begin + static_cast<std::int64_t>(i);
    const bool keep = touches[i] != 0;
    history[p] = keep ? history[p] : 0.0;
    energy_offsets[p] = keep ? energy_offsets[p] : 0.0;
    starts[p] = keep ? starts[p] : PairStart::settled;
  }
  for (std::size_t t = 0; t < touching_count; ++t) {
    const std::int64_t p = begin + touching_index[t];
    const auto& a_nodes = corners[pair_ids[p][0]];
    const auto& b_nodes = corners[pair_ids[p][1]];
    consume(p, a_nodes, b_nodes, pair_forces(nodes, a_nodes, b_nodes, law, contacts[t], history[p], energy_offsets[p], starts[p]));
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
