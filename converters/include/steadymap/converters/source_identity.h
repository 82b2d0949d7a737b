#pragma once
// Which recording a sequence folder holds, whatever the path it is reached by: the same traversal
// given twice (by another path, a symlink, or a copy) must not be fused twice, and two maps of one
// recording must not be merged as if they were two.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/converters/source.h"

namespace steadymap {

/// FNV-1a 64 over the sequence's content: its scan count, every scan stamp, and the points of its
/// first, middle and last scans as read (sensor frame, float32). A copy of a folder, or the folder
/// through a symlink, has the same digest; two recordings differ in their stamps or their points.
/// Never 0 (0 stands for "unknown" in archives of older builds).
std::uint64_t source_content_digest(const Source& source);

/// The content digest of each of `sources`, in order. Throws InputError when two hold one recording
/// (equal digests), naming both folders as given; `option` is how the user gave them ("--traversal").
std::vector<std::uint64_t> refuse_repeated_recordings(const std::vector<const Source*>& sources, const std::string& option);

}  // namespace steadymap
