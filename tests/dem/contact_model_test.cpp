// The contact Model's pair loop over many blocks (dem/contact_list.hpp): the blocked sums, interior
// pairs in place and cross pairs through their scratch records, equal a plain sum over every touching
// pair; runs on 1 and 2 threads are bit-identical on a packing large enough to have several blocks
// and cross pairs between them, while it expands and its candidates are searched again; and the
// four-wide AVX2 path is bit-identical to the scalar one. The residual's mean normal force, which the
// pair loop sums block by block, is each block's sum in pair order, on any path and thread count.
#include <gtest/gtest.h>

#include "tests/support/units.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

#include "dem/models/contact_model.hpp"
#include "dem/simulation.hpp"
#include "tests/support/random_packing.hpp"

namespace vac::dem {
namespace {

// 3000 disks of radii 0.9-1.1 mm on a lattice pressed 0.5 % together, moving and spinning at random.
World pressed_world(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  World w;
  for (const Disk& d : test::jittered_lattice(3000, 1.0, -0.005, 0.002, seed))
    w.particles.add(d.centre, d.radius * (1 + 0.1 * u(rng)), test::water_density_t_per_mm3);
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    w.particles.velocity[i] = {50 * u(rng), 50 * u(rng)};  // mm/s
    w.particles.angular_velocity[i] = 50 * u(rng);         // rad/s
  }
  return w;
}

// Bodies whose position, velocity, spin, force or torque differ in any bit.
std::size_t differing_bodies(const ParticleState& a, const ParticleState& b) {
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differing += a.position[i].x != b.position[i].x || a.position[i].y != b.position[i].y ||
                 a.velocity[i].x != b.velocity[i].x || a.velocity[i].y != b.velocity[i].y ||
                 a.angular_velocity[i] != b.angular_velocity[i] || a.force[i].x != b.force[i].x ||
                 a.force[i].y != b.force[i].y || a.torque[i] != b.torque[i];
  return differing;
}

ContactLawParameters frictional_law(NormalLaw normal) {
  ContactLawParameters law;
  law.law = normal;
  law.linear_stiffness_MPa = 2000;
  law.friction = 0.5;
  law.damping_ratio = damping_ratio_from_restitution(0.5);
  return law;
}

TEST(ContactModel, TheBlockedSumsEqualAPlainSumOverEveryTouchingPair) {
  for (NormalLaw normal : {NormalLaw::hertz, NormalLaw::linear}) {
    World w = pressed_world(11);
    w.elapsed = 1e-7;  // s: the springs advance from zero by the slip of one step
    const ContactLawParameters law = frictional_law(normal);
    ContactModel model(law);
    model.initialise(w);
    w.sum_normal_forces = true;
    model.add_forces(w);
    ASSERT_GE(w.contacts.block_start().size(), 3u);  // 3000 disks in blocks of 1024: three blocks
    ASSERT_GT(w.contacts.cross().size(), 100u);
    // The mean normal force: each block's positive forces in pair order, the blocks in order, to the bit
    // (cross pairs included with their block, not after it).
    {
      const std::vector<double>& fn = std::as_const(w.contacts).normal_force();
      const auto& start = w.contacts.block_start();
      double sum = 0;
      std::size_t count = 0;
      for (std::size_t b = 0; b + 1 < start.size(); ++b) {
        double block_sum = 0;
        for (std::size_t c = start[b]; c < start[b + 1]; ++c)
          if (fn[c] > 0) block_sum += fn[c], ++count;
        sum += block_sum;
      }
      ASSERT_GT(count, 1000u);
      EXPECT_EQ(w.contacts.mean_normal_force(), sum / static_cast<double>(count)) << "blocked order";
    }
    // The plain sum: every pair in contact by a search over all pairs, in long double.
    const ParticleState& s = w.particles;
    const std::size_t n = s.size();
    std::vector<long double> fx(n, 0), fy(n, 0), t(n, 0);
    std::size_t touching = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec2 d = s.position[j] - s.position[i];
        const double distance = norm(d);
        const double overlap = s.radius[i] + s.radius[j] - distance;
        if (!(overlap > 0)) continue;
        ++touching;
        const Vec2 normal_ij = (1.0 / distance) * d;
        const double K = hertz_coefficient(law.hertz, s.radius[i], s.radius[j]);
        const PairInput in{normal_ij,
                           overlap,
                           s.radius[i],
                           s.radius[j],
                           s.mass[i] * s.mass[j] / (s.mass[i] + s.mass[j]),
                           K,
                           s.velocity[j] - s.velocity[i],
                           s.angular_velocity[i],
                           s.angular_velocity[j],
                           w.elapsed};
        double spring = 0;
        const PairOutput out = normal == NormalLaw::hertz
                                   ? contact_force<true, true, true>(law, law.friction, in, spring)
                                   : contact_force<false, true, true>(law, law.friction, in, spring);
        const Vec2 on_j = out.normal_force * normal_ij + out.tangential_force * Vec2{-normal_ij.y, normal_ij.x};
        const PairTorques torques = pair_torques(s.radius[i], s.radius[j], overlap, out.tangential_force);
        fx[j] += on_j.x, fy[j] += on_j.y, fx[i] -= on_j.x, fy[i] -= on_j.y;
        t[i] += torques.on_i, t[j] += torques.on_j;
      }
    EXPECT_EQ(w.contact_pairs().size(), touching);
    // The mean counts the pairs pressed together (a dashpot may cancel a touching pair's force).
    long double plain_sum = 0;
    std::size_t pressed = 0;
    for (const ContactPair& p : w.contact_pairs())
      if (p.normal_force > 0) plain_sum += p.normal_force, ++pressed;
    // About 4000 positive terms, each rounded once into a sum of their order: 4000 eps bounds the
    // difference from the long double sum (by far; it is random-walk in practice).
    EXPECT_NEAR(w.contacts.mean_normal_force(), static_cast<double>(plain_sum / static_cast<long double>(pressed)),
                4000 * 2.2e-16 * w.contacts.mean_normal_force());
    long double largest = 0;
    for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, std::hypot(fx[i], fy[i]));
    ASSERT_GT(largest, 0);
    // Each particle adds at most ~7 terms in another order: a few ulps of the largest force.
    const double tolerance = 1e-13 * static_cast<double>(largest);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(s.force[i].x, static_cast<double>(fx[i]), tolerance) << "particle " << i;
      EXPECT_NEAR(s.force[i].y, static_cast<double>(fy[i]), tolerance) << "particle " << i;
      EXPECT_NEAR(s.torque[i], static_cast<double>(t[i]), tolerance * 1.1) << "particle " << i;  // arms of ~1 mm
    }
    // An evaluation that did not sum leaves no mean to read.
    w.sum_normal_forces = false;
    model.add_forces(w);
    EXPECT_THROW(w.contacts.mean_normal_force(), std::logic_error);
  }
}

TEST(ContactModel, RunsOnOneAndTwoThreadsAreBitIdenticalAcrossBlocks) {
  auto run = [](int threads) {
    std::vector<std::unique_ptr<Model>> models;
    models.push_back(std::make_unique<ContactModel>(frictional_law(NormalLaw::hertz)));
    RunControls rc;
    rc.relaxation = Relaxation::none;
    rc.time_step_s = 2e-7;
    rc.max_steps = 300;
    rc.threads = threads;
    Simulation sim(pressed_world(12), std::move(models), rc);
    sim.run();
    EXPECT_GE(sim.world().contacts.rebuild_stats().rebuilds, 2u);  // the packing springs apart
    EXPECT_GT(sim.world().contacts.cross().size(), 100u);
    return sim.world();
  };
  const World one = run(1);
  for (int threads : {2, 3, 4}) {  // two, three and four blocks of threads over the same fixed blocks
    const World other = run(threads);
    EXPECT_EQ(differing_bodies(one.particles, other.particles), 0u) << threads << " threads";
    EXPECT_EQ(one.contacts.mean_normal_force(), other.contacts.mean_normal_force()) << threads << " threads";
  }
}

// The four-wide path in its AVX2 build and, where the processor has it, in its AVX-512 one (the same
// lanes with 32 registers), each against the scalar loop.
TEST(ContactModel, TheAvx2PathIsBitIdenticalToTheScalarOne) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this processor has no AVX2: only the scalar path runs here";
  enum Path { scalar_path, avx2_path, avx512_path };
  std::vector<Path> wide_paths{avx2_path};
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) wide_paths.push_back(avx512_path);
  // Without and with the dashpot (the two variants with a four-wide path), and with the last 1000 bodies
  // taken as a chain's beads, whose contacts have their own friction (selected lane by lane).
  for (const Path path : wide_paths)
    for (const auto& [restitution_case, beads_case] :
         {std::pair{1.0, false}, std::pair{0.5, false}, std::pair{1.0, true}}) {
      const double restitution =
          restitution_case;  // (lambdas may not capture structured bindings before C++20's clang 16)
      const bool beads = beads_case;
      auto run = [&](Path p) {
        ContactLawParameters law = frictional_law(NormalLaw::hertz);
        law.damping_ratio = damping_ratio_from_restitution(restitution);
        auto model = std::make_unique<ContactModel>(law);
        model->use_avx2(p != scalar_path);
        model->use_avx512(p == avx512_path);
        std::vector<std::unique_ptr<Model>> models;
        models.push_back(std::move(model));
        RunControls rc;
        rc.relaxation = Relaxation::none;
        rc.time_step_s = 2e-7;
        rc.max_steps = 200;
        rc.threads = 1;
        World w = pressed_world(13);
        if (beads) w.chain = {w.particles.size() - 1000, 1000, 0, 0.1};
        Simulation sim(std::move(w), std::move(models), rc);
        sim.run();
        return sim.world();
      };
      const World scalar = run(scalar_path), wide = run(path);
      EXPECT_EQ(differing_bodies(scalar.particles, wide.particles), 0u)
          << (path == avx512_path ? "AVX-512" : "AVX2") << ", restitution " << restitution << (beads ? ", beads" : "");
      // And the pairs' records: springs and forces, every candidate.
      ASSERT_EQ(scalar.contacts.candidate_count(), wide.contacts.candidate_count());
      World& s = const_cast<World&>(scalar);
      World& v = const_cast<World&>(wide);
      EXPECT_EQ(s.contacts.spring(), v.contacts.spring());
      EXPECT_EQ(s.contacts.normal_force(), v.contacts.normal_force());
      EXPECT_EQ(s.contacts.tangential_force(), v.contacts.tangential_force());
      EXPECT_EQ(scalar.contacts.mean_normal_force(), wide.contacts.mean_normal_force());
      // The comparison covers the Coulomb branch: pairs sliding at the cap |f_t| = mu f_n (to round-off)
      // in the last evaluation, where the lanes select the capped spring (the beads' own mu is 0.1).
      const double mu = frictional_law(NormalLaw::hertz).friction;
      std::size_t sliding = 0;
      for (std::size_t c = 0; c < v.contacts.candidate_count(); ++c) {
        const double fn = v.contacts.normal_force()[c], ft = v.contacts.tangential_force()[c];
        sliding += fn > 0 && std::fabs(ft) >= (1 - 1e-12) * mu * fn;
      }
      EXPECT_GT(sliding, 100u)
          << "no lane reached the Coulomb cap: the test would not see its branch";  // 998-1480 measured
    }
}

}  // namespace
}  // namespace vac::dem
