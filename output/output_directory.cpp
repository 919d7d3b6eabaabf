#include "output/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/atomic_file.hpp"

namespace vac::output {
namespace {

constexpr const char* lock_name = ".vacuumatics.lock";
constexpr const char* manifest_name = ".vacuumatics-manifest";

bool plain_name(const std::string& n) {
  return !n.empty() && n.find('/') == std::string::npos && n != "." && n != ".." && n != lock_name &&
         n != manifest_name;
}

}  // namespace

OutputDirectory::OutputDirectory(std::filesystem::path directory, const std::string& option)
    : dir_(std::move(directory)) {
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (!std::filesystem::is_directory(dir_))
    throw io::OutputError(option + " " + dir_.string() + ": cannot create the output directory" +
                          (error ? " (" + error.message() + ")" : " (a file of that name is in the way)"));
  const std::string lock = (dir_ / lock_name).string();
  // The lock file is removed when a run ends, so a run that opened it just before may hold a lock on a
  // file no longer there while a third run creates a new one: a lock counts only where the path still
  // names the file locked. Each retry follows a run that ended meanwhile; 8 of them in a row is refused.
  for (int attempt = 0;; ++attempt) {
    lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0)
      throw io::OutputError(option + " " + dir_.string() + ": the output directory is not writable (" +
                            std::strerror(errno) + ")");
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(lock_fd_);
      lock_fd_ = -1;
      throw io::OutputError(option + " " + dir_.string() +
                            ": another vacuumatics run is writing into this directory (it holds " + lock +
                            "); wait for it to end, or choose another directory");
    }
    struct stat held {
    }, named{};
    if (::fstat(lock_fd_, &held) == 0 && ::stat(lock.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (attempt == 7)
      throw io::OutputError(option + " " + dir_.string() +
                            ": other vacuumatics runs keep starting and ending in this directory; "
                            "choose another directory");
  }
  lock_cleanup_ = std::make_unique<io::RemovedOnAbruptExit>(dir_ / lock_name);
  // The previous run's files, and only those.
  std::ifstream old(dir_ / manifest_name);
  std::string name;
  while (std::getline(old, name))
    if (plain_name(name) && std::filesystem::is_regular_file(dir_ / name, error))
      std::filesystem::remove(dir_ / name, error);
  old.close();
  manifest_fd_ = ::open((dir_ / manifest_name).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (manifest_fd_ < 0)
    throw io::OutputError(option + " " + dir_.string() + ": cannot write the manifest (" + std::strerror(errno) + ")");
}

OutputDirectory::~OutputDirectory() {
  if (manifest_fd_ >= 0) ::close(manifest_fd_);
  if (lock_fd_ >= 0) {
    ::unlink((dir_ / lock_name).c_str());  // while still held: no run can have locked the file since
    ::close(lock_fd_);                     // releases the lock
  }
}

std::filesystem::path OutputDirectory::file(const std::string& name) {
  if (!plain_name(name)) throw io::OutputError("output file name '" + name + "' is not a plain file name");
  if (!recorded_.count(name)) {
    // Listed before it exists: an interrupted write leaves at most a name without its file.
    const std::string line = name + "\n";
    if (::write(manifest_fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
      throw io::OutputError("cannot extend the manifest in " + dir_.string() + " (disk full?)");
    recorded_.insert(name);
  }
  return dir_ / name;
}

std::string file_name_of(const std::string& name) {
  std::string out;
  for (char c : name)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  const std::size_t first = out.find_first_not_of('.');
  out = first == std::string::npos ? "" : out.substr(first);
  return out.empty() ? "scene" : out;
}

}  // namespace vac::output
