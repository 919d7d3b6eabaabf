// The Verlet contact list: candidates match a brute-force search, stay sorted by (i, j), the incidence
// lists are complete and ascending, and the tangential history survives a rebuild for the pairs that
// persist while new pairs start from none.
#include <gtest/gtest.h>

#include <random>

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
  for (const ContactPair& p : list.candidates()) got.push_back({p.i, p.j});
  EXPECT_EQ(got, expected);  // the same pairs, in (i, j) order
}

TEST(ContactList, CandidatesAreThoseOfABruteForceSearchInOrder) {
  const ParticleState s = random_state(400, 1);
  ContactList list;
  list.update(s, 1);
  double r_min = INFINITY;
  for (double r : s.radius) r_min = std::min(r_min, r);
  expect_matches_brute_force(list, s, 0.2 * r_min);
  // Incidence: every pair appears under both its particles, ascending.
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::uint32_t previous = 0;
    bool first = true;
    for (std::uint32_t k = list.incident_start()[i]; k < list.incident_start()[i + 1]; ++k) {
      const std::uint32_t c = list.incident()[k];
      EXPECT_TRUE(list.candidates()[c].i == i || list.candidates()[c].j == i);
      EXPECT_TRUE(first || c > previous);
      previous = c, first = false;
    }
  }
  EXPECT_EQ(list.incident().size(), 2 * list.candidates().size());
}

TEST(ContactList, HistorySurvivesARebuildForPersistingPairsOnly) {
  ParticleState s = random_state(300, 2);
  ContactList list;
  list.update(s, 2);
  for (ContactPair& p : list.candidates()) p.tangential_spring = {static_cast<double>(p.i), static_cast<double>(p.j)};
  const std::vector<ContactPair> before = list.candidates();
  // Put particle 0 beside a particle it was not near, which forces a rebuild, and shift everything a little.
  std::uint32_t stranger = 1;
  while (std::any_of(before.begin(), before.end(), [&](const ContactPair& q) { return q.i == 0 && q.j == stranger; })) ++stranger;
  for (Vec2& x : s.position) x += Vec2{0.01, -0.02};
  s.position[0] = s.position[stranger] + Vec2{s.radius[0] + s.radius[stranger], 0};
  list.update(s, 2);
  double r_min = INFINITY;
  for (double r : s.radius) r_min = std::min(r_min, r);
  expect_matches_brute_force(list, s, 0.2 * r_min);
  std::size_t kept = 0, fresh = 0;
  for (const ContactPair& p : list.candidates()) {
    const bool existed = std::any_of(before.begin(), before.end(), [&](const ContactPair& q) { return q.i == p.i && q.j == p.j; });
    if (existed) {
      EXPECT_EQ(p.tangential_spring.x, p.i);
      EXPECT_EQ(p.tangential_spring.y, p.j);
      ++kept;
    } else {
      EXPECT_EQ(p.tangential_spring.x, 0);
      EXPECT_EQ(p.tangential_spring.y, 0);
      ++fresh;
    }
  }
  EXPECT_GT(kept, 100u);
  EXPECT_GT(fresh, 0u);  // particle 0 met new neighbours
}

TEST(ContactList, NoRebuildWhileEveryParticleMovedLessThanHalfTheSkin) {
  ParticleState s = random_state(200, 3);
  ContactList list;
  list.update(s, 1);
  for (ContactPair& p : list.candidates()) p.tangential_spring = {1, 1};
  double r_min = INFINITY;
  for (double r : s.radius) r_min = std::min(r_min, r);
  for (Vec2& x : s.position) x += Vec2{0.09 * r_min, 0};  // < skin / 2 = 0.1 r_min
  list.update(s, 1);
  for (const ContactPair& p : list.candidates()) EXPECT_EQ(p.tangential_spring.x, 1);  // untouched: no new search
  // The counts say the same: one search so far; one more once a particle has moved past skin / 2.
  EXPECT_EQ(list.rebuild_stats().rebuilds, 1u);
  s.position[7] += Vec2{0.02 * r_min, 0};  // 0.11 r_min in all
  list.update(s, 1);
  EXPECT_EQ(list.rebuild_stats().rebuilds, 2u);
  EXPECT_GT(list.rebuild_stats().seconds, 0.0);
}

}  // namespace
}  // namespace vac::dem
