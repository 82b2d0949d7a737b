#pragma once
// Whether two archives describe cells of one lattice in one world frame: the check `steadymap diff`
// runs before comparing cells and `steadymap merge` runs before fusing them, written once.
//
// Same lattice: voxel size and tiling (submap size and origin) equal to 1e-9. Same world frame: UTM
// zone equal, origins closer than `origin_tolerance_m`, roll/pitch/yaw closer than
// `rotation_tolerance_rad`. A failure is an InputError "<B>: <object in B>: <relation> <A>:
// <parameter> <value in A> in A, <value in B> in B", e.g. "b.h5: /parameters@voxel_size: not
// comparable with a.h5: voxel size 0.6 m in A, 0.5 m in B".
#include <string>

#include "steadymap/formats/io/archive.h"

namespace steadymap {

struct FrameTolerance {
  double origin_tolerance_m = 1e-3;      ///< Georeference origins closer than this are the same [m].
  double rotation_tolerance_rad = 1e-6;  ///< ... and origin roll/pitch/yaw closer than this [rad].
};

/// Throws InputError (see above) unless A and B share voxel size, tiling and world frame. The
/// paths name the maps in the message; `relation` is e.g. "not comparable with".
void require_same_lattice_and_frame(const ArchiveMetadata& a, const ArchiveMetadata& b, const FrameTolerance& tolerance,
                                    const std::string& path_a, const std::string& path_b, const std::string& relation);

bool same_occupancy(const OccupancyParams& a, const OccupancyParams& b);
bool same_gaussian(const GaussianParams& a, const GaussianParams& b);

}  // namespace steadymap
