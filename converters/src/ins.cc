#include "steadymap/converters/ins.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {
namespace {

/// No vehicle an INS logs moves faster than this [m/s]: a larger velocity is a corrupt record.
constexpr double kMaxSpeed_mps = 1000.0;

/// A row's values, each within what it can physically be: latitude and longitude in degrees,
/// positions within kMaxCoordinate_m of the UTM origin, velocities within kMaxSpeed_mps.
InsRecord parse_row(const detail::CsvRow& row) {
  InsRecord r;
  r.stamp_us = row.integer(0);
  r.status = row.text(1);
  r.good = r.status == kInsSolutionGood;
  r.latitude = row.bounded(2, 90.0, "a latitude in degrees");
  r.longitude = row.bounded(3, 180.0, "a longitude in degrees");
  r.altitude = row.bounded(4, detail::kMaxCoordinate_m, "an altitude in metres");
  r.northing = row.bounded(5, detail::kMaxCoordinate_m, "a UTM northing in metres");
  r.easting = row.bounded(6, detail::kMaxCoordinate_m, "a UTM easting in metres");
  r.down = row.bounded(7, detail::kMaxCoordinate_m, "a down coordinate in metres");
  r.utm_zone = row.text(8);
  r.v_north = row.bounded(9, kMaxSpeed_mps, "a velocity in m/s");
  r.v_east = row.bounded(10, kMaxSpeed_mps, "a velocity in m/s");
  r.v_down = row.bounded(11, kMaxSpeed_mps, "a velocity in m/s");
  r.roll = row.number(12);
  r.pitch = row.number(13);
  r.yaw = row.number(14);
  return r;
}

void check_angles(const detail::LineReader& lines, const InsRecord& r) {
  for (double a : {r.roll, r.pitch, r.yaw}) {
    if (std::abs(a) > 2.0 * M_PI) {
      throw InputError(located(lines.path(), lines.where(),
                               "expected roll, pitch and yaw in radians within [-2π, 2π], found " + std::to_string(a)));
    }
  }
}

}  // namespace

const std::vector<std::string>& ins_csv_header() {
  static const std::vector<std::string> header = {
      "timestamp", "ins_status",     "latitude",      "longitude",     "altitude", "northing", "easting", "down",
      "utm_zone",  "velocity_north", "velocity_east", "velocity_down", "roll",     "pitch",    "yaw"};
  return header;
}

InsLog read_ins_csv(const std::string& path) {
  detail::CsvReader csv(path, "INS file (ins.csv)", ins_csv_header());
  InsLog log;
  log.path = path;
  detail::CsvRow row;
  while (csv.next(&row)) {
    InsRecord r = parse_row(row);
    check_angles(csv.lines(), r);
    detail::check_increasing(path, csv.lines().where(), log.records.empty() ? 0 : log.records.back().stamp_us,
                             r.stamp_us, !log.records.empty());
    if (!r.good) ++log.not_good;
    log.records.push_back(std::move(r));
  }
  if (log.records.empty())
    throw InputError(located(path, "", "expected at least one INS row after the header, found none"));
  return log;
}

void write_ins_csv(const std::string& path, const std::vector<InsRecord>& records) {
  write_text_atomically(path, [&](std::ostream& out) {
    const auto& h = ins_csv_header();
    for (std::size_t i = 0; i < h.size(); ++i) out << (i ? "," : "") << h[i];
    out << '\n';
    char buf[512];
    for (const InsRecord& r : records) {
      const int len = std::snprintf(
          buf, sizeof buf, "%019lld,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
          static_cast<long long>(r.stamp_us), r.status.c_str(), r.latitude, r.longitude, r.altitude, r.northing,
          r.easting, r.down, r.utm_zone.c_str(), r.v_north, r.v_east, r.v_down, r.roll, r.pitch, r.yaw);
      if (len < 0 || len >= static_cast<int>(sizeof buf))
        throw InputError(located(path, "", "INS row too long to write"));
      out << buf;
    }
  });
}

}  // namespace steadymap
