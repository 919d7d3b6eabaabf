// The Verlet contact list: candidates match a brute-force search, stay sorted by (i, j), the blocks'
// interior and cross pairs partition them with complete, ascending cross incidence, the tangential
// history and the pair cache survive a rebuild for the pairs that persist while new pairs start from
// none, the same on 1 and 2 threads, and joined beads are never candidates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

#include "dem/contact_list.hpp"

namespace vac::dem {
namespace {

ParticleState random_state(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 60), r(0.8, 1.2);
  ParticleState s;
  for (std::size_t i = 0; i < n; ++i) s.add({u(rng), u(rng)}, r(rng), 1e-9);
  return s;
}

void expect_matches_brute_force(const ContactList& list, const ParticleState& s, double skin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected, got;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j)
      if (norm(s.position[j] - s.position[i]) < s.radius[i] + s.radius[j] + skin) expected.push_back({i, j});
  for (std::size_t c = 0; c < list.candidate_count(); ++c) got.push_back({list.first()[c], list.second()[c]});
  EXPECT_EQ(got, expected);  // the same pairs, in (i, j) order
}

TEST(ContactList, CandidatesAreThoseOfABruteForceSearchInOrder) {
  const ParticleState s = random_state(400, 1);
  ContactList list;
  list.update(s, 1);
  double r_min = INFINITY;
  for (double r : s.radius) r_min = std::min(r_min, r);
  expect_matches_brute_force(list, s, 0.2 * r_min);
}

TEST(ContactList, BlocksSplitThePairsIntoInteriorAndCrossWithCompleteAscendingIncidence) {
  const ParticleState s = random_state(5000, 4);  // 1024 a block: 5 blocks
  ContactList list;
  list.update(s, 1);
  const std::size_t b = list.block_size();
  ASSERT_EQ(b, 1024u);
  ASSERT_EQ(list.block_start().size(), 6u);
  std::vector<std::uint32_t> cross;
  for (std::size_t block = 0; block + 1 < list.block_start().size(); ++block)
    for (std::uint32_t c = list.block_start()[block]; c < list.block_start()[block + 1]; ++c) {
      EXPECT_EQ(list.first()[c] / b, block);  // the pairs whose i lies in the block
      if (list.second()[c] / b != block) cross.push_back(c);
    }
  EXPECT_EQ(list.block_start().back(), list.candidate_count());
  EXPECT_EQ(list.cross(), cross);
  EXPECT_GT(cross.size(), 10u);
  // Every cross pair under both its particles, each particle's positions ascending.
  std::vector<int> seen(cross.size(), 0);
  for (std::size_t q = 0; q < list.cross_particles().size(); ++q) {
    const std::uint32_t p = list.cross_particles()[q];
    for (std::uint32_t k = list.cross_incident_start()[q]; k < list.cross_incident_start()[q + 1]; ++k) {
      const std::uint32_t at = list.cross_incident()[k];
      const std::uint32_t c = cross[at];
      EXPECT_TRUE(list.first()[c] == p || list.second()[c] == p);
      if (k > list.cross_incident_start()[q]) {
        EXPECT_GT(at, list.cross_incident()[k - 1]);
      }
      ++seen[at];
    }
  }
  for (int n : seen) EXPECT_EQ(n, 2);
}

TEST(ContactList, JoinedBeadsAreNeverCandidates) {
  // Ten beads in a ring, touching their neighbours, around nothing: joined_neighbours 2 leaves out
  // the pairs 1 and 2 apart along the ring (and across the closing of the ring).
  ParticleState s;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 10; ++k) s.add({10 * std::cos(2 * pi * k / 10), 10 * std::sin(2 * pi * k / 10)}, 9.0, 1e-9);
  ChainBodies chain;
  chain.first = 0;
  chain.count = 10;
  chain.joined_neighbours = 2;
  ContactList list;
  list.update(s, chain, 1);
  ASSERT_EQ(list.candidate_count(),
            20u);  // beads 3 and 4 apart are within reach (16.2, 19.0 mm < 19.8 mm), 5 apart not
  for (std::size_t c = 0; c < list.candidate_count(); ++c) {
    const std::uint32_t d = list.second()[c] - list.first()[c];
    EXPECT_GT(std::min<std::uint32_t>(d, 10 - d), 2u) << list.first()[c] << "-" << list.second()[c];
  }
}

// Each thread count's list after the second search (the particles split between the threads for the
// search and the merge alike).
ContactList rebuilt_with_history(int threads) {
  ParticleState s = random_state(300, 2);
  ContactList list;
  list.update(s, threads);
  using Pair = std::pair<std::uint32_t, std::uint32_t>;
  std::vector<Pair> before;
  for (std::size_t c = 0; c < list.candidate_count(); ++c) {
    const std::uint32_t i = list.first()[c], j = list.second()[c];
    list.spring()[c] = 1000.0 * i + j;
    EXPECT_TRUE(std::isnan(list.pair_cache()[c]));  // a new pair's, for its Model to fill in
    list.pair_cache()[c] = i + 0.5;
    before.push_back({i, j});
  }
  // Put particle 0 beside a particle it was not near, which forces a rebuild, and shift everything a little.
  std::uint32_t stranger = 1;
  while (std::find(before.begin(), before.end(), Pair{0, stranger}) != before.end()) ++stranger;
  for (Vec2& x : s.position) x += Vec2{0.01, -0.02};
  s.position[0] = s.position[stranger] + Vec2{s.radius[0] + s.radius[stranger], 0};
  list.update(s, 2);
  double r_min = INFINITY;
  for (double r : s.radius) r_min = std::min(r_min, r);
  expect_matches_brute_force(list, s, 0.2 * r_min);
  std::size_t kept = 0, fresh = 0;
  for (std::size_t c = 0; c < list.candidate_count(); ++c) {
    const std::uint32_t i = list.first()[c], j = list.second()[c];
    if (std::find(before.begin(), before.end(), Pair{i, j}) != before.end()) {
      EXPECT_EQ(list.spring()[c], 1000.0 * i + j);
      EXPECT_EQ(list.pair_cache()[c], i + 0.5);
      ++kept;
    } else {
      EXPECT_EQ(list.spring()[c], 0);
      EXPECT_TRUE(std::isnan(list.pair_cache()[c]));
      ++fresh;
    }
  }
  EXPECT_GT(kept, 100u);
  EXPECT_GT(fresh, 0u);  // particle 0 met new neighbours
  // The force records were the old candidates': unreadable until an evaluation writes them again.
  EXPECT_FALSE(list.forces_recorded());
  EXPECT_THROW(std::as_const(list).normal_force(), std::logic_error);
  EXPECT_THROW(list.mean_normal_force(), std::logic_error);
  return list;
}

TEST(ContactList, HistorySurvivesARebuildForPersistingPairsOnly) {
  ContactList one = rebuilt_with_history(1), two = rebuilt_with_history(2);
  EXPECT_EQ(one.first(), two.first());
  EXPECT_EQ(one.second(), two.second());
  EXPECT_EQ(one.spring(), two.spring());
  for (std::size_t c = 0; c < one.candidate_count() && c < two.candidate_count(); ++c)
    EXPECT_TRUE(one.pair_cache()[c] == two.pair_cache()[c] ||
                (std::isnan(one.pair_cache()[c]) && std::isnan(two.pair_cache()[c])))
        << c;
}

TEST(ContactList, NoRebuildWhileEveryParticleMovedLessThanHalfTheSkin) {
  ParticleState s = random_state(200, 3);
  ContactList list;
  list.update(s, 1);
  for (double& spring : list.spring()) spring = 1;
  const std::uint64_t generation = list.generation();
  double r_min = INFINITY;
  for (double r : s.radius) r_min = std::min(r_min, r);
  for (Vec2& x : s.position) x += Vec2{0.09 * r_min, 0};  // < skin / 2 = 0.1 r_min
  list.update(s, 1);
  for (double spring : list.spring()) EXPECT_EQ(spring, 1);  // untouched: no new search
  EXPECT_EQ(list.generation(), generation);
  // The counts say the same: one search so far; one more once a particle has moved past skin / 2.
  EXPECT_EQ(list.rebuild_stats().rebuilds, 1u);
  s.position[7] += Vec2{0.02 * r_min, 0};  // 0.11 r_min in all
  list.update(s, 1);
  EXPECT_EQ(list.rebuild_stats().rebuilds, 2u);
  EXPECT_NE(list.generation(), generation);
  EXPECT_GT(list.rebuild_stats().seconds, 0.0);
}

}  // namespace
}  // namespace vac::dem
