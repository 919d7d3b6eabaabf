// Fuzz target: the restart reader of the native engine, on a small fixed scene of each dimension. The input is taken as
// a restart file's body and given its correct checksum, so the fuzzer explores the parser behind the
// checksum (which the unit tests check on its own). Bad input must end in InputError, and a refused
// file must leave the engine runnable.
#include <cstdint>
#include <memory>
#include <string>

#include "core/input_error.hpp"
#include "dem/native_engine.hpp"
#include "dem/scene_reader.hpp"

namespace {

vac::dem::NativeEngine& engine() {
  static std::unique_ptr<vac::dem::NativeEngine> e = [] {
    vac::dem::SceneSpec spec = vac::dem::read_scene_text(R"([particles]
source = "generator"
generator = "triangle"
[material]
friction = 0.3
[[models]]
type = "contact"
[[models]]
type = "atmospheric_pressure"
[run]
relaxation = "none"
max_steps = 3
threads = 1
)",
                                                         "fuzz_restart.toml");
    return std::make_unique<vac::dem::NativeEngine>(spec);
  }();
  return *e;
}

// A 3D scene: spheres, contacts with 3-vector springs, and walls with their own records.
vac::dem::NativeEngine3D& engine_3d() {
  static std::unique_ptr<vac::dem::NativeEngine3D> e = [] {
    vac::dem::SceneSpec spec = vac::dem::read_scene_text(R"([scene]
dimension = 3
[particles]
source = "inline"
spheres = [[0.0, 0.0, 5.0, 5.0], [9.99, 0.0, 5.0, 5.0], [5.0, 8.66, 4.99, 5.0]]
[material]
friction = 0.3
[[models]]
type = "contact"
[[models]]
type = "gravity"
[[models]]
type = "walls"
planes = [{point_mm = [0.0, 0.0, 0.0], normal = [0.0, 0.0, 1.0]}]
[run]
relaxation = "none"
max_steps = 3
threads = 1
)",
                                                         "fuzz_restart_3d.toml");
    return std::make_unique<vac::dem::NativeEngine3D>(spec);
  }();
  return *e;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string body(reinterpret_cast<const char*>(data), size);
  if (body.find("checksum ") != std::string::npos) body.resize(body.find("checksum "));
  if (!body.empty() && body.back() != '\n') body += '\n';
  const std::string content = body + "checksum " + vac::dem::fingerprint_of(body) + "\n";
  try {
    engine().read_restart_content(content, "fuzz.restart");
    engine().run({});  // an accepted state must step without crashing (it may blow up: an InputError)
  } catch (const vac::InputError&) {}
  try {
    engine_3d().read_restart_content(content, "fuzz.restart");
    engine_3d().run({});
  } catch (const vac::InputError&) {}
  return 0;
}
