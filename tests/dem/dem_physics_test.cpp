// The DEM against closed forms: a two-disk impact for both laws, the triangle and beam under vacuum
// against the Newton solve of the deformed packing, conservation of the prestress, thread-count
// independence.
#include <gtest/gtest.h>

#include <gsl/gsl_sf_gamma.h>
#include "tests/support/units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analytic/edge_particle.hpp"
#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/damping_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/simulation.hpp"
#include "skin/compute.hpp"
#include "skin/hertz_network.hpp"
#include "skin/prestress_loads.hpp"

namespace vac::dem {
namespace {

World world_of(const Packing& p) {
  World w;
  for (const Disk& d : p) w.particles.add(d.centre, d.radius, test::water_density_t_per_mm3);
  return w;
}

std::unique_ptr<Model> fixed_skin(double pressure_MPa, double skin_radius_mm) {
  SkinSpec skin;
  skin.pressure_MPa = pressure_MPa;
  skin.skin_radius_mm = skin_radius_mm;
  return std::make_unique<PressureModel>(skin, std::vector<std::size_t>{}, 0.0);
}

// A beam of `p` under the contact law and a fixed skin (0.1 MPa, R_s mm), dynamics without relaxation.
std::unique_ptr<Simulation> beam_under_vacuum(const Packing& p, const ContactLawParameters& law, double skin_radius_mm,
                                              std::uint64_t max_steps, int threads) {
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(law));
  models.push_back(fixed_skin(0.1, skin_radius_mm));
  RunControls rc;
  rc.relaxation = Relaxation::none;
  rc.max_steps = max_steps;
  rc.threads = threads;
  return std::make_unique<Simulation>(world_of(p), std::move(models), rc);
}

// The prestress the pressure Model reports (it is the second Model of these runs), and the skin's length.
std::vector<Vec2> prestress_of(const Simulation& sim) {
  ModelFigures f;
  sim.models()[1]->report(f, sim.world());
  return *f.particle_vector("prestress_N_per_mm");
}
double skin_length_of(const Simulation& sim) {
  ModelFigures f;
  sim.models()[1]->report(f, sim.world());
  return *f.scalar("skin_length_mm");
}

struct Impact {
  double duration = 0, max_overlap = 0, energy_before = 0, energy_after = 0;
};

// Two disks of radius 10 mm approach at v0 each way; measure the contact from first to last overlap.
Impact collide(const ContactLawParameters& law, double v0, double dt) {
  World w = world_of({{{0, 0}, 10}, {{20.0 + 1e-9, 0}, 10}});
  w.particles.velocity[0] = {v0, 0};
  w.particles.velocity[1] = {-v0, 0};
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(law));
  RunControls rc;
  rc.relaxation = Relaxation::none;
  rc.time_step_s = dt;
  rc.max_steps = 1;
  rc.threads = 1;
  Simulation sim(std::move(w), std::move(models), rc);
  auto energy = [&] {
    const auto& s = sim.world().particles;
    return 0.5 * s.mass[0] * dot(s.velocity[0], s.velocity[0]) + 0.5 * s.mass[1] * dot(s.velocity[1], s.velocity[1]);
  };
  auto overlap = [&] {
    const auto& s = sim.world().particles;
    return s.radius[0] + s.radius[1] - norm(s.position[1] - s.position[0]);
  };
  Impact r;
  r.energy_before = energy();
  // The contact starts and ends where the overlap changes sign, found by linear interpolation between
  // the steps; the largest overlap by the parabola through the three steps around it. Both then carry
  // the integrator's O(dt^2) error only, not the step's O(dt) granularity.
  double first = -1, last = -1, previous_time = sim.world().time, previous = overlap();
  std::vector<double> times, overlaps;
  for (int k = 0; k < 2000000; ++k) {
    sim.step();
    const double t = sim.world().time, o = overlap();
    if (first < 0 && o > 0) first = previous_time + (t - previous_time) * (-previous) / (o - previous);
    if (first >= 0) times.push_back(t), overlaps.push_back(o);
    if (first >= 0 && o <= 0) {
      last = previous_time + (t - previous_time) * previous / (previous - o);
      break;
    }
    previous_time = t, previous = o;
  }
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(overlaps.begin(), overlaps.end()) - overlaps.begin());
  const double a = overlaps[peak - 1], b = overlaps[peak], c = overlaps[peak + 1];
  r.max_overlap = b + 0.125 * (c - a) * (c - a) / (2 * b - a - c);  // the vertex of the parabola through a, b, c
  r.duration = last - first;
  r.energy_after = energy();
  return r;
}

TEST(TwoDiskImpact, LinearLawMatchesItsClosedForm) {
  ContactLawParameters law;
  law.law = NormalLaw::linear;
  law.linear_stiffness_MPa = 1e3;
  const double m = test::water_density_t_per_mm3 * std::numbers::pi * 100, m_star = m / 2, v0 = 100;  // mm/s each way
  const double omega = std::sqrt(law.linear_stiffness_MPa / m_star);
  const double duration = std::numbers::pi / omega;  // half a period of the pair's oscillation
  // dt = T/2000: Verlet's error in the phase is O((omega dt)^2) ~ 2.5e-6, so 1e-4 holds with margin.
  const Impact r = collide(law, v0, duration / 2000);
  EXPECT_NEAR(r.duration, duration, 1e-4 * duration);
  EXPECT_NEAR(r.max_overlap, 2 * v0 / omega, 1e-4 * 2 * v0 / omega);  // approach speed 2 v0
  EXPECT_NEAR(r.energy_after, r.energy_before, 1e-6 * r.energy_before);
}

TEST(TwoDiskImpact, HertzLawMatchesItsClosedForm) {
  ContactLawParameters law;  // Hertz, default material
  const double m = test::water_density_t_per_mm3 * std::numbers::pi * 100, m_star = m / 2, v = 200;  // approach speed
  const double K = hertz_coefficient(law.hertz, 10, 10);
  // Energy: m* v^2 / 2 = (2/5) K delta^(5/2); duration 2 (delta/v) int_0^1 (1 - x^(5/2))^(-1/2) dx
  // = (4/5) B(2/5, 1/2) delta / v = 2.943 delta / v.
  const double delta = std::pow(5 * m_star * v * v / (4 * K), 0.4);
  const double duration = 0.8 * gsl_sf_beta(0.4, 0.5) * delta / v;
  const Impact r = collide(law, v / 2, duration / 4000);  // the same O(dt^2) argument as the linear law
  EXPECT_NEAR(r.max_overlap, delta, 1e-4 * delta);
  EXPECT_NEAR(r.duration, duration, 1e-4 * duration);
  EXPECT_NEAR(r.energy_after, r.energy_before, 1e-6 * r.energy_before);
}

struct Relaxed {
  World world;
  RunReport report;
};

Relaxed relax(const Packing& p, double rs, const ContactLawParameters& law, int threads,
              Relaxation how = Relaxation::fire, double tolerance = 1e-9) {
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(law));
  models.push_back(fixed_skin(0.1, rs));
  if (how == Relaxation::damped) models.push_back(std::make_unique<DampingModel>(DampingKind::cundall, 0.7));
  RunControls rc;
  rc.relaxation = how;
  rc.tolerance = tolerance;
  rc.threads = threads;
  rc.max_steps = 400000;
  Simulation sim(world_of(p), std::move(models), rc);
  Relaxed r;
  r.report = sim.run([](const Simulation& s) {
    // Conservation: the prestress forces sum to zero at every step.
    Vec2 sum;
    double magnitude = 0;
    for (const Vec2& f : prestress_of(s)) sum += f, magnitude += norm(f);
    EXPECT_LE(norm(sum), 1e-12 * magnitude) << "step " << s.world().step;
    return true;
  });
  r.world = sim.world();
  return r;
}

TEST(DemUnderVacuum, TriangleMatchesTheNewtonSolveAndTendsToTable1) {
  const Packing p = triangle_packing(50);
  double previous = INFINITY;
  const double table1 = evaluate_regular_edge_particle(50, std::numbers::pi / 3, 50, 0.1).F_n;
  for (double E : {3e2, 3e3, 3e4}) {
    ContactLawParameters law;
    law.hertz.young_modulus_MPa = E;
    const Relaxed r = relax(p, 50, law, 1);
    ASSERT_TRUE(r.report.converged) << E;
    const HertzSolution newton = solve_hertz_network(p, find_contacts(p), 50, 0.1, law.hertz);
    ASSERT_EQ(r.world.contact_pairs().size(), 3u);
    for (const ContactPair& c : r.world.contact_pairs())
      EXPECT_NEAR(c.normal_force, newton.network.contacts[0].normal_force,
                  1e-6 * newton.network.contacts[0].normal_force);
    const double gap = std::fabs(r.world.contact_pairs()[0].normal_force - table1);
    std::printf("E = %g MPa: DEM F_n = %.9f N/mm, Newton %.9f, closed form %.9f, steps %llu\n", E,
                r.world.contact_pairs()[0].normal_force, newton.network.contacts[0].normal_force, table1,
                static_cast<unsigned long long>(r.report.steps));
    EXPECT_LT(gap, previous);
    previous = gap;
  }
}

TEST(DemUnderVacuum, HexagonAndBeamMatchTheHertzNetwork) {
  for (const Packing& p : {hexagon_packing(1, 50), beam_packing(3, 8, 50)}) {
    ContactLawParameters law;
    const Relaxed r = relax(p, 50, law, 2);
    ASSERT_TRUE(r.report.converged);
    const HertzSolution newton = solve_hertz_network(p, find_contacts(p), 50, 0.1, law.hertz);
    ASSERT_EQ(r.world.contact_pairs().size(), newton.network.contacts.size());
    for (std::size_t c = 0; c < newton.network.contacts.size(); ++c) {
      const auto& d = r.world.contact_pairs()[c];
      const auto& e = newton.network.contacts[c];
      ASSERT_EQ(d.i, e.i);
      ASSERT_EQ(d.j, e.j);
      EXPECT_NEAR(d.normal_force, e.normal_force, 1e-4 * newton.network.max_contact_force);
    }
  }
}

TEST(DemUnderVacuum, ResultsDoNotDependOnTheThreadCount) {
  const Packing p = beam_packing(6, 30, 50);
  ContactLawParameters law;
  law.friction = 0.3;
  law.damping_ratio = damping_ratio_from_restitution(0.5);
  auto run = [&](int threads) {
    const auto sim = beam_under_vacuum(p, law, 50, 300, threads);
    sim->run();
    return sim->world();
  };
  const World one = run(1), two = run(2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(one.particles.position[i].x, two.particles.position[i].x);
    EXPECT_EQ(one.particles.position[i].y, two.particles.position[i].y);
    EXPECT_EQ(one.particles.angular_velocity[i], two.particles.angular_velocity[i]);
  }
}

// The residual of a packing of more than one chunk (1024 particles, and as many contacts) is summed over
// fixed chunks, measured in parallel: a 6000-disk beam relaxing under vacuum reports the same residual,
// bit for bit, and stops at the same step on one thread and on two. (A tolerance of 0.3 is where this
// beam's residual is after about 1000 steps: the residual is measured a hundred times before it stops.)
TEST(DemUnderVacuum, TheResidualOfManyChunksDoesNotDependOnTheThreadCount) {
  const Packing p = beam_packing(20, 300, 50);
  auto run = [&](int threads) {
    std::vector<std::unique_ptr<Model>> models;
    models.push_back(std::make_unique<ContactModel>(ContactLawParameters{}));
    models.push_back(fixed_skin(0.1, 40));
    models.push_back(std::make_unique<DampingModel>(DampingKind::cundall, 0.7));
    RunControls rc;
    rc.relaxation = Relaxation::damped;
    rc.tolerance = 0.3;
    rc.max_steps = 3000;
    rc.threads = threads;
    Simulation sim(world_of(p), std::move(models), rc);
    return sim.run();
  };
  const RunReport one = run(1), two = run(2);
  EXPECT_TRUE(one.converged);
  EXPECT_GT(one.steps, 20u);  // the residual decided the stop more than once
  EXPECT_EQ(one.steps, two.steps);
  EXPECT_EQ(one.residual.max_relative, two.residual.max_relative);
  EXPECT_EQ(one.residual.mean_relative, two.residual.mean_relative);
  EXPECT_EQ(one.residual.mean_torque_relative, two.residual.mean_torque_relative);
  EXPECT_EQ(one.residual.mean_contact_force, two.residual.mean_contact_force);
  EXPECT_GT(one.residual.mean_contact_force, 0.0);
}

// A FIRE relaxation mixes every body's velocity towards its force in parallel, from sums taken in one
// order: 2000 disks under vacuum relax to the same step and the same state, bit for bit, on one thread and
// on two.
TEST(DemUnderVacuum, AFireRelaxationDoesNotDependOnTheThreadCount) {
  const Packing p = beam_packing(20, 100, 50);
  auto run = [&](int threads) {
    std::vector<std::unique_ptr<Model>> models;
    models.push_back(std::make_unique<ContactModel>(ContactLawParameters{}));
    models.push_back(fixed_skin(0.1, 40));
    RunControls rc;
    rc.relaxation = Relaxation::fire;
    rc.tolerance = 1e-3;
    rc.max_steps = 20000;
    rc.threads = threads;
    auto sim = std::make_unique<Simulation>(world_of(p), std::move(models), rc);
    const RunReport report = sim->run();
    return std::pair{report, sim->world()};
  };
  const auto [one, one_world] = run(1);
  const auto [two, two_world] = run(2);
  EXPECT_TRUE(one.converged);
  EXPECT_GT(one.steps, 100u);  // FIRE mixed over many steps before it stopped
  EXPECT_EQ(one.steps, two.steps);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(one_world.particles.position[i].x, two_world.particles.position[i].x) << "particle " << i;
    ASSERT_EQ(one_world.particles.position[i].y, two_world.particles.position[i].y) << "particle " << i;
    ASSERT_EQ(one_world.particles.velocity[i].x, two_world.particles.velocity[i].x) << "particle " << i;
  }
}

// Issue 16: the skin updated at every step, its walk carried over while its certificate holds (and its
// component search spared by the connectivity certificate), gives the forces of a fresh trace of the
// same positions, bit for bit, through a long run in which the beam is pressed together by the vacuum
// (1e-12 is what the issue asks; equality is what the certificates promise: the topology is the one a
// fresh walk finds, evaluated by the same code). The skin's length, which the Model evaluates only when
// it is asked for (SkinLength::on_demand), is the fresh skin's perimeter too; asked for every 100 steps
// here, so most updates never measure it.
TEST(DemUnderVacuum, TheSkinUpdatedEveryStepIsAFreshTraceThroughoutALongRun) {
  const Packing p = beam_packing(6, 30, 50);
  ContactLawParameters law;
  law.friction = 0.3;
  const auto simulation = beam_under_vacuum(p, law, 40, 1, 1);
  Simulation& sim = *simulation;
  double moved = 0;
  for (int step = 1; step <= 3000; ++step) {
    sim.step();
    if (step % 100 != 0) continue;
    const ParticleState& s = sim.world().particles;
    Packing now;
    for (std::size_t i = 0; i < s.size(); ++i) now.push_back({s.position[i], s.radius[i]});
    const Skin fresh = compute_skin(now, 40, 0.1);
    std::vector<Vec2> expected(s.size());
    for (const ParticlePrestress& e : fresh.edge_particles) expected[e.particle] = e.total;
    const std::vector<Vec2> applied = prestress_of(sim);
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(applied[i].x, expected[i].x) << "particle " << i << ", step " << step;
      ASSERT_EQ(applied[i].y, expected[i].y) << "particle " << i << ", step " << step;
    }
    ASSERT_EQ(skin_length_of(sim), fresh.perimeter) << "step " << step;
    for (std::size_t i = 0; i < s.size(); ++i) moved = std::max(moved, norm(s.position[i] - p[i].centre));
  }
  EXPECT_GT(moved, 1e-3);  // mm: the packing moved, so the trace had something to follow
  // Most updates carried the walk over (skin/walk_certificate.hpp), and some walked afresh.
  const auto& stats = dynamic_cast<const PressureModel&>(*sim.models()[1]).update_stats();
  EXPECT_GT(stats.carried_walks, stats.updates / 2);
  EXPECT_GE(stats.fresh_walks, 1u);
  EXPECT_EQ(stats.carried_walks + stats.fresh_walks, stats.updates);
  // The beam's contacts join it, so no trace searched for its components: the first took its certificate
  // from the contact candidates.
  EXPECT_EQ(stats.connectivity_searches, 0u);
}

// Inside run() without relaxation a step's second half kick rides in the next step's first pass; the
// operations are the same, in the same order, so a run equals the same steps taken whole, bit for bit,
// at its end and at every step an observer says it reads the state.
TEST(Integrator, ARunWithItsKicksDeferredEqualsWholeStepsBitForBit) {
  const Packing p = beam_packing(6, 30, 50);
  ContactLawParameters law;
  law.friction = 0.3;
  law.damping_ratio = damping_ratio_from_restitution(0.5);
  auto simulation = [&](std::uint64_t steps) { return beam_under_vacuum(p, law, 50, steps, 1); };
  auto expect_equal = [](const World& a, const World& b, std::uint64_t step) {
    ASSERT_EQ(a.step, b.step);
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
      ASSERT_EQ(a.particles.position[i].x, b.particles.position[i].x) << i << " at step " << step;
      ASSERT_EQ(a.particles.velocity[i].x, b.particles.velocity[i].x) << i << " at step " << step;
      ASSERT_EQ(a.particles.velocity[i].y, b.particles.velocity[i].y) << i << " at step " << step;
      ASSERT_EQ(a.particles.angular_velocity[i], b.particles.angular_velocity[i]) << i << " at step " << step;
      ASSERT_EQ(a.particles.force[i].x, b.particles.force[i].x) << i << " at step " << step;
      ASSERT_EQ(a.particles.torque[i], b.particles.torque[i]) << i << " at step " << step;
    }
    const auto &pa = a.contact_pairs(), &pb = b.contact_pairs();
    ASSERT_EQ(pa.size(), pb.size()) << "at step " << step;
    for (std::size_t c = 0; c < pa.size(); ++c) {
      ASSERT_EQ(pa[c].normal_force, pb[c].normal_force) << "pair " << c << " at step " << step;
      ASSERT_EQ(pa[c].tangential_force, pb[c].tangential_force) << "pair " << c << " at step " << step;
    }
  };
  auto whole = simulation(1);
  std::vector<World> observed;
  auto deferred = simulation(400);
  // Every 55th step: not a residual step (every 10th), whose pair forces are recorded anyway.
  deferred->run(
      [&](const Simulation& s) {
        if (s.world().step % 55 == 0) observed.push_back(s.world());
        return true;
      },
      [](std::uint64_t step) { return step % 55 == 0; });
  ASSERT_EQ(observed.size(), 7u);
  for (std::uint64_t step = 1; step <= 400; ++step) {
    whole->step();
    if (step % 55 == 0) expect_equal(observed[step / 55 - 1], whole->world(), step);
  }
  expect_equal(deferred->world(), whole->world(), 400);
  // Between the observed steps the velocities were a half kick behind: the deferral did happen.
  auto peek = simulation(3);
  World middle;
  peek->run(
      [&](const Simulation& s) {
        if (s.world().step == 2) middle = s.world();
        return true;
      },
      [](std::uint64_t) { return false; });
  auto two = simulation(1);
  two->step(), two->step();
  EXPECT_NE(middle.particles.velocity[0].x, two->world().particles.velocity[0].x);
  // ... and its pair forces were not recorded, which a reader is told rather than handed stale ones.
  EXPECT_FALSE(middle.contacts.forces_recorded());
  EXPECT_THROW(middle.contact_pairs(), std::logic_error);
  // Interrupted after a step that recorded nothing, the run takes one whole step more, so what it
  // leaves is whole: 7 steps, equal to 7 whole steps.
  auto interrupted = simulation(400);
  const RunReport r =
      interrupted->run([](const Simulation& s) { return s.world().step < 6; }, [](std::uint64_t) { return false; });
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.steps, 7u);
  auto seven = simulation(1);
  for (int k = 0; k < 7; ++k) seven->step();
  expect_equal(interrupted->world(), seven->world(), 7);
}

// A Model that puts a non-finite force on two particles from step `from` on (positions stay finite
// until the next drift), as a Model whose law broke would.
class BreakingModel : public Model {
public:
  explicit BreakingModel(std::uint64_t from) : from_(from) {}
  const char* name() const override { return "breaking"; }
  void add_forces(World& w) override {
    if (w.step < from_) return;
    w.particles.force[5].y += INFINITY;
    w.particles.force[3].x += NAN;
  }

private:
  std::uint64_t from_;
};

// A non-finite force stops the run naming the step and the first particle, whether the check rode in
// the step's own second pass (whole steps) or in the next step's first (a run).
TEST(Integrator, ABlowUpNamesTheSameStepAndParticleWithTheKickDeferredOrNot) {
  const Packing p = beam_packing(2, 4, 50);
  auto simulation = [&](std::uint64_t steps) {
    std::vector<std::unique_ptr<Model>> models;
    models.push_back(std::make_unique<ContactModel>(ContactLawParameters{}));
    models.push_back(std::make_unique<BreakingModel>(4));
    RunControls rc;
    rc.relaxation = Relaxation::none;
    rc.max_steps = steps;
    rc.threads = 1;
    return std::make_unique<Simulation>(world_of(p), std::move(models), rc);
  };
  auto message = [](auto&& run) -> std::string {
    try {
      run();
    } catch (const SimulationError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string expected = "step 4: particle 3 has a non-finite position or force (NaN): the run blew up";
  auto deferred = simulation(10), whole = simulation(1), ending = simulation(4);
  EXPECT_EQ(message([&] { deferred->run(); }), expected);
  EXPECT_EQ(message([&] {
              for (int k = 0; k < 10; ++k) whole->step();
            }),
            expected);
  EXPECT_EQ(message([&] { ending->run(); }), expected);  // the last step's check, when run() ends
}

}  // namespace
}  // namespace vac::dem
