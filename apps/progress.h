#pragma once
// The one progress display of the long commands (build, localize, simulate, experiment): on a
// terminal a bar rewritten in place with \r about five times a second; otherwise (a log, a pipe) a
// plain line about every 10 s and one at the end, each with the rate and the ETA, never a \r.
// -q/--quiet: nothing.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace steadymap::cli {

class Progress {
 public:
  /// label: the command ("build"); unit: what is counted ("scans"). Writes to stderr.
  Progress(std::string label, std::string unit, bool quiet);
  /// On a terminal, ends a bar that was left unfinished (an error follows on its own line).
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// done of total so far; detail is appended (e.g. "tracking, match 80%"). The last call
  /// (done == total) always prints and ends the line.
  void update(std::uint64_t done, std::uint64_t total, const std::string& detail = "");
  /// An event line (a failed job, ...), printed even when quiet: on a terminal it replaces the bar,
  /// which the next update draws again below it.
  void line(const std::string& text);

 private:
  std::string label_, unit_;
  bool quiet_ = false, terminal_ = false, ended_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
  bool bar_shown_ = false;  ///< a bar without its newline is on the terminal
};

}  // namespace steadymap::cli
