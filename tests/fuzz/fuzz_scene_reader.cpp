// Fuzz target: a scene file's text into a SceneSpec, then the native engine built from it (Models
// created, forces at t = 0). Bad input must end in InputError; anything else is a finding.
#include <cstdint>
#include <string_view>

#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/scene_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    vac::dem::SceneSpec spec = vac::dem::read_scene_text(text, "fuzz.toml");
    if (spec.particle_count() <= 2000) {  // building a huge generated packing is slow, not a finding
      spec.run.threads = 1;
      vac::dem::make_engine(spec, "native");
    }
  } catch (const vac::InputError&) {}
  return 0;
}
