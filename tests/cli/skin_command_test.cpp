// `vacuumatics skin` as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test::skin_cli {
namespace {

namespace fs = std::filesystem;

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("vac_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

const std::string hexagon = std::string(VACUUMATICS_DATA_DIR) + "/packings/hexagon7.csv";

TEST(SkinCommand, JsonHasTheEdgesAndBalances) {
  const CommandResult r = run_vacuumatics("skin " + hexagon + " --pv 0.1 --rs 50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["R_s"].get<double>(), 50.0);
  ASSERT_EQ(j["edges"].size(), 6u);
  double fx = 0, fy = 0;
  for (const auto& e : j["edges"]) {
    EXPECT_NE(e["i"].get<int>(), 0);
    for (const char* key : {"alpha", "fx", "fy", "torque"}) EXPECT_TRUE(e.contains(key));
    fx += e["fx"].get<double>();
    fy += e["fy"].get<double>();
  }
  EXPECT_LT(std::hypot(fx, fy), 1e-12);
  // R_s = R_p: each probe centre makes an equilateral triangle with its two disks (sides 100 mm), so
  // every covered arc spans 120 deg and every skin arc 60 deg: L = 6 (50 * 2 pi / 3 + 50 * pi / 3) =
  // 300 pi mm. The area is the star of the six outer centres (at 100 mm) and the six probe centres (at
  // 100 sqrt 3 mm), twelve triangles of 2500 sqrt 3 mm^2, plus the six covered sectors (120 deg, r = 50)
  // less the six skin sectors (60 deg): 30000 sqrt 3 + 2500 pi mm^2. The skin's angles hold to 1e-14
  // rad (skin/compute.hpp); 1e-12 leaves the sums' rounding room.
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(j["perimeter"].get<double>(), 300 * pi, 1e-12 * 300 * pi);
  EXPECT_NEAR(j["area"].get<double>(), 30000 * std::sqrt(3.0) + 2500 * pi, 1e-12 * 6e4);
}

TEST(SkinCommand, SolvesTheRadiusFromALengthAndWritesAnSvg) {
  const fs::path svg = fs::temp_directory_path() / ("vac_skin_" + std::to_string(::getpid()) + ".svg");
  const CommandResult r =
      run_vacuumatics("skin " + hexagon + " --pv 0.1 --length 950 --svg " + svg.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["perimeter"].get<double>(), 950.0, 1e-9);
  const std::string text = slurp(svg);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_NE(text.find("stroke=\"#d62728\""), std::string::npos);
  EXPECT_NE(text.find("stroke=\"#1f77b4\""), std::string::npos);
  fs::remove(svg);
}

TEST(SkinCommand, BadInputExitsTwoNamingTheCause) {
  struct Case {
    std::string csv, arguments, names;
  };
  const Case cases[] = {
      {"x,y,r\n0,0,1\n1,2\n", "--rs 1", ":3: expected 3 fields x,y,r, found 2"},
      {"x,y,r\n0,0,1\nnan,0,1\n", "--rs 1", ":3: x = nan: must be finite"},
      {"x,y,r\n0,0,1\n0,0,2\n", "--rs 1", "disks 0 and 1 have the same centre"},
      {"x,y,r\n0,0,-1\n", "--rs 1", ":2: r = -1 mm: must be positive"},
      {"x,y\n0,0\n", "--rs 1", ":1: the header must be x,y,r"},
      {"x,y,r\n0,0,1\n2,0,1\n10,0,1\n", "--rs 0.5", "gap between disks 1 and 2 is 6 mm > 2 R_s = 1 mm"},
      {"x,y,r\n0,0,1\n2,0,1\n", "--length 1", "below the convex-hull limit"},
      {"x,y,r\n0,0,1\n2,0,1\n", "--rs 1 --length 9", "exactly one of --rs, --length"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const fs::path csv = write_temp("bad" + std::to_string(k++) + ".csv", c.csv);
    const CommandResult r = run_vacuumatics("skin " + csv.string() + " --pv 0.1 " + c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.csv;
    EXPECT_EQ(error_line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.csv << " -> " << r.err;
    fs::remove(csv);
  }
  EXPECT_EQ(run_vacuumatics("skin /nonexistent.csv --pv 0.1 --rs 1").exit_code, 2);
  const CommandResult unwritable =
      run_vacuumatics("skin " + hexagon + " --pv 0.1 --rs 50 --svg /nonexistent_dir/x.svg");
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_NE(unwritable.err.find("cannot write /nonexistent_dir/x.svg"), std::string::npos) << unwritable.err;
}

TEST(SkinCommand, AFailedSvgLeavesTheUsersFileAlone) {
  // A packing the skin cannot close: the error comes before anything is written.
  const fs::path svg = write_temp("keep.svg", "precious");
  const fs::path csv = write_temp("apart.csv", "x,y,r\n0,0,1\n10,0,1\n");
  const CommandResult r = run_vacuumatics("skin " + csv.string() + " --pv 0.1 --rs 1 --svg " + svg.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(slurp(svg), "precious");
  fs::remove(svg);
  fs::remove(csv);
}

}  // namespace
}  // namespace vac::test::skin_cli

namespace vac::test::skin_cli {
namespace {

// The skin's totals and the packing's header fit 100 columns (they were 130 and 129 wide).
TEST(TerminalOutput, SkinTotalsAndPackingHeadersFitOneHundredColumns) {
  for (const std::string& args :
       {"skin " + std::string(VACUUMATICS_DATA_DIR) + "/packings/hexagon7.csv --pv 0.1 --rs 50",
        "skin " + std::string(VACUUMATICS_DATA_DIR) + "/packings/cluster15.csv --pv 0.1 --length 150",
        std::string("packing hexagon --rings 1 --rp 50 --pv 0.1 --rs 50"),
        std::string("packing beam --rows 3 --cols 4 --rp 50 --pv 0.1 --rs 50 --law hertz"),
        std::string("calc --ri 50 --rj 40 --rk 60 --dij 90 --dik 110 --djk 150 --rs-ij 20 --rs-ik 80 --pv 0.1")}) {
    const CommandResult r = run_vacuumatics(args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    EXPECT_LE(widest_line(r.out), 100u) << args << ":\n" << r.out;
  }
}

}  // namespace
}  // namespace vac::test::skin_cli
