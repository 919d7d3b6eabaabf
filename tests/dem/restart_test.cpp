// Restart through the engine seam: a restarted run continues bit-identically, and a truncated file, a
// damaged one, a foreign one and one from another scene are each refused with the reason; a file of the
// previous version still continues the run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/native_engine.hpp"
#include "dem/scene_reader.hpp"
#include "dem/spec_writer.hpp"

namespace vac::dem {
namespace {

namespace fs = std::filesystem;

const char* scene_text = R"([particles]
source = "generator"
generator = "hexagon"
rings = 1
radius_mm = 10.0
[material]
friction = 0.4
[[models]]
type = "contact"
[[models]]
type = "atmospheric_pressure"
skin_radius_mm = 8.0
update_interval = 3
[run]
relaxation = "none"
max_steps = 120
threads = 1
)";

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("vac_restart_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string refusal(Engine& e, const fs::path& file) {
  try {
    e.read_restart(file);
  } catch (const InputError& x) {
    return x.what();
  }
  return "(accepted)";
}

// Without contacts (gravity alone): the residual after the restart has no contact force to scale by,
// as before it.
const char* falling_scene_text = R"([particles]
source = "generator"
generator = "hexagon"
rings = 1
radius_mm = 10.0
[[models]]
type = "gravity"
[run]
relaxation = "none"
max_steps = 120
threads = 1
)";

class RestartedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(RestartedScene, ARestartedRunContinuesBitIdentically) {
  const fs::path d = scratch();
  SceneSpec spec = read_scene_text(GetParam(), "restart.toml");
  NativeEngine full(spec);
  full.run({});
  spec.run.max_steps = 50;
  NativeEngine first(spec);
  first.run({});
  first.write_restart(d / "half.restart");
  spec.run.max_steps = 70;
  NativeEngine second(spec);
  second.read_restart(d / "half.restart");
  second.run({});
  full.write_restart(d / "full.restart");
  second.write_restart(d / "second.restart");
  EXPECT_EQ(slurp(d / "full.restart"), slurp(d / "second.restart"));
  const Snapshot a = full.snapshot(), b = second.snapshot();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position[i].x, b.position[i].x);
    EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]);
  }
  fs::remove_all(d);
}
INSTANTIATE_TEST_SUITE_P(WithAndWithoutContacts, RestartedScene, ::testing::Values(scene_text, falling_scene_text));

// A version 2 file (the tangential spring and the pair's force as vectors, with the pair's normal, overlap
// and torques) is still read: written here from a version 3 file of the same state, it continues the run
// as the version 3 file does, to rounding (the spring's length is taken back from its vector).
std::string as_version_2(const std::string& v3, const Snapshot& state) {
  std::istringstream in(v3);
  std::string line, body;
  std::vector<Vec2> position;
  while (std::getline(in, line)) {
    if (line.rfind("checksum ", 0) == 0) break;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "vacuumatics-restart") line = "vacuumatics-restart 2";
    if (tag == "p") {
      std::string x, y;
      words >> x >> y;
      position.push_back({std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr)});
    }
    if (tag == "c") {
      std::size_t i = 0, j = 0;
      std::string spring, fn, ft;
      words >> i >> j >> spring >> fn >> ft;
      const double s = std::strtod(spring.c_str(), nullptr), Fn = std::strtod(fn.c_str(), nullptr),
                   Ft = std::strtod(ft.c_str(), nullptr);
      const Vec2 d = position.at(j) - position.at(i);
      const double distance = norm(d), overlap = state.radius[i] + state.radius[j] - distance;
      const Vec2 n = (1.0 / distance) * d, t{-n.y, n.x};
      const Vec2 spring_vector = s * t, force = Fn * n + Ft * t;
      char b[400];
      std::snprintf(b, sizeof b, "c %zu %zu %a %a %a %a %a %a %a %a %a %a", i, j, spring_vector.x, spring_vector.y, n.x,
                    n.y, overlap, Fn, force.x, force.y, -(state.radius[i] - 0.5 * overlap) * Ft,
                    -(state.radius[j] - 0.5 * overlap) * Ft);
      line = b;
    }
    body += line + "\n";
  }
  return body + "checksum " + fingerprint_of(body) + "\n";
}

TEST(Restart, AVersion2FileContinuesTheRunToRounding) {
  const fs::path d = scratch();
  // A torque on the middle disk and a push on another turn and slide the contacts: springs of every sign.
  SceneSpec spec =
      read_scene_text(std::string(scene_text) +
                          "[[models]]\ntype = \"point_loads\"\nloads = [{particle = 0, torque_N_mm_per_mm = 40.0}, "
                          "{particle = 2, fx_N_per_mm = 3.0}]\n",
                      "restart.toml");
  spec.run.max_steps = 50;
  NativeEngine first(spec);
  first.run({});
  first.write_restart(d / "v3.restart");
  const std::string v3 = slurp(d / "v3.restart");
  const std::string v2 = as_version_2(v3, first.snapshot());
  ASSERT_NE(v2.find("vacuumatics-restart 2"), std::string::npos);
  spit(d / "v2.restart", v2);
  spec.run.max_steps = 70;
  NativeEngine from_v3(spec), from_v2(spec);
  from_v3.read_restart(d / "v3.restart");
  from_v2.read_restart(d / "v2.restart");
  const Snapshot at_start = from_v2.snapshot();
  ASSERT_GT(at_start.contacts.size(), 3u);
  double tangential = 0;  // N/mm, the largest tangential force at the restart
  for (const auto& c : at_start.contacts)
    tangential = std::max(tangential,
                          std::sqrt(std::max(0.0, dot(c.force_on_j, c.force_on_j) - c.normal_force * c.normal_force)));
  EXPECT_GT(tangential, 0.05);  // the friction carries the torque
  from_v3.run({});
  from_v2.run({});
  const Snapshot a = from_v3.snapshot(), b = from_v2.snapshot();
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  double largest = 0;
  for (const auto& c : a.contacts) largest = std::max(largest, c.normal_force);
  // The springs differ by a rounding of their length (norm of s t against |s|): 1e-12 of the largest
  // force after 70 steps leaves room for its growth and nothing for a spring read with the wrong sign.
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    EXPECT_NEAR(a.contacts[k].force_on_j.x, b.contacts[k].force_on_j.x, 1e-12 * largest);
    EXPECT_NEAR(a.contacts[k].force_on_j.y, b.contacts[k].force_on_j.y, 1e-12 * largest);
  }
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a.position[i].x, b.position[i].x, 1e-12 * 10);  // mm, R_p 10 mm
  fs::remove_all(d);
}

TEST(Restart, DamagedForeignAndMismatchedFilesAreRefusedWithTheReason) {
  const fs::path d = scratch();
  const SceneSpec spec = read_scene_text(scene_text, "restart.toml");
  NativeEngine engine(spec);
  engine.run({});
  engine.write_restart(d / "good.restart");
  const std::string good = slurp(d / "good.restart");
  NativeEngine reader(spec);

  spit(d / "truncated.restart", good.substr(0, good.size() / 2));
  EXPECT_NE(refusal(reader, d / "truncated.restart").find("not a complete restart file"), std::string::npos);

  std::string flipped = good;
  flipped[good.size() / 3] ^= 0x01;
  spit(d / "flipped.restart", flipped);
  EXPECT_NE(refusal(reader, d / "flipped.restart").find("checksum does not match"), std::string::npos);

  spit(d / "foreign.restart", "x,y,r\n0,0,1\n");
  EXPECT_NE(refusal(reader, d / "foreign.restart").find("not a complete restart file"), std::string::npos);

  EXPECT_NE(refusal(reader, d / "missing.restart").find("cannot open"), std::string::npos);

  // Another scene: one changed material constant changes the fingerprint.
  SceneSpec other = spec;
  other.material.young_modulus_MPa *= 2;
  NativeEngine stranger(other);
  EXPECT_NE(refusal(stranger, d / "good.restart").find("written by another scene"), std::string::npos);

  // A refused file leaves the run as it was.
  const Snapshot before = reader.snapshot();
  refusal(reader, d / "flipped.restart");
  EXPECT_EQ(reader.snapshot().position[3].x, before.position[3].x);
  fs::remove_all(d);
}

}  // namespace
}  // namespace vac::dem
