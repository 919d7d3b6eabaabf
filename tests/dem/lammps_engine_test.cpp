// The LAMMPS engine against the native one, in this process (one rank; tests/cli runs two under
// mpirun): one pair through a frictional, damped impact under gravity on a support, step by step, and
// the Table 1 triangle relaxed under the atmospheric pressure. Skipped, with the reason, in a build
// without LAMMPS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/scene_reader.hpp"

namespace vac::dem {
namespace {

#ifndef VACUUMATICS_HAVE_LAMMPS
#define REQUIRE_LAMMPS() \
  GTEST_SKIP() << "the LAMMPS engine is not built: Debian's liblammps-dev was not found at configure time"
#else
#define REQUIRE_LAMMPS() (void)0
#endif

// Disk 1 (r = 8 mm) falls under gravity onto disk 0 (r = 10 mm, held), off its axis: it slides, rolls,
// bounces (restitution 0.5) and leaves. Hertz with a fixed depth, mu = 0.5.
const char* falling_pair = R"(
[scene]
name = "falling_pair"
[particles]
source = "inline"
disks = [[0.0, 0.0, 10.0], [3.0, 18.2, 8.0]]
[material]
depth_mm = 20.0
friction = 0.5
restitution = 0.5
[[models]]
type = "contact"
law = "hertz"
[[models]]
type = "gravity"
acceleration_mm_s2 = [0.0, -9.81e6]
[[models]]
type = "supports"
particles = [0]
hold = "all"
[run]
relaxation = "none"
max_steps = 20
)";

// With a dashpot the two engines' per-contact forces differ by design while the disks move: LAMMPS'
// compute pair/local evaluates a contact at the end of the step (full-step velocities), the native
// engine reports the force of the step's evaluation (half-step velocities). The states agree either
// way; the forces are compared without a dashpot (restitution 1), where only the state enters them.
void compare_falling_pair(const std::string& restitution, bool compare_forces) {
  std::string text = falling_pair;
  text.replace(text.find("restitution = 0.5"), 17, "restitution = " + restitution);
  const SceneSpec spec = read_scene_text(text, "falling_pair.toml");
  const auto native = make_engine(spec, "native");
  const auto lammps = make_engine(spec, "lammps");
  double worst_state = 0, worst_force = 0;
  int in_contact = 0;
  for (int chunk = 0; chunk < 600; ++chunk) {
    native->run();
    lammps->run();
    const Snapshot a = native->snapshot(), b = lammps->snapshot();
    ASSERT_EQ(a.step, b.step);
    ASSERT_EQ(a.contacts.size(), b.contacts.size()) << "at step " << a.step;
    const double speed = std::max(norm(a.velocity[1]), 1.0);
    worst_state =
        std::max({worst_state, norm(a.position[1] - b.position[1]) / 18.0, norm(a.velocity[1] - b.velocity[1]) / speed,
                  std::fabs(a.angular_velocity[1] - b.angular_velocity[1]) * 8.0 / speed});
    if (!a.contacts.empty()) {
      ++in_contact;
      const SnapshotContact &p = a.contacts[0], &q = b.contacts[0];
      worst_force = std::max({worst_force, std::fabs(p.normal_force - q.normal_force) / p.normal_force,
                              norm(p.force_on_j - q.force_on_j) / p.normal_force});
    }
  }
  // The impact must have happened, with friction at work, for the comparison to mean anything.
  EXPECT_GT(in_contact, 3);
  EXPECT_GT(std::fabs(native->snapshot().angular_velocity[1]), 1.0);
  // Measured: 5e-14 (state) and 1e-13 (forces, e = 1). The same step in another summation order:
  // round-off, amplified by the contact's stiffness; a mapping error (k_n, k_t, the dashpot, the lever
  // arm) shows as 1e-3 or more.
  EXPECT_LT(worst_state, 1e-10);
  if (compare_forces) {
    EXPECT_LT(worst_force, 1e-9);
  }
  std::printf("falling pair, e = %s: %d of 600 snapshots in contact; worst state %.3g, worst contact force %.3g\n",
              restitution.c_str(), in_contact, worst_state, worst_force);
}

TEST(LammpsEngine, OnePairMatchesTheNativeEngineStepByStep) {
  REQUIRE_LAMMPS();
  compare_falling_pair("0.5", false);
  compare_falling_pair("1.0", true);
}

TEST(LammpsEngine, TheTriangleRelaxesToTheNativeForces) {
  REQUIRE_LAMMPS();
  const SceneSpec spec = read_scene(std::filesystem::path(VACUUMATICS_DATA_DIR) / "scenes/engines/triangle_rs50.toml");
  const auto native = make_engine(spec, "native");
  const auto lammps = make_engine(spec, "lammps");
  const RunReport ra = native->run(), rb = lammps->run();
  ASSERT_TRUE(ra.converged && rb.converged);
  const Snapshot a = native->snapshot(), b = lammps->snapshot();
  ASSERT_EQ(a.contacts.size(), 3u);
  ASSERT_EQ(b.contacts.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.contacts[k].i, b.contacts[k].i);
    EXPECT_EQ(a.contacts[k].j, b.contacts[k].j);
    // The issue's figure, 1e-6 of the largest; measured 2e-12.
    EXPECT_NEAR(b.contacts[k].normal_force, a.contacts[k].normal_force, 1e-6 * a.contacts[k].normal_force);
    // And the closed form 20 / sqrt(3) N/mm, to the compliance the native engine shows (dem_triangle).
    EXPECT_NEAR(b.contacts[k].normal_force, 20 / std::sqrt(3.0), 1e-3);
  }
  EXPECT_EQ(b.engine, "lammps");
  EXPECT_TRUE(b.residual.within(spec.run.tolerance));
  const std::vector<Vec2> pa = a.prestress(), pb = b.prestress();
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(norm(pa[i] - pb[i]), 1e-6 * norm(pa[i]));
}

TEST(LammpsEngine, RestartsAreRefusedWithTheReason) {
  REQUIRE_LAMMPS();
  const SceneSpec spec = read_scene(std::filesystem::path(VACUUMATICS_DATA_DIR) / "scenes/engines/triangle_rs50.toml");
  const auto lammps = make_engine(spec, "lammps");
  EXPECT_FALSE(lammps->restartable());
  for (const auto& attempt : std::vector<std::function<void()>>{[&] { lammps->write_restart("x.restart"); },
                                                                [&] { lammps->read_restart("x.restart"); },
                                                                [&] { (void)lammps->checkpoint(); }}) {
    try {
      attempt();
      ADD_FAILURE() << "not refused";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("our Models' state"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(std::filesystem::exists("x.restart"));
}

}  // namespace
}  // namespace vac::dem
