// The bead-chain membrane: its layout and spacing rule, its forces (zero sum and moment, the gradient of
// its energy), leakage, restart, and the Young–Laplace law on a relaxed chain.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <random>

#include "dem/models/bead_chain_layout.hpp"
#include "dem/models/bead_chain_model.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/native_engine.hpp"
#include "dem/scene_reader.hpp"
#include "dem/scene_spec.hpp"
#include "dem/simulation_error.hpp"
#include "verify/membrane_measures.hpp"

namespace vac::dem {
namespace {

std::string triangle_scene(const std::string& chain_keys,
                           const std::string& run = "relaxation = \"fire\"\ntolerance = 1e-10") {
  return R"([particles]
source = "generator"
generator = "triangle"
radius_mm = 50.0
[material]
density_kg_m3 = 1000.0
young_modulus_MPa = 3000.0
restitution = 1.0
[[models]]
type = "contact"
[[models]]
type = "bead_chain"
axial_stiffness_N_per_mm = 500.0
rest_length_fraction = 0.99
bead_mass = "quasi_static"
)" + chain_keys +
         "\n[run]\n" + run + "\n";
}

TEST(BeadChain, TheLayoutFollowsTheSkinOfThePackingInflatedByTheBeadRadius) {
  const Packing p = {{{0, 0}, 50}, {{100, 0}, 50}, {{50, 86.6025403784}, 50}};
  const double rb = 2.5, spacing = 5;
  const std::vector<Vec2> beads = generated_bead_layout(p, rb, spacing, 50);
  EXPECT_GT(twice_signed_area(beads), 0);  // counter-clockwise
  std::size_t on_a_disk = 0;
  for (std::size_t k = 0; k < beads.size(); ++k) {
    EXPECT_LE(norm(beads[(k + 1) % beads.size()] - beads[k]), spacing * (1 + 1e-12));
    double nearest = INFINITY;
    for (const Disk& d : p) nearest = std::min(nearest, norm(beads[k] - d.centre) - d.radius);
    EXPECT_GE(nearest, rb - 1e-9);  // no bead inside a particle
    on_a_disk += std::fabs(nearest - rb) < 1e-9;
  }
  EXPECT_GT(on_a_disk, beads.size() / 2);
}

TEST(BeadChain, ASpacingThatLetsAParticleThroughIsRefusedBeforeTheRun) {
  // About 8 beads along the 630 mm bead line: chords near 75 mm, gaps near 70 mm > R_min = 50 mm.
  const SceneSpec spec = read_scene_text(triangle_scene("bead_radius_mm = 2.5\nbead_spacing_mm = 80.0"), "gappy.toml");
  try {
    make_engine(spec);
    FAIL() << "a chain with gaps wider than R_min was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bead spacing at most 2 bead_radius_mm + R_min = 55 mm"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(
      make_engine(read_scene_text(triangle_scene("bead_radius_mm = 2.5\nbead_spacing_mm = 50.0"), "ok.toml")));
}

// beads_csv: a clockwise ring of 60 beads around one disk is turned counter-clockwise, relaxes, and a
// bead dropped from the file opens a gap the rule refuses.
TEST(BeadChain, AnExplicitChainFromCsvRunsAndItsGapsAreChecked) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vac_beads_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write_ring = [&](const std::string& name, int skip) {
    std::ofstream f(dir / name);
    f << "x_mm,y_mm\n";
    for (int k = 59; k >= 0; --k)
      if (k != skip) {
        const Vec2 p = 13.0 * unit_at_angle(2 * 3.14159265358979323846 * k / 60.0);
        f << p.x << ',' << p.y << '\n';
      }
  };
  write_ring("ring.csv", -1);
  write_ring("gappy.csv", 7);
  auto scene = [&](const std::string& csv) {
    return R"([particles]
source = "inline"
disks = [[0.0, 0.0, 10.0]]
[material]
restitution = 1.0
[[models]]
type = "contact"
[[models]]
type = "bead_chain"
bead_radius_mm = 0.75
beads_csv = ")" +
           csv + R"("
axial_stiffness_N_per_mm = 200.0
bead_mass = "quasi_static"
[run]
tolerance = 1e-9
)";
  };
  auto engine = make_engine(read_scene_text(scene("ring.csv"), dir / "ring.toml"));
  EXPECT_TRUE(engine->run().converged);
  const auto m = verify::membrane_view(engine->snapshot());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->beads.size(), 60u);
  EXPECT_GT(twice_signed_area(m->beads), 0);
  // 60 beads on r = 13 mm are 1.36 mm apart; without bead 7 two are 2.72 mm apart, a gap of 1.22 mm: below
  // R_min = 10 mm, so around a disk of 0.5 mm, where it is not.
  std::string small = scene("gappy.csv");
  small.replace(small.find("10.0]]"), 6, "0.5]]");
  try {
    make_engine(read_scene_text(small, dir / "gappy.toml"));
    FAIL() << "a gap wider than R_min was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beads 6 and 7"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// A thin loop of beads (r_b = 0.75 mm, 1 mm apart: neighbours overlap) whose two long sides lie 1.2 mm
// apart: the sides touch each other (the membrane cannot pass through itself), consecutive beads do not
// (the springs join them). Also the mass from the areal density and the chain's time-step bound.
TEST(BeadChain, JoinedBeadsDoNotTouchOtherBeadsDoAndTheMassAndTimeStepFollowTheSpec) {
  SceneSpec scene;
  scene.particles = {{{10, 0.6}, 0.1}};
  scene.models.push_back(std::make_shared<ContactModelSpec>());
  auto chain = std::make_shared<BeadChainSpec>();
  chain->bead_radius_mm = 0.75;
  chain->axial_stiffness_N_per_mm = 1e6;
  chain->areal_density_kg_per_m2 = 2.0;
  for (int k = 0; k <= 20; ++k) chain->explicit_beads.push_back({static_cast<double>(k), 0.0});
  for (int k = 20; k >= 0; --k) chain->explicit_beads.push_back({static_cast<double>(k), 1.2});
  scene.models.push_back(chain);
  scene.run.relaxation = Relaxation::none;
  scene.run.max_steps = 1;
  scene.run.runaway_overlap_fraction = 5;  // the disk inside (r = 0.1 mm) overlaps the beads by 2.5 r: one step only
  auto engine = make_engine(scene);
  engine->run();
  const Snapshot s = engine->snapshot();
  const std::size_t first = 1, n = chain->explicit_beads.size();
  std::size_t across = 0;
  for (const SnapshotContact& c : s.contacts) {
    if (c.i < first) continue;  // the disk's contacts
    const std::size_t d = c.j - c.i;
    EXPECT_GT(std::min(d, n - d), 1u) << "beads " << c.i << " and " << c.j << " are joined by a spring, not a contact";
    ++across;
  }
  EXPECT_GE(across, 19u);  // each interior bead of one side touches the one facing it
  double length = 0;
  for (std::size_t k = 0; k < n; ++k) length += norm(chain->explicit_beads[(k + 1) % n] - chain->explicit_beads[k]);
  const double mass = 2.0 * 1e-9 * length / static_cast<double>(n);  // kg/m^2 -> t/mm^2, times the mean spacing
  EXPECT_DOUBLE_EQ(*s.scalar("bead_chain", "bead_mass_t_per_mm"), mass);
  // The springs bound the step: 2 / omega, omega^2 = 4 EA / (l0 m), the shortest l0 = 1 mm; dt = 0.1 of it.
  EXPECT_NEAR(s.time_step_s, 0.1 * 2 / std::sqrt(4 * 1e6 / 1.0 / mass), 1e-12 * s.time_step_s);
}

TEST(BeadChain, AScenePairingTheChainWithTheApmIsRefused) {
  const std::string text = triangle_scene("bead_radius_mm = 2.5") + "\n[[models]]\ntype = \"atmospheric_pressure\"\n";
  // [[models]] after [run] is still a models entry in TOML (an array of tables), so the reader sees both.
  try {
    read_scene_text(text, "two_skins.toml");
    FAIL() << "a scene with two skins was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two models of the same skin"), std::string::npos) << e.what();
  }
}

// A chain of 40 beads around one disk, moved off its layout at random: what the Model alone adds.
struct LooseChain {
  World world;
  std::unique_ptr<Model> chain;
  explicit LooseChain(double bending) {
    SceneSpec scene;
    scene.particles = {{{0, 0}, 10}};
    BeadChainSpec spec;
    spec.bead_radius_mm = 1;
    spec.axial_stiffness_N_per_mm = 300;
    spec.rest_length_fraction = 0.97;
    spec.bending_stiffness_N_mm2_per_mm = bending;
    spec.pressure_MPa = 0.2;
    for (int k = 0; k < 40; ++k)
      spec.explicit_beads.push_back(12.0 * unit_at_angle(2 * 3.14159265358979323846 * static_cast<double>(k) / 40));
    chain = spec.create(scene);
    world.particles.add({0, 0}, 10, 1e-9);
    chain->add_bodies(world);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.4, 0.4);
    for (std::size_t i = 1; i < world.particles.size(); ++i)
      world.particles.position[i] += Vec2{jitter(random), jitter(random)};
  }
  std::vector<Vec2> forces() {
    std::fill(world.particles.force.begin(), world.particles.force.end(), Vec2{});
    chain->add_forces(world);
    return world.particles.force;
  }
  // Springs (tension only), the pressure's work P_v A (vacuum inside) and the bending energy.
  double energy() const {
    const auto& x = world.particles.position;
    const std::size_t n = x.size() - 1;
    double e = 0, twice_area = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = x[1 + k], b = x[1 + (k + 1) % n], c = x[1 + (k + 2) % n];
      const double l0 = 0.97 * norm(12.0 * unit_at_angle(2 * 3.14159265358979323846 * static_cast<double>(k + 1) / 40) -
                                    12.0 * unit_at_angle(2 * 3.14159265358979323846 * static_cast<double>(k) / 40));
      const double l = norm(b - a);
      if (l > l0) e += 0.5 * 300 / l0 * (l - l0) * (l - l0);
      twice_area += cross(a, b);
      const double theta = std::atan2(cross(b - a, c - b), dot(b - a, c - b));
      e += 0.5 * bending_ / l0 * theta * theta;
    }
    return e + 0.2 * 0.5 * twice_area;
  }
  double bending_ = 0;
};

TEST(BeadChain, TheChainsForcesSumToZeroAndHaveNoMoment) {
  LooseChain c(50.0);
  const std::vector<Vec2> f = c.forces();
  Vec2 sum;
  double moment = 0, scale = 0;
  for (std::size_t i = 1; i < f.size(); ++i) {
    sum += f[i];
    moment += cross(c.world.particles.position[i], f[i]);
    scale += norm(f[i]);
  }
  EXPECT_LT(norm(sum), 1e-13 * scale);
  EXPECT_LT(std::fabs(moment), 1e-13 * scale * 12);
}

TEST(BeadChain, TheForcesAreMinusTheGradientOfTheEnergy) {
  LooseChain c(50.0);
  c.bending_ = 50.0;
  const std::vector<Vec2> f = c.forces();
  double worst = 0, largest = 0;
  for (std::size_t i = 1; i < f.size(); ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      const double h = 1e-6;
      Vec2& x = c.world.particles.position[i];
      double& coordinate = axis == 0 ? x.x : x.y;
      const double keep = coordinate;
      coordinate = keep + h;
      const double up = c.energy();
      coordinate = keep - h;
      const double down = c.energy();
      coordinate = keep;
      const double numeric = -(up - down) / (2 * h);
      worst = std::max(worst, std::fabs(numeric - (axis == 0 ? f[i].x : f[i].y)));
      largest = std::max(largest, std::fabs(numeric));
    }
  }
  EXPECT_LT(worst, 1e-6 * largest);  // central differences at h = 1e-6 mm: O(h^2) and rounding near 1e-8
}

TEST(BeadChain, ALeakStopsTheRunNamingTheStepTheParticleAndTheSegment) {
  auto engine = make_engine(
      read_scene_text(triangle_scene("bead_radius_mm = 2.5", "relaxation = \"none\"\nmax_steps = 3"), "leak.toml"));
  engine->run();
  engine->place({2}, {{50, 400}});  // far outside the chain
  try {
    engine->run();
    FAIL() << "a particle outside the chain went unnoticed";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step 4: particle 2 escaped the bead chain"), std::string::npos) << what;
    EXPECT_NE(what.find("through segment"), std::string::npos) << what;
  }
}

TEST(BeadChain, ARestartContinuesBitIdentically) {
  const std::string text = triangle_scene("bead_radius_mm = 5.0\nbending_stiffness_N_mm2_per_mm = 20.0",
                                          "relaxation = \"fire\"\nmax_steps = 300\ntolerance = 1e-14");
  auto a = make_engine(read_scene_text(text, "restart.toml"));
  a->run();
  const std::string saved = a->checkpoint();
  a->run();
  auto b = make_engine(read_scene_text(text, "restart.toml"));
  b->restore(saved);
  b->run();
  const Snapshot sa = a->snapshot(), sb = b->snapshot();
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa.position[i].x, sb.position[i].x) << i;
    EXPECT_EQ(sa.position[i].y, sb.position[i].y) << i;
  }
}

// The issue's pin: on the relaxed triangle every free span is a circle of the discrete Young–Laplace
// radius to 1e-6 (verify/membrane_measures.hpp), and the continuum law's error is the derived one.
TEST(BeadChain, FreeSpansFollowYoungLaplace) {
  auto engine = make_engine(read_scene(VACUUMATICS_DATA_DIR "/scenes/bead_chain/triangle_rb2.5.toml"));
  ASSERT_TRUE(engine->run().converged);
  const Snapshot s = engine->snapshot();
  const auto m = verify::membrane_view(s);
  ASSERT_TRUE(m);
  const auto spans = verify::free_spans(s, *m);
  ASSERT_EQ(spans.size(), 3u);
  for (const auto& f : spans) {
    EXPECT_NEAR(f.fit.radius / f.discrete_radius(), 1, 1e-6);
    EXPECT_LT(f.spread, 1e-6);
    const double l_over_rho = f.segment / f.fit.radius;
    EXPECT_NEAR(f.continuum_error(), 1 / std::sqrt(1 - 0.25 * l_over_rho * l_over_rho) - 1, 1e-8);
    EXPECT_GT(f.continuum_error(), 1e-4);  // the continuum law is off by the polygon's error, not exact
  }
}

}  // namespace
}  // namespace vac::dem
