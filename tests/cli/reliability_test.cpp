// Issue 12, case by case: every input that once crashed, hung, ended in "internal error" or printed
// nonsense now ends in exit 2 with one line naming the input (or in the right answer); outputs never
// mix or vanish; an interrupted run keeps its state and continues bit-identically.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "output/output_directory.hpp"
#include "tests/cli/run_command.hpp"

namespace vac::test::reliability_cli {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return fresh_directory("rel_" + name); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const std::string data = VACUUMATICS_DATA_DIR;
const std::string hexagon = data + "/packings/hexagon7.csv";

const char* triangle_scene = R"([particles]
source = "generator"
generator = "triangle"
[[models]]
type = "contact"
[[models]]
type = "atmospheric_pressure"
)";

struct Case {
  std::string what, arguments, message;
  int exit_code = 2;
};

// Runs each case with a 60 s limit (timeout's 124 marks a hang) and checks the exit code, one line on
// stderr for a refusal, and the message.
void expect_cases(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    const CommandResult r = run_vacuumatics(c.arguments, 60);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.what << ": " << c.arguments << "\n" << r.err;
    if (c.exit_code == 2) {
      EXPECT_EQ(error_line_count(r.err), 1) << c.what << ": " << r.err;
    }
    EXPECT_NE((r.err + r.out).find(c.message), std::string::npos) << c.what << ": " << c.arguments << " -> " << r.err;
  }
}

TEST(Reliability, FormerCrashesAreInputErrors) {
  const fs::path d = scratch("crash");
  write(d / "no_type.toml", std::string(triangle_scene) + "[[models]]\nlaw = \"hertz\"\n");
  write(d / "typo.toml", std::string(triangle_scene) + "[[models]]\ntyve = \"gravity\"\n");
  write(d / "no_generator.toml", "[particles]\nsource = \"generator\"\n[[models]]\ntype = \"contact\"\n");
  std::string bending;
  {
    std::ifstream in(data + "/scenes/beam_4x20_fixed.toml");
    bending.assign(std::istreambuf_iterator<char>(in), {});
  }
  write(d / "huge_beam.toml", bending.replace(bending.find("radius_mm = 50.0"), 16, "radius_mm = 1e308"));
  expect_cases({
      {"a Model without a type", "simulate " + (d / "no_type.toml").string() + " --out " + (d / "o").string(),
       "key 'models[2].type': missing"},
      {"a mistyped type key", "simulate " + (d / "typo.toml").string() + " --out " + (d / "o").string(),
       "key 'models[2].type': missing"},
      {"a generator source without a generator",
       "simulate " + (d / "no_generator.toml").string() + " --out " + (d / "o").string(),
       "key 'particles.generator': missing"},
      {"a bending beam of radius 1e308 mm",
       "simulate " + (d / "huge_beam.toml").string() + " --out " + (d / "o").string(), "coordinates overflow"},
  });
  fs::remove_all(d);
}

TEST(Reliability, FormerHangsEndAtOnce) {
  const fs::path d = scratch("hang");
  write(d / "tiny.csv", "x,y,r\n0,0,1e-316\n");
  write(d / "huge.csv", "x,y,r\n0,0,1e308\n");
  const std::string tiny = (d / "tiny.csv").string(), huge = (d / "huge.csv").string();
  expect_cases({
      {"one tiny disk, a length", "skin " + tiny + " --pv 0.1 --length 950",
       "a single disk's skin is its circumference"},
      {"one huge disk, a length", "skin " + huge + " --pv 0.1 --length 60", "overflows a double"},
      {"one tiny disk, an elastic skin", "skin " + tiny + " --pv 0.1 --ea 10 --rest-length 5", "slack"},
      {"one huge disk, an elastic skin", "skin " + huge + " --pv 0.1 --ea 10 --rest-length 5", "overflows a double"},
      {"negative rows", "packing beam --rows -3 --cols 4", "--rows: Value -3 not in range"},
      {"negative columns", "packing beam --rows 3 --cols -1", "--cols: Value -1 not in range"},
      {"rings that wrap", "packing hexagon --rings 4294967295", "--rings: Value 4294967295 not in range"},
      {"rings that wrap to 0", "packing hexagon --rings 4294967296", "--rings: Value 4294967296 not in range"},
  });
  fs::remove_all(d);
}

TEST(Reliability, FormerInternalErrorsAreInputErrorsOrRightAnswers) {
  const fs::path d = scratch("exit3");
  write(d / "apart.toml",
        "[particles]\nsource = \"inline\"\ndisks = [[0.0, 0.0, 10.0], [100.0, 0.0, 10.0]]\n"
        "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"atmospheric_pressure\"\nskin_radius_mm = 5.0\n");
  write(d / "slack.toml",
        "[particles]\nsource = \"generator\"\ngenerator = \"triangle\"\n[[models]]\ntype = \"contact\"\n"
        "[[models]]\ntype = \"atmospheric_pressure\"\nskin_mode = \"elastic\"\naxial_stiffness_N_per_mm = 100.0\n"
        "rest_length_mm = 100000.0\n");
  auto triangle_of = [&](const std::string& r) {
    const fs::path p = d / ("r" + r + ".toml");
    write(p, "[particles]\nsource = \"generator\"\ngenerator = \"triangle\"\nradius_mm = " + r +
                 "\n[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"atmospheric_pressure\"\nskin_radius_mm = " +
                 r + "\n[run]\ntolerance = 1e-9\n");
    return p.string();
  };
  expect_cases({
      {"disconnected disks", "simulate " + (d / "apart.toml").string() + " --out " + (d / "o").string(),
       "not one connected cluster at R_s = 5 mm"},
      {"a slack elastic skin", "simulate " + (d / "slack.toml").string() + " --out " + (d / "o").string(),
       "the skin is slack"},
      {"a radius of 1e-308 mm", "simulate " + triangle_of("1e-308") + " --out " + (d / "o").string(),
       "gives a mass of 0"},
      {"R_p = 1e308 mm", "packing triangle --rp 1e308", "coordinates overflow a double"},
  });
  // A radius of 1e19 mm is in range: the same triangle at another scale, F_n = 20/sqrt(3) x (r / 50 mm).
  const CommandResult r = run_vacuumatics("simulate " + triangle_of("1e19") + " --out " + (d / "big").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(d / "big" / "summary.json"));
  for (const auto& c : summary["contacts"]) EXPECT_NEAR(c["F_n"].get<double>() / 2e17, 11.547005, 1e-5);
  fs::remove_all(d);
}

TEST(Reliability, FormerNonsenseIsRefusedOrRight) {
  const fs::path d = scratch("nonsense");
  std::string bending;
  {
    std::ifstream in(data + "/scenes/beam_4x20_fixed.toml");
    bending.assign(std::istreambuf_iterator<char>(in), {});
  }
  write(d / "wide_beam.toml", bending.replace(bending.find("radius_mm = 50.0"), 16, "radius_mm = 1e6"));
  expect_cases({
      {"R_s below the coordinates' resolution", "skin " + hexagon + " --pv 0.1 --rs 1e-15",
       "below what this packing resolves"},
      {"R_s beyond 1e12 r_max", "skin " + hexagon + " --pv 0.1 --rs 1e300",
       "more than 1e12 times the largest particle radius"},
      {"an EA beyond any skin radius", "skin " + hexagon + " --pv 0.1 --ea 1e300 --rest-length 900",
       "EA = 1e+300 N/mm"},
      {"a pressure whose forces overflow", "skin " + hexagon + " --pv 1e308 --rs 50", "beyond the range of a double"},
      {"an 80 mm overlap", "calc --ri 50 --rj 50 --rk 50 --dij 20 --dik 20 --djk 40 --rs-ij 20 --rs-ik 20 --pv 0.1",
       "--dij = 20 mm: the disks overlap by 80 mm"},
      {"loads below what the relaxation resolves",
       "simulate " + (d / "wide_beam.toml").string() + " --out " + (d / "o").string(),
       "below what the relaxation resolves"},
  });
  // R_p = R_s = 3e307 mm: alpha = pi, as at any scale (2 R_p overflowed before).
  const CommandResult r = run_vacuumatics("calc --rp 3e307 --rs 3e307 --pv 0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)[0]["alpha"].get<double>(), 3.141592653589793, 1e-15);
  fs::remove_all(d);
}

TEST(Reliability, InvalidValuesAreRefused) {
  const fs::path d = scratch("invalid");
  const std::string out = " --out " + (d / "o").string();
  std::vector<Case> cases;
  auto scene = [&](const std::string& name, const std::string& text, const std::string& message) {
    write(d / (name + ".toml"), text);
    cases.push_back({name, "simulate " + (d / (name + ".toml")).string() + out, message});
  };
  const std::string t = triangle_scene;
  scene("frame_interval", t + "[output]\nframe_interval = -1\n", "key 'output.frame_interval': -1 is out of range");
  scene("residual_interval", t + "[run]\nresidual_interval = 0\n", "key 'run.residual_interval': 0 is out of range");
  scene("ramp_steps", t + "[[models]]\ntype = \"point_loads\"\nloads = []\nramp_steps = -10\n", "-10 is out of range");
  scene("threads_negative", t + "[run]\nthreads = -1\n", "key 'run.threads': -1 is out of range");
  scene("threads_huge", t + "[run]\nthreads = 100000\n", "key 'run.threads': 100000 is out of range");
  scene("two_contacts", t + "[[models]]\ntype = \"contact\"\n", "a second 'contact' Model");
  scene("two_skins", t + "[[models]]\ntype = \"atmospheric_pressure\"\n", "a second 'atmospheric_pressure' Model");
  scene("inline_with_generator_keys",
        "[particles]\nsource = \"inline\"\ndisks = [[0.0, 0.0, 1.0], [2.0, 0.0, 1.0]]\nrings = 2\n[[models]]\ntype = "
        "\"contact\"\n",
        "key 'particles.rings': unknown key");
  scene("safety", t + "[run]\ntime_step_safety = 50.0\n", "key 'run.time_step_safety': 50 is above 1");
  const std::string triangle = data + "/scenes/triangle_rs50.toml";
  for (const char* steps : {"0", "-1", "1e20"})
    cases.push_back(
        {std::string("--max-steps ") + steps, "simulate " + triangle + " --max-steps " + steps + out, "--max-steps"});
  cases.push_back({"--threads -5", "simulate " + triangle + " --threads -5" + out, "--threads: Value -5 not in range"});
  cases.push_back(
      {"--depth -1", "packing beam --rows 3 --cols 4 --law hertz --depth -1", "--depth: must not be negative"});
  cases.push_back(
      {"--gamma with the general form",
       "calc --ri 50 --rj 50 --rk 50 --dij 100 --dik 100 --djk 100 --rs-ij 20 --rs-ik 20 --pv 0.1 --gamma 30",
       "--gamma belongs to the regular form"});
  cases.push_back({"--rs with the general form",
                   "calc --ri 50 --rj 50 --rk 50 --dij 100 --dik 100 --djk 100 --rs-ij 20 --rs-ik 20 --pv 0.1 --rs 5",
                   "--rs belongs to the regular form"});
  expect_cases(cases);
  fs::remove_all(d);
}

TEST(Reliability, OutputsNeverMixOrVanish) {
  const fs::path d = scratch("outputs");
  write(d / "scene.toml", std::string(triangle_scene) + "[run]\nrelaxation = \"none\"\n[output]\nframe_interval = 1\n");
  const std::string scene = (d / "scene.toml").string(), out = (d / "out").string();
  ASSERT_EQ(run_vacuumatics("simulate " + scene + " --max-steps 5 --out " + out).exit_code, 0);
  write(d / "out" / "notes.txt", "mine");
  ASSERT_EQ(run_vacuumatics("simulate " + scene + " --max-steps 2 --out " + out).exit_code, 0);
  EXPECT_TRUE(fs::exists(d / "out" / "particles_000000002.csv"));
  EXPECT_FALSE(fs::exists(d / "out" / "particles_000000005.csv"))
      << "a frame of the earlier run was left beside the new ones";
  EXPECT_EQ(slurp(d / "out" / "notes.txt"), "mine");
  {
    // A second run into a directory another run holds refuses at once.
    output::OutputDirectory held(d / "out");
    const CommandResult r = run_vacuumatics("simulate " + scene + " --max-steps 2 --out " + out);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("another vacuumatics run is writing into this directory"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(d / "out" / "notes.txt"), "mine");
  // Scene names cannot escape the working directory.
  for (const char* name : {"../../escape", "/tmp/absolute", ""}) {
    write(d / "named.toml",
          std::string("[scene]\nname = \"") + name + "\"\n" + triangle_scene + "[run]\nmax_steps = 3\n");
    const CommandResult r = run_vacuumatics("simulate " + (d / "named.toml").string());
    EXPECT_EQ(r.exit_code, 1) << name << ": " << r.err;  // 3 steps: not relaxed
  }
  EXPECT_FALSE(fs::exists(fs::current_path() / ".." / ".." / "escape-out"));
  EXPECT_TRUE(fs::exists(fs::current_path() / "_.._escape-out"));  // the name with its separators replaced
  EXPECT_TRUE(fs::exists(fs::current_path() / "_tmp_absolute-out"));
  EXPECT_TRUE(fs::exists(fs::current_path() / "scene-out"));
  for (const char* made : {"_.._escape-out", "_tmp_absolute-out", "scene-out"})
    fs::remove_all(fs::current_path() / made);
  // verify refuses an empty data directory, and an unusable --out before any check runs.
  fs::create_directories(d / "empty");
  expect_cases({{"an empty data directory", "verify --data " + (d / "empty").string() + " --out " + (d / "r").string(),
                 "no scenario files"}});
  write(d / "notes_file", "x");
  const auto start = std::chrono::steady_clock::now();
  expect_cases(
      {{"--out under a file", "verify --data " + data + " --out " + (d / "notes_file").string() + "/x", "--out"},
       {"--out is a file", "verify --data " + data + " --out " + (d / "notes_file").string(), "--out"}});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0)
      << "it ran the checks first";
  fs::remove_all(d);
}

TEST(Reliability, AnInterruptedRunKeepsItsStateAndContinuesBitIdentically) {
  const fs::path d = scratch("interrupt");
  write(d / "long.toml", R"([particles]
source = "generator"
generator = "beam"
rows = 10
columns = 100
radius_mm = 5.0
[material]
friction = 0.3
[[models]]
type = "contact"
[[models]]
type = "atmospheric_pressure"
skin_radius_mm = 4.0
[run]
relaxation = "none"
max_steps = 1000000
threads = 1
[output]
vtk = false
svg = false
)");
  const std::string scene = (d / "long.toml").string();
  for (const auto& [signal, code] : {std::pair{"INT", 130}, std::pair{"TERM", 143}}) {
    const fs::path out = d / (std::string("stopped_") + signal);
    const std::string command = "sh -c '" + std::string(VACUUMATICS_CLI) + " simulate " + scene + " --out " +
                                out.string() + " & p=$!; sleep 1; kill -" + signal + " $p; wait $p'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), code) << signal;
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_TRUE(summary["interrupted"].get<bool>());
    const long long k = summary["steps"].get<long long>();
    ASSERT_GT(k, 0);
    ASSERT_TRUE(fs::exists(out / "state.restart"));
    // The interrupted run continued to k + 50 steps equals an uninterrupted run of k + 50.
    ASSERT_EQ(run_vacuumatics("simulate " + scene + " --max-steps " + std::to_string(k + 50) + " --out " +
                              (d / "whole").string())
                  .exit_code,
              0);
    ASSERT_EQ(run_vacuumatics("simulate " + scene + " --restart " + (out / "state.restart").string() +
                              " --max-steps 50 --out " + (d / "continued").string())
                  .exit_code,
              0);
    EXPECT_EQ(slurp(d / "whole" / "state.restart"), slurp(d / "continued" / "state.restart")) << signal;
  }
  // A damaged restart file, or one of another scene, is refused.
  std::string restart = slurp(d / "stopped_INT" / "state.restart");
  restart[restart.size() / 2] ^= 0x04;
  write(d / "flipped.restart", restart);
  write(d / "other.toml", std::string(triangle_scene));
  expect_cases(
      {{"a flipped byte",
        "simulate " + scene + " --restart " + (d / "flipped.restart").string() + " --out " + (d / "x").string(),
        "the checksum does not match"},
       {"another scene",
        "simulate " + (d / "other.toml").string() + " --restart " + (d / "stopped_INT" / "state.restart").string() +
            " --out " + (d / "x").string(),
        "written by another scene"}});
  fs::remove_all(d);
}

}  // namespace
}  // namespace vac::test::reliability_cli

namespace vac::test::reliability_cli {
namespace {

// Issue 32: the two inputs a mutation fuzz found that never answered, now answered within a second.
TEST(NoHang, ASubnormalRadiusAmongNormalOnesIsRefusedAtOnce) {
  const fs::path d = scratch("subnormal");
  std::string cluster;
  {
    std::ifstream in(data + "/packings/cluster15.csv");
    cluster.assign(std::istreambuf_iterator<char>(in), {});
  }
  // The fourth line's radius (disk 2) becomes the smallest subnormal double.
  std::size_t line_start = 0;
  for (int k = 0; k < 3; ++k) line_start = cluster.find('\n', line_start) + 1;
  const std::size_t line_end = cluster.find('\n', line_start);
  const std::size_t comma = cluster.rfind(',', line_end);
  write(d / "subnormal.csv", cluster.substr(0, comma + 1) + "4.9406564584124654e-324" + cluster.substr(line_end));
  const std::string file = (d / "subnormal.csv").string();
  for (const std::string length : {"60", "950", "1e4", "1e9"}) {
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = run_vacuumatics("skin " + file + " --pv 0.1 --length " + length, 20);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 2) << length << ": " << r.err;
    EXPECT_NE(r.err.find("disk 2 radius 5e-324 mm is 3.15e-325 of the packing's extent 15.6855 mm"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("the skin resolves radii down to 2.27e-13 of the extent"), std::string::npos) << r.err;
    EXPECT_LT(seconds, 5.0) << "--length " << length;  // (it answers in milliseconds; the old search never did)
  }
  // The same refusal for every other entry point of the skin, before any solve.
  expect_cases({{"--rs", "skin " + file + " --pv 0.1 --rs 50", "the skin resolves radii down to"},
                {"--ea", "skin " + file + " --pv 0.1 --ea 1000 --rest-length 900", "the skin resolves radii down to"}});
  fs::remove_all(d);
}

TEST(NoHang, AContactNetworkOfNearlyEqualForcesIsDrawnAtOnce) {
  // Relaxed for one to three steps, the hexagon's contacts carry forces a few ulps apart: the colour
  // scale's ticks once stalled on that range and grew until memory ran out.
  const fs::path d = scratch("equal_forces");
  for (const char* steps : {"1", "2", "3"}) {
    const fs::path out = d / (std::string("o") + steps);
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = run_vacuumatics(
        "simulate " + data + "/scenes/hexagon7.toml --max-steps " + steps + " --out " + out.string(), 20);
    EXPECT_NE(r.exit_code, 124) << "a hang";
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;  // 1: not relaxed in so few steps
    EXPECT_TRUE(fs::exists(out / "network.svg")) << r.err;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  }
  fs::remove_all(d);
}

// The first signal asks for a graceful stop; a second ends the process at once, whatever it is doing.
// Here the graceful stop's write of summary.json blocks for ever (its temporary file is a FIFO nobody
// reads, as a stalled file system would): the second SIGINT must end the process within a second, by
// the signal, with the temporary file removed and no summary.json, half or whole.
TEST(NoHang, ASecondSignalEndsTheProcessAtOnce) {
  const fs::path d = scratch("second_signal");
  write(d / "long.toml",
        std::string(triangle_scene) +
            "[run]\nrelaxation = \"none\"\nmax_steps = 1000000000\n[output]\nvtk = false\nsvg = false\n");
  const fs::path out = d / "out";
  fs::create_directories(out);
  // $$ of `sh -c` is the program's pid after exec: the temporary file's name is "<file>.tmp.<pid>".
  const std::string command = "sh -c '" + std::string("(exec sh -c \"mkfifo ") + out.string() +
                              "/summary.json.tmp.\\$\\$ && exec " + VACUUMATICS_CLI + " simulate " +
                              (d / "long.toml").string() + " --out " + out.string() + " --quiet\") 2>" +
                              (d / "err").string() + " & p=$!; sleep 1; kill -INT $p; sleep 1; date +%s.%N > " +
                              (d / "second").string() + "; kill -INT $p; wait $p; echo $? > " +
                              (d / "status").string() + "; date +%s.%N > " + (d / "ended").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const double second = std::stod(slurp(d / "second")), ended = std::stod(slurp(d / "ended"));
  EXPECT_LT(ended - second, 1.0) << slurp(d / "err");
  EXPECT_EQ(std::stoi(slurp(d / "status")), 130) << "ended by SIGINT: " << slurp(d / "err");
  EXPECT_NE(slurp(d / "err").find("a second signal: ended at once"), std::string::npos) << slurp(d / "err");
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path() << " left behind";
    EXPECT_NE(entry.path().filename(), "summary.json");
    EXPECT_NE(entry.path().filename(), ".vacuumatics.lock");
  }
  fs::remove_all(d);
}

// A signal during set-up (here the generation of a 40,000-disk grown cluster, about a second), when no run
// can stop gracefully yet, ends the program at once and says what it stopped; nothing is written.
TEST(NoHang, ASignalDuringSetUpSaysWhatItStopped) {
  const fs::path d = scratch("setup_signal");
  write(d / "grow.toml",
        "[particles]\nsource = \"generator\"\ngenerator = \"cluster\"\ncount = 40000\nradius_min_mm = 4.0\n"
        "radius_max_mm = 5.0\n[[models]]\ntype = \"contact\"\n[run]\nrelaxation = \"none\"\nmax_steps = 1\n");
  const fs::path out = d / "out";
  const std::string command = "sh -c '" + std::string(VACUUMATICS_CLI) + " simulate " + (d / "grow.toml").string() +
                              " --out " + out.string() + " 2>" + (d / "err").string() +
                              " & p=$!; sleep 0.3; kill -INT $p; wait $p; echo $? > " + (d / "status").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(std::stoi(slurp(d / "status")), 130);
  EXPECT_NE(slurp(d / "err").find(
                "vacuumatics: interrupted during set-up (reading the scene and generating its particles): stopped "
                "there; no output was written"),
            std::string::npos)
      << slurp(d / "err");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(d);
}

}  // namespace
}  // namespace vac::test::reliability_cli
