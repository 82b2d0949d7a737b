#pragma once
// One writer per output: an advisory exclusive lock (flock) on "<path>.lock", held for the lifetime
// of the object. The kernel releases it when the holder dies, however it dies (SIGKILL included),
// so a stale lock file never blocks a later writer. The lock file records the holder's pid; it is
// removed by the holder when the lock is released.
#include <string>

namespace steadymap {

class ExclusiveLock {
 public:
  /// Locks "<path>.lock" without waiting. Throws InputError naming the path and the holder's pid
  /// when another process holds it, or the system's reason when the lock file cannot be created.
  /// `what` names the locked thing in messages, e.g. "output" or "checkpoint".
  ExclusiveLock(const std::string& path, const std::string& what);
  ~ExclusiveLock();
  ExclusiveLock(const ExclusiveLock&) = delete;
  ExclusiveLock& operator=(const ExclusiveLock&) = delete;

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace steadymap
