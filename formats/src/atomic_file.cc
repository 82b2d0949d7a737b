#include "steadymap/formats/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "steadymap/formats/error.h"
#include "steadymap/formats/interrupt.h"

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

}  // namespace

std::string temporary_path_for(const std::string& destination) {
  static std::atomic<unsigned> counter{0};
  std::string path = destination + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  register_temporary(path);  // removed on SIGINT / SIGTERM until its writer forgets it (interrupt.h)
  return path;
}

void write_atomically(const std::string& destination, const std::function<void(const std::string&)>& write) {
  const std::string tmp = temporary_path_for(destination);
  try {
    write(tmp);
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
