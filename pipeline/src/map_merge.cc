// merge_maps: refusals, provenance, and the streaming merge submap by submap (map_merge.h).
#include "steadymap/pipeline/map_merge.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "steadymap/formats/io/archive_compare.h"
#include "steadymap/formats/io/digest.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/exclusive_lock.h"
#include "steadymap/formats/util/output_guard.h"
#include "steadymap/ndt_om/map_merge.h"
#include "steadymap/pipeline/map_build.h"
#include "steadymap/pipeline/mapper_config.h"

namespace steadymap {
namespace fs = std::filesystem;
namespace {

constexpr const char* kCannotMerge = "cannot be merged with";

/// The builder settings an input was made with (its recorded mapper_config; the defaults when it
/// has none, e.g. a map of the MapBuilder API) and the archive's own parameters.
NdtOmConfig builder_settings(const ArchiveReader& r) {
  const auto it = r.metadata().extra.find("mapper_config");
  NdtOmConfig c = it == r.metadata().extra.end() ? NdtOmConfig{}
                                                 : parse_mapper_config(it->second, r.path() + ": /provenance@mapper_config").map;
  c.map_parameters() = r.metadata().map_parameters();
  return c;
}

std::string flags_of(const NdtOmConfig& c) {
  auto on = [](bool b) { return b ? "true" : "false"; };
  return std::string("carve_with_all_rays ") + on(c.carve_with_all_rays) + ", bundle_rays " + on(c.bundle_rays) + ", track_free_cells " +
         on(c.track_free_cells) + ", drop_statistics_when_free " + on(c.drop_statistics_when_free) + ", export_free_cells " +
         on(c.export_free_cells);
}

std::string version_of(const ArchiveReader& r) { return std::to_string(r.version_major()) + "." + std::to_string(r.version_minor()); }

/// Throws the first reason why input b cannot be merged into a map made of input a.
void require_mergeable(const ArchiveReader& a, const ArchiveReader& b) {
  auto fail = [&](const std::string& object, const std::string& what) {
    throw InputError(located(b.path(), object, std::string(kCannotMerge) + " " + a.path() + ": " + what));
  };
  if (a.version_major() != b.version_major()) {
    fail("/@format_version", "archive format " + version_of(a) + " in A, " + version_of(b) +
                                 " in B (rewrite the older one with `steadymap migrate` first)");
  }
  require_same_lattice_and_frame(a.metadata(), b.metadata(), FrameTolerance{}, a.path(), b.path(), kCannotMerge);
  const ArchiveMetadata& ma = a.metadata();
  const ArchiveMetadata& mb = b.metadata();
  if (ma.map_classes != mb.map_classes) {
    fail("/parameters@map_classes", "map classes " + ma.map_classes.to_string() + " in A, " + mb.map_classes.to_string() + " in B");
  }
  if (!same_occupancy(ma.occupancy, mb.occupancy)) fail("/parameters", "occupancy constants differ (log-odds on another scale)");
  if (!same_gaussian(ma.gaussian, mb.gaussian)) fail("/parameters", "Gaussian parameters differ");
  const std::string fa = flags_of(builder_settings(a)), fb = flags_of(builder_settings(b));
  if (fa != fb) fail("/provenance@mapper_config", "builder settings " + fa + " in A; " + fb + " in B");
}

/// Two inputs hold one recording when their traversals' content digests agree (whatever the folder
/// names); where either digest is unknown (maps before format 2.1), when the names agree.
void refuse_shared_traversals(const std::vector<ArchiveReader>& readers) {
  struct Seen {
    const SourceTraversal* source;
    std::string path;
  };
  std::vector<Seen> seen;
  for (const ArchiveReader& r : readers) {
    for (const SourceTraversal& s : r.metadata().sources) {
      for (const Seen& e : seen) {
        const bool known = s.content_digest != 0 && e.source->content_digest != 0;
        if (known ? s.content_digest != e.source->content_digest : s.name != e.source->name) continue;
        const std::string which = known ? "the same recording (traversal " + e.source->name + " there, " + s.name +
                                              " here, content digest " + digest_hex(s.content_digest) + ")"
                                        : "traversal " + s.name;
        throw InputError(located(r.path(), "/sources", std::string(kCannotMerge) + " " + e.path + ": both hold " + which +
                                                           " (its points would count twice)"));
      }
      seen.push_back({&s, r.path()});
    }
  }
}

ArchiveMetadata merged_metadata(const std::vector<ArchiveReader>& readers, const std::string& command_line) {
  ArchiveMetadata m = readers.front().metadata();
  m.writer_version.clear();
  m.sources.clear();
  m.extra.clear();
  const auto first_config = readers.front().metadata().extra.find("mapper_config");
  if (first_config != readers.front().metadata().extra.end()) m.extra["mapper_config"] = first_config->second;
  std::string inputs;
  for (std::size_t i = 0; i < readers.size(); ++i) {
    const ArchiveMetadata& in = readers[i].metadata();
    m.sources.insert(m.sources.end(), in.sources.begin(), in.sources.end());
    char label[32];
    std::snprintf(label, sizeof label, "input_%02zu", i);
    const std::string prefix = std::string(label) + ".";
    std::string names;
    for (const SourceTraversal& s : in.sources) names += (names.empty() ? "" : ", ") + s.name;
    inputs += std::string(label) + ": " + readers[i].path() + " (traversals " + names + "; " + std::to_string(readers[i].total_cells()) +
              " cells; written by " + in.writer_version + ")\n";
    for (const auto& [key, value] : in.extra) {
      if (key == "mapper_config" && first_config != readers.front().metadata().extra.end() && value == first_config->second) continue;
      m.extra[prefix + key] = value;
    }
  }
  m.extra["created_by"] = "steadymap merge";
  m.extra["command_line"] = command_line;
  m.extra["merged_inputs"] = inputs;
  m.extra["merge"] =
      "cells of one key fused in input order with the builder's rules: N, mean and scatter merged exactly, points per class "
      "summed, log-odds added and clamped to +-clamp after each input; a free cell of an input (no points) is a free-space update: "
      "statistics dropped where the log-odds is then <= 0 (drop_statistics_when_free)";
  return m;
}

}  // namespace

MergeSummary merge_maps(const MergeOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.inputs.empty()) throw InputError("merge: expected at least one input map");
  if (o.output.empty()) throw InputError("merge: expected an output archive (-o MAP.h5)");
  refuse_output_over_inputs(o.output, "merge: the output", {o.inputs, {}});
  std::vector<ArchiveReader> readers;
  for (const std::string& path : o.inputs) readers.emplace_back(path);
  for (std::size_t i = 1; i < readers.size(); ++i) require_mergeable(readers.front(), readers[i]);
  refuse_shared_traversals(readers);
  const NdtOmConfig config = builder_settings(readers.front());

  const ExclusiveLock lock(o.output, "output");
  ArchiveWriter writer(o.output, merged_metadata(readers, o.command_line));
  std::set<TileKey> tiles;
  MergeSummary summary;
  summary.inputs = readers.size();
  for (const ArchiveReader& r : readers) {
    for (const SubmapInfo& info : r.index()) tiles.insert(info.key);
    summary.cells_in += r.total_cells();
  }
  for (const TileKey& tile : tiles) {  // one tile of every input in memory at a time
    std::vector<Submap> parts;
    for (const ArchiveReader& r : readers) {
      if (r.find(tile)) parts.push_back(r.load_submap(tile));
    }
    Submap merged = merge_submaps(tile, parts, config);
    if (merged.keys.empty()) continue;
    summary.cells += merged.keys.size();
    ++summary.submaps;
    writer.add_submap(std::move(merged));
  }
  writer.commit();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.peak_rss_mb = peak_rss_mb();
  return summary;
}

}  // namespace steadymap
