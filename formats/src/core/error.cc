#include "steadymap/formats/core/error.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace steadymap {

std::string located(const std::string& file, const std::string& where, const std::string& what) {
  std::string out = file;
  if (!where.empty()) out += ": " + where;
  return out + ": " + what;
}

std::string system_reason(const std::string& fallback) { return errno != 0 ? std::strerror(errno) : fallback; }

std::string quote_input(const std::string& text, std::size_t limit) {
  static const char kBom[] = "\xEF\xBB\xBF";
  const bool bom = text.compare(0, 3, kBom) == 0;
  const std::size_t begin = bom ? 3 : 0;
  const std::size_t end = std::min(text.size(), begin + limit);
  std::string out = bom ? "a UTF-8 byte order mark, then '" : "'";
  for (std::size_t i = begin; i < end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  out += "'";
  if (end < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace steadymap
