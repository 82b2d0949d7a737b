#pragma once
// Where a sequence's poses come from: the one choice behind build's, cloud's and partition-score's
// --poses and align-gt's --odometry. Each option takes the values that make sense for it and
// refuses the others naming them (parse_pose_source).
#include <initializer_list>
#include <string>

namespace steadymap {

struct SourceOptions;

enum class PoseSource {
  kGroundTruth,  ///< "gt": the source's reference poses (RobotCar: the radar ground truth aligned to
                 ///< its UTM odometry; kitti, pcd: their own poses)
  kTruth,        ///< "truth": the simulator's truth/poses_velodyne.tum (RobotCar layout, exact 6-DoF)
  kIns,          ///< "ins": the INS (RobotCar gps/ins.csv, INS_SOLUTION_GOOD rows)
  kGps,          ///< "gps": the GPS fixes (RobotCar gps/gps.csv; positions only, an alignment target)
  kAuto,         ///< "auto": ins where gps/ins.csv exists, else gps (an alignment target)
};

/// "gt" | "truth" | "ins" | "gps" | "auto".
const char* to_string(PoseSource source);
/// `name` as one of `allowed`; InputError "<option>: expected 'a', 'b' or 'c', found 'x'" otherwise.
PoseSource parse_pose_source(const std::string& name, std::initializer_list<PoseSource> allowed, const std::string& option);
/// --poses of build, cloud and partition-score: one of `allowed`, or the path of an existing TUM
/// file of a kitti or pcd source's sensor poses (set as source->poses_tum; the choice is then gt,
/// "the source's own poses").
PoseSource parse_pose_argument(const std::string& value, std::initializer_list<PoseSource> allowed, SourceOptions* source);

}  // namespace steadymap
