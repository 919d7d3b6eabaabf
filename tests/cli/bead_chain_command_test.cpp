// The bead chain as a user runs it: `simulate` writes the membrane (CSV, VTK, summary.json, the SVG),
// and `verify` measures the convergence to the APM at the order the issue asks to pin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test::bead_chain_cli {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return fresh_directory("chain_" + name); }

TEST(BeadChainCommand, SimulateWritesTheMembrane) {
  const fs::path out = scratch("simulate");
  const CommandResult r = run_vacuumatics(std::string("simulate ") + VACUUMATICS_DATA_DIR +
                                          "/scenes/bead_chain/two_disks_rb2.5.toml --out " + (out / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "run" / "summary.json"));
  ASSERT_TRUE(summary.contains("membrane"));
  const auto& m = summary["membrane"];
  EXPECT_EQ(m["beads"].size(), m["tension_N_per_mm"].size());
  EXPECT_EQ(m["first_bead"].get<int>(), 2);
  EXPECT_GT(m["length_mm"].get<double>(), 2 * 3.14159 * 52.5);
  for (const auto& t : m["tension_N_per_mm"]) EXPECT_GT(t.get<double>(), 0);
  bool csv = false, vtp = false;
  for (const auto& e : fs::directory_iterator(out / "run")) {
    const std::string name = e.path().filename().string();
    csv = csv || (name.rfind("membrane_", 0) == 0 && e.path().extension() == ".csv");
    vtp = vtp || (name.rfind("membrane_", 0) == 0 && e.path().extension() == ".vtp");
  }
  EXPECT_TRUE(csv);
  EXPECT_TRUE(vtp);
  EXPECT_NE(slurp(out / "run" / "network.svg").find("membrane, width by tension"), std::string::npos);
  fs::remove_all(out);
}

// A disk pushed through a soft chain: the run stops at the step it leaks, naming the particle and the
// segment, with exit code 2, and keeps the frames written before.
TEST(BeadChainCommand, ALeakStopsTheRunAndKeepsTheFramesWrittenBefore) {
  const fs::path dir = scratch("leak");
  {
    std::ofstream f(dir / "leak.toml");
    f << R"([particles]
source = "inline"
disks = [[0.0, 0.0, 10.0]]
[material]
restitution = 1.0
[[models]]
type = "contact"
[[models]]
type = "bead_chain"
pressure_MPa = 0.001
bead_radius_mm = 1.0
axial_stiffness_N_per_mm = 1.0
bead_mass = "quasi_static"
[[models]]
type = "point_loads"
loads = [{particle = 0, fx_N_per_mm = 0.0, fy_N_per_mm = -50.0}]
[run]
relaxation = "none"
max_steps = 200000
[output]
frame_interval = 100
)";
  }
  const CommandResult r =
      run_vacuumatics("simulate " + (dir / "leak.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("particle 0 escaped the bead chain"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("through segment"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "membrane_000000100.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "particles_000000500.csv"));
  fs::remove_all(dir);
}

// The convergence order of the contact forces to the APM, measured by verify (--fast: r_b = R_p/5 and
// R_p/10): first order (0.8 and up) for the triangle, the hexagon and the beam.
TEST(BeadChainCommand, TheChainConvergesToTheApmAtFirstOrderOrBetter) {
  const fs::path out = scratch("verify");
  const CommandResult r = run_vacuumatics(std::string("verify --fast --quiet --only bead_chain_apm --data ") +
                                          VACUUMATICS_DATA_DIR + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  int orders = 0;
  for (const auto& c : report["results"])
    if (c["item"].get<std::string>().find("order of convergence") != std::string::npos) {
      EXPECT_GT(c["computed"].get<double>(), 0.8) << c["item"];  // the scenario's order_min
      ++orders;
    }
  EXPECT_EQ(orders, 3);
  fs::remove_all(out);
}

}  // namespace
}  // namespace vac::test::bead_chain_cli
