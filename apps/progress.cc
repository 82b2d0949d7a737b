#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <utility>

namespace steadymap::cli {

Progress::Progress(std::string label, std::string unit, bool quiet)
    : label_(std::move(label)), unit_(std::move(unit)), quiet_(quiet), terminal_(isatty(fileno(stderr)) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (bar_shown_) {
    std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
}

void Progress::line(const std::string& text) {
  if (bar_shown_) {
    std::fprintf(stderr, "\r\033[K");  // back to the start of the bar's line, cleared
    bar_shown_ = false;
    printed_ = false;  // the next update draws the bar again at once
  }
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

void Progress::update(std::uint64_t done, std::uint64_t total, const std::string& detail) {
  if (quiet_ || ended_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool last = total > 0 && done >= total;
  const double since_print = std::chrono::duration<double>(now - last_).count();
  const double interval = terminal_ ? (printed_ ? 0.2 : 0.0) : 10.0;
  if (!last && since_print < interval) return;
  last_ = now;
  printed_ = true;
  const double seconds = std::max(std::chrono::duration<double>(now - start_).count(), 1e-9);
  const double rate = done / seconds;
  const double eta = rate > 0 && total > done ? (total - done) / rate : 0.0;
  const double fraction = total > 0 ? std::min(1.0, static_cast<double>(done) / total) : 0.0;
  const auto n = static_cast<unsigned long long>(done), m = static_cast<unsigned long long>(total);
  const char* sep = detail.empty() ? "" : ", ";
  if (terminal_) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r%s [%s%s] %llu/%llu %s, %.1f %s/s, ETA %.0f s%s%s   ", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), n, m, unit_.c_str(), rate, unit_.c_str(), eta, sep, detail.c_str());
    if (last) std::fprintf(stderr, "\n");
    bar_shown_ = !last;
  } else {
    std::fprintf(stderr, "%s: %llu/%llu %s (%.0f%%), %.1f %s/s, ETA %.0f s%s%s\n", label_.c_str(), n, m, unit_.c_str(),
                 100.0 * fraction, rate, unit_.c_str(), eta, sep, detail.c_str());
  }
  std::fflush(stderr);
  ended_ = last;
}

}  // namespace steadymap::cli
