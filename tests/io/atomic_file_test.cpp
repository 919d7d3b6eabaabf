// Atomic writes: a failure leaves the old file and no temporary behind, and is an OutputError (bad input)
// naming the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"

namespace vac::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vac_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesTheWholeFileAndLeavesNoTemporary) {
  const fs::path d = scratch("ok");
  write_file_atomically(d / "a.txt", [](std::ostream& out) { out << "hello\n"; });
  EXPECT_EQ(slurp(d / "a.txt"), "hello\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(AtomicFile, AFailingWriterKeepsTheOldFile) {
  const fs::path d = scratch("throw");
  write_file_atomically(d / "a.txt", [](std::ostream& out) { out << "old\n"; });
  EXPECT_THROW(write_file_atomically(d / "a.txt",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("the writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(d / "a.txt"), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);  // no temporary left
  fs::remove_all(d);
}

TEST(AtomicFile, AMissingDirectoryIsAnOutputErrorNamingTheFile) {
  const fs::path d = scratch("missing");
  try {
    write_file_atomically(d / "no" / "such" / "a.txt", [](std::ostream& out) { out << "x"; });
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((d / "no" / "such" / "a.txt").string()), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

TEST(AtomicFile, AnUnwritableDirectoryIsAnOutputError) {
  // /proc takes no new files, not even from root (CI runs as root, so permission bits would not do).
  EXPECT_THROW(write_file_atomically("/proc/vacuumatics_atomic_test.txt", [](std::ostream& out) { out << "x"; }),
               OutputError);
  // A regular file where the directory should be.
  const fs::path d = scratch("notdir");
  write_file_atomically(d / "file", [](std::ostream& out) { out << "x"; });
  EXPECT_THROW(write_file_atomically(d / "file" / "a.txt", [](std::ostream& out) { out << "x"; }), OutputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace vac::io
