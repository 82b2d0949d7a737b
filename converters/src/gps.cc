#include "steadymap/converters/gps.h"

#include <cstdio>
#include <ostream>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {
namespace {

GpsRecord parse_row(const detail::CsvReader& csv, const detail::CsvRow& row) {
  GpsRecord r;
  r.stamp_us = row.integer(0);
  const std::int64_t satellites = row.integer(1);
  r.latitude = row.bounded(2, 90.0, "a latitude in degrees");
  r.longitude = row.bounded(3, 180.0, "a longitude in degrees");
  r.altitude = row.bounded(4, detail::kMaxCoordinate_m, "an altitude in metres");
  r.latitude_sigma = row.bounded(5, detail::kMaxCoordinate_m, "a standard deviation in metres");
  r.longitude_sigma = row.bounded(6, detail::kMaxCoordinate_m, "a standard deviation in metres");
  r.altitude_sigma = row.bounded(7, detail::kMaxCoordinate_m, "a standard deviation in metres");
  r.northing = row.bounded(8, detail::kMaxCoordinate_m, "a UTM northing in metres");
  r.easting = row.bounded(9, detail::kMaxCoordinate_m, "a UTM easting in metres");
  r.down = row.bounded(10, detail::kMaxCoordinate_m, "a down coordinate in metres");
  r.utm_zone = row.text(11);
  if (satellites < 0 || satellites > 1000 || r.latitude_sigma < 0 || r.longitude_sigma < 0 || r.altitude_sigma < 0) {
    throw InputError(located(csv.lines().path(), csv.lines().where(),
                             "expected a satellite count in [0, 1000] and sigmas ≥ 0, found " +
                                 std::to_string(satellites) + " satellites, sigmas " +
                                 std::to_string(r.latitude_sigma) + " " + std::to_string(r.longitude_sigma) + " " +
                                 std::to_string(r.altitude_sigma)));
  }
  r.num_satellites = static_cast<int>(satellites);
  return r;
}

}  // namespace

const std::vector<std::string>& gps_csv_header() {
  static const std::vector<std::string> header = {
      "timestamp",       "num_satellites", "latitude", "longitude", "altitude", "latitude_sigma",
      "longitude_sigma", "altitude_sigma", "northing", "easting",   "down",     "utm_zone"};
  return header;
}

std::vector<GpsRecord> read_gps_csv(const std::string& path) {
  detail::CsvReader csv(path, "GPS file (gps.csv)", gps_csv_header());
  std::vector<GpsRecord> out;
  detail::CsvRow row;
  while (csv.next(&row)) {
    GpsRecord r = parse_row(csv, row);
    detail::check_increasing(path, csv.lines().where(), out.empty() ? 0 : out.back().stamp_us, r.stamp_us,
                             !out.empty());
    out.push_back(std::move(r));
  }
  if (out.empty()) throw InputError(located(path, "", "expected at least one GPS row after the header, found none"));
  return out;
}

void write_gps_csv(const std::string& path, const std::vector<GpsRecord>& records) {
  write_text_atomically(path, [&](std::ostream& out) {
    const auto& h = gps_csv_header();
    for (std::size_t i = 0; i < h.size(); ++i) out << (i ? "," : "") << h[i];
    out << '\n';
    char buf[512];
    for (const GpsRecord& r : records) {
      const int len = std::snprintf(buf, sizeof buf, "%019lld,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s\n",
                                    static_cast<long long>(r.stamp_us), r.num_satellites, r.latitude, r.longitude,
                                    r.altitude, r.latitude_sigma, r.longitude_sigma, r.altitude_sigma, r.northing,
                                    r.easting, r.down, r.utm_zone.c_str());
      if (len < 0 || len >= static_cast<int>(sizeof buf))
        throw InputError(located(path, "", "GPS row too long to write"));
      out << buf;
    }
  });
}

}  // namespace steadymap
