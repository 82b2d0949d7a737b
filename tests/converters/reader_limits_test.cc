// The sequence readers' limits: PCD headers and bodies checked before PCL allocates anything,
// VIEWPOINT poses, ascii rows; KITTI scans paired with times.txt / poses.txt by their number, pose
// and Tr rotation blocks, calib.txt keys; ins.csv values within what they can physically be; the
// ground-truth alignment silent on stderr. Each refusal names the file and the line or field.
#include <sys/resource.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>

#include "converters_test_util.h"
#include "steadymap/converters/gps.h"
#include "steadymap/converters/gt_alignment.h"
#include "steadymap/converters/ins.h"
#include "steadymap/converters/source.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;
using test::ScratchFiles;

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string u32(std::uint32_t v) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);
  return s;
}

/// Three points x y z intensity as float32 bytes.
std::string three_points() {
  const float v[12] = {10.0f, 2.0f, -1.5f, 0.25f, -3.0f, -4.0f, 0.5f, 0.5f, 0.0f, 7.0f, 1.0f, 0.0f};
  return std::string(reinterpret_cast<const char*>(v), sizeof v);
}

/// A PCD header of x y z intensity (float32), `points` points, line 9 the VIEWPOINT (or none).
std::string header(const std::string& data, std::uint64_t points = 3, const std::string& viewpoint = "VIEWPOINT 1 2 3 1 0 0 0\n") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\n" + viewpoint + "POINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

/// Peak resident memory of this process [bytes].
std::uint64_t peak_rss() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::uint64_t>(u.ru_maxrss) * 1024;
}

class PcdLimits : public ScratchFiles {
 protected:
  std::string pcd(const std::string& bytes) {
    const fs::path p = dir_ / "000000.pcd";
    write_bytes(p, bytes);
    return p.string();
  }
};

TEST_F(PcdLimits, EmptyAndGarbageFilesAreRefusedNamingTheFile) {
  const std::string empty = pcd("");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), empty + ": file size: expected a PCD file", "found an empty file");
  EXPECT_INPUT_ERROR(read_pcd_scan(empty), empty, "found an empty file");
  std::mt19937 rng(5000);
  std::string garbage(5000, '\0');
  for (char& c : garbage) c = static_cast<char>(rng() & 0xFF);
  const std::string path = pcd(garbage);
  EXPECT_INPUT_ERROR(open_source(dir_.string()), path + ": line ", "expected a PCD header line (VERSION, FIELDS");
  EXPECT_INPUT_ERROR(read_pcd_scan(path), path, "expected a PCD header line");
  // no newline in 64 KiB: not a header
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd("VERSION " + std::string(70000, '7'))), "header", "expected the DATA line within the first 65536 bytes");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\n")), "header", "found the end of the file after line 3");
}

TEST_F(PcdLimits, HeaderKeysAreCheckedOneByOne) {
  const std::string body = three_points();
  std::string twice = header("binary");
  twice.insert(twice.find("SIZE"), "FIELDS a b c d\n");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(twice + body)), "line 4", "expected FIELDS once, found it again (first on line 3)");
  std::string sizes = header("binary");
  sizes.replace(sizes.find("SIZE 4 4 4 4"), 12, "SIZE 4 4 4");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(sizes + body)), "line 4 (SIZE)", "expected 4 values (one per field of FIELDS), found 3");
  std::string half = header("binary");
  half.replace(half.find("SIZE 4 4 4 4"), 12, "SIZE 4 4 4 2");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(half + body)), "SIZE", "expected 4 or 8 bytes for the float field 'intensity', found 2");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("lzf") + body)), "line 11 (DATA)", "expected DATA ascii, binary or binary_compressed, found 'DATA lzf'");
  std::string organized = header("binary");
  organized.replace(organized.find("HEIGHT 1"), 8, "HEIGHT 2");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(organized + body)), "POINTS", "expected WIDTH × HEIGHT = 3 × 2 = 6 points, found 3");
  std::string count = header("binary");
  count.replace(count.find("COUNT 1 1 1 1"), 13, "COUNT 1 1 1 1000000");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(count + body)), "line 6 (COUNT)", "expected a field's count (a whole number in [0, 256]), found '1000000'");
}

TEST_F(PcdLimits, ClaimedSizesAreCheckedAgainstTheFileBeforeAllocating) {
  const std::uint64_t before = peak_rss();
  const std::string body = three_points();  // 48 bytes
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary_compressed") + u32(16) + u32(0x7FFFFFFF) + std::string(16, '\0'))),
                     "DATA binary_compressed, uncompressed size", "expected POINTS × point size = 3 × 16 = 48 bytes, found 2147483647");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary_compressed") + u32(0x7FFFFFFF) + u32(48) + std::string(16, '\0'))),
                     "DATA binary_compressed, compressed size", "expected at most the 16 bytes the file holds after the sizes, found 2147483647");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary_compressed") + u32(0) + u32(48))), "compressed size", "LZF expands at most 88-fold");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary_compressed") + "abc")), "DATA binary_compressed", "expected the compressed and uncompressed sizes");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary", 4000000000) + body)), "POINTS", "expected at most 16777216 points, found 4000000000");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary", 4) + body)), "POINTS",
                     "expected POINTS × point size = 4 × 16 = 64 bytes of binary points after the header, found 48 bytes");
  // the largest scan claimed by a 1 MB file: refused from the file size, not read
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(header("binary", kMaxScanPoints) + std::string(1 << 20, '\0'))), "POINTS", "found 1048576 bytes");
  EXPECT_LT(peak_rss() - before, std::uint64_t{256} << 20) << "a refused PCD allocated what its header claims";
}

TEST_F(PcdLimits, CorrectFilesOfEachEncodingStillRead) {
  PcdScan s;
  s.points = {{1.5f, 2.25f, -0.125f}, {-3.0f, 4.0f, 5.0f}};
  s.intensity = {10.0f, 20.0f};
  s.labels = {10, 252};
  s.viewpoint = Eigen::Translation3d(7.0, -8.0, 0.5) * Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ());
  for (const char* encoding : {"ascii", "binary", "binary_compressed"}) {
    const std::string path = (dir_ / (std::string(encoding) + ".pcd")).string();
    write_pcd_scan(path, s, encoding);
    const PcdScan r = read_pcd_scan(path);
    EXPECT_EQ(r.points, s.points) << encoding;
    EXPECT_EQ(r.intensity, s.intensity) << encoding;
    EXPECT_EQ(r.labels, s.labels) << encoding;
    EXPECT_TRUE(read_pcd_viewpoint(path).isApprox(s.viewpoint, 1e-6)) << encoding;
    EXPECT_TRUE(pcd_has_label_field(path)) << encoding;
  }
}

TEST_F(PcdLimits, ViewpointMustBeAPose) {
  const std::string body = three_points();
  EXPECT_INPUT_ERROR(read_pcd_viewpoint(pcd(header("binary", 3, "VIEWPOINT 1 2 3 nan 0 0 0\n") + body)), "line 9 (VIEWPOINT)",
                     "expected a finite number as qw (tx ty tz qw qx qy qz), found 'nan'");
  EXPECT_INPUT_ERROR(read_pcd_viewpoint(pcd(header("binary", 3, "VIEWPOINT 1 2 3 0 0 0 0\n") + body)), "line 9 (VIEWPOINT)",
                     "expected a unit quaternion qw qx qy qz (norm 1 within 0.001), found norm 0");
  EXPECT_INPUT_ERROR(read_pcd_viewpoint(pcd(header("binary", 3, "VIEWPOINT 1e308 2 3 1 0 0 0\n") + body)), "line 9 (VIEWPOINT)",
                     "expected a sensor position tx ty tz within 1e+08 m, found (1e+308, 2, 3)");
  EXPECT_INPUT_ERROR(read_pcd_viewpoint(pcd(header("binary", 3, "VIEWPOINT 1 2 3 1 0 0\n") + body)), "line 9 (VIEWPOINT)",
                     "expected 7 numbers tx ty tz qw qx qy qz, found 6");
  // a quaternion unit to its printed digits is normalised
  const Eigen::Isometry3d T = read_pcd_viewpoint(pcd(header("binary", 3, "VIEWPOINT 1 2 3 0.7071 0 0 0.7071\n") + body));
  EXPECT_TRUE(T.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_EQ(T.translation(), Eigen::Vector3d(1, 2, 3));
  // A position is kept to the printed digits (a UTM northing as a float would lose a metre).
  EXPECT_EQ(read_pcd_viewpoint(pcd(header("binary", 3, "VIEWPOINT 5735848.358 620057.41 0 1 0 0 0\n") + body)).translation().x(), 5735848.358);
}

TEST_F(PcdLimits, MissingViewpointIsRefusedUnlessTheTumFileGivesThePoses) {
  const std::string path = pcd(header("binary", 3, "") + three_points());
  EXPECT_INPUT_ERROR(open_source(dir_.string()), path + ": VIEWPOINT", "expected a VIEWPOINT line", "--poses FILE.tum");
  EXPECT_INPUT_ERROR(read_pcd_viewpoint(path), path, "found none");
  SourceOptions o;
  o.poses_tum = file("poses.tum", "5.0 1 2 3 0 0 0 1\n");
  const std::unique_ptr<Source> s = open_source(dir_.string(), o);
  EXPECT_EQ(s->stamps(), std::vector<Timestamp>{5000000});
  EXPECT_TRUE(s->ground_truth({}).trajectory.T_world_sensor(5000000).translation().isApprox(Eigen::Vector3d(1, -2, -3), 1e-12));
  EXPECT_EQ(s->read_scan(5000000).points_sensor[1], Eigen::Vector3f(-3.0f, 4.0f, -0.5f));
}

TEST_F(PcdLimits, AsciiRowsMustHoldOneNumberPerField) {
  const std::string h = header("ascii");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(h + "10 2 -1.5 0.25\n-3 -4\n0 7 1 0\n")), "line 13", "expected 4 values (FIELDS x y z intensity), found 2");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(h + "10 2 -1.5 0.25\n-3 -4 abc 0.5\n0 7 1 0\n")), "line 13, field 'z'", "expected a number, found 'abc'");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(h + "10 2 -1.5 0.25\n0 7 1 0\n")), "DATA ascii", "expected POINTS = 3 rows of points, found 2");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(h + "1 2 3 4\n1 2 3 4\n1 2 3 4\n1 2 3 4\n")), "line 15", "expected POINTS = 3 rows of points, found more");
  std::string labelled = h;
  labelled.replace(labelled.find("FIELDS x y z intensity"), 22, "FIELDS x y z label");
  labelled.replace(labelled.find("TYPE F F F F"), 12, "TYPE F F F U");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(labelled + "1 2 3 4\n1 2 3 4294967296\n1 2 3 4\n")), "line 13, field 'label'",
                     "expected a whole number of 4 bytes, unsigned, found '4294967296'");
  EXPECT_INPUT_ERROR(read_pcd_scan(pcd(labelled + "1 2 3 4\n1 2 3 -1\n1 2 3 4\n")), "line 13, field 'label'", "found '-1'");
  // blank lines and \r\n line ends are fine; the values are PCL's
  const PcdScan s = read_pcd_scan(pcd(labelled + "1 2 3 4\r\n\n-3 -4 0.5 4294967295\r\n0 7 1 0\n"));
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[1], Eigen::Vector3f(-3.0f, -4.0f, 0.5f));
  EXPECT_EQ(s.labels, (std::vector<std::uint32_t>{4, 4294967295u, 0}));
}

// ---- KITTI ----

void write_kitti_bin(const fs::path& path) {
  const std::string b = three_points();
  write_bytes(path, b);
}

/// A KITTI sequence of scans `names` (velodyne/<name>.bin), times.txt and poses.txt with a line each, Tr = I.
class KittiLimits : public ScratchFiles {
 protected:
  void sequence(const std::vector<std::string>& names, bool with_times = true, bool with_poses = true) {
    fs::remove_all(dir_ / "velodyne");
    fs::create_directories(dir_ / "velodyne");
    std::string times, poses;
    for (std::size_t i = 0; i < names.size(); ++i) {
      write_kitti_bin(dir_ / "velodyne" / (names[i] + ".bin"));
      times += std::to_string(0.1 * static_cast<double>(i)) + "\n";
      poses += "1 0 0 " + std::to_string(i) + " 0 1 0 0 0 0 1 0\n";
    }
    fs::remove(dir_ / "times.txt");
    fs::remove(dir_ / "poses.txt");
    if (with_times) file("times.txt", times);
    if (with_poses) file("poses.txt", poses);
    file("calib.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  }
};

TEST_F(KittiLimits, AGapInTheScanNumbersIsRefusedNamingTheScan) {
  sequence({"000000", "000001", "000003"});
  const std::string scan = (dir_ / "velodyne" / "000003.bin").string();
  EXPECT_INPUT_ERROR(open_source(dir_.string()), scan + ": scan number: expected scan 000002 next", "000002.bin is missing", "times.txt",
                     "poses.txt");
  sequence({"000000", "000001", "000003"}, /*with_times=*/false);
  EXPECT_INPUT_ERROR(open_source(dir_.string()), scan, "expected scan 000002 next", "poses.txt");
  sequence({"000001", "000002"}, true, false);  // the first scan must be 000000: scan n is line n + 1
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "000001.bin: scan number: expected scan 000000 next", "line n + 1 of times.txt");
  sequence({"000000", "scan"});
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "scan.bin: scan number", "expected a scan named by its number", "found 'scan.bin'");
  sequence({"0", "000001"});  // unpadded names count by their number
  EXPECT_EQ(open_source(dir_.string())->stamps().size(), 2u);
  // nothing paired by line (no times.txt, no poses.txt): any numbering, scans 0.1 s apart in order
  sequence({"000720", "001500"}, false, false);
  EXPECT_EQ(open_source(dir_.string())->stamps(), (std::vector<Timestamp>{0, 100000}));
}

TEST_F(KittiLimits, ACorrectSequenceReadsTheSamePoses) {
  sequence({"000000", "000001", "000002"});
  // line 3: the camera turned 90° about its z axis, at (1, 2, 3); Tr = I, so T_world_sensor = F·P·F
  file("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n0 -1 0 1 1 0 0 2 0 0 1 3\n");
  const std::unique_ptr<Source> s = open_source(dir_.string());
  ASSERT_EQ(s->stamps(), (std::vector<Timestamp>{0, 100000, 200000}));
  const Eigen::Isometry3d T = s->ground_truth({}).trajectory.T_world_sensor(200000);
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1, -2, -3), 1e-12)) << T.translation().transpose();
  Eigen::Matrix3d R;
  R << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // F·Rz(90°)·F = Rz(−90°)
  EXPECT_TRUE(T.linear().isApprox(R, 1e-12)) << T.linear();
  EXPECT_TRUE(s->ground_truth({}).trajectory.T_world_sensor(100000).translation().isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
}

TEST_F(KittiLimits, PoseRotationBlocksMustBeRotations) {
  const std::string one = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  EXPECT_INPUT_ERROR(read_kitti_poses(file("scaled.txt", one + "2 0 0 1 0 2 0 0 0 0 2 0\n")), "scaled.txt: line 2",
                     "expected a pose with a rotation block (RᵀR = I and det R = +1 within 0.0001), found max |RᵀR − I| = 3, det R = 8");
  EXPECT_INPUT_ERROR(read_kitti_poses(file("mirror.txt", "1 0 0 0 0 1 0 0 0 0 -1 0\n")), "mirror.txt: line 1", "max |RᵀR − I| = 0, det R = -1");
  EXPECT_INPUT_ERROR(read_kitti_poses(file("shear.txt", "1 0.01 0 0 0 1 0 0 0 0 1 0\n")), "shear.txt: line 1", "max |RᵀR − I| = 0.01");
  EXPECT_INPUT_ERROR(read_kitti_poses(file("far.txt", "1 0 0 1e308 0 1 0 0 0 0 1 0\n")), "far.txt: line 1",
                     "expected a pose with a translation within 1e+08 m, found 1e+308 m");
  // a rotation printed to 6 significant digits is one
  const std::vector<Eigen::Isometry3d> P = read_kitti_poses(file("six.txt", "0.866025 -0.5 0 4 0.5 0.866025 0 5 0 0 1 6\n"));
  ASSERT_EQ(P.size(), 1u);
  EXPECT_NEAR(P[0].linear()(0, 0), 0.866025, 1e-15);
}

TEST_F(KittiLimits, CalibKeysOnceAndTrARigidTransform) {
  const std::string tr = "Tr: 1 0 0 0.5 0 1 0 0 0 0 1 0\n";
  EXPECT_INPUT_ERROR(read_kitti_calib_tr(file("twice.txt", tr + "Tr: 0 -1 0 0 1 0 0 0 0 0 1 0\n")), "twice.txt: line 2, key 'Tr'",
                     "expected each key once, found it again (first on line 1)");
  EXPECT_INPUT_ERROR(read_kitti_calib_tr(file("p0.txt", "P0: 1 2\n" + tr + "P0: 3 4\n")), "p0.txt: line 3, key 'P0'", "first on line 1");
  EXPECT_INPUT_ERROR(read_kitti_calib_tr(file("singular.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 0 0 0 0 0 0 0 0 0 0 0 0\n")),
                     "singular.txt: line 2, key 'Tr'", "expected the lidar → camera 0 transform Tr with a rotation block", "det R = 0");
  const Eigen::Isometry3d T = read_kitti_calib_tr(file("calib.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n" + tr + "Tr_imu_velo: 1 2 3\n"));
  EXPECT_EQ(T.translation(), Eigen::Vector3d(0.5, 0, 0));
  // through the source: the singular Tr named, not a non-finite point later
  sequence({"000000", "000001"});
  file("calib.txt", "Tr: 0 0 0 0 0 0 0 0 0 0 0 0\n");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "calib.txt: line 1, key 'Tr'", "rotation block");
}

TEST_F(KittiLimits, TimesBeyondAnyClockAreRefused) {
  EXPECT_INPUT_ERROR(read_kitti_times(file("times.txt", "0\n1e308\n")), "times.txt: line 2", "expected a scan time in seconds, |value| ≤ 1e+11, found 1e+308");
  EXPECT_EQ(read_kitti_times(file("times.txt", "0\n1.5\n")), (std::vector<Timestamp>{0, 1500000}));
}

// ---- ins.csv ----

const char* kInsHeader =
    "timestamp,ins_status,latitude,longitude,altitude,northing,easting,down,utm_zone,velocity_north,velocity_east,"
    "velocity_down,roll,pitch,yaw\n";

std::string ins_row(const std::string& latitude, const std::string& northing, const std::string& v_north = "0.35") {
  return "0001547213094015673,INS_SOLUTION_GOOD," + latitude + ",-1.260381,114.696263," + northing + ",620057.410348,-114.696263,30U," + v_north +
         ",-0.028782,0.011870,0.034337,-0.018738,0.047108\n";
}

TEST_F(ScratchFiles, InsValuesBeyondWhatTheyCanBeAreRefusedNamingLineAndColumn) {
  EXPECT_INPUT_ERROR(read_ins_csv(file("north.csv", kInsHeader + ins_row("51.76", "1e308"))), "north.csv: line 2, column 'northing'",
                     "expected a UTM northing in metres, |value| ≤ 1e+08, found 1e+308");
  EXPECT_INPUT_ERROR(read_ins_csv(file("lat.csv", kInsHeader + ins_row("91", "5735848.36"))), "lat.csv: line 2, column 'latitude'",
                     "expected a latitude in degrees, |value| ≤ 90, found 91");
  EXPECT_INPUT_ERROR(read_ins_csv(file("speed.csv", kInsHeader + ins_row("51.76", "5735848.36", "3e5"))), "speed.csv: line 2, column 'velocity_north'",
                     "expected a velocity in m/s, |value| ≤ 1000, found 300000");
  const InsLog log = read_ins_csv(file("ok.csv", kInsHeader + ins_row("-89.5", "9999999.5")));
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_EQ(log.records[0].northing, 9999999.5);
  EXPECT_EQ(log.records[0].latitude, -89.5);
}

TEST_F(ScratchFiles, GpsValuesBeyondWhatTheyCanBeAreRefusedNamingLineAndColumn) {
  const std::string header =
      "timestamp,num_satellites,latitude,longitude,altitude,latitude_sigma,longitude_sigma,altitude_sigma,northing,easting,"
      "down,utm_zone\n";
  auto row = [](const std::string& northing) {
    return "0001547131010502681,7,51.762042,-1.262751,65.176138,0.766980,0.683444,0.955170," + northing +
           ",619890.113928,-65.176138,30U\n";
  };
  EXPECT_INPUT_ERROR(read_gps_csv(file("north.csv", header + row("1e308"))), "north.csv: line 2, column 'northing'",
                     "expected a UTM northing in metres, |value| ≤ 1e+08, found 1e+308");
  const std::vector<GpsRecord> fixes = read_gps_csv(file("ok.csv", header + row("5736000.133896")));
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(fixes[0].northing, 5736000.133896);
}

// ---- the ground-truth alignment ----

TEST(GtAlignmentLog, CeresPrintsNothingEvenWhenItFails) {
  std::vector<AlignmentPair> pairs;
  for (int i = 0; i < 9; ++i) pairs.push_back({1000000 + 250000 * i, Eigen::Vector2d(0.25 * i, 0.0), Eigen::Vector2d(i == 4 ? 1e308 : 0.25 * i, 0.0), 0.0});
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const AlignmentResult r = fit_se2_ceres(pairs, AlignmentOptions{});
  const std::string out = ::testing::internal::GetCapturedStdout(), err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("FAILURE"), std::string::npos) << r.message;  // the reason is in the result
  EXPECT_EQ(err, "");
  EXPECT_EQ(out, "");
}

}  // namespace
}  // namespace steadymap
