#pragma once
// Job fingerprints: what determines a job's result, stored beside the result, so a re-run of the
// experiment reuses a result only when nothing that made it has changed. A fingerprint holds the
// job's full command line, the tool's version (writer_version_string) and the identity of every input
// the command names (each argument that is an existing file or folder, except the job's outputs, a
// run's references, a KITTI/PCD traversal's poses and odometry files); for a KITTI/PCD traversal also
// its source (format, poses, odometry: ExperimentJob). A map job that is re-run rewrites its map, so
// the runs that read that map see a new identity and are re-run too.
//
// An input's identity is its content: the digest of a file is FNV-1a 64 (formats/io/digest.h) over its
// bytes; that of a folder folds the relative path and digest of every regular file under it. So a
// file rewritten with other bytes is a changed input even when its size and modification time were
// kept (`cp -p`, `rsync -t`, a restored backup), and a file touched or copied with the same bytes
// is not. Special files (devices, FIFOs) count by their name only: they are never read.
//
// Contents are hashed once: <plan_dir>/input_digests/ keeps each input's file digests (one TSV file
// per input, input_digest_cache_path) under the file's size, mtime, ctime and inode, and a file whose
// size, mtime, ctime or inode changed is hashed again. The ctime is what catches a rewrite whose mtime
// was set back: every write sets it, and nothing sets it back. A file whose ctime is less than
// kRacyWindowNs older than the moment it was hashed could still change within the same timestamp
// tick unseen, so its digest is kept for this process only, not in the folder. A damaged or foreign
// cache line is read over (its file is hashed again); the cache never decides a digest it cannot vouch for.
#include <cstdint>
#include <string>

#include "steadymap/experiment/plan.h"

namespace steadymap {

/// The fingerprint of `job` as it would run now: a JSON text (one line), compared whole.
std::string job_fingerprint(const ExperimentJob& job);

/// Where the job's fingerprint is kept: "<output>.fingerprint.json".
std::string fingerprint_path(const ExperimentJob& job);

/// The stored fingerprint, or "" when there is none (or it cannot be read).
std::string stored_fingerprint(const ExperimentJob& job);

/// Stores job_fingerprint(job) atomically (after the job succeeded).
void store_fingerprint(const ExperimentJob& job, const std::string& fingerprint);

/// A digest is kept in the cache folder only when the file's last change (ctime) lies at least this
/// long before the moment it was hashed: 2 s, above the timestamp resolution of the file systems
/// inputs live on (1 s on some NFS servers and older file systems, a few ms on ext4, XFS, Btrfs).
inline constexpr std::int64_t kRacyWindowNs = 2'000'000'000;

/// The cache file of one input (a file or a folder, as the command names it) in `plan_dir`:
/// <plan_dir>/input_digests/<16 hex digits: FNV-1a 64 of the input's absolute path>.tsv. Its first
/// line is "# steadymap input digests 1<TAB><absolute input path>"; then one line per file:
/// digest (16 hex digits), size, mtime and ctime (ns since the epoch), inode, the path relative to
/// the input ("." for a file input), tab-separated.
std::string input_digest_cache_path(const std::string& plan_dir, const std::string& input);

}  // namespace steadymap
