#include "steadymap/formats/config/config_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string read_config_file(const std::string& path, const std::string& what) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) {
    throw InputError(located(path, "", "cannot open the " + what + ": " + std::strerror(errno)));
  }
  if (!S_ISREG(s.st_mode)) {
    throw InputError(located(path, "", "expected the " + what + " as a regular file, found " + kind_of(s.st_mode)));
  }
  if (static_cast<std::size_t>(s.st_size) > kMaxConfigFileBytes) {
    throw InputError(located(path, "", "expected a " + what + " of at most " + std::to_string(kMaxConfigFileBytes >> 20) +
                                           " MiB, found " + std::to_string(s.st_size) + " bytes"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(located(path, "", "cannot open the " + what + ": " + std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(located(path, "", "cannot read the " + what + ": " + std::strerror(errno)));
  return text.str();
}

}  // namespace steadymap
