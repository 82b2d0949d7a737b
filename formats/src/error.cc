#include "steadymap/formats/error.h"

namespace steadymap {

std::string located(const std::string& file, const std::string& where, const std::string& what) {
  std::string out = file;
  if (!where.empty()) out += ": " + where;
  return out + ": " + what;
}

}  // namespace steadymap
