#pragma once
// Paths to remove when the process must end at once, from a signal handler (cli/interrupt.cpp: a
// second SIGINT or SIGTERM, or the first where nothing stops gracefully): the temporary file an atomic
// write is filling, an output directory's lock. A handler may run at any moment and may call only
// async-signal-safe functions, so each path is copied into a fixed slot when registered, and the
// handler's removal is unlink(2) over the slots that are in use.
#include <filesystem>

namespace vac::io {

// Registers `path` for the life of the object. When all slots are taken (more writes at once than
// there are slots), the path is not registered: it is then only what an ordinary exit removes.
class RemovedOnAbruptExit {
public:
  explicit RemovedOnAbruptExit(const std::filesystem::path& path) noexcept;
  ~RemovedOnAbruptExit();
  RemovedOnAbruptExit(const RemovedOnAbruptExit&) = delete;
  RemovedOnAbruptExit& operator=(const RemovedOnAbruptExit&) = delete;

private:
  int slot_ = -1;
};

// Unlinks every registered path. Async-signal-safe; for a signal handler about to _exit.
void remove_registered_paths() noexcept;

}  // namespace vac::io
