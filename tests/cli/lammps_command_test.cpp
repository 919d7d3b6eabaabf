// `vacuumatics simulate --engine lammps` as a user runs it, on one rank and under mpirun on two: the
// same forces as the native engine, LAMMPS' log in the output directory, the refusals. Skipped, with
// the reason, in a build without LAMMPS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test::lammps_cli {
namespace {

namespace fs = std::filesystem;

#ifndef VACUUMATICS_HAVE_LAMMPS
#define REQUIRE_LAMMPS() \
  GTEST_SKIP() << "the LAMMPS engine is not built: Debian's liblammps-dev was not found at configure time"
#else
#define REQUIRE_LAMMPS() allow_mpi_leaks()
#endif

const std::string scenes = std::string(VACUUMATICS_DATA_DIR) + "/scenes/";

// Open MPI refuses root (CI runs as root) unless told, and counts cores as slots.
std::string mpirun(int ranks) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return std::string(VACUUMATICS_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks);
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vac_lmp_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

nlohmann::json run(const std::string& scene, const std::string& engine, const std::string& launcher = {}) {
  const fs::path out = scratch(fs::path(scene).stem().string() + "_" + engine + (launcher.empty() ? "" : "_mpi"));
  const CommandResult r =
      run_vacuumatics("simulate " + scenes + scene + " --engine " + engine + " --out " + out.string(), 120, launcher);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  if (r.exit_code != 0) return {};
  auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  summary["out_dir"] = out.string();
  return summary;
}

// The largest |F_n| difference, pair by pair, over the largest F_n; contacts must be the same pairs.
double worst_contact_deviation(const nlohmann::json& a, const nlohmann::json& b) {
  EXPECT_EQ(a["contacts"].size(), b["contacts"].size());
  if (a["contacts"].size() != b["contacts"].size()) return INFINITY;
  double largest = 0, worst = 0;
  for (std::size_t k = 0; k < a["contacts"].size(); ++k) {
    const auto &p = a["contacts"][k], &q = b["contacts"][k];
    EXPECT_EQ(p["i"], q["i"]);
    EXPECT_EQ(p["j"], q["j"]);
    largest = std::max(largest, std::fabs(p["F_n"].get<double>()));
    worst = std::max(worst, std::fabs(p["F_n"].get<double>() - q["F_n"].get<double>()));
  }
  return worst / largest;
}

// The largest centre distance between two runs' final particles (mm).
double worst_position_deviation(const nlohmann::json& a, const nlohmann::json& b) {
  EXPECT_EQ(a["particles"].size(), b["particles"].size());
  double worst = 0;
  for (std::size_t k = 0; k < a["particles"].size() && k < b["particles"].size(); ++k)
    for (const char* c : {"x", "y", "z"})
      worst = std::max(worst, std::fabs(a["particles"][k][c].get<double>() - b["particles"][k][c].get<double>()));
  return worst;
}

TEST(LammpsCommand, A3DPourAgreesWithTheNativeEngineOnOneAndTwoRanks) {
  REQUIRE_LAMMPS();
  // 150 spheres falling into a box of walls for 30000 steps (data/scenes/3d/pour_3d.toml): the same
  // state to rounding amplified by the collisions, measured 2.0e-12 mm on 1 and 2 ranks in a 36 mm box;
  // 1e-9 mm is 3e-11 of the box and would fail any difference of the laws.
  const auto native = run("3d/pour_3d.toml", "native");
  const auto one = run("3d/pour_3d.toml", "lammps");
  const auto two = run("3d/pour_3d.toml", "lammps", mpirun(2));
  ASSERT_FALSE(native.is_null() || one.is_null() || two.is_null());
  EXPECT_EQ(two["dimension"], 3);
  EXPECT_EQ(one["steps"], 30000);
  EXPECT_LT(worst_position_deviation(native, one), 1e-9);
  EXPECT_LT(worst_position_deviation(native, two), 1e-9);
}

TEST(LammpsCommand, TheTriangleAgreesWithTheNativeEngineOnOneAndTwoRanks) {
  REQUIRE_LAMMPS();
  const auto native = run("engines/triangle_rs50.toml", "native");
  const auto one = run("engines/triangle_rs50.toml", "lammps");
  const auto two = run("engines/triangle_rs50.toml", "lammps", mpirun(2));
  ASSERT_FALSE(native.is_null() || one.is_null() || two.is_null());
  EXPECT_EQ(one["engine"], "lammps");
  // The figure, 1e-6 of the largest contact force; measured 2e-12 (1 rank) and 2e-12 (2 ranks).
  EXPECT_LT(worst_contact_deviation(native, one), 1e-6);
  EXPECT_LT(worst_contact_deviation(native, two), 1e-6);
  // 1 and 2 ranks: the same relaxation, so the same state to the relaxation tolerance (1e-9).
  EXPECT_LT(worst_contact_deviation(one, two), 1e-9);
  EXPECT_EQ(one["steps"], two["steps"]);
  // LAMMPS' own log is in the output directory, written by rank 0; no restart file from this engine.
  const fs::path dir = two["out_dir"].get<std::string>();
  EXPECT_TRUE(fs::exists(dir / "lammps.log"));
  EXPECT_NE(slurp(dir / "lammps.log").find("2 by 1 by 1 MPI processor grid"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "state.restart"));
}

TEST(LammpsCommand, TheBeamSceneGivesTheNativeForcesOnTwoRanks) {
  REQUIRE_LAMMPS();
  // data/scenes/beam_4x20.toml as it is: equal radii, so the default Hertz depth is one constant, 100 mm.
  const auto native = run("beam_4x20.toml", "native");
  const auto two = run("beam_4x20.toml", "lammps", mpirun(2));
  ASSERT_FALSE(native.is_null() || two.is_null());
  // Relaxed to 1e-6 of the mean contact force: the two relaxations agree to about that (measured 2.3e-9).
  EXPECT_LT(worst_contact_deviation(native, two), 1e-6);
}

TEST(LammpsCommand, WhatLammpsCannotRunIsRefusedWithTheReason) {
  REQUIRE_LAMMPS();
  const fs::path out = scratch("refused");
  // FIRE (Table 1's own scenes).
  CommandResult r = run_vacuumatics("simulate " + scenes + "triangle_rs50.toml --engine lammps --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("run.relaxation = \"fire\" is not mapped"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // A restart.
  r = run_vacuumatics("simulate " + scenes + "engines/triangle_rs50.toml --engine lammps --restart x.restart --out " +
                      out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--restart is not supported"), std::string::npos) << r.err;
  // The native engine under mpirun would run twice and write the same files.
  r = run_vacuumatics("simulate " + scenes + "engines/triangle_rs50.toml --out " + out.string(), 60, mpirun(2));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("engine \"native\" runs on one process"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("engine \"native\" runs on one process"), r.err.rfind("engine \"native\" runs on one process"))
      << "only rank 0 speaks: " << r.err;
}

TEST(LammpsCommand, ARunThatBlowsUpStopsWithTheStepAndTheParticle) {
  REQUIRE_LAMMPS();
  // A disk dropped with a forced time step of 1 ms moves further in one step than its radius: LAMMPS
  // would go on until its neighbour bins overflow and it ends the process; the engine stops first.
  const fs::path dir = scratch("blowup");
  fs::create_directories(dir);
  std::ofstream(dir / "drop.toml")
      << "[scene]\nname = \"drop\"\n[particles]\nsource = \"inline\"\n"
         "disks = [[0.0, 0.0, 10.0], [3.0, 18.2, 8.0]]\n[material]\ndepth_mm = 20.0\n"
         "[[models]]\ntype = \"contact\"\nlaw = \"hertz\"\n[[models]]\ntype = \"gravity\"\n"
         "acceleration_mm_s2 = [0.0, -9.81e6]\n[run]\nrelaxation = \"none\"\nmax_steps = 1000\n"
         "time_step_s = 0.001\nforce_time_step = true\n";
  const CommandResult r =
      run_vacuumatics("simulate " + (dir / "drop.toml").string() + " --engine lammps --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("step 1: the run blew up: particle 0 moves"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vac::test::lammps_cli
