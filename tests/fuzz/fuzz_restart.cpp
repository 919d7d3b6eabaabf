// Fuzz target: the restart reader of the native engine, on a small fixed scene. The input is taken as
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string body(reinterpret_cast<const char*>(data), size);
  if (body.find("checksum ") != std::string::npos) body.resize(body.find("checksum "));
  if (!body.empty() && body.back() != '\n') body += '\n';
  try {
    engine().read_restart_content(body + "checksum " + vac::dem::fingerprint_of(body) + "\n", "fuzz.restart");
    engine().run({});  // an accepted state must step without crashing (it may blow up: an InputError)
  } catch (const vac::InputError&) {}
  return 0;
}
