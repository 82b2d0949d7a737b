#include "steadymap/converters/radar_odometry.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {
namespace {

constexpr double kPlanarTolerance = 1e-4;  ///< largest |z|, |roll|, |pitch| accepted as the 0 of SE(2)

RadarOdometryRecord parse_row(const detail::CsvReader& csv, const detail::CsvRow& row) {
  const std::string& path = csv.lines().path();
  const std::string where = csv.lines().where();
  RadarOdometryRecord r;
  r.source_stamp_us = row.integer(0);
  r.destination_stamp_us = row.integer(1);
  r.x = row.number(2);
  r.y = row.number(3);
  const char* planar[3] = {"z", "roll", "pitch"};
  for (int i = 0; i < 3; ++i) {
    const double v = row.number(4 + i);
    if (std::abs(v) > kPlanarTolerance) {
      throw InputError(located(path, where + ", column '" + planar[i] + "'",
                               "expected 0 (SE(2) ground truth), found " + std::to_string(v)));
    }
  }
  // One radar step (4 Hz) is metres; beyond kMaxStep the file is corrupt, not a fast vehicle.
  constexpr double kMaxStep = 1000.0;
  for (const auto& [name, v] : {std::pair<const char*, double>{"x", r.x}, {"y", r.y}}) {
    if (std::abs(v) > kMaxStep) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", v);
      throw InputError(located(path, where + ", column '" + name + "'",
                               std::string("expected one radar step, |value| ≤ 1000 m, found ") + buf));
    }
  }
  r.yaw = row.number(7);
  if (std::abs(r.yaw) > M_PI)
    throw InputError(located(path, where + ", column 'yaw'", "expected |yaw| ≤ π, found " + std::to_string(r.yaw)));
  r.source_radar_stamp_us = row.integer(8);
  r.destination_radar_stamp_us = row.integer(9);
  if (r.source_stamp_us <= r.destination_stamp_us) {
    throw InputError(located(path, where,
                             "expected the source stamp after the destination stamp, found source " +
                                 std::to_string(r.source_stamp_us) + " ≤ destination " +
                                 std::to_string(r.destination_stamp_us)));
  }
  return r;
}

std::string chain_error(Timestamp source, Timestamp destination) {
  return "broken odometry chain: expected this row's destination_timestamp to equal the previous row's "
         "source_timestamp " +
         std::to_string(source) + ", found " + std::to_string(destination);
}

}  // namespace

const std::vector<std::string>& radar_odometry_csv_header() {
  static const std::vector<std::string> header = {
      "source_timestamp",       "destination_timestamp",      "x", "y", "z", "roll", "pitch", "yaw",
      "source_radar_timestamp", "destination_radar_timestamp"};
  return header;
}

std::vector<RadarOdometryRecord> read_radar_odometry_csv(const std::string& path) {
  detail::CsvReader csv(path, "radar odometry file (radar_odometry.csv)", radar_odometry_csv_header());
  std::vector<RadarOdometryRecord> out;
  detail::CsvRow row;
  while (csv.next(&row)) {
    RadarOdometryRecord r = parse_row(csv, row);
    if (!out.empty() && r.destination_stamp_us != out.back().source_stamp_us) {
      throw InputError(
          located(path, csv.lines().where(), chain_error(out.back().source_stamp_us, r.destination_stamp_us)));
    }
    out.push_back(r);
  }
  if (out.empty())
    throw InputError(located(path, "", "expected at least one odometry row after the header, found none"));
  return out;
}

void write_radar_odometry_csv(const std::string& path, const std::vector<RadarOdometryRecord>& records) {
  write_text_atomically(path, [&](std::ostream& out) {
    const auto& h = radar_odometry_csv_header();
    for (std::size_t i = 0; i < h.size(); ++i) out << (i ? "," : "") << h[i];
    out << '\n';
    char buf[256];
    for (const RadarOdometryRecord& r : records) {
      std::snprintf(buf, sizeof buf, "%lld,%lld,%.6f,%.6f,0.000000,0.000000,0.000000,%.6f,%lld,%lld\n",
                    static_cast<long long>(r.source_stamp_us), static_cast<long long>(r.destination_stamp_us), r.x, r.y,
                    r.yaw, static_cast<long long>(r.source_radar_stamp_us),
                    static_cast<long long>(r.destination_radar_stamp_us));
      out << buf;
    }
  });
}

Trajectory chain_radar_odometry(const std::vector<RadarOdometryRecord>& records) {
  if (records.empty()) throw InputError("radar odometry: expected at least one record to chain, found none");
  std::vector<StampedPose> poses;
  poses.reserve(records.size() + 1);
  Pose2 T;  // T_G_radar(k), composed in 2D so that it stays exactly planar
  poses.push_back({records.front().destination_stamp_us, to_isometry(T)});
  for (std::size_t i = 0; i < records.size(); ++i) {
    const RadarOdometryRecord& r = records[i];
    if (i > 0 && r.destination_stamp_us != records[i - 1].source_stamp_us) {
      throw InputError("radar odometry: record " + std::to_string(i) + ": " +
                       chain_error(records[i - 1].source_stamp_us, r.destination_stamp_us));
    }
    const double c = std::cos(T.yaw), s = std::sin(T.yaw);
    T = Pose2{T.x + c * r.x - s * r.y, T.y + s * r.x + c * r.y, wrap_angle(T.yaw + r.yaw)};
    poses.push_back({r.source_stamp_us, to_isometry(T)});
  }
  return Trajectory(std::move(poses), "chained radar odometry");
}

}  // namespace steadymap
