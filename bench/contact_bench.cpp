// SPDX-License-Identifier: GPL-3.0-or-later
// Throughput of the contact narrow phase (Munjiza's potential contact, both ways, with its exact
// gradient, batched as ContactForces runs it) in pairs per second, on the candidate pairs of a "fragmented" layout: a 100 × 100
// grid of cells of two triangles, each owning its nodes, jittered by 2 % of the cell so that
// neighbours overlap slightly along their shared edges and corners, as the faces of broken joints do.
//   build/bench/brisance_bench --benchmark_filter=NarrowPhase --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "contact/contact_search.hpp"
#include "contact/potential_contact.hpp"
#include "narrow_phase.hpp"

namespace {

using namespace brisance::contact;

struct PairSet {
  std::vector<std::array<TriangleCorners, 2>> pairs;
  std::size_t overlapping = 0;
};

const PairSet& fragmented_pairs() {
  static const PairSet set = [] {
    constexpr int cells = 100;
    constexpr double side = 0.01, jitter = 0.02;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> x, y;
    std::vector<std::array<std::int32_t, 3>> triangles;
    for (int row = 0; row < cells; ++row)
      for (int column = 0; column < cells; ++column) {
        const double x0 = column * side, y0 = row * side;
        const double corners[2][6] = {{x0, y0, x0 + side, y0, x0 + side, y0 + side},
                                      {x0, y0, x0 + side, y0 + side, x0, y0 + side}};
        for (const auto& c : corners) {
          const auto first = static_cast<std::int32_t>(x.size());
          for (int k = 0; k < 3; ++k) {
            x.push_back(c[2 * k] + jitter * side * unit(random));
            y.push_back(c[2 * k + 1] + jitter * side * unit(random));
          }
          triangles.push_back({first, first + 1, first + 2});
        }
      }
    ContactSearch search(0.1 * side);
    search.update(x, y, triangles);
    PairSet result;
    for (const auto& [a, b] : search.pair_list().pairs) {
      std::array<TriangleCorners, 2> pair;
      for (int k = 0; k < 3; ++k) {
        pair[0][k] = {x[triangles[a][k]], y[triangles[a][k]]};
        pair[1][k] = {x[triangles[b][k]], y[triangles[b][k]]};
      }
      result.overlapping += potential_contact(pair[0], pair[1], 1.0).active ? 1 : 0;
      result.pairs.push_back(pair);
    }
    return result;
  }();
  return set;
}

void NarrowPhase(benchmark::State& state) {
  const PairSet& set = fragmented_pairs();
  std::vector<TouchingPair> touching;
  std::vector<PairContact> contacts;
  for (auto _ : state) {
    brisance::bench::batched_narrow_phase(set.pairs, 78.2e9, touching, contacts);
    benchmark::DoNotOptimize(contacts.data());
  }
  state.counters["pairs"] = static_cast<double>(set.pairs.size());
  state.counters["overlapping_pairs"] = static_cast<double>(set.overlapping);
  state.counters["pairs_per_second"] =
      benchmark::Counter(static_cast<double>(set.pairs.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(NarrowPhase)->Unit(benchmark::kMillisecond);

}  // namespace
