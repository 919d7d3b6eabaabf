#pragma once
// An output directory one run owns. Opening it creates it if needed, proves it writable, and takes an
// exclusive lock (flock on DIR/.vacuumatics.lock), so a second run into the same directory refuses at
// once instead of mixing its files with the first's. The lock file lives as long as the run: it is
// removed when the directory is released, or when a signal ends the process at once. It then removes the files that the previous run
// of the toolkit wrote there, as listed in its manifest (DIR/.vacuumatics-manifest), and no other file:
// a file the user put there survives every run. Each file this run writes is listed in the new
// manifest before it is written.
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_set>

#include "io/exit_cleanup.hpp"

namespace vac::output {

class OutputDirectory {
public:
  // `option` names the input in messages ("--out"). Throws InputError (io::OutputError) when the
  // directory cannot be created or written, or another run holds it.
  OutputDirectory(std::filesystem::path directory, const std::string& option = "--out");
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  // The path of a file of this run (a plain name, no directories), recorded in the manifest.
  std::filesystem::path file(const std::string& name);

private:
  std::filesystem::path dir_;
  int lock_fd_ = -1, manifest_fd_ = -1;
  std::unique_ptr<io::RemovedOnAbruptExit> lock_cleanup_;
  std::unordered_set<std::string> recorded_;
};

// A scene's name made safe as a file name: letters, digits, '.', '-' and '_' kept, anything else
// (a '/', a space) becomes '_', leading dots are dropped, and an empty result is "scene". So
// name = "../../escape" cannot write outside the working directory.
std::string file_name_of(const std::string& name);

}  // namespace vac::output
