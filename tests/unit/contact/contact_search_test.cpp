// SPDX-License-Identifier: GPL-3.0-or-later
// The buffered contact search: re-searches only beyond buffer/2 of motion, never misses an
// overlapping pair in between, applies the exclusion only on rebuilds, and carries the
// friction history of persisting pairs.
#include "contact/contact_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "contact/potential_contact.hpp"
#include "contact_test_support.hpp"

namespace brisance::contact {
namespace {

struct Soup {
  std::vector<double> x, y;
  std::vector<std::array<std::int32_t, 3>> triangles;
};

Soup random_soup(unsigned seed, int count, double extent, double size) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> position(0.0, extent);
  Soup soup;
  for (int t = 0; t < count; ++t) {
    const auto p = testing::random_triangle(random, position(random), position(random), size);
    const auto first = static_cast<std::int32_t>(soup.x.size());
    for (int k = 0; k < 3; ++k) {
      soup.x.push_back(p[2 * k]);
      soup.y.push_back(p[2 * k + 1]);
    }
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

bool overlapping(const Soup& soup, std::int32_t i, std::int32_t j) {
  TriangleCorners a, b;
  for (int k = 0; k < 3; ++k) {
    a[k] = {soup.x[soup.triangles[i][k]], soup.y[soup.triangles[i][k]]};
    b[k] = {soup.x[soup.triangles[j][k]], soup.y[soup.triangles[j][k]]};
  }
  return may_touch(a, b);
}

TEST(ContactSearch, SearchesOnlyBeyondHalfTheBuffer) {
  Soup soup = random_soup(3, 200, 1.0, 0.08);
  const double buffer = 0.01;
  ContactSearch search(buffer);
  EXPECT_TRUE(search.update(soup.x, soup.y, soup.triangles));
  EXPECT_EQ(search.search_count(), 1);
  for (auto& value : soup.x) value += 0.45 * buffer;  // everything moves, but by less than buffer/2
  for (auto& value : soup.y) value -= 0.45 * buffer;
  EXPECT_FALSE(search.update(soup.x, soup.y, soup.triangles));
  soup.y[17] -= 0.1 * buffer;  // one node now 0.55 buffer from where it was
  EXPECT_TRUE(search.update(soup.x, soup.y, soup.triangles));
  EXPECT_EQ(search.search_count(), 2);
  search.invalidate();
  EXPECT_TRUE(search.update(soup.x, soup.y, soup.triangles));
  EXPECT_EQ(search.search_count(), 3);
  soup.x[5] = std::numeric_limits<double>::quiet_NaN();  // a blown-up node counts as moved
  EXPECT_TRUE(search.update(soup.x, soup.y, soup.triangles));
}

TEST(ContactSearch, NeverMissesAnOverlapBetweenSearches) {
  // Random walk of a dense soup: after every update the list holds every overlapping pair.
  Soup soup = random_soup(5, 300, 1.0, 0.09);
  std::mt19937 random(9);
  std::normal_distribution<double> kick(0.0, 1.0);
  std::vector<double> velocity_x(soup.x.size()), velocity_y(soup.x.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {  // rigid drift per triangle
    const double vx = kick(random), vy = kick(random);
    for (const std::int32_t node : soup.triangles[t]) {
      velocity_x[node] = vx;
      velocity_y[node] = vy;
    }
  }
  ContactSearch search(0.02);
  int checked = 0;
  for (int step = 0; step < 200; ++step) {
    for (std::size_t i = 0; i < soup.x.size(); ++i) {
      soup.x[i] += 1e-3 * velocity_x[i];
      soup.y[i] += 1e-3 * velocity_y[i];
    }
    search.update(soup.x, soup.y, soup.triangles);
    const auto& pairs = search.pair_list().pairs;
    for (const auto& pair : brute_force_pairs(soup.x, soup.y, soup.triangles, 0.0)) {
      if (!overlapping(soup, pair[0], pair[1])) continue;
      ++checked;
      ASSERT_TRUE(std::binary_search(pairs.begin(), pairs.end(), pair)) << "step " << step;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(search.search_count(), 3);
  EXPECT_LT(search.search_count(), 100);  // the buffer saved most searches
}

TEST(ContactSearch, ExclusionIsEvaluatedOnlyOnRebuild) {
  Soup soup = random_soup(21, 200, 1.0, 0.1);
  std::int64_t calls = 0;
  // "Bonded" pairs: triangles whose ids have the same parity.
  ContactSearch search(0.01, [&calls](std::int32_t i, std::int32_t j) {
    ++calls;
    return (i - j) % 2 == 0;
  });
  search.update(soup.x, soup.y, soup.triangles);
  const std::int64_t after_first = calls;
  EXPECT_GT(after_first, 0);
  for (const auto& pair : search.pair_list().pairs) EXPECT_NE((pair[0] - pair[1]) % 2, 0);
  for (int step = 0; step < 10; ++step) EXPECT_FALSE(search.update(soup.x, soup.y, soup.triangles));
  EXPECT_EQ(calls, after_first);
  const auto all = brute_force_pairs(soup.x, soup.y, soup.triangles, 0.01);
  EXPECT_EQ(after_first, static_cast<std::int64_t>(all.size()));
}

TEST(ContactSearch, CarriesFrictionHistoryOfPersistingPairs) {
  Soup soup = random_soup(31, 150, 1.0, 0.1);
  ContactSearch search(0.01);
  search.update(soup.x, soup.y, soup.triangles);
  ContactPairList& list = search.pair_list();
  ASSERT_EQ(list.tangential_force.size(), list.pairs.size());
  const auto code = [](const TrianglePair& pair) { return 1000.0 * pair[0] + pair[1] + 0.5; };
  for (std::size_t p = 0; p < list.pairs.size(); ++p) list.tangential_force[p] = code(list.pairs[p]);
  const auto old_pairs = list.pairs;
  const std::uint64_t old_generation = list.generation;
  // Move half of the triangles far enough that some pairs vanish and others appear.
  for (std::size_t t = 0; t < soup.triangles.size(); t += 2)
    for (const std::int32_t node : soup.triangles[t]) soup.x[node] += 0.03;
  ASSERT_TRUE(search.update(soup.x, soup.y, soup.triangles));
  EXPECT_NE(list.generation, old_generation);
  int kept = 0, fresh = 0;
  for (std::size_t p = 0; p < list.pairs.size(); ++p) {
    if (std::binary_search(old_pairs.begin(), old_pairs.end(), list.pairs[p])) {
      EXPECT_EQ(list.tangential_force[p], code(list.pairs[p]));
      ++kept;
    } else {
      EXPECT_EQ(list.tangential_force[p], 0.0);
      ++fresh;
    }
  }
  EXPECT_GT(kept, 10);
  EXPECT_GT(fresh, 10);
}

TEST(ContactSearch, InsertPairsKeepsOrderAndHistory) {
  Soup soup = random_soup(41, 100, 1.0, 0.1);
  ContactSearch search(0.01, [](std::int32_t i, std::int32_t j) { return i == 0 && j == 99; });
  search.update(soup.x, soup.y, soup.triangles);
  ContactPairList& list = search.pair_list();
  std::fill(list.tangential_force.begin(), list.tangential_force.end(), 7.0);
  const std::size_t before = list.pairs.size();
  const std::uint64_t generation = list.generation;
  ASSERT_GT(before, 0u);
  const TrianglePair existing = list.pairs[0];
  const bool listed_before = std::binary_search(list.pairs.begin(), list.pairs.end(), TrianglePair{3, 98});
  const std::vector<TrianglePair> added{{98, 3}, {3, 98}, {existing[1], existing[0]}, {99, 0}, {5, 5}};
  search.insert_pairs(added);
  EXPECT_TRUE(std::is_sorted(list.pairs.begin(), list.pairs.end()));
  EXPECT_EQ(std::adjacent_find(list.pairs.begin(), list.pairs.end()), list.pairs.end());
  const TrianglePair inserted{3, 98}, excluded{0, 99};
  EXPECT_TRUE(std::binary_search(list.pairs.begin(), list.pairs.end(), inserted));
  EXPECT_FALSE(std::binary_search(list.pairs.begin(), list.pairs.end(), excluded));
  EXPECT_NE(list.generation, generation);
  for (std::size_t p = 0; p < list.pairs.size(); ++p)
    EXPECT_EQ(list.tangential_force[p], list.pairs[p] == inserted && !listed_before ? 0.0 : 7.0);
  EXPECT_EQ(list.pairs.size(), before + (listed_before ? 0 : 1));
}

TEST(ContactSearch, RejectsNonPositiveBuffer) {
  EXPECT_THROW(ContactSearch(0.0), std::invalid_argument);
  EXPECT_THROW(ContactSearch(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace brisance::contact
