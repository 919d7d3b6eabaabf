// Fuzz target: a verification scenario's text, read and validated against the check registry (the
// checks themselves are not run: they run DEMs). Bad input must end in InputError.
#include <cstdint>
#include <string_view>

#include "core/input_error.hpp"
#include "verify/driver.hpp"
#include "verify/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vac::verify::Scenario s(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    vac::verify::validate_scenario(s);
  } catch (const vac::InputError&) {}
  return 0;
}
