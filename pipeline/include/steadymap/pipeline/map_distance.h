#pragma once
// How far a pose is from a map (a localisation that starts off the map says so): the xy distance of a
// world point to the nearest cell centre of an archive. Submaps are visited nearest box first and the
// search stops once no unread submap can hold a closer cell, so it reads one or a few submaps.
#include <Eigen/Core>

#include "steadymap/formats/io/archive.h"

namespace steadymap {

/// xy distance [m, world frame] from `p_world` to the nearest cell centre of the archive; infinity
/// for a map without cells.
double distance_to_nearest_cell(const ArchiveReader& archive, const Eigen::Vector2d& p_world);

}  // namespace steadymap
