// The native engine in 3D: the Hertz closed form at the extremes of the radius ratio and the overlap,
// against a long double evaluation; the statics of the regular tetrahedron and of FCC's first shell;
// momentum and angular momentum through frictional impacts; a planar scene that stays in its plane;
// the two-lane pair path against the scalar one, 1 thread against 2 and a restart, bit for bit; and
// the scene reader's refusals of what a 3D scene cannot be.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "analytic/sphere_packings.hpp"
#include "dem/models/contact_model_3d.hpp"
#include "dem/native_engine.hpp"
#include "dem/scene_reader.hpp"
#include "dem/simulation.hpp"
#include "tests/support/input_error_of.hpp"

namespace vac::dem {
namespace {

const char* const material = R"(
[material]
density_kg_m3 = 2500
young_modulus_MPa = 3000
poisson_ratio = 0.35
restitution = 0.5
friction = 0.5
)";

std::string inline_spheres(const std::vector<Sphere>& spheres) {
  char b[200];
  std::string s = "[scene]\ndimension = 3\n[particles]\nsource = \"inline\"\nspheres = [";
  for (const Sphere& x : spheres) {
    std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g, %.17g],", x.centre.x, x.centre.y, x.centre.z, x.radius);
    s += b;
  }
  s.back() = ']';
  return s + "\n";
}

TEST(Engine3D, TwoSpheresPressedTogetherCarryHertzsForceToRoundOff) {
  // F = (4/3) E* sqrt(R*) delta^(3/2), E* = E / (2 (1 - nu^2)), from the scene's first force evaluation.
  double worst = 0;
  for (double ratio : {1e-3, 0.1, 1.0, 10.0, 1e3})
    for (double relative_overlap : {1e-9, 1e-6, 1e-3, 0.1}) {
      const double r_i = 5.0, r_j = r_i * ratio, overlap = relative_overlap * std::min(r_i, r_j);
      const std::string scene =
          inline_spheres({{{0, 0, 0}, r_i}, {{r_i + r_j - overlap, 0, 0}, r_j}}) + "max_initial_overlap = 0.2\n" +
          material + "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"supports\"\nparticles = [0, 1]\n" +
          "[run]\nrelaxation = \"none\"\nmax_steps = 1\ntime_step_s = 1e-9\nforce_time_step = true\n";
      NativeEngine3D engine(read_scene_text(scene, "pair.toml"));
      const Snapshot s = engine.snapshot();
      ASSERT_EQ(s.contacts.size(), 1u) << ratio << " " << relative_overlap;
      // The overlap is the engine's r_i + r_j - |x_j - x_i| in doubles: at 1e-9 of a radius of 5e-3 mm its
      // rounding alone is 2e-4 of it (an ulp of 5 mm over 5e-12 mm), which is the geometry's conditioning,
      // not the law's. It is checked to be that, and the force against the law at that overlap.
      const double engine_overlap = (r_i + r_j) - ((r_i + r_j - overlap) - 0.0);
      EXPECT_EQ(s.contacts[0].overlap, engine_overlap);
      const long double e_star = 3000.0L / (2.0L * (1.0L - 0.35L * 0.35L));
      const long double r_star = static_cast<long double>(r_i) * r_j / (static_cast<long double>(r_i) + r_j);
      const long double d = s.contacts[0].overlap;
      const long double expected = 4.0L / 3.0L * e_star * std::sqrt(r_star) * d * std::sqrt(d);
      const double error = std::fabs(static_cast<double>((s.contacts[0].normal_force - expected) / expected));
      worst = std::max(worst, error);
      EXPECT_LE(error, 1e-12) << "r_j / r_i = " << ratio << ", overlap " << relative_overlap;
    }
  std::printf("Hertz in 3D over r_j/r_i 1e-3..1e3 and overlaps 1e-9..0.1 of r_min: worst %.3g\n", worst);
}

double relaxed_contact_force_spread(const char* scene, double expected) {
  NativeEngine3D engine(read_scene(std::string(VACUUMATICS_DATA_DIR) + "/scenes/3d/" + scene));
  const RunReport r = engine.run({});
  EXPECT_TRUE(r.converged) << scene;
  double worst = 0;
  for (const SnapshotContact& c : engine.snapshot().contacts)
    worst = std::max(worst, std::fabs(c.normal_force - expected) / expected);
  return worst;
}

TEST(Engine3D, TheTetrahedronAndTheFccShellCarryTheirStaticsClosedForms) {
  // Relaxed to 1e-10 of the mean contact force: the forces are the closed forms to about that.
  EXPECT_LE(relaxed_contact_force_spread("tetrahedron.toml", 10.0 / std::sqrt(6.0)), 1e-9);
  EXPECT_LE(relaxed_contact_force_spread("fcc_shell.toml", 10.0), 1e-9);
}

struct Momenta {
  Vec3 linear, angular;
};
Momenta momenta_of(const ParticleState3D& s) {
  Momenta m;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m.linear += s.mass[i] * s.velocity[i];
    m.angular += s.mass[i] * cross(s.position[i], s.velocity[i]) + s.inertia[i] * s.angular_velocity[i];
  }
  return m;
}

TEST(Engine3D, FrictionalImpactsConserveMomentumAndAngularMomentum) {
  // Oblique impacts of spinning spheres, sliding and sticking: every pair's forces are equal and
  // opposite and its torques, with lever arms to the contact point, cancel the couple of its forces.
  struct Case {
    Vec3 v, w_i, w_j;
  };
  for (const Case& c : {Case{{40, -200, 30}, {0, 0, 50}, {20, 0, -80}}, Case{{0, -150, 0}, {0, 0, 0}, {300, 100, 0}}}) {
    // Sphere 1 starts 1e-6 mm from sphere 0 (r = 10, 8 mm), its centre of mass near the origin.
    const Vec3 d = (18.000001 / std::sqrt(1.0 + 18.5 * 18.5 + 4.0)) * Vec3{1, 18.5, -2};
    SceneSpec spec = read_scene_text(inline_spheres({{{0, 0, 0}, 10}, {d, 8}}) + material +
                                         "[[models]]\ntype = \"contact\"\n[run]\nrelaxation = \"none\"\n"
                                         "time_step_s = 2e-7\n",
                                     "impact.toml");
    spec.initial_velocity_mm_s = {{0, 0, 0}, c.v};
    spec.initial_angular_velocity_rad_s = {c.w_i, c.w_j};
    World3D world = build_world_3d(spec);
    std::vector<std::unique_ptr<Model3D>> models;
    models.push_back(spec.models[0]->create_3d(spec));
    Simulation3D sim(std::move(world), std::move(models), spec.run);
    const auto& s = sim.world().particles;
    const Momenta before = momenta_of(s);
    const double p_scale = s.mass[1] * norm(c.v), l_scale = p_scale * (s.radius[0] + s.radius[1]);
    // Through the contact and until the spheres part: the momenta change only by the pair's forces.
    bool touched = false;
    int steps = 0;
    for (; steps < 200000; ++steps) {
      sim.step();
      if (!sim.world().contact_pairs().empty())
        touched = true;
      else if (touched)
        break;
    }
    ASSERT_TRUE(touched);
    const Momenta after = momenta_of(s);
    EXPECT_LE(norm(after.linear - before.linear), 1e-14 * p_scale);
    EXPECT_LE(norm(after.angular - before.angular), 1e-14 * l_scale);
    EXPECT_GT(norm(s.angular_velocity[0] - c.w_i), 1.0) << "friction should have turned sphere 0";
    std::printf("impact of %d steps: |dp| = %.3g of m v, |dL| = %.3g of m v (r_i + r_j)\n", steps,
                norm(after.linear - before.linear) / p_scale, norm(after.angular - before.angular) / l_scale);
  }
}

TEST(Engine3D, AScenesInAPlaneStaysInItExactly) {
  // Spheres, loads and gravity in the x-y plane: every z force, z velocity and in-plane spin is zero
  // by the kernel's arithmetic (0 times anything), not only to round-off.
  const std::string text = inline_spheres({{{0, 0, 0}, 5}, {{9.99, 0, 0}, 5}, {{4.995, 8.65, 0}, 5}}) + material +
                           "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"gravity\"\n"
                           "acceleration_mm_s2 = [300.0, -9810.0, 0.0]\n"
                           "[[models]]\ntype = \"supports\"\nparticles = [0, 1]\nhold = \"xy\"\n"
                           "[run]\nrelaxation = \"none\"\nmax_steps = 3000\n";
  NativeEngine3D engine(read_scene_text(text, "plane.toml"));
  engine.run({});
  const Snapshot s = engine.snapshot();
  ASSERT_FALSE(s.contacts.empty());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.spatial.position[i].z, 0.0);
    EXPECT_EQ(s.spatial.velocity[i].z, 0.0);
    EXPECT_EQ(s.spatial.angular_velocity[i].x, 0.0);
    EXPECT_EQ(s.spatial.angular_velocity[i].y, 0.0);
  }
  EXPECT_NE(s.spatial.angular_velocity[2].z, 0.0) << "friction turns the top sphere about z";
}

// A random settling packing with friction: enough spheres for several blocks of the pair loop.
SceneSpec settling_scene(int threads) {
  SceneSpec spec = read_scene_text(std::string("[scene]\ndimension = 3\n[particles]\nsource = \"generator\"\n"
                                               "generator = \"random\"\nlength_mm = 120.0\nwidth_mm = 60.0\n"
                                               "height_mm = 60.0\nradius_min_mm = 1.5\nradius_max_mm = 2.5\n"
                                               "solid_fraction = 0.25\nseed = 3\n") +
                                       material +
                                       "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"gravity\"\n"
                                       "[[models]]\ntype = \"walls\"\nplanes = [{point_mm = [0.0, 0.0, 0.0], "
                                       "normal = [0.0, 0.0, 1.0]}]\n"
                                       "[run]\nrelaxation = \"none\"\nmax_steps = 600\ntime_step_s = 1e-6\nthreads = " +
                                       std::to_string(threads) + "\n",
                                   "settle.toml");
  // Start them falling fast enough to collide within the test's steps.
  spec.initial_velocity_mm_s.assign(spec.spheres.size(), {0, 0, 0});
  for (std::size_t i = 0; i < spec.spheres.size(); ++i)
    spec.initial_velocity_mm_s[i] = {std::sin(static_cast<double>(i)) * 3000,
                                     std::cos(2.0 * static_cast<double>(i)) * 3000, -2000};
  return spec;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(Engine3D, LanesThreadsAndRestartsGiveTheSameBits) {
  const SceneSpec one = settling_scene(1);
  ASSERT_GT(one.spheres.size(), 2048u) << "the packing should span several blocks of the pair loop";
  // The default path (eight lanes where the processor has AVX-512F, else two), the two-lane path and the
  // scalar one, and the default on two threads.
  NativeEngine3D scalar(one), lanes(one), two_lanes(one), two(settling_scene(2));
  for (auto& m : scalar.simulation().models())
    if (auto* c = dynamic_cast<ContactModel3D*>(m.get())) c->use_lanes(false);  // the test's own switches
  for (auto& m : two_lanes.simulation().models())
    if (auto* c = dynamic_cast<ContactModel3D*>(m.get())) c->use_avx512(false);
  scalar.run({}), lanes.run({}), two_lanes.run({}), two.run({});
  const Snapshot a = scalar.snapshot(), b = lanes.snapshot(), c = two.snapshot(), d = two_lanes.snapshot();
  EXPECT_TRUE(same_bits(a.spatial.velocity, d.spatial.velocity));
  EXPECT_TRUE(same_bits(a.spatial.angular_velocity, d.spatial.angular_velocity));
  ASSERT_GT(a.contacts.size(), 100u);
  EXPECT_TRUE(same_bits(a.spatial.position, b.spatial.position));
  EXPECT_TRUE(same_bits(a.spatial.velocity, b.spatial.velocity));
  EXPECT_TRUE(same_bits(a.spatial.angular_velocity, b.spatial.angular_velocity));
  EXPECT_TRUE(same_bits(b.spatial.position, c.spatial.position));
  EXPECT_TRUE(same_bits(b.spatial.angular_velocity, c.spatial.angular_velocity));
  EXPECT_TRUE(same_bits(b.spatial.force, c.spatial.force));

  // A restart carries the springs (of the pairs and the walls) and every 3-vector: 600 steps more from
  // the checkpoint equal 600 steps more of the run that wrote it.
  const std::string checkpoint = lanes.checkpoint();
  lanes.run({});
  NativeEngine3D restarted(one);
  restarted.restore(checkpoint);
  restarted.run({});
  EXPECT_TRUE(same_bits(lanes.snapshot().spatial.position, restarted.snapshot().spatial.position));
  EXPECT_TRUE(same_bits(lanes.snapshot().spatial.angular_velocity, restarted.snapshot().spatial.angular_velocity));
}

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { read_scene_text(text, "s.toml"); });
}

TEST(Engine3D, TheReaderRefusesWhatA3DSceneCannotBe) {
  const std::string head = inline_spheres({{{0, 0, 0}, 5}, {{10, 0, 0}, 5}});
  EXPECT_NE(error_of(head + "[[models]]\ntype = \"gravity\"\nacceleration_mm_s2 = [0.0, -9810.0]\n")
                .find("key 'models[0].acceleration_mm_s2': has two components, but the scene is 3D"),
            std::string::npos);
  const std::string apm = error_of(head + "[[models]]\ntype = \"atmospheric_pressure\"\npressure_MPa = 0.1\n");
  EXPECT_NE(apm.find("key 'models[0].type': 'atmospheric_pressure' is a 2D Model and this scene is 3D"),
            std::string::npos)
      << apm;
  EXPECT_NE(apm.find("3D membrane"), std::string::npos) << apm;
  EXPECT_NE(error_of(head + "[[models]]\ntype = \"bead_chain\"\n").find("is a 2D Model"), std::string::npos);
  EXPECT_NE(error_of("[scene]\ndimension = 3\n[particles]\nsource = \"generator\"\ngenerator = \"fcc\"\n"
                     "rows = 10000\ncolumns = 10000\nlayers = 10000\n[[models]]\ntype = \"contact\"\n")
                .find("rows x columns x layers = 10000 x 10000 x 10000 is more than 10000000 particles"),
            std::string::npos);
  EXPECT_NE(error_of("[scene]\ndimension = 4\n").find("key 'scene.dimension'"), std::string::npos);
  EXPECT_NE(error_of(head + "[[models]]\ntype = \"point_loads\"\nloads = [{particle = 0, fx_N_per_mm = 1.0}]\n")
                .find("fx_N_per_mm"),
            std::string::npos);
  EXPECT_NE(error_of("[particles]\nsource = \"generator\"\ngenerator = \"triangle\"\n[[models]]\ntype = \"walls\"\n")
                .find("'walls' are planes of a 3D scene"),
            std::string::npos);
  EXPECT_NE(error_of(inline_spheres({{{0, 0, 0}, -5}})).find("radius -5 mm must be positive"), std::string::npos);
}

}  // namespace
}  // namespace vac::dem
