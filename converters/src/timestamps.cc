#include "steadymap/converters/timestamps.h"

#include <ostream>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {

std::vector<FrameStamp> read_timestamps(const std::string& path) {
  detail::LineReader lines(path, "timestamps file");
  std::vector<FrameStamp> frames;
  std::string line;
  while (lines.next(&line)) {
    const std::vector<std::string> tokens = detail::split(line, ' ');
    std::int64_t stamp = 0, chunk = 0;
    if (tokens.size() != 2 || !detail::parse_int64(tokens[0], &stamp) || !detail::parse_int64(tokens[1], &chunk)) {
      throw InputError(
          located(path, lines.where(), "expected '<unix_us> <chunk>' (two base-10 integers), found " + quote_input(line)));
    }
    if (stamp <= 0 || chunk < 0 || chunk > 1000000) {
      throw InputError(
          located(path, lines.where(), "expected a positive time stamp and a chunk ≥ 0, found " + quote_input(line)));
    }
    detail::check_increasing(path, lines.where(), frames.empty() ? 0 : frames.back().stamp_us, stamp, !frames.empty());
    frames.push_back({stamp, static_cast<int>(chunk)});
  }
  if (frames.empty()) throw InputError(located(path, "", "expected at least one '<unix_us> <chunk>' line, found none"));
  return frames;
}

void write_timestamps(const std::string& path, const std::vector<FrameStamp>& frames) {
  write_text_atomically(path, [&](std::ostream& out) {
    for (const FrameStamp& f : frames) out << f.stamp_us << ' ' << f.chunk << '\n';
  });
}

}  // namespace steadymap
