// `vacuumatics calc` as a user runs it: tables, JSON with 17 digits, and exit code 2 on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test::calc_cli {
namespace {

TEST(CalcCommand, RegularTableHasOneRowPerSkinRadius) {
  const CommandResult r = run_vacuumatics("calc --rp 50 --pv 0.1 --rs 5,50,250 --gamma 60");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("F_indir"), std::string::npos);  // the JSON key, as the column label
  EXPECT_NE(r.out.find("11.547"), std::string::npos);   // F_n at R_s = 50
  EXPECT_NE(r.out.find("32.4672"), std::string::npos);  // F_n at R_s = 250
  EXPECT_EQ(line_count(r.out), 1 + 2 + 3);              // title, header, units, three rows
}

TEST(CalcCommand, RegularJsonRoundTripsAndDefaultsGammaTo60Degrees) {
  const CommandResult r = run_vacuumatics("calc --rp 50 --pv 0.1 --rs 5,50,250 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 3u);
  for (const char* key : {"R_s_ij", "R_s_ik", "gamma", "beta_ij", "beta_ik", "alpha", "F_dir", "F_s_ij", "F_s_ik",
                          "F_indir", "F_v", "M", "F_n"})
    EXPECT_TRUE(rows[0].contains(key)) << key;
  EXPECT_DOUBLE_EQ(rows[0]["gamma"].get<double>(), M_PI / 3);
  EXPECT_DOUBLE_EQ(rows[1]["F_n"].get<double>(), 20.0 / std::sqrt(3.0));
  // 17 significant digits: the F_n text is "11.547005383792516" or similar, never shortened.
  EXPECT_NE(r.out.find("\"F_n\":11.54700538379251"), std::string::npos) << r.out;
}

TEST(CalcCommand, GeneralFormGivesTorqueOfUnequalSkinRadii) {
  const CommandResult r = run_vacuumatics(
      "calc --ri 50 --rj 40 --rk 60 --dij 90 --dik 110 --djk 150 --rs-ij 20 --rs-ik 80 --pv 0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0]["M"].get<double>(), (8.0 - 2.0) * 50);  // (F_s;i-k - F_s;i-j) R_p;i
  EXPECT_FALSE(rows[0].contains("F_n"));
}

TEST(CalcCommand, BadInputExitsTwoWithOneLineNamingTheParameter) {
  struct Case {
    const char* arguments;
    const char* names;
  };
  const Case cases[] = {
      {"calc --rp -5 --pv 0.1 --rs 5", "R_p = -5 mm"},
      {"calc --rp 50 --pv nan --rs 5", "P_v = nan MPa"},
      {"calc --rp 50 --pv 0.1 --rs 5,-1", "--rs = -1 mm"},
      {"calc --rp 50 --pv 0.1 --rs 5 --gamma 180", "--gamma = 180 deg"},
      {"calc --ri 50 --rj 50 --rk 50 --dij 100 --dik 100 --djk 300 --rs-ij 5 --rs-ik 5 --pv 0.1",
       "violate the triangle inequality"},
      {"calc --ri 50 --rj 50 --rk 50 --dij 120 --dik 100 --djk 100 --rs-ij 5 --rs-ik 5 --pv 0.1",
       "gap i-j = 20 mm is wider than 2 R_s;i-j = 10 mm"},
      {"calc --ri 1 --rj 100 --rk 100 --dij 101 --dik 101 --djk 101 --rs-ij 1000 --rs-ik 1000 --pv 0.1",
       "the skin does not reach particle i"},
      {"calc --rp 50 --rs 5", "--pv"},
      {"calc --rp 50 --pv 0.1 --rs abc", "--rs"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_vacuumatics(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments;
    EXPECT_EQ(error_line_count(r.err), 1) << c.arguments << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.arguments << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.arguments;
  }
}

}  // namespace
}  // namespace vac::test::calc_cli
