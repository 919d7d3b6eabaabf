// Fuzz target: disks as CSV (the reader of `vacuumatics skin` and of csv scenes), then their skin the
// ways `skin` computes it, chosen by the data's first byte: at a radius of the data's own choosing
// (--rs), for a skin length (--length: the search for the tight wrap and the Brent solve), or for an
// elastic skin (--ea, --rest-length). Bad input must end in InputError, every search within its bound.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/input_error.hpp"
#include "io/disk_csv.hpp"
#include "skin/compute.hpp"
#include "skin/length_solve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const vac::Packing disks = vac::read_disks_csv(in, "fuzz.csv");
    if (disks.size() > 500) return 0;  // large packings are slow, not a finding
    const unsigned first = size > 0 ? data[0] : 0, last = size > 0 ? data[size - 1] : 0;
    const double rs = 1e-3 * static_cast<double>(1 + first) * disks[0].radius;
    switch (last % 3) {
      case 0:
        vac::compute_skin(disks, rs, 0.1);
        break;
      case 1: {
        // A length between 0.5 and 2.5 times the skin's at rs: inside the range, or either side of it.
        const double length = (0.5 + static_cast<double>(first) / 128.0) * vac::skin_length(disks, rs);
        vac::skin_radius_for_length(disks, length);
        break;
      }
      default:
        vac::skin_radius_for_elastic_skin(
            disks, 1000.0, (0.5 + static_cast<double>(first) / 128.0) * vac::skin_length(disks, rs), 0.1);
    }
  } catch (const vac::InputError&) {}
  return 0;
}
