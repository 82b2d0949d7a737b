#include "steadymap/formats/error.h"

#include <cerrno>
#include <cstring>

namespace steadymap {

std::string located(const std::string& file, const std::string& where, const std::string& what) {
  std::string out = file;
  if (!where.empty()) out += ": " + where;
  return out + ": " + what;
}

std::string system_reason(const std::string& fallback) { return errno != 0 ? std::strerror(errno) : fallback; }

}  // namespace steadymap
