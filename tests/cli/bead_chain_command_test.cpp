// The bead chain as a user runs it: `simulate` writes the membrane (CSV, VTK, summary.json, the SVG),
// and `verify` measures the convergence to the APM at the order the issue asks to pin.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vac_chain_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(BeadChainCommand, SimulateWritesTheMembrane) {
  const fs::path out = scratch("simulate");
  const CommandResult r =
      run_vacuumatics(std::string("simulate ") + VACUUMATICS_DATA_DIR + "/scenes/bead_chain/two_disks_rb2.5.toml --out " + (out / "run").string());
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

// The convergence order of the contact forces to the APM, measured by verify (--fast: r_b = R_p/5 and
// R_p/10): first order (0.8 and up) for the triangle, the hexagon and the beam.
TEST(BeadChainCommand, TheChainConvergesToTheApmAtFirstOrderOrBetter) {
  const fs::path out = scratch("verify");
  const CommandResult r = run_vacuumatics(std::string("verify --fast --quiet --only bead_chain_apm --data ") + VACUUMATICS_DATA_DIR +
                                          " --out " + out.string());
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
}  // namespace vac::test
