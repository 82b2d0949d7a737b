#include "steadymap/formats/util/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace steadymap {
namespace {

constexpr int kSlots = 256;
constexpr std::size_t kMaxPath = 4096;

// A slot is free (0), being filled (1) or holds a live temporary's path (2). The signal handler reads
// only slots in state 2; a slot is filled before it is published.
struct Slot {
  std::atomic<int> state{0};
  char path[kMaxPath];
};
Slot g_slots[kSlots];

extern "C" void on_interrupt(int signal) {
  for (Slot& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  }
  ::_exit(128 + signal);
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void register_temporary(const std::string& path) {
  if (path.size() >= kMaxPath) return;
  for (Slot& s : g_slots) {
    int expected = 0;
    if (!s.state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) continue;
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.state.store(2, std::memory_order_release);
    return;
  }
}

void forget_temporary(const std::string& path) {
  for (Slot& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) != 2 || path != s.path) continue;
    int expected = 2;
    s.state.compare_exchange_strong(expected, 0, std::memory_order_acq_rel);
    return;
  }
}

}  // namespace steadymap
