// `vacuumatics verify` on data/ and on altered copies of it: a check that can fail, JUnit XML, and
// broken scenario files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/cli/run_command.hpp"

namespace vac::test::verify_cli {
namespace {

namespace fs = std::filesystem;

fs::path copy_of_data(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vac_data_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(VACUUMATICS_DATA_DIR, dir, fs::copy_options::recursive);
  return dir;
}

void replace_in_file(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

TEST(VerifyCommand, ShippedDataPassesAndReportsTheKnownDiscrepancy) {
  const fs::path out = fs::temp_directory_path() / ("vac_report_" + std::to_string(::getpid()));
  // --fast: every scenario and check, at their cheapest settings (the full run is make verify). Under the
  // sanitizers the 4 x 40 bead-chain beam is left out: the same check as bead_chain_bending's on a beam
  // twice as long, 50 s of the run's 100 there (the release build runs it).
  allow_mpi_leaks();  // dem_engines runs the LAMMPS engine
  fs::path data = VACUUMATICS_DATA_DIR;
#ifdef VACUUMATICS_SANITIZED
  data = copy_of_data("sanitized");
  fs::remove(data / "bead_chain_bending_4x40.toml");
#endif
  const CommandResult r = run_vacuumatics("verify --fast --data " + data.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("F_n @ R_s = 50 mm"), std::string::npos);
  EXPECT_NE(r.out.find("discrepancy"), std::string::npos);
  // The terminal summary fits 100 columns: one line per scenario, a line or two per discrepancy.
  EXPECT_LE(widest_line(r.out), 100u) << r.out;
  for (const char* f : {"report.md", "report.json", "junit.xml", "report.html"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  // report.html stands alone: every figure inline, the discrepancies before the scenarios.
  const std::string html = slurp(out / "report.html");
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_LT(html.find("Discrepancies"), html.find("id=\"s-table1\""));
  const std::string junit = slurp(out / "junit.xml");
  EXPECT_NE(junit.find("<testsuites"), std::string::npos);
  EXPECT_NE(junit.find("<testsuite name=\"table1\""), std::string::npos);
  // Every check of the report is a testcase.
  int testcases = 0;
  for (auto at = junit.find("<testcase "); at != std::string::npos; at = junit.find("<testcase ", at + 1)) ++testcases;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(testcases, static_cast<int>(report["results"].size()));
  EXPECT_GT(testcases, 30);
  for (const char* check : {"printed_cells_match_closed_form", "table_row_fits", "membrane_fit_uniform",
                            "dem_matches_newton_solve", "dem_fit_skin_radius", "dem_speed_accuracy_trade"})
    EXPECT_NE(junit.find(check), std::string::npos) << check;
  for (const char* figure :
       {"table1_fit_residuals.svg", "dem_triangle_dem_convergence.svg", "dem_trade_triangle_trade_off.svg"})
    EXPECT_TRUE(fs::exists(out / figure)) << figure;
  fs::remove_all(out);
  if (data != VACUUMATICS_DATA_DIR) fs::remove_all(data);
}

TEST(VerifyCommand, AChangedTabulatedCellFailsAndIsNamed) {
  const fs::path data = copy_of_data("changed");
  replace_in_file(data / "paper" / "table1.csv", "F_v;dir,N/mm,8.2,", "F_v;dir,N/mm,8.3,");
  const CommandResult r =
      run_vacuumatics("verify --only table1 --data " + data.string() + " --out " + (data / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL: table1, F_v;dir @ R_s = 5 mm"), std::string::npos) << r.out;
  const std::string junit = slurp(data / "out" / "junit.xml");
  EXPECT_NE(junit.find("<failure"), std::string::npos);
  fs::remove_all(data);
}

TEST(VerifyCommand, ABrokenScenarioNamesFileLineAndKeyAndTheOthersStillRun) {
  const fs::path data = copy_of_data("broken");
  // Only the Table 1 scenarios: the point is that the good one still runs beside the broken one.
  for (const auto& e : fs::directory_iterator(data))
    if (e.path().extension() == ".toml" && e.path().filename() != "table1.toml") fs::remove(e.path());
  fs::copy_file(data / "table1.toml", data / "table1_copy.toml");
  replace_in_file(data / "table1_copy.toml", "name = \"table1\"", "name = \"table1_copy\"");
  replace_in_file(data / "table1_copy.toml", "P_v_MPa = 0.1", "P_v_MPa = \"a lot\"");
  const CommandResult r = run_vacuumatics("verify --data " + data.string() + " --out " + (data / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("table1_copy.toml:8: key 'case.P_v_MPa': must be a number"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("input error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("table1      21    20     0            1"), std::string::npos)
      << r.out;  // table1 itself still ran
  fs::remove_all(data);
}

}  // namespace
}  // namespace vac::test::verify_cli

namespace vac::test::verify_cli {
namespace {

// --baseline: the same data against its own report passes; one result and one figure point moved beyond
// their tolerance in the baseline exit 1 and are named, with old, new and the difference.
TEST(VerifyCommand, ABaselineNamesWhatDriftedAndPassesWhenNothingDid) {
  const fs::path dir = fs::temp_directory_path() / ("vac_baseline_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string data = std::string(" --only table1 --quiet --data ") + VACUUMATICS_DATA_DIR;
  ASSERT_EQ(run_vacuumatics("verify" + data + " --out " + (dir / "first").string()).exit_code, 0);
  const CommandResult same = run_vacuumatics("verify" + data + " --out " + (dir / "second").string() + " --baseline " +
                                             (dir / "first" / "report.json").string());
  EXPECT_EQ(same.exit_code, 0) << same.out;
  EXPECT_NE(same.out.find("0 drifts"), std::string::npos) << same.out;
  auto report = nlohmann::json::parse(slurp(dir / "first" / "report.json"));
  for (auto& r : report["results"])
    if (r["item"] == "F_v;indir @ R_s = 250 mm") r["computed"] = r["computed"].get<double>() + 0.1;  // tolerance 0.05
  report["figures"][0]["series"][0]["y"][3] = report["figures"][0]["series"][0]["y"][3].get<double>() * (1 + 1e-6);
  std::ofstream(dir / "changed.json") << report.dump();
  const CommandResult drift = run_vacuumatics("verify" + data + " --out " + (dir / "third").string() + " --baseline " +
                                              (dir / "changed.json").string());
  EXPECT_EQ(drift.exit_code, 1) << drift.out;
  EXPECT_NE(drift.out.find("DRIFT: table1: F_v;indir @ R_s = 250 mm: old 46.96"), std::string::npos) << drift.out;
  EXPECT_NE(drift.out.find("difference -0.1"), std::string::npos) << drift.out;
  EXPECT_NE(drift.out.find("DRIFT: " + report["figures"][0]["name"].get<std::string>()), std::string::npos)
      << drift.out;
  EXPECT_NE(drift.out.find("2 drifts"), std::string::npos) << drift.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vac::test::verify_cli

namespace vac::test::verify_cli {
namespace {

// Scenarios run on several workers at once; the report may not depend on how many, nor on which
// finished first: every result and figure of --jobs 1 and --jobs 3 the same, to the bit, in the same
// order (wall times, and the settings chosen by them, aside). Six cheap scenarios that share runs.
TEST(VerifyCommand, TheReportIsTheSameOnOneWorkerAndOnSeveral) {
  const fs::path data = copy_of_data("jobs");
  const std::set<std::string> kept = {"table1.toml",
                                      "dem_triangle.toml",
                                      "dem_friction.toml",
                                      "membrane_fit.toml",
                                      "bead_chain_young_laplace.toml",
                                      "dem_trade_triangle.toml"};
  for (const auto& e : fs::directory_iterator(data))
    if (e.path().extension() == ".toml" && !kept.count(e.path().filename().string())) fs::remove(e.path());
  nlohmann::json reports[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = data / ("out" + std::to_string(k));
    const CommandResult r = run_vacuumatics("verify --quiet --jobs " + std::string(k ? "3" : "1") + " --data " +
                                            data.string() + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("6 scenarios in"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find(" on 3 workers") != std::string::npos, k == 1) << r.out;
    reports[k] = nlohmann::json::parse(slurp(out / "report.json"));
  }
  EXPECT_EQ(reports[0]["jobs"], 1);
  EXPECT_EQ(reports[1]["jobs"], 3);
  for (const char* list : {"results", "figures"}) {
    auto strip = [&](nlohmann::json j) {
      nlohmann::json kept_items = nlohmann::json::array();
      for (auto& item : j[list]) {
        if (item["timing"].get<bool>()) continue;
        item.erase("seconds");
        kept_items.push_back(item);
      }
      return kept_items;
    };
    const nlohmann::json one = strip(reports[0]), several = strip(reports[1]);
    EXPECT_GT(one.size(), 0u);
    EXPECT_EQ(one, several) << list;
  }
  // The timing table names every check of every scenario, in the same order.
  ASSERT_EQ(reports[0]["check_timings"].size(), reports[1]["check_timings"].size());
  for (std::size_t k = 0; k < reports[0]["check_timings"].size(); ++k)
    EXPECT_EQ(reports[0]["check_timings"][k]["check"], reports[1]["check_timings"][k]["check"]);
  EXPECT_NE(slurp(data / "out1" / "report.md").find("## Where the time goes"), std::string::npos);
  fs::remove_all(data);
}

}  // namespace
}  // namespace vac::test::verify_cli

namespace vac::test::verify_cli {
namespace {

// A deviation reads as one, a threshold as a threshold: never "against 0" or "tolerance 0".
TEST(VerifyCommand, DeviationsAndThresholdsReadAsWhatTheyAre) {
  const fs::path dir = fresh_directory("wording");
  const CommandResult r = run_vacuumatics("verify --quiet --only dem_triangle --data " +
                                          std::string(VACUUMATICS_DATA_DIR) + " --out " + (dir / "a").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.out.find("scenes/triangle_rs5.toml: relative\n    deviation 0.00197 (tolerance 0.0001 of the largest force)"),
      std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("against 0 ("), std::string::npos) << r.out;
  const CommandResult t = run_vacuumatics("verify --quiet --fast --only bead_chain_apm --data " +
                                          std::string(VACUUMATICS_DATA_DIR) + " --out " + (dir / "b").string());
  EXPECT_EQ(t.exit_code, 0) << t.err;
  const std::string md = slurp(dir / "b" / "report.md");
  EXPECT_NE(md.find("| order of convergence of F_n to the APM in r_b/R_p, apm_triangle | pass | "), std::string::npos);
  EXPECT_NE(md.find(" | at least 0.8 | – | – | "), std::string::npos) << md.substr(0, 2000);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vac::test::verify_cli
