// The text readers: known answers on real and hand-written rows, and a broken-file corpus with
// the specific error each must give.
#include <cstring>

#include "converters_test_util.h"
#include "steadymap/converters/extrinsics.h"
#include "steadymap/converters/gps.h"
#include "steadymap/converters/ins.h"
#include "steadymap/converters/timestamps.h"
#include "steadymap/converters/vo.h"

namespace steadymap {
namespace {

const char* kInsHeader =
    "timestamp,ins_status,latitude,longitude,altitude,northing,easting,down,utm_zone,velocity_north,velocity_east,"
    "velocity_down,roll,pitch,yaw\n";
const char* kInsRow =  // CONVENTIONS §1.4
    "0001547213094015673,INS_SOLUTION_GOOD,51.760642,-1.260381,114.696263,5735848.358489,620057.410348,-114.696263,"
    "30U,0.352838,-0.028782,0.011870,0.034337,-0.018738,0.047108\n";
const char* kGpsHeader =
    "timestamp,num_satellites,latitude,longitude,altitude,latitude_sigma,longitude_sigma,altitude_sigma,northing,"
    "easting,down,utm_zone\n";

class Files : public test::ScratchFiles {};

TEST_F(Files, TimestampsKnownAnswer) {
  const auto frames = read_timestamps(test::robotcar_sample() + "/velodyne_left.timestamps");
  ASSERT_EQ(frames.size(), 65u);
  EXPECT_EQ(frames.front().stamp_us, 1547131046710002);
  EXPECT_EQ(frames.back().stamp_us, 1547131058896739);
  EXPECT_EQ(frames.front().chunk, 1);
  const auto padded = read_timestamps(file("padded.timestamps", "0000000000000010 0\n0000000000000011 2\r\n"));
  EXPECT_EQ(padded[0].stamp_us, 10);  // base 10, never octal
  EXPECT_EQ(padded[1].chunk, 2);
  write_timestamps((dir_ / "out.timestamps").string(), frames);
  EXPECT_EQ(read_timestamps((dir_ / "out.timestamps").string()).back().stamp_us, frames.back().stamp_us);
}

TEST_F(Files, TimestampsBroken) {
  EXPECT_INPUT_ERROR(read_timestamps(file("a", "")), "expected at least one '<unix_us> <chunk>' line, found none");
  EXPECT_INPUT_ERROR(read_timestamps(file("b", "100 1\n100 1\n")), "b: line 2", "duplicate time stamp",
                     "after 100, found 100");
  EXPECT_INPUT_ERROR(read_timestamps(file("c", "100 1\n99 1\n")), "line 2", "non-monotonic", "found 99");
  EXPECT_INPUT_ERROR(read_timestamps(file("d", "100\n")), "line 1", "two base-10 integers", "found '100'");
  EXPECT_INPUT_ERROR(read_timestamps(file("e", "100 1\n1x0 1\n")), "line 2", "found '1x0 1'");
  EXPECT_INPUT_ERROR(read_timestamps(file("f", "100 1\n\n200 1\n")), "line 2", "empty line");
  EXPECT_INPUT_ERROR(read_timestamps(file("g", "100 -1\n")), "chunk ≥ 0");
  EXPECT_INPUT_ERROR(read_timestamps((dir_ / "missing").string()), "missing", "cannot open timestamps file");
}

TEST_F(Files, InsKnownAnswer) {
  const InsLog log = read_ins_csv(file("ins.csv", std::string(kInsHeader) + kInsRow +
                                                      "0001547213094035673,INS_ALIGNING,51.7,-1.2,114.7,5735848.4,"
                                                      "620057.4,-114.7,30U,0,0,0,0.03,-0.02,0.05\n"));
  ASSERT_EQ(log.records.size(), 2u);
  const InsRecord& r = log.records[0];
  EXPECT_EQ(r.stamp_us, 1547213094015673);  // the zero-padded 19-char field, base 10
  EXPECT_TRUE(r.good);
  EXPECT_EQ(r.status, "INS_SOLUTION_GOOD");
  EXPECT_DOUBLE_EQ(r.northing, 5735848.358489);
  EXPECT_DOUBLE_EQ(r.easting, 620057.410348);
  EXPECT_DOUBLE_EQ(r.down, -114.696263);
  EXPECT_EQ(r.utm_zone, "30U");
  EXPECT_DOUBLE_EQ(r.v_east, -0.028782);
  EXPECT_DOUBLE_EQ(r.yaw, 0.047108);
  EXPECT_FALSE(log.records[1].good);
  EXPECT_EQ(log.not_good, 1u);
  write_ins_csv((dir_ / "out.csv").string(), log.records);
  const std::vector<char> bytes = test::read_bytes(dir_ / "out.csv");
  const std::string written(bytes.begin(), bytes.end());
  EXPECT_EQ(written.substr(0, std::strlen(kInsHeader) + std::strlen(kInsRow)), std::string(kInsHeader) + kInsRow);
}

TEST_F(Files, InsBroken) {
  const std::string h = kInsHeader;
  const std::string row = kInsRow;
  EXPECT_INPUT_ERROR(read_ins_csv(file("empty.csv", "")), "empty.csv: line 1", "expected the header",
                     "found an empty file");
  EXPECT_INPUT_ERROR(read_ins_csv(file("header.csv", "timestamp,ins_status\n" + row)), "line 1",
                     "found 'timestamp,ins_status'");
  EXPECT_INPUT_ERROR(read_ins_csv(file("none.csv", h)), "expected at least one INS row");
  EXPECT_INPUT_ERROR(read_ins_csv(file("short.csv", h + row.substr(0, 60) + "\n")), "line 2",
                     "expected 15 comma-separated fields, found 5");
  std::string nan_row = row;
  nan_row.replace(nan_row.find("5735848.358489"), 14, "nan");
  EXPECT_INPUT_ERROR(read_ins_csv(file("nan.csv", h + nan_row)), "line 2, column 'northing'",
                     "expected a finite number, found 'nan'");
  std::string inf_row = row;
  inf_row.replace(inf_row.find("0.047108"), 8, "-inf");
  EXPECT_INPUT_ERROR(read_ins_csv(file("inf.csv", h + inf_row)), "column 'yaw'", "found '-inf'");
  std::string garbage = row;
  garbage.replace(garbage.find("620057.410348"), 13, "620057.4x");
  EXPECT_INPUT_ERROR(read_ins_csv(file("garbage.csv", h + garbage)), "column 'easting'", "found '620057.4x'");
  std::string bad_stamp = row;
  bad_stamp.replace(0, 19, "0x01547213094015673");
  EXPECT_INPUT_ERROR(read_ins_csv(file("stamp.csv", h + bad_stamp)), "column 'timestamp'", "a base-10 integer");
  EXPECT_INPUT_ERROR(read_ins_csv(file("dup.csv", h + row + row)), "line 3", "duplicate time stamp");
  std::string earlier = row;
  earlier.replace(0, 19, "0001547213094015000");
  EXPECT_INPUT_ERROR(read_ins_csv(file("order.csv", h + row + earlier)), "line 3", "non-monotonic",
                     "found 1547213094015000");
  std::string no_status = row;
  no_status.replace(no_status.find("INS_SOLUTION_GOOD"), 17, "");
  EXPECT_INPUT_ERROR(read_ins_csv(file("status.csv", h + no_status)), "column 'ins_status'", "a non-empty value");
  std::string degrees = row;
  degrees.replace(degrees.find("0.047108"), 8, "47.108");
  EXPECT_INPUT_ERROR(read_ins_csv(file("degrees.csv", h + degrees)), "line 2", "radians", "found 47.108");
}

TEST_F(Files, GpsRealSample) {
  const auto fixes = read_gps_csv(test::robotcar_sample() + "/gps/gps.csv");
  ASSERT_EQ(fixes.size(), 2833u);
  EXPECT_EQ(fixes.front().stamp_us, 1547131010502681);  // "0001547131010502681"
  EXPECT_EQ(fixes.front().num_satellites, 7);
  EXPECT_DOUBLE_EQ(fixes.front().northing, 5736000.133896);
  EXPECT_DOUBLE_EQ(fixes.front().altitude_sigma, 0.955170);
  EXPECT_EQ(fixes.back().utm_zone, "30U");
  write_gps_csv((dir_ / "gps.csv").string(), fixes);
  EXPECT_EQ(test::read_bytes(dir_ / "gps.csv"), test::read_bytes(test::robotcar_sample() + "/gps/gps.csv"));
}

TEST_F(Files, GpsBroken) {
  const std::string h = kGpsHeader;
  const std::string row =
      "0001547131010502681,7,51.762042,-1.262751,65.176138,0.766980,0.683444,0.955170,5736000.133896,619890.113928,-65."
      "176138,30U\n";
  EXPECT_INPUT_ERROR(read_gps_csv(file("cols.csv", h + "0001547131010502681,7,51.76\n")), "line 2",
                     "expected 12 comma-separated fields, found 3");
  EXPECT_INPUT_ERROR(read_gps_csv(file("dup.csv", h + row + row)), "line 3", "duplicate time stamp");
  std::string sats = row;
  sats.replace(20, 1, "-3");
  EXPECT_INPUT_ERROR(read_gps_csv(file("sats.csv", h + sats)), "line 2", "satellite count", "found -3 satellites");
  std::string nan_row = row;
  nan_row.replace(nan_row.find("65.176138"), 9, "NaN");
  EXPECT_INPUT_ERROR(read_gps_csv(file("nan.csv", h + nan_row)), "column 'altitude'", "found 'NaN'");
  EXPECT_INPUT_ERROR(read_gps_csv(file("ins_header.csv", std::string(kInsHeader) + row)), "line 1",
                     "expected the header 'timestamp,num_satellites");
}

TEST_F(Files, VoKnownAnswerAndChain) {
  const std::string h = "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw\n";
  const auto rows = read_vo_csv(file("vo.csv", h + "200,100,1,0,0,0,0,0.5\n300,200,1,0,0,0,0,0\n"));
  const Trajectory T = chain_vo(rows);
  ASSERT_EQ(T.size(), 3u);
  EXPECT_EQ(T.first_stamp(), 100);
  EXPECT_NEAR(T.poses()[2].T_world_body.translation().x(), 1 + std::cos(0.5), 1e-12);
  EXPECT_NEAR(T.poses()[2].T_world_body.translation().y(), std::sin(0.5), 1e-12);
  EXPECT_INPUT_ERROR(read_vo_csv(file("chain.csv", h + "200,100,1,0,0,0,0,0\n300,250,1,0,0,0,0,0\n")), "line 3",
                     "broken odometry chain", "source_timestamp 200, found 250");
  EXPECT_INPUT_ERROR(read_vo_csv(file("order.csv", h + "100,200,1,0,0,0,0,0\n")), "line 2",
                     "source stamp after the destination");
  EXPECT_INPUT_ERROR(read_vo_csv(file("cols.csv", h + "200,100,1,0,0\n")),
                     "expected 8 comma-separated fields, found 5");
}

TEST_F(Files, ExtrinsicsKnownAnswer) {
  const std::string dir = test::shared_data("robotcar_sdk_extrinsics/extrinsics").string();
  const Eigen::Isometry3d T = read_extrinsics(dir + "/radar.txt");
  EXPECT_TRUE(T.isApprox(se3_from_xyzrpy(-0.71813, 0.12, -0.54479, 0, 0.05, 0), 1e-12));
  const Extrinsics from_files = read_extrinsics_dir(dir);
  const Extrinsics built_in = sdk_extrinsics();
  EXPECT_TRUE(from_files.T_stereo_velo_left.isApprox(built_in.T_stereo_velo_left, 1e-12));
  EXPECT_TRUE(from_files.T_stereo_ins.isApprox(built_in.T_stereo_ins, 1e-12));
  EXPECT_TRUE(from_files.T_stereo_radar.isApprox(built_in.T_stereo_radar, 1e-12));
  // The Velodyne faces backwards (yaw ≈ −π) and sits left of and above the radar.
  const Eigen::Isometry3d T_radar_velo = built_in.T_radar_velo();
  EXPECT_LT(T_radar_velo.linear()(0, 0), -0.99);
  EXPECT_TRUE(T_radar_velo.isApprox(built_in.T_stereo_radar.inverse() * built_in.T_stereo_velo_left));
  EXPECT_TRUE(built_in.T_ins_velo().isApprox(built_in.T_ins_radar() * T_radar_velo, 1e-12));
}

TEST_F(Files, ExtrinsicsBroken) {
  EXPECT_INPUT_ERROR(read_extrinsics(file("five.txt", "1 2 3 4 5\n")), "five.txt: line 1", "expected 6 numbers",
                     "found 5");
  EXPECT_INPUT_ERROR(read_extrinsics(file("garbage.txt", "1 2 3 a 5 6\n")), "found 'a'");
  EXPECT_INPUT_ERROR(read_extrinsics(file("nan.txt", "1 2 3 nan 5 6\n")), "found 'nan'");
  EXPECT_INPUT_ERROR(read_extrinsics(file("two.txt", "1 2 3 0 0 0\n1 2 3 0 0 0\n")), "line 2", "found a second line");
  EXPECT_INPUT_ERROR(read_extrinsics(file("deg.txt", "0 0 0 0 0 180\n")), "radians", "found 180");
  EXPECT_INPUT_ERROR(read_extrinsics_dir((dir_ / "nowhere").string()), "nowhere", "expected an extrinsics folder");
  std::filesystem::create_directories(dir_ / "partial");
  test::write_text(dir_ / "partial/velodyne_left.txt", "0 0 0 0 0 0\n");
  EXPECT_INPUT_ERROR(read_extrinsics_dir((dir_ / "partial").string()), "partial/ins.txt",
                     "cannot open extrinsics file");
}

TEST_F(Files, ExtrinsicsLookupOrder) {
  const std::string sdk = test::shared_data("robotcar_sdk_extrinsics/extrinsics").string();
  EXPECT_EQ(load_extrinsics(dir_.string(), "").source, "built-in SDK values");
  EXPECT_EQ(load_extrinsics(dir_.string(), sdk).source, sdk);
  std::filesystem::create_directories(dir_ / "extrinsics");
  for (const char* name : {"velodyne_left.txt", "ins.txt", "radar.txt"})
    test::write_text(dir_ / "extrinsics" / name, "1 0 0 0 0 0\n");
  const Extrinsics own = load_extrinsics(dir_.string(), "");
  EXPECT_EQ(own.source, (dir_ / "extrinsics").string());
  EXPECT_EQ(own.T_stereo_radar.translation().x(), 1.0);
  EXPECT_EQ(load_extrinsics(dir_.string(), sdk).source, sdk);  // --extrinsics wins
  EXPECT_INPUT_ERROR(load_extrinsics(dir_.string(), (dir_ / "typo").string()), "typo", "expected an extrinsics folder");
}

}  // namespace
}  // namespace steadymap
