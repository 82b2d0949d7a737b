#pragma once
// `--isolate`: read archives in a child process, so that a crash (or hang) of libhdf5 on a crafted
// file becomes an error of the command instead of taking the program down
// (formats/SCHEMA.md "What is guaranteed").
#include <functional>
#include <string>

namespace steadymap {

struct IsolateConfig {
  std::string files;                 ///< What the child reads, for the message, e.g. "a.h5" or "a.h5, b.h5".
  unsigned timeout_seconds = 0;      ///< Kill the child after this long (0: no limit).
};

/// Runs `work` in a forked child and returns its exit status: what `work` returned, or 2 after
/// printing "steadymap: error: the HDF5 library crashed reading FILES (signal N)" (or "... did not
/// finish reading FILES within T s") to stderr when the child was killed. stdout and stderr are
/// flushed before the fork and by the child before it exits; the child runs no atexit handlers.
int run_isolated(const IsolateConfig& config, const std::function<int()>& work);

}  // namespace steadymap
