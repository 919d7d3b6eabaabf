// Friction that balances moments: tangential forces act at the contact point (r - delta/2 from each
// centre), so every contact's pair of forces has zero net moment. Angular momentum is then conserved
// through frictional impacts; the engine matches an independent replica of the law; a free frictional
// cluster under the atmospheric pressure relaxes with no net moment; and a relaxed frictional packing
// balances every particle's force and torque, skin torques of unequal skin radii (eq. 7) included.
#include <gtest/gtest.h>

#include "tests/support/units.hpp"

#include <cmath>
#include <cstdio>

#include "analytic/contact_laws.hpp"
#include "analytic/packing_generators.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/point_load_model.hpp"
#include "dem/models/pressure_model.hpp"
#include "dem/models/support_model.hpp"
#include "dem/simulation.hpp"
#include "skin/compute.hpp"

namespace vac::dem {
namespace {

struct Body {
  Vec2 x, v;
  double omega = 0, r = 0, m = 0, inertia = 0;
};

double angular_momentum(const ParticleState& s) {
  double L = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    L += s.mass[i] * cross(s.position[i], s.velocity[i]) + s.inertia[i] * s.angular_velocity[i];
  return L;
}

ContactLawParameters frictional_law() {
  ContactLawParameters law;
  law.friction = 0.5;
  law.damping_ratio = damping_ratio_from_restitution(0.7);
  return law;
}

// Two free disks: i at the origin, j approaching obliquely, both spinning.
World impact_world(Vec2 v_j, double omega_i, double omega_j) {
  World w;
  w.particles.add({0, 0}, 10, test::water_density_t_per_mm3);
  w.particles.add({0, 10.0 + 8.0 + 1e-6}, 8, test::water_density_t_per_mm3);
  w.particles.velocity[1] = v_j;
  w.particles.angular_velocity[0] = omega_i;
  w.particles.angular_velocity[1] = omega_j;
  return w;
}

Simulation impact(const World& w, double dt) {
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(frictional_law()));
  RunControls rc;
  rc.relaxation = Relaxation::none;
  rc.time_step_s = dt;
  rc.threads = 1;
  return Simulation(w, std::move(models), rc);
}

TEST(Friction, AngularMomentumIsConservedThroughObliqueAndSpinningImpacts) {
  struct Case {
    const char* name;
    Vec2 v;
    double w_i, w_j;
  };
  const Case cases[] = {{"oblique", {40, -200}, 0, 0}, {"spinning onto a disk at rest", {0, -150}, 0, 300}};
  for (const Case& c : cases) {
    Simulation sim = impact(impact_world(c.v, c.w_i, c.w_j), 2e-7);
    const auto& s = sim.world().particles;
    const double scale = s.mass[1] * norm(c.v) * (s.radius[0] + s.radius[1]);  // m V (r_i + r_j)
    const double L0 = angular_momentum(s);
    double worst = 0;
    bool touched = false, sliding = false;
    for (int k = 0; k < 200000; ++k) {
      sim.step();
      worst = std::max(worst, std::fabs(angular_momentum(s) - L0));
      const auto& pairs = sim.world().contact_pairs();
      if (!pairs.empty()) {
        touched = true;
        const ContactPair& p = pairs[0];
        const double ft = norm(p.force_on_j - p.normal_force * p.normal);
        sliding = sliding || ft >= 0.999 * 0.5 * p.normal_force;
      } else if (touched) {
        break;
      }
    }
    ASSERT_TRUE(touched) << c.name;
    EXPECT_TRUE(sliding) << c.name << ": the impact should reach the Coulomb cap, so that sliding is tested too";
    std::printf("%s: |L - L0| <= %.3g of m V (r_i + r_j)\n", c.name, worst / scale);
    EXPECT_LE(worst, 1e-12 * scale) << c.name;
    EXPECT_NE(s.angular_velocity[0], c.w_i) << c.name;  // friction did turn the disks
  }
}

// An independent replica of the law for two disks (written from the law's statement in
// dem/contact_force.hpp, not from its code): velocity Verlet, Hertz with a dashpot, the tangential
// spring as a signed length along the tangent, Coulomb's cap, and lever arms `arm(r, delta)`.
template <class Arm>
std::pair<Body, Body> replica(Body a, Body b, const ContactLawParameters& law, double dt, int steps, Arm arm) {
  const double K = hertz_coefficient(law.hertz, a.r, b.r), m_star = a.m * b.m / (a.m + b.m);
  double spring = 0;
  Vec2 f_b;
  double tau_a = 0, tau_b = 0;
  auto forces = [&] {
    const Vec2 d = b.x - a.x;
    const double dist = norm(d), delta = a.r + b.r - dist;
    f_b = {}, tau_a = tau_b = 0;
    if (delta <= 0) {
      spring = 0;
      return;
    }
    const Vec2 n = (1 / dist) * d, t{-n.y, n.x};
    const double k = 1.5 * K * std::sqrt(delta);
    const Vec2 v = b.v - a.v;
    const double fn =
        std::max(0.0, K * delta * std::sqrt(delta) - 2 * law.damping_ratio * std::sqrt(m_star * k) * dot(v, n));
    const double kt = law.tangential_stiffness_ratio * k;
    spring += (dot(v, t) - (a.omega * a.r + b.omega * b.r)) * dt;
    double ft = -kt * spring;
    if (std::fabs(ft) > law.friction * fn) ft = std::copysign(law.friction * fn, ft), spring = -ft / kt;
    f_b = fn * n + ft * t;
    tau_a = -arm(a.r, delta) * ft;
    tau_b = -arm(b.r, delta) * ft;
  };
  forces();
  for (int s = 0; s < steps; ++s) {
    auto kick = [&](double h) {
      a.v -= (h / a.m) * f_b, b.v += (h / b.m) * f_b;
      a.omega += h * tau_a / a.inertia, b.omega += h * tau_b / b.inertia;
    };
    kick(dt / 2);
    a.x += dt * a.v, b.x += dt * b.v;
    forces();
    kick(dt / 2);
  }
  return {a, b};
}

TEST(Friction, TheEngineMatchesAReplicaOfTheLawAndTheOldLeverArmsDifferLittle) {
  const World w = impact_world({40, -200}, 50, -80);
  const double dt = 2e-7;
  const int steps = 12000;  // through the whole impact and beyond
  Simulation sim = impact(w, dt);
  for (int k = 0; k < steps; ++k) sim.step();
  const auto& s = sim.world().particles;
  auto body = [&](std::size_t i) {
    return Body{w.particles.position[i], w.particles.velocity[i], w.particles.angular_velocity[i],
                w.particles.radius[i],   w.particles.mass[i],     w.particles.inertia[i]};
  };
  const auto contact_point =
      replica(body(0), body(1), frictional_law(), dt, steps, [](double r, double d) { return r - 0.5 * d; });
  const auto centre_radius = replica(body(0), body(1), frictional_law(), dt, steps, [](double r, double) { return r; });
  const double V = 200;  // mm/s, the impact speed's scale
  auto gap = [&](const std::pair<Body, Body>& r) {
    return std::max({norm(r.first.v - s.velocity[0]), norm(r.second.v - s.velocity[1]),
                     std::fabs(r.first.omega - s.angular_velocity[0]) * s.radius[0],
                     std::fabs(r.second.omega - s.angular_velocity[1]) * s.radius[1]}) /
           V;
  };
  std::printf("engine against the replica: %.3g of V; against the old lever arms r_i, r_j: %.3g of V\n",
              gap(contact_point), gap(centre_radius));
  // The replica and the engine round differently, in a few hundred steps of contact: 1e-12 of V is
  // far above that and far below any difference of the law.
  EXPECT_LE(gap(contact_point), 1e-12);
  // The old lever arms change the outcome by O(delta / r): within 1e-3 of the impact speed.
  EXPECT_LE(gap(centre_radius), 1e-3);
  EXPECT_GT(gap(centre_radius), 1e-9);  // and the change is real
}

TEST(Friction, AFreeFrictionalClusterUnderThePressureRelaxesWithNoNetMoment) {
  const Packing p = grown_cluster(40, 20, 60, 3);
  World w;
  for (const Disk& d : p) w.particles.add(d.centre, d.radius, test::water_density_t_per_mm3);
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(frictional_law()));
  SkinSpec skin;
  skin.skin_radius_mm = 50;
  models.push_back(std::make_unique<PressureModel>(skin, std::vector<std::size_t>{}, 0.0));
  RunControls rc;
  rc.tolerance = 1e-9;
  rc.max_steps = 200000;
  rc.threads = 1;
  Simulation sim(std::move(w), std::move(models), rc);
  const RunReport r = sim.run();
  ASSERT_TRUE(r.converged) << "residual " << r.residual.max_relative << ", torque " << r.residual.max_torque_relative;
  const auto& s = sim.world().particles;
  Vec2 net, centre;
  double moment = 0, size = 0;
  for (std::size_t i = 0; i < s.size(); ++i) centre += (1.0 / static_cast<double>(s.size())) * s.position[i];
  for (std::size_t i = 0; i < s.size(); ++i) {
    net += s.force[i];
    moment += cross(s.position[i] - centre, s.force[i]) + s.torque[i];
    size = std::max(size, norm(s.position[i] - centre) + s.radius[i]);
  }
  const double scale = r.residual.mean_contact_force * size;
  std::printf("free cluster of 40: %llu steps, net force %.3g, net moment %.3g of F_mean x size\n",
              static_cast<unsigned long long>(r.steps), norm(net) / r.residual.mean_contact_force,
              std::fabs(moment) / scale);
  EXPECT_LE(norm(net), 1e-10 * r.residual.mean_contact_force);
  EXPECT_LE(std::fabs(moment), 1e-10 * scale);
}

TEST(Friction, ARelaxedFrictionalPackingBalancesEveryForceAndTorqueOfItsContacts) {
  // The hexagon of 19 under the prestress of a skin with unequal gap radii, whose edge particles carry
  // the torques of eq. 7, applied as fixed loads. After relaxing, each particle's contact forces, rebuilt
  // from the contacts alone (normal and tangential parts, lever arms r - delta/2), balance its load and
  // its torque. Fixed inward loads make a rigid rotation of the whole cluster unstable (the second
  // variation of their potential is sum F.x < 0), so two supports remove the rigid modes: particle 0 in
  // x and y, particle 1 in y. The loads are self-equilibrated on the undeformed packing; on the deformed
  // one their moment is of the order of the displacements times the loads, and the supports carry that
  // couple: it enters the balance as their reactions.
  const Packing p = hexagon_packing(2, 50);
  const SkinTopology topology = trace_skin(p, 50);
  std::vector<double> radii(topology.gap_count());
  for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 50 * (1 + 0.3 * std::sin(1.7 * static_cast<double>(k)));
  const Skin skin = evaluate_skin(p, topology, 50, 0.1, radii);
  std::vector<PointLoad> loads;
  double largest_torque = 0;
  for (const ParticlePrestress& e : skin.edge_particles) {
    loads.push_back({e.particle, e.total, e.torque});
    largest_torque = std::max(largest_torque, std::fabs(e.torque));
  }
  ASSERT_GT(largest_torque, 1.0);  // N mm/mm: the skin torques are there
  World w;
  for (const Disk& d : p) w.particles.add(d.centre, d.radius, test::water_density_t_per_mm3);
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(frictional_law()));
  models.push_back(std::make_unique<PointLoadModel>(loads, 0, 1.0));
  models.push_back(std::make_unique<SupportModel>(std::vector<std::size_t>{0}, hold_x | hold_y));
  models.push_back(std::make_unique<SupportModel>(std::vector<std::size_t>{1}, hold_y));
  RunControls rc;
  rc.tolerance = 1e-10;
  rc.max_steps = 400000;
  rc.threads = 1;
  Simulation sim(std::move(w), std::move(models), rc);
  const RunReport r = sim.run();
  ASSERT_TRUE(r.converged) << r.residual.max_relative << " " << r.residual.max_torque_relative;
  const auto& s = sim.world().particles;
  std::vector<Vec2> force(s.size());
  std::vector<double> torque(s.size());
  for (const PointLoad& l : loads) force[l.particle] += l.force, torque[l.particle] += l.torque;
  bool frictional = false;
  for (const ContactPair& c : sim.world().contact_pairs()) {
    const Vec2 ft = c.force_on_j - dot(c.force_on_j, c.normal) * c.normal;
    frictional = frictional || norm(ft) > 1e-3 * c.normal_force;
    force[c.j] += c.force_on_j;
    force[c.i] -= c.force_on_j;
    torque[c.i] += cross((s.radius[c.i] - 0.5 * c.overlap) * c.normal, -1.0 * ft);
    torque[c.j] += cross(-(s.radius[c.j] - 0.5 * c.overlap) * c.normal, ft);
  }
  EXPECT_TRUE(frictional) << "the unequal skin torques should load the contacts tangentially";
  const double F = r.residual.mean_contact_force;
  double largest_reaction = 0;
  for (std::size_t m : {2u, 3u}) {
    ModelFigures f;
    sim.models()[m]->report(f, sim.world());
    const std::vector<Vec2>& reaction = *f.particle_vector("reaction_N_per_mm");
    for (std::size_t i = 0; i < s.size(); ++i)
      force[i] += reaction[i], largest_reaction = std::max(largest_reaction, norm(reaction[i]));
  }
  std::printf(
      "relaxed in %llu steps; the supports' reactions (the couple of the loads on the deformed packing) reach "
      "%.3g of the mean contact force\n",
      static_cast<unsigned long long>(r.steps), largest_reaction / F);
  for (std::size_t i = 0; i < s.size(); ++i) {
    // The relaxation's tolerance is 1e-10 of the mean contact force; 1e-9 allows the rebuild's rounding.
    EXPECT_LE(norm(force[i]), 1e-9 * F) << "particle " << i;
    EXPECT_LE(std::fabs(torque[i]) / s.radius[i], 1e-9 * F) << "particle " << i;
  }
}

}  // namespace
}  // namespace vac::dem

namespace vac::dem {
namespace {

// The first force evaluation of a run takes the tangential springs as the state gives them: no time has
// passed, so two disks that start overlapping and sliding carry no tangential force until the first step
// (LAMMPS' setup does not advance its shear history either; data: LAMMPS' examples/pour/in.pour.2d pile,
// both engines equal to 2e-16 in force after one step). The step then advances the spring by v_t dt.
TEST(Friction, TheFirstEvaluationTakesTheSpringsAsGiven) {
  World w;
  w.particles.add({0, 0}, 10, test::water_density_t_per_mm3);
  w.particles.add({19.9, 0}, 10, test::water_density_t_per_mm3);
  w.particles.velocity[1] = {0, 50};  // sliding along the contact's tangent
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(frictional_law()));
  RunControls rc;
  rc.relaxation = Relaxation::none;
  rc.time_step_s = 1e-6;
  rc.max_steps = 1;
  rc.threads = 1;
  Simulation sim(std::move(w), std::move(models), rc);
  ASSERT_EQ(sim.world().contact_pairs().size(), 1u);
  const ContactPair before = sim.world().contact_pairs()[0];
  EXPECT_EQ(before.force_on_j.y, 0.0);  // normal along x: no tangential part
  EXPECT_EQ(before.torque_on_i, 0.0);
  sim.run();
  const ContactPair after = sim.world().contact_pairs()[0];
  // One step of v_t dt = 50 mm/s x 1e-6 s against the spring k_t, opposing the slip (on j: -y).
  EXPECT_LT(after.force_on_j.y, 0.0);
  EXPECT_NEAR(std::fabs(after.tangential_spring), 50 * 1e-6,
              1e-3 * 50 * 1e-6);  // the rim speed is 0: only the translation
}

}  // namespace
}  // namespace vac::dem
