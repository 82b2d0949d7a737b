#pragma once
// Test helper: flip one byte of a file at a time and check what a reader makes of it. A watchdog
// (alarm) ends the test process with a message naming the offset if one check hangs.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "test_util.h"

namespace steadymap::testing {

/// Every offset when the file has at most `max_all` bytes, else the first 512 (superblock and the
/// root's object header) and `sample` more, drawn with `seed`; sorted, unique.
inline std::vector<std::size_t> flip_offsets(std::size_t size, std::size_t max_all, std::size_t sample, unsigned seed) {
  std::vector<std::size_t> out;
  if (size <= max_all) {
    for (std::size_t i = 0; i < size; ++i) out.push_back(i);
    return out;
  }
  std::vector<bool> chosen(size, false);
  for (std::size_t i = 0; i < std::min<std::size_t>(512, size); ++i) chosen[i] = true;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, size - 1);
  for (std::size_t drawn = 0; drawn < std::min(sample, size - 512);) {
    const std::size_t i = pick(rng);
    if (!chosen[i]) chosen[i] = true, ++drawn;
  }
  for (std::size_t i = 0; i < size; ++i)
    if (chosen[i]) out.push_back(i);
  return out;
}

inline volatile std::size_t g_flip_offset = 0;
inline void flip_watchdog(int) {
  char msg[128];
  const int n = std::snprintf(msg, sizeof msg, "byte flip at offset %zu: the reader hung (watchdog)\n", g_flip_offset);
  if (n > 0) (void)!::write(2, msg, static_cast<std::size_t>(n));
  std::_Exit(1);
}

/// For each offset, writes `original` with that byte XOR a seeded non-zero mask to `path` and calls
/// check(offset); each check may take at most `timeout_s` seconds.
inline void for_each_flip(const std::vector<char>& original, const std::string& path, const std::vector<std::size_t>& offsets,
                          const std::function<void(std::size_t)>& check, unsigned timeout_s = 20, unsigned seed = 21) {
  std::mt19937 rng(seed);
  std::signal(SIGALRM, flip_watchdog);
  std::vector<char> bytes = original;
  for (std::size_t offset : offsets) {
    const char mask = static_cast<char>(1 + rng() % 255);
    bytes[offset] = static_cast<char>(original[offset] ^ mask);
    test::write_bytes(path, bytes);
    g_flip_offset = offset;
    ::alarm(timeout_s);
    check(offset);
    ::alarm(0);
    bytes[offset] = original[offset];
  }
  std::signal(SIGALRM, SIG_DFL);
}

}  // namespace steadymap::testing
