#pragma once
// Checkpoints of a map build (Boost.Serialization binary archives; Boost stays in checkpoint.cc).
// A checkpoint folder holds:
//   state.bin         everything needed to continue: position in the scan sequence, the builder's
//                     submaps in memory (free cells included) and counters, the dynamic filter's
//                     tracks, and the list of submaps already streamed to the archive;
//   submap_<n>.bin    the n-th submap streamed to the archive, kept so that a resumed build can
//                     stream it again into its new archive (the killed build's archive never
//                     reached its final name).
// Every file is written to a temporary name and renamed into place, so a build killed at any
// moment (SIGKILL included) leaves the previous checkpoint intact. The state spans the NDT-OM
// builder, the partition's tracker and the build's own counters, so it belongs to the build job.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/io/archive.h"
#include "steadymap/ndt_om/ndt_om_builder.h"
#include "steadymap/partition/cluster_tracker.h"

namespace steadymap {

struct CheckpointState {
  std::string fingerprint;     ///< Inputs and options of the build; a resume with others is refused.
  std::uint64_t next_scan = 0; ///< Index (over all traversals) of the first scan not yet in the map.
  BuilderCounters counters;
  std::vector<Submap> submaps;  ///< Submaps in memory, every cell (snapshot_submap).
  std::vector<Track> tracks;    ///< Dynamic filter state.
  std::uint64_t next_track_id = 1;
  Timestamp tracker_last_stamp = 0;
  bool tracker_motion_labels_seen = false;  ///< Whether the labeller was seen to give motion labels.
  std::uint64_t tracker_traversal = 0;  ///< Traversal the tracks belong to.
  std::vector<TileKey> streamed;  ///< Submaps already given to the archive writer, in order.
  std::uint64_t scans_used = 0, scans_without_pose = 0;  ///< Pipeline counters.
};

/// Writes state atomically. Throws InputError on I/O failure.
void save_checkpoint_state(const std::string& path, const CheckpointState& state);
/// Reads state; throws InputError naming the file when it is missing, truncated or not a
/// checkpoint of this version.
CheckpointState load_checkpoint_state(const std::string& path);
/// One submap in its own file (atomically).
void save_submap_file(const std::string& path, const Submap& submap);
Submap load_submap_file(const std::string& path);

}  // namespace steadymap
