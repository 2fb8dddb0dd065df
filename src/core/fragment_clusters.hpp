// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Fragments as connected clusters, shared by both engines (analysis/fragments.hpp for the
/// triangles held by intact joints, dem/fragments.hpp for the disks held by intact bonds): the
/// union-find of the elements over their intact links, and the finishing of the mass-weighted
/// sums into fragments ordered by mass (ties by their lowest element, so ids are stable).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <vector>

namespace brisance {

/// Each element's cluster, numbered in the order of the clusters' lowest elements.
struct ElementClusters {
  std::vector<std::int32_t> cluster;        ///< per element
  std::vector<std::int32_t> first_element;  ///< per cluster: its lowest element
};

/// The clusters of `count` elements joined by the links that `visit_links(join)` reports, one
/// call join(a, b) per intact link (union-find with path halving; roots are the lowest index).
template <class VisitLinks>
ElementClusters connected_clusters(std::size_t count, VisitLinks&& visit_links) {
  std::vector<std::int32_t> parent(count);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](std::int32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  visit_links([&](std::int32_t a, std::int32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  });
  ElementClusters clusters;
  clusters.cluster.resize(count);
  std::vector<std::int32_t> root_cluster(count, -1);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int32_t root = find(static_cast<std::int32_t>(i));
    if (root_cluster[root] < 0) {  // the root is the lowest element, so it is met first
      root_cluster[root] = static_cast<std::int32_t>(clusters.first_element.size());
      clusters.first_element.push_back(static_cast<std::int32_t>(i));
    }
    clusters.cluster[i] = root_cluster[root];
  }
  return clusters;
}

/// Turns per-cluster sums (mass, area, mass x centroid, mass x velocity) into fragments:
/// centroid and velocity divided by the mass, equivalent diameter d = 2 sqrt(A / pi), ordered by
/// descending mass (ties by the lowest element); `clusters.cluster` is renumbered to match.
template <class Fragment>
std::vector<Fragment> finish_fragments(std::vector<Fragment> sums, ElementClusters& clusters) {
  for (Fragment& f : sums) {
    f.centroid_x /= f.mass, f.centroid_y /= f.mass, f.velocity_x /= f.mass, f.velocity_y /= f.mass;
    f.equivalent_diameter = 2.0 * std::sqrt(f.area / std::numbers::pi);
  }
  std::vector<std::int32_t> order(sums.size());
  std::iota(order.begin(), order.end(), 0);
  const std::vector<std::int32_t>& first = clusters.first_element;
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return sums[a].mass != sums[b].mass ? sums[a].mass > sums[b].mass : first[a] < first[b];
  });
  std::vector<std::int32_t> rank(sums.size());
  std::vector<Fragment> fragments;
  fragments.reserve(sums.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    rank[order[k]] = static_cast<std::int32_t>(k);
    fragments.push_back(sums[order[k]]);
  }
  for (std::int32_t& c : clusters.cluster) c = rank[c];
  std::vector<std::int32_t> reordered_first(first.size());
  for (std::size_t c = 0; c < first.size(); ++c) reordered_first[rank[c]] = first[c];
  clusters.first_element = std::move(reordered_first);
  return fragments;
}

}  // namespace brisance
