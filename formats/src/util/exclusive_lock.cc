#include "steadymap/formats/util/exclusive_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/interrupt.h"

namespace steadymap {
namespace {

/// The pid the holder wrote into the lock file, or "unknown".
std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof(buf) - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos ? "unknown" : pid;
}

}  // namespace

ExclusiveLock::ExclusiveLock(const std::string& path, const std::string& what) : lock_path_(path + ".lock") {
  if (is_special_file(path)) return;  // a device or a FIFO is written through, never replaced: nothing to guard
  // The holder unlinks the file on release; a process that opened the old file before the unlink
  // locks an orphan inode, so after locking check that the path still names the file we hold.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw InputError(located(lock_path_, "", "cannot create the lock file of the " + what + ": " + std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = holder_of(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw InputError(located(path, "", "another process (pid " + holder + ") is writing this " + what +
                                               " (lock " + lock_path_ + "); one writer per output"));
      }
      throw InputError(located(lock_path_, "", "cannot lock the " + what + ": " + std::strerror(err)));
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        // The pid is informative only; the lock itself is held.
      }
      fd_ = fd;
      register_temporary(lock_path_);  // SIGINT / SIGTERM remove it like the temporaries
      return;
    }
    ::close(fd);  // the file was removed or replaced while we locked it: try again
  }
  throw InputError(located(lock_path_, "", "cannot lock the " + what + ": the lock file keeps changing"));
}

ExclusiveLock::~ExclusiveLock() {
  if (fd_ < 0) return;
  forget_temporary(lock_path_);
  ::unlink(lock_path_.c_str());  // while still holding it, so no one else can be holding this inode
  ::close(fd_);
}

}  // namespace steadymap
