#include "io/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "io/exit_cleanup.hpp"

namespace vac::io {

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  const RemovedOnAbruptExit cleanup(temporary);  // a second signal mid-write leaves no half file
  try {
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) throw OutputError("cannot write " + path.string() + ": its directory is missing or not writable");
      write(out);
      out.flush();
      if (!out) throw OutputError("writing " + path.string() + " failed (disk full?); the previous file is kept");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw OutputError("cannot replace " + path.string() + ": " + error.message());
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace vac::io
