#pragma once
// Runs the built `vacuumatics` program as a user would, capturing exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vac::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// For a program that starts MPI (the LAMMPS engine), in the sanitizer build: Open MPI and LAMMPS keep
// about 120 kB in 3400 allocations until the process ends (MPI's own state), reported by LeakSanitizer
// through frames of unloaded components that no suppression can name. Leak checking stays on for every
// test that does not start MPI.
// An empty directory of this test process under the system's temporary one: /tmp/vac_<name>_<pid>.
inline std::filesystem::path fresh_directory(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("vac_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void allow_mpi_leaks() { ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1); }

// `timeout_s` > 0 runs it under timeout(1): a hang then ends in exit code 124.
// `launcher` goes before the program (mpirun -np 2).
inline CommandResult run_vacuumatics(const std::string& arguments, int timeout_s = 0,
                                     const std::string& launcher = {}) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const auto out = dir / ("vac_out_" + tag), err = dir / ("vac_err_" + tag);
  const std::string command = (timeout_s > 0 ? "timeout " + std::to_string(timeout_s) + " " : std::string()) +
                              (launcher.empty() ? std::string() : launcher + " ") + std::string(VACUUMATICS_CLI) + " " +
                              arguments + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// The widest line in display columns (UTF-8 characters count once).
inline std::size_t widest_line(const std::string& s) {
  std::size_t widest = 0, width = 0;
  for (char c : s) {
    if (c == '\n')
      widest = std::max(widest, width), width = 0;
    else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80)
      ++width;
  }
  return std::max(widest, width);
}

inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// The lines of stderr that are errors: all but the plausibility warnings ("vacuumatics: warning: ..."),
// which may precede an error and never change the exit code.
inline int error_line_count(const std::string& err) {
  int n = 0;
  std::size_t start = 0;
  for (std::size_t end; (end = err.find('\n', start)) != std::string::npos; start = end + 1)
    n += err.compare(start, 21, "vacuumatics: warning:") != 0;
  return n;
}

}  // namespace vac::test
