// What a new user runs into first: a mistyped option, no arguments at all, and values that are valid but
// most likely not meant (a vacuum above one atmosphere, an angle in radians where degrees are asked).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "core/number_format.hpp"
#include "tests/cli/run_command.hpp"

namespace vac::test::usability_cli {
namespace {

const std::string hexagon = std::string(VACUUMATICS_DATA_DIR) + "/packings/hexagon7.csv";

TEST(Usability, AMistypedOptionGetsTheNearestOneOfItsSubcommand) {
  struct Case {
    std::string arguments, expected;
  };
  for (const Case& c : std::vector<Case>{
           {"calc --rpp 50 --pv 0.1 --rs 50", "'--rpp' is not an option of vacuumatics calc: did you mean '--rp'?"},
           {"skin " + hexagon + " --pv 0.1 --lenght 950",
            "'--lenght' is not an option of vacuumatics skin: did you mean '--length'?"},
           {"verify --quite", "'--quite' is not an option of vacuumatics verify: did you mean '--quiet'?"},
           {"packing hexagon --ring 2", "'--ring' is not an option of vacuumatics packing: did you mean '--rings'?"},
           {"calc --rp 50 --pv 0.1 --rs 50 --zzzzzzzz 1",
            "'--zzzzzzzz' is not an option of vacuumatics calc (see vacuumatics calc --help)"},
       }) {
    const CommandResult r = run_vacuumatics(c.arguments, 20);
    EXPECT_EQ(r.exit_code, 2) << c.arguments;
    EXPECT_EQ(error_line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.arguments << " -> " << r.err;
  }
}

TEST(Usability, NoArgumentsPrintsTheUsageAndWhereToReadMore) {
  const CommandResult r = run_vacuumatics("", 20);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(error_line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("usage: vacuumatics calc|skin|packing|simulate|verify [options]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("see vacuumatics --help"), std::string::npos) << r.err;
}

// Warnings go to stderr, the answer to stdout as always, and the exit code stays 0.
TEST(Usability, ImplausibleValuesAreWarnedAboutAndStillComputed) {
  const CommandResult radians = run_vacuumatics("calc --rp 50 --pv 0.1 --rs 50 --gamma 1.0472", 20);
  EXPECT_EQ(radians.exit_code, 0) << radians.err;
  EXPECT_NE(radians.err.find("vacuumatics: warning: --gamma = 1.0472 deg looks like radians (1.047 rad = 60 deg)"),
            std::string::npos)
      << radians.err;
  EXPECT_NE(radians.out.find("gamma = 1.0472 deg"), std::string::npos) << radians.out;
  const CommandResult deep = run_vacuumatics("skin " + hexagon + " --pv 0.5 --rs 50", 20);
  EXPECT_EQ(deep.exit_code, 0) << deep.err;
  EXPECT_NE(deep.err.find("vacuumatics: warning: --pv = 0.5 MPa is above one atmosphere (0.101325 MPa)"),
            std::string::npos)
      << deep.err;
  EXPECT_NE(deep.err.find("outside overpressure"), std::string::npos);
  // At one atmosphere, and at 60 degrees, nothing is said.
  for (const char* quiet : {"calc --rp 50 --pv 0.101325 --rs 50 --gamma 60",
                            "calc --rp 50 --pv 0.1 --rs 50 --gamma 1.5708", "packing hexagon --pv 0.1"}) {
    const CommandResult r = run_vacuumatics(std::string(quiet), 20);
    EXPECT_EQ(r.exit_code, 0) << quiet;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << quiet << ": " << r.err;
  }
  // A scene's pressure too, named with its file and Model.
  const CommandResult scene = run_vacuumatics("simulate " + std::string(VACUUMATICS_DATA_DIR) +
                                                  "/scenes/triangle_rs50.toml --max-steps 1 --out " +
                                                  (fresh_directory("usability_scene") / "o").string(),
                                              20);
  EXPECT_EQ(scene.err.find("warning"), std::string::npos) << scene.err;
}

}  // namespace
}  // namespace vac::test::usability_cli

namespace vac::test::usability_cli {
namespace {

// Every number a run writes as CSV is in the shortest form that reads back as the same double: 0.05,
// not 0.050000000000000003.
TEST(Usability, CsvNumbersAreInTheirShortestExactForm) {
  const std::filesystem::path out = fresh_directory("shortest") / "o";
  const CommandResult r = run_vacuumatics(
      "simulate " + std::string(VACUUMATICS_DATA_DIR) + "/scenes/triangle_rs50.toml --out " + out.string(), 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    if (entry.path().extension() != ".csv") continue;
    std::istringstream in(slurp(entry.path()));
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');) {
        char* end = nullptr;
        const double v = std::strtod(field.c_str(), &end);
        if (end == field.c_str() || *end != '\0') continue;  // not a number
        EXPECT_EQ(format_number(v), field) << entry.path().filename() << ": " << line;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20u);
}

}  // namespace
}  // namespace vac::test::usability_cli
