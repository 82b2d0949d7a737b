#pragma once
// Opening a file as an archive (private to formats/): the steps identify_archive reports on.
#include "steadymap/formats/io/detail/hdf5_util.h"
#include "steadymap/formats/io/archive_check.h"

namespace steadymap {

/// Validates the superblock, opens the file read-only and checks `format` and `format_version`.
/// Returns the open file when id->kind is ArchiveKind::archive, else an invalid handle; never throws.
h5::Handle open_archive_file(const std::string& path, ArchiveIdentity* id);

}  // namespace steadymap
