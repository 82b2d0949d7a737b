#include "steadymap/converters/source_identity.h"

#include <map>

#include "steadymap/formats/io/digest.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {

std::uint64_t source_content_digest(const Source& source) {
  const std::vector<Timestamp>& stamps = source.stamps();
  const std::uint64_t count = stamps.size();
  std::uint64_t h = fnv1a64(&count, sizeof count);
  if (!stamps.empty()) h = fnv1a64(stamps.data(), stamps.size() * sizeof(Timestamp), h);
  if (!stamps.empty()) {
    for (const std::size_t i : {std::size_t{0}, stamps.size() / 2, stamps.size() - 1}) {
      const VelodyneScan scan = source.read_scan(stamps[i]);
      const std::uint64_t points = scan.points_sensor.size();
      h = fnv1a64(&points, sizeof points, h);
      for (const Eigen::Vector3f& p : scan.points_sensor) h = fnv1a64(p.data(), 3 * sizeof(float), h);
    }
  }
  return h == 0 ? 1 : h;
}

std::vector<std::uint64_t> refuse_repeated_recordings(const std::vector<const Source*>& sources, const std::string& option) {
  std::map<std::uint64_t, const Source*> first_with;
  std::vector<std::uint64_t> digests;
  for (const Source* s : sources) {
    const std::uint64_t digest = digests.emplace_back(source_content_digest(*s));
    const auto [it, fresh] = first_with.emplace(digest, s);
    if (!fresh) {
      throw InputError(option + " " + quote_input(s->dir(), 240) + " holds the same recording as " + option + " " +
                       quote_input(it->second->dir(), 240) + " (same scan stamps and points, digest " + digest_hex(digest) +
                       "): its points would count twice; give each traversal once");
    }
  }
  return digests;
}

}  // namespace steadymap
