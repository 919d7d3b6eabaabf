// Restart through the engine seam: a restarted run continues bit-identically, and a truncated file, a
// damaged one, a foreign one and one from another scene are each refused with the reason.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/native_engine.hpp"
#include "dem/scene_reader.hpp"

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

TEST(Restart, ARestartedRunContinuesBitIdentically) {
  const fs::path d = scratch();
  SceneSpec spec = read_scene_text(scene_text, "restart.toml");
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
