#pragma once
// The one validation path for numeric command-line options: a CLI11 validator that checks
// finiteness and the allowed range where the option is parsed, before any conversion or allocation, and
// names the option, the value and the range: "--init-extent: expected a finite number in (0, 100000] m,
// found 'nan'". Numbers are decimal (no hexadecimal "0x10"), as in config files. It throws InputError (exit status 2, like every other bad input), the value quoted
// with quote_input (bounded, printable).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "steadymap/formats/core/error.h"

namespace steadymap::cli {

/// Bounds of a numeric option; `lo_open` excludes lo itself ("> 0").
struct NumberRange {
  double lo = 0, hi = 0;
  const char* unit = "";
  bool lo_open = false;
  bool integer = false;  ///< Whole numbers only (counts, indices, seeds).
};

inline std::string range_text(const NumberRange& r) {
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return std::string(buf);
  };
  std::string s = std::string(r.integer ? "a whole number" : "a finite number") + " in " + (r.lo_open ? "(" : "[") +
                  num(r.lo) + ", " + num(r.hi) + "]";
  if (*r.unit) s += std::string(" ") + r.unit;
  return s;
}

/// Adds the check to `option` and returns it (for chaining).
inline CLI::Option* checked(CLI::Option* option, NumberRange range) {
  const std::string name = option->get_name();
  option->check(CLI::Validator(
      [name, range](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        // Decimal only, as in config files: strtod and CLI11 would also read "0x10" as 16.
        const bool decimal = text.find_first_not_of("0123456789+-.eE") == std::string::npos;
        const bool parsed = decimal && !text.empty() && end && *end == '\0' && errno != ERANGE;
        const bool ok = parsed && std::isfinite(v) && (range.lo_open ? v > range.lo : v >= range.lo) && v <= range.hi &&
                        (!range.integer || v == std::floor(v));
        if (!ok) throw InputError(name + ": expected " + range_text(range) + ", found " + quote_input(text));
        return "";
      },
      range_text(range), "checked number"));
  return option;
}

}  // namespace steadymap::cli
