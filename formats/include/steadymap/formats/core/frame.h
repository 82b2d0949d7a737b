#pragma once
// The two frames maps are handed out in. The archive's world frame is FRD (x forward, y right,
// z down, like RobotCar's vehicle frame and NED); ROS (REP-103), beluga, OctoMap and PCL viewers
// expect FLU (x forward, y left, z up). FLU = FRD turned by π about x: (x, y, z) → (x, −y, −z), its
// own inverse. Cells map losslessly (formats/SCHEMA.md, "Frames on export"): the voxel
// [j·v, (j+1)·v) along y becomes (−(j+1)·v, −j·v], i.e. key j → −j − 1 (the same for z), the mean
// offset from the cell centre and the scatter flip signs exactly; floats negate without rounding,
// so frd → flu → frd gives back the same bits.
#include <string>

#include <Eigen/Core>

#include "steadymap/formats/core/map_metadata.h"
#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/ndt_cell.h"

namespace steadymap {

enum class MapFrame { kFrd, kFlu };

/// "frd" | "flu"; InputError otherwise (`what` names the option, e.g. "--frame").
MapFrame parse_map_frame(const std::string& name, const std::string& what = "frame");
const char* to_string(MapFrame frame);

/// A point or direction of the archive's (FRD) world frame in `frame` (and back: the map is its own inverse).
inline Eigen::Vector3d to_frame(MapFrame frame, const Eigen::Vector3d& p) {
  return frame == MapFrame::kFlu ? Eigen::Vector3d(p.x(), -p.y(), -p.z()) : p;
}
/// A covariance or scatter (symmetric 3 × 3) in `frame`: R Σ Rᵀ with R = diag(1, −1, −1).
inline Eigen::Matrix3d to_frame(MapFrame frame, const Eigen::Matrix3d& s) {
  if (frame == MapFrame::kFrd) return s;
  Eigen::Matrix3d r = s;
  r(0, 1) = -r(0, 1), r(1, 0) = -r(1, 0), r(0, 2) = -r(0, 2), r(2, 0) = -r(2, 0);
  return r;
}
/// A cell key in `frame`: (i, j, k) → (i, −j − 1, −k − 1) for FLU.
inline CellKey to_frame(MapFrame frame, const CellKey& k) {
  return frame == MapFrame::kFlu ? CellKey{k.x, -k.y - 1, -k.z - 1} : k;
}
/// A cell's statistics in `frame` (key mapped with to_frame): mean offset and scatter flipped exactly.
inline NdtCell to_frame(MapFrame frame, const NdtCell& c) {
  if (frame == MapFrame::kFrd) return c;
  NdtCell r = c;
  r.mean = {c.mean[0], -c.mean[1], -c.mean[2]};
  r.scatter = {c.scatter[0], -c.scatter[1], -c.scatter[2], c.scatter[3], c.scatter[4], c.scatter[5]};
  return r;
}
/// A submap's keys and cells in `frame` (the tile key stays the archive's).
inline Submap to_frame(MapFrame frame, Submap s) {
  if (frame == MapFrame::kFrd) return s;
  for (CellKey& k : s.keys) k = to_frame(frame, k);
  for (NdtCell& c : s.cells) c = to_frame(frame, c);
  return s;
}

}  // namespace steadymap
