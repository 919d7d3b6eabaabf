// `vacuumatics simulate` as a user runs it: a scene from data/, its outputs, restart, bad scenes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test::simulate_cli {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return fresh_directory("sim_" + name); }

const std::string scenes = std::string(VACUUMATICS_DATA_DIR) + "/scenes/";

TEST(SimulateCommand, TriangleSceneRelaxesToTable1AndWritesEveryOutput) {
  const fs::path out = scratch("triangle");
  const CommandResult r = run_vacuumatics("simulate " + scenes + "triangle_rs50.toml --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // not a terminal: silent apart from the summary
  EXPECT_NE(r.out.find("triangle_rs50: relaxed in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("atmospheric_pressure: pressure_MPa 0.1, skin_radius_mm 50"), std::string::npos) << r.out;
  EXPECT_LE(widest_line(r.out), 100u) << r.out;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  for (const char* key : {"steps", "residual", "wall_seconds", "particles", "contacts"})
    EXPECT_TRUE(summary.contains(key));
  ASSERT_EQ(summary["contacts"].size(), 3u);
  // Hertz contacts of E = 3000 MPa: F_n = 11.546996 N/mm, 1e-6 below the rigid 20/sqrt(3) (the Newton
  // solve of the deformed packing gives the same to 1e-9).
  for (const auto& c : summary["contacts"]) EXPECT_NEAR(c["F_n"].get<double>(), 11.546996, 2e-6);
  for (const char* f : {"network.svg", "state.restart", "run.pvd"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  bool frame = false;
  for (const auto& e : fs::directory_iterator(out)) frame = frame || e.path().extension() == ".vtp";
  EXPECT_TRUE(frame);
  fs::remove_all(out);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* base_scene = R"([particles]
source = "generator"
generator = "triangle"
radius_mm = 50.0

[[models]]
type = "contact"

[[models]]
type = "atmospheric_pressure"
pressure_MPa = 0.1
skin_radius_mm = 50.0
)";

TEST(SimulateCommand, RestartContinuesBitIdentically) {
  const fs::path dir = scratch("restart");
  // Friction, so the tangential history must survive the restart; no relaxation, fixed step count.
  write(dir / "scene.toml", std::string(base_scene) + "[material]\nfriction = 0.4\n[run]\nrelaxation = \"none\"\n");
  ASSERT_EQ(
      run_vacuumatics("simulate " + (dir / "scene.toml").string() + " --max-steps 400 --out " + (dir / "full").string())
          .exit_code,
      0);
  ASSERT_EQ(
      run_vacuumatics("simulate " + (dir / "scene.toml").string() + " --max-steps 150 --out " + (dir / "a").string())
          .exit_code,
      0);
  const CommandResult r = run_vacuumatics("simulate " + (dir / "scene.toml").string() + " --max-steps 250 --restart " +
                                          (dir / "a" / "state.restart").string() + " --out " + (dir / "b").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "full" / "state.restart"), slurp(dir / "b" / "state.restart"));
  EXPECT_EQ(slurp(dir / "full" / "particles_000000400.csv"), slurp(dir / "b" / "particles_000000400.csv"));
  fs::remove_all(dir);
}

TEST(SimulateCommand, BadScenesNameTheKeyAndTheLine) {
  const fs::path dir = scratch("bad");
  struct Case {
    std::string scene, names;
  };
  const Case cases[] = {
      {"[[models]]\ntype = \"contact\"\n", "key 'particles': missing"},
      {std::string(base_scene) + "[material]\ndensity_kg_m3 = \"heavy\"\n",
       ":14: key 'material.density_kg_m3': must be a number"},
      {std::string(base_scene) + "[material]\nradius_m = 0.05\n", ":14: key 'material.radius_m': unknown key"},
      {std::string(base_scene) + "[[models]]\ntype = \"wind\"\n", ":14: key 'models[2].type': 'wind' is not one of"},
      {std::string(base_scene) + "[run]\ntime_step_s = 1.0\n", "above the stable limit"},
      {std::string(base_scene) + "[run]\nrelaxation = \"damped\"\n", "'damped' needs a damping Model"},
      {"[particles]\nsource = \"inline\"\ndisks = [[0.0, 0.0, 10.0], [15.0, 0.0, 10.0]]\n[[models]]\ntype = "
       "\"contact\"\n",
       "particles 0 and 1 overlap by 5 mm"},
      {"[particles]\nsource = \"inline\"\ndisks = [[0.0, 0.0, -1.0]]\n[[models]]\ntype = \"contact\"\n",
       "radius -1 mm"},
      {"this is not toml = = 3\n", ":1:"},
      {std::string(base_scene) + "[[models]]\nlaw = \"hertz\"\n", ":13: key 'models[2].type': missing"},
      {std::string(base_scene) + "[[models]]\ntyve = \"contact\"\n", ":13: key 'models[2].type': missing"},
      {"[particles]\nsource = \"generator\"\nradius_mm = 5.0\n[[models]]\ntype = \"contact\"\n",
       ":1: key 'particles.generator': missing"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const fs::path scene = dir / ("bad" + std::to_string(k++) + ".toml");
    write(scene, c.scene);
    const CommandResult r = run_vacuumatics("simulate " + scene.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << c.scene;
    EXPECT_EQ(error_line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.scene << "\n -> " << r.err;
  }
  fs::remove_all(dir);
}

TEST(SimulateCommand, ABlownUpRunNamesTheStepAndKeepsItsFrames) {
  const fs::path dir = scratch("blowup");
  // A forced time step 50x the stable one: the run stops within a few steps.
  write(dir / "scene.toml",
        std::string(base_scene) +
            "[run]\nrelaxation = \"none\"\ntime_step_s = 2e-3\nforce_time_step = true\nmax_steps = 100000\n"
            "[output]\nframe_interval = 1\n");
  const CommandResult r =
      run_vacuumatics("simulate " + (dir / "scene.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("step "), std::string::npos) << r.err;
  EXPECT_TRUE(r.err.find("runaway overlap") != std::string::npos || r.err.find("NaN") != std::string::npos ||
              r.err.find("cannot close") != std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "particles_000000001.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vac::test::simulate_cli
