#include "steadymap/formats/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/interrupt.h"

namespace steadymap {
namespace {

void fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string parent_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

/// The file name of `path` ("out.h5" of "a/b/out.h5").
std::string name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Copies the finished temporary file into a special destination (a device, a FIFO) and removes it:
/// such a destination is written through, never replaced.
void copy_into(const std::string& tmp, const std::string& destination) {
  const int in = ::open(tmp.c_str(), O_RDONLY);
  const int out = ::open(destination.c_str(), O_WRONLY);
  bool good = in >= 0 && out >= 0;
  std::vector<char> block(1 << 20);
  while (good) {
    const ssize_t n = ::read(in, block.data(), block.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      good = n == 0;
      break;
    }
    for (ssize_t done = 0; good && done < n;) {
      const ssize_t w = ::write(out, block.data() + done, static_cast<std::size_t>(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w == 0) errno = EIO;
      good = w > 0;
      done += w > 0 ? w : 0;
    }
  }
  const int saved = errno;
  if (in >= 0) ::close(in);
  if (out >= 0 && ::close(out) != 0) good = false;
  errno = saved;
  if (!good) {
    throw InputError(located(destination, "", "cannot write the output (staged in " + tmp + "): " + system_reason("write failed")));
  }
}

}  // namespace

bool is_special_file(const std::string& path) {
  struct stat s {};
  return ::stat(path.c_str(), &s) == 0 && !S_ISREG(s.st_mode) && !S_ISDIR(s.st_mode);
}

std::string temporary_path_for(const std::string& destination) {
  static std::atomic<unsigned> counter{0};
  // Beside the destination, so the rename is atomic; for a device or a FIFO, in the system's
  // temporary folder, since the result is copied into it instead.
  std::string base = destination;
  if (is_special_file(destination)) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
    base = ((ec ? std::filesystem::path("/tmp") : dir) / ("steadymap-" + name_of(destination))).string();
  }
  std::string path = base + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  register_temporary(path);  // removed on SIGINT / SIGTERM until its writer forgets it (interrupt.h)
  return path;
}

void write_atomically(const std::string& destination, const std::function<void(const std::string&)>& write) {
  const std::string tmp = temporary_path_for(destination);
  try {
    write(tmp);
    if (is_special_file(destination)) {
      copy_into(tmp, destination);
      std::remove(tmp.c_str());
      forget_temporary(tmp);
      return;
    }
    fsync_path(tmp);
    if (std::rename(tmp.c_str(), destination.c_str()) != 0) {
      throw InputError(located(destination, "", std::string("cannot rename the temporary file into place: ") +
                                                   std::strerror(errno)));
    }
    forget_temporary(tmp);
    fsync_path(parent_of(destination));
  } catch (...) {
    std::remove(tmp.c_str());
    forget_temporary(tmp);
    throw;
  }
}

void write_text_atomically(const std::string& destination, const std::function<void(std::ostream&)>& write) {
  write_atomically(destination, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(located(destination, "", std::string("cannot create output file: ") + std::strerror(errno)));
    write(out);
    out.flush();
    if (!out) throw InputError(located(destination, "", std::string("write failed: ") + std::strerror(errno)));
  });
}

}  // namespace steadymap
