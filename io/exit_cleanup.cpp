#include "io/exit_cleanup.hpp"

#include <unistd.h>

#include <atomic>
#include <cstring>

namespace vac::io {
namespace {

// 64 slots: writes run one at a time per thread, and a run holds one output directory's lock.
constexpr int slot_count = 64;
constexpr std::size_t path_capacity = 4096;  // PATH_MAX on Linux

struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 in use (the handler reads only these)
  char path[path_capacity];
};
Slot slots[slot_count];

static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only read lock-free atomics");

}  // namespace

RemovedOnAbruptExit::RemovedOnAbruptExit(const std::filesystem::path& path) noexcept {
  const std::string& text = path.native();
  if (text.size() + 1 > path_capacity) return;
  for (int k = 0; k < slot_count; ++k) {
    int expected = 0;
    if (!slots[k].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slots[k].path, text.c_str(), text.size() + 1);
    slots[k].state.store(2);
    slot_ = k;
    return;
  }
}

RemovedOnAbruptExit::~RemovedOnAbruptExit() {
  if (slot_ >= 0) slots[slot_].state.store(0);
}

void remove_registered_paths() noexcept {
  for (Slot& s : slots)
    if (s.state.load() == 2) ::unlink(s.path);
}

}  // namespace vac::io
