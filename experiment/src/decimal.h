#pragma once
// The numbers of the experiment's tables (results.csv, cells.csv, results.md): 4 decimals.
#include <cstdio>
#include <string>

namespace steadymap {

inline std::string fixed4(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", x);
  return buf;
}

}  // namespace steadymap
