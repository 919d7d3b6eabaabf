// Scene files into specs: the registry finds every Model type; a missing type or generator, an unknown
// type, a Model listed twice and keys of another source are errors naming the file, the line and the key.
#include <gtest/gtest.h>

#include "dem/model_registry.hpp"
#include "dem/scene_reader.hpp"

namespace vac::dem {
namespace {

const std::string particles = "[particles]\nsource = \"generator\"\ngenerator = \"triangle\"\n";

std::string error_of(const std::string& text) {
  try {
    read_scene_text(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SceneReader, EveryRegisteredModelReadsItsEntry) {
  const SceneSpec s = read_scene_text(particles + R"(
[[models]]
type = "contact"
[[models]]
type = "atmospheric_pressure"
[[models]]
type = "gravity"
[[models]]
type = "point_loads"
loads = [{particle = 0, fy_N_per_mm = -1.0}]
[[models]]
type = "supports"
particles = [1, 2]
[[models]]
type = "damping"
)",
                                      "s.toml");
  // The bead chain is the other model of the skin: a scene takes it or the APM, so it reads in a scene of its own.
  const SceneSpec chained = read_scene_text(particles + R"(
[[models]]
type = "bead_chain"
bead_radius_mm = 0.5
axial_stiffness_N_per_mm = 100.0
)",
                                            "c.toml");
  // The walls are planes of a 3D scene.
  const SceneSpec walled = read_scene_text(R"([scene]
dimension = 3
[particles]
source = "inline"
spheres = [[0.0, 0.0, 5.0, 5.0]]
[[models]]
type = "walls"
planes = [{point_mm = [0.0, 0.0, 0.0], normal = [0.0, 0.0, 2.0]}]
)",
                                           "w.toml");
  ASSERT_EQ(s.models.size() + chained.models.size() + walled.models.size(), model_types().size());
  for (std::size_t k = 0; k < s.models.size(); ++k) EXPECT_EQ(s.models[k]->type(), model_types()[k].type);
  EXPECT_EQ(chained.models[0]->type(), model_types()[s.models.size()].type);
  EXPECT_EQ(walled.models[0]->type(), model_types().back().type);
  EXPECT_EQ(s.particles.size(), 3u);

  // Each Model says what it is (dem/model.hpp's ModelTraits): the scene reader, the LAMMPS mapping and
  // the run diagnosis ask these instead of the type names.
  auto traits_of = [&](std::string_view type) {
    for (const auto* scene : {&s, &chained, &walled})
      for (const auto& m : scene->models)
        if (m->type() == type) return std::pair{m->traits(), m->contact_law(*scene).has_value()};
    ADD_FAILURE() << "no " << type;
    return std::pair{ModelTraits{}, false};
  };
  struct Expected {
    const char* type;
    bool skin, body_force, holds, damps, state_only, contact_law;
  };
  for (const Expected& e : {Expected{"contact", false, false, false, false, false, true},
                            Expected{"atmospheric_pressure", true, false, false, false, true, false},
                            Expected{"gravity", false, true, false, false, true, false},
                            Expected{"point_loads", false, false, false, false, true, false},
                            Expected{"supports", false, false, true, false, true, false},
                            Expected{"damping", false, false, false, true, true, false},
                            Expected{"bead_chain", true, false, false, false, false, false},
                            Expected{"walls", false, false, true, false, true, false}}) {
    const auto [t, law] = traits_of(e.type);
    EXPECT_EQ(t.skin, e.skin) << e.type;
    EXPECT_EQ(t.body_force, e.body_force) << e.type;
    EXPECT_EQ(t.holds, e.holds) << e.type;
    EXPECT_EQ(t.damps, e.damps) << e.type;
    EXPECT_EQ(t.state_only, e.state_only) << e.type;
    EXPECT_EQ(law, e.contact_law) << e.type;
  }
}

TEST(SceneReader, AMissingTypeOrGeneratorNamesTheLineAndTheKey) {
  EXPECT_EQ(
      error_of(particles + "[[models]]\nlaw = \"hertz\"\n"),
      "s.toml:4: key 'models[0].type': missing (every Model names its type: one of contact, atmospheric_pressure, "
      "gravity, point_loads, supports, damping, bead_chain, walls)");
  EXPECT_EQ(
      error_of(particles + "[[models]]\ntyve = \"contact\"\n").rfind("s.toml:4: key 'models[0].type': missing", 0), 0u);
  EXPECT_EQ(error_of("[particles]\nsource = \"generator\"\n[[models]]\ntype = \"contact\"\n"),
            "s.toml:1: key 'particles.generator': missing (one of triangle, hexagon, beam, cluster is required)");
}

TEST(SceneReader, RefusesWhatItCannotHonour) {
  EXPECT_NE(error_of(particles + "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"contact\"\n")
                .find("key 'models[1].type': a second 'contact' Model"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          "[particles]\nsource = \"inline\"\ndisks = [[0.0, 0.0, 1.0]]\nrows = 3\n[[models]]\ntype = \"contact\"\n")
          .find("key 'particles.rows': unknown key"),
      std::string::npos);
  EXPECT_NE(error_of(particles + "[[models]]\ntype = \"contact\"\n[run]\nresidual_interval = 0\n")
                .find("key 'run.residual_interval': 0 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(particles + "[[models]]\ntype = \"contact\"\n[output]\nframe_interval = -1\n")
                .find("key 'output.frame_interval': -1 is out of range"),
            std::string::npos);
  EXPECT_NE(
      error_of(particles + "[[models]]\ntype = \"point_loads\"\nloads = []\nramp_steps = -10\n").find("ramp_steps"),
      std::string::npos);
  EXPECT_NE(error_of(particles + "[[models]]\ntype = \"contact\"\n[run]\ntime_step_safety = 50.0\n").find("above 1"),
            std::string::npos);
  EXPECT_NE(error_of(particles + "[[models]]\ntype = \"atmospheric_pressure\"\naxial_stiffness_N_per_mm = 5.0\n")
                .find("belong to skin_mode = \"elastic\""),
            std::string::npos);
}

TEST(SceneReader, TheFingerprintChangesWithThePhysicsOnly) {
  const std::string base = particles + "[[models]]\ntype = \"contact\"\n";
  const SceneSpec a = read_scene_text(base, "a.toml");
  const SceneSpec b =
      read_scene_text("[scene]\nname = \"other\"\n" + base + "[run]\nmax_steps = 7\nthreads = 2\n", "b.toml");
  const SceneSpec c = read_scene_text(base + "[material]\nfriction = 0.1\n", "c.toml");
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
  EXPECT_NE(a.fingerprint(), c.fingerprint());
}

}  // namespace
}  // namespace vac::dem
