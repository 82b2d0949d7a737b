#pragma once
// Job fingerprints (issue 24): what determines a job's result, stored beside the result, so a re-run of
// the experiment reuses a result only when nothing that made it has changed. A fingerprint holds the
// job's full command line, the tool's version (writer_version_string) and the identity of every input
// the command names (each argument that is an existing file or folder, except the job's outputs, a
// run's references, a KITTI/PCD traversal's poses and odometry files): path, size and modification
// time of every regular file under it; for a KITTI/PCD traversal also its source (format, poses,
// odometry: ExperimentJob). A map job that is
// re-run rewrites its map, so the runs that read that map see a new identity and are re-run too.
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

}  // namespace steadymap
