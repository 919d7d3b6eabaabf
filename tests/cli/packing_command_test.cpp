// `vacuumatics packing` as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"

namespace vac::test::packing_cli {
namespace {

TEST(PackingCommand, HexagonJsonHasParticlesAndTwelveEqualContacts) {
  const CommandResult r = run_vacuumatics("packing hexagon --rings 1 --rp 50 --pv 0.1 --rs 50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["particles"].size(), 7u);
  for (const char* key : {"i", "x", "y", "r", "fx", "fy"}) EXPECT_TRUE(j["particles"][0].contains(key)) << key;
  ASSERT_EQ(j["contacts"].size(), 12u);
  const double first = j["contacts"][0]["F_n"].get<double>();
  EXPECT_GT(first, 0);  // compression positive
  for (const auto& c : j["contacts"]) EXPECT_NEAR(c["F_n"].get<double>(), first, 1e-10 * first);
}

TEST(PackingCommand, HertzReportsTheLinearisedNetworkToo) {
  const CommandResult r = run_vacuumatics("packing triangle --rs 250 --law hertz --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& c : j["contacts"]) {
    // Determinate: the linearised network equals the rigid F_v / sqrt(3) = 32.4672 N/mm.
    EXPECT_NEAR(c["F_n_linearized"].get<double>(), 32.46717, 1e-4);
  }
  // The deformed state stays an equilateral triangle (symmetry), closer by the Hertz overlaps. Its
  // contact force is then the closed form's at the deformed spacing: F_n = F_v(d) / (2 cos 30 deg), F_v
  // from `calc` (eqs. 1-5) at d. The Newton solve stops at a residual of 1e-11 of the largest force, so
  // 1e-10 of F_n is what it earns (the rigid value differs by 3e-4 of it).
  const auto& p = j["particles"];
  auto spacing = [&](int a, int b) {
    return std::hypot(p[a]["x"].get<double>() - p[b]["x"].get<double>(),
                      p[a]["y"].get<double>() - p[b]["y"].get<double>());
  };
  const double d = spacing(0, 1);
  EXPECT_NEAR(spacing(0, 2), d, 1e-12 * d);
  EXPECT_NEAR(spacing(1, 2), d, 1e-12 * d);
  char args[160];
  std::snprintf(
      args, sizeof args,
      "calc --ri 50 --rj 50 --rk 50 --dij %.17g --dik %.17g --djk %.17g --rs-ij 250 --rs-ik 250 --pv 0.1 --json", d, d,
      d);
  const CommandResult closed = run_vacuumatics(args);
  ASSERT_EQ(closed.exit_code, 0) << closed.err;
  const double fv = nlohmann::json::parse(closed.out)[0]["F_v"].get<double>();
  EXPECT_NEAR(-p[2]["fy"].get<double>(), fv, 1e-12 * fv) << "the prestress on the deformed packing";
  for (const auto& c : j["contacts"]) EXPECT_NEAR(c["F_n"].get<double>(), fv / std::sqrt(3.0), 1e-10 * fv);
}

TEST(PackingCommand, CsvFeedsTheSkinCommand) {
  const auto csv = std::filesystem::temp_directory_path() / ("vac_beam_" + std::to_string(::getpid()) + ".csv");
  ASSERT_EQ(run_vacuumatics("packing beam --rows 3 --cols 5 --csv " + csv.string()).exit_code, 0);
  const CommandResult r = run_vacuumatics("skin " + csv.string() + " --pv 0.1 --rs 50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 15 disks; of the middle row only its protruding right end is reached: at R_s = R_p exactly the
  // probe that spans the left end's two outer disks just touches the recessed one (zero covered angle).
  EXPECT_EQ(nlohmann::json::parse(r.out)["edges"].size(), 11u);
  std::filesystem::remove(csv);
}

TEST(PackingCommand, BadInputExitsTwo) {
  struct Case {
    const char* arguments;
    const char* names;
  };
  const Case cases[] = {
      {"packing beam --rows 0 --cols 3", "--rows: Value 0 not in range 1 to 10000000"},
      {"packing beam --rows 2 --cols 0", "--cols: Value 0 not in range"},
      {"packing beam --rows 1 --cols 1", "no contacts"},
      {"packing square --rows 3 --cols 3", "--allow-square"},
      {"packing square --rows 3 --cols 3 --allow-square", "mechanism"},
      {"packing hexagon --rings 0", "--rings: Value 0 not in range 1 to 1825"},
      {"packing pentagon", "packing kind 'pentagon'"},
      {"packing triangle --rp -1", "R_p = -1 mm"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_vacuumatics(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments;
    EXPECT_EQ(error_line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.arguments << " -> " << r.err;
  }
}

}  // namespace
}  // namespace vac::test::packing_cli
