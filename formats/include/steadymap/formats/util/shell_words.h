#pragma once
// Command lines as a POSIX shell reads them: plan.txt, the scripts of --emit, a map's recorded
// command line.
#include <string>
#include <vector>

namespace steadymap {

/// `s` as one shell word: as it is when made of safe characters only, else single-quoted.
inline std::string shell_word(const std::string& s) {
  const bool safe = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-+=/.,:@%") == std::string::npos;
  if (safe) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The words joined by spaces, each as shell_word.
inline std::string shell_words(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + shell_word(w);
  return out;
}

}  // namespace steadymap
