#include "steadymap/converters/vo.h"

#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {

const std::vector<std::string>& vo_csv_header() {
  static const std::vector<std::string> header = {
      "source_timestamp", "destination_timestamp", "x", "y", "z", "roll", "pitch", "yaw"};
  return header;
}

std::vector<VoRecord> read_vo_csv(const std::string& path) {
  detail::CsvReader csv(path, "visual odometry file (vo.csv)", vo_csv_header());
  std::vector<VoRecord> out;
  detail::CsvRow row;
  while (csv.next(&row)) {
    const VoRecord r{row.integer(0), row.integer(1), row.number(2), row.number(3),
                     row.number(4),  row.number(5),  row.number(6), row.number(7)};
    const std::string where = csv.lines().where();
    if (r.source_stamp_us <= r.destination_stamp_us) {
      throw InputError(located(path, where,
                               "expected the source stamp after the destination stamp, found source " +
                                   std::to_string(r.source_stamp_us) + " ≤ destination " +
                                   std::to_string(r.destination_stamp_us)));
    }
    if (!out.empty() && r.destination_stamp_us != out.back().source_stamp_us) {
      throw InputError(located(path, where,
                               "broken odometry chain: expected this row's destination_timestamp to equal the previous "
                               "row's source_timestamp " +
                                   std::to_string(out.back().source_stamp_us) + ", found " +
                                   std::to_string(r.destination_stamp_us)));
    }
    out.push_back(r);
  }
  if (out.empty())
    throw InputError(located(path, "", "expected at least one odometry row after the header, found none"));
  return out;
}

Trajectory chain_vo(const std::vector<VoRecord>& records) {
  if (records.empty()) throw InputError("visual odometry: expected at least one record to chain, found none");
  std::vector<StampedPose> poses;
  poses.reserve(records.size() + 1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  poses.push_back({records.front().destination_stamp_us, T});
  for (const VoRecord& r : records) {
    T = T * se3_from_xyzrpy(r.x, r.y, r.z, r.roll, r.pitch, r.yaw);
    poses.push_back({r.source_stamp_us, T});
  }
  return Trajectory(std::move(poses), "chained visual odometry");
}

}  // namespace steadymap
