#pragma once
// Archive checks of the commands that read maps in the main process.
#include <string>

#include "steadymap/formats/io/archive_check.h"
#include "steadymap/formats/core/error.h"

namespace steadymap::cli {

/// Format 1 keeps structures libhdf5 parses without checksums: a crafted file can crash or hang the
/// library mid-run, so localize and merge read format 2 only and name the remedy, which reads the
/// old file in a child process.
inline void refuse_format1_map(const std::string& map) {
  const SuperblockCheck superblock = check_superblock(map);
  if (superblock.problem.empty() && superblock.version < 2) {
    throw InputError(located(map, "", "a format-1 archive (HDF5 superblock version " + std::to_string(superblock.version) +
                                          "); read format 2 only: run `steadymap migrate --isolate " + map +
                                          " -o NEW.h5` and use NEW.h5"));
  }
}

}  // namespace steadymap::cli
