// The temporary files being written, for a signal handler to remove (unfinished_files.hpp).

#include "core/unfinished_files.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

namespace frazil {
namespace {

enum SlotState : int { kFree = 0, kFilling = 1, kTracked = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[4096] = {};
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the states");

// Constant-initialised (no guard on first use), so the signal handler may be the first reader.
std::array<Slot, 64> g_slots;

}  // namespace

UnfinishedFile::UnfinishedFile(const std::filesystem::path& temporary) noexcept : slot_(-1) {
  const std::string& name = temporary.native();
  if (name.size() >= sizeof(Slot::path)) return;
  for (int i = 0; i < static_cast<int>(g_slots.size()); ++i) {
    Slot& slot = g_slots[static_cast<std::size_t>(i)];
    int expected = kFree;
    if (!slot.state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(slot.path, name.c_str(), name.size() + 1);
    slot.state.store(kTracked, std::memory_order_release);
    slot_ = i;
    return;
  }
}

UnfinishedFile::~UnfinishedFile() {
  if (slot_ >= 0) g_slots[static_cast<std::size_t>(slot_)].state.store(kFree);
}

void remove_unfinished_files() noexcept {
  for (Slot& slot : g_slots) {
    if (slot.state.load(std::memory_order_acquire) == kTracked) ::unlink(slot.path);
  }
}

}  // namespace frazil
