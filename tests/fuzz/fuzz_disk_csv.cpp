// Fuzz target: disks as CSV (the reader of `vacuumatics skin` and of csv scenes), then their skin at a
// radius of the data's own choosing. Bad input must end in InputError.
#include <cstdint>
#include <sstream>
#include <string>

#include "analytic/disk_csv.hpp"
#include "analytic/skin.hpp"
#include "core/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const vac::Packing disks = vac::read_disks_csv(in, "fuzz.csv");
    if (disks.size() <= 500) {
      const double rs = size > 0 ? 1e-3 * static_cast<double>(1 + data[0]) * disks[0].radius : 1.0;
      vac::compute_skin(disks, rs, 0.1);
    }
  } catch (const vac::InputError&) {
  }
  return 0;
}
