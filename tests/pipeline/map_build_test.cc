// End to end on simulated data (the tiny preset, cut to one 15 s traversal) and the real RobotCar
// sample: static vs baseline maps against the simulator's truth, kill-and-resume, thread count.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/sensor_trajectory.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/exclusive_lock.h"
#include "steadymap/ndt_om/map_builder.h"
#include "steadymap/pipeline/auto_label_score.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/checkpoint.h"
#include "steadymap/pipeline/map_build.h"
#include "steadymap/pipeline/localize_job.h"
#include "steadymap/pipeline/localize_method.h"
#include "steadymap/pipeline/partition_score.h"
#include "steadymap/pipeline/scan_preparer.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/simulate.h"
#include "test_util.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;

/// One traversal of the tiny preset, 15 s long, generated once and shared by the tests of this
/// file (each runs in its own process under ctest): written aside and renamed into place.
std::string tiny_traversal() {
  const fs::path root = fs::path(STEADYMAP_BINARY_DIR) / "test_scratch" / "mapper_tiny_15s";
  if (!fs::exists(root / "done")) {
    const fs::path tmp = root.string() + ".tmp-" + std::to_string(::getpid());
    fs::remove_all(tmp);
    sim::SimulationConfig c = sim::preset_config("tiny");
    sim::set_days(&c, 1);
    c.raw_png = false;
    c.ego.max_duration = 15.0;
    c.threads = 2;
    sim::simulate(c, tmp.string());
    test::write_text(tmp / "done", "");
    std::error_code ec;
    fs::rename(tmp, root, ec);  // another process may have won the race: then use its copy
    if (ec) fs::remove_all(tmp);
  }
  for (const auto& e : fs::directory_iterator(root)) {
    if (e.is_directory()) return e.path().string();
  }
  throw std::runtime_error("no traversal in " + root.string());
}

BuildOptions options(const std::string& traversal, const std::string& output, ClassSet classes) {
  BuildOptions o;
  o.traversals = {traversal};
  o.output = output;
  o.map_classes = classes;
  o.config.map.num_threads = 1;
  return o;
}

std::vector<Submap> read_all(const std::string& path) {
  const ArchiveReader r(path);
  std::vector<Submap> out;
  for (const SubmapInfo& s : r.index()) out.push_back(r.load_submap(s.key));
  return out;
}

void expect_same_cells(const std::string& a, const std::string& b) {
  const std::vector<Submap> sa = read_all(a), sb = read_all(b);
  ASSERT_EQ(sa.size(), sb.size());
  std::size_t cells = 0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa[i].key, sb[i].key);
    ASSERT_EQ(sa[i].keys, sb[i].keys) << "submap " << submap_group_name(sa[i].key);
    for (std::size_t j = 0; j < sa[i].cells.size(); ++j) ASSERT_EQ(sa[i].cells[j], sb[i].cells[j]) << "cell " << j;
    cells += sa[i].cells.size();
  }
  EXPECT_GT(cells, 1000u);
}

/// Per cell, over the whole traversal (points placed exactly as the build places them): the
/// truth classes (S, E, D) of its points, and how many semi-static or dynamic points carry a
/// static label (the label noise a static map cannot avoid).
struct CellTruth {
  std::array<std::uint64_t, 3> cls{};
  std::uint64_t nonstatic_labelled_static = 0, static_labelled_static = 0;
  bool nonstatic() const { return cls[1] + cls[2] > cls[0]; }
  /// What a static map fuses here (static-labelled points) is mostly semi-static or dynamic.
  bool nonstatic_in_static_map() const { return nonstatic_labelled_static > static_labelled_static; }
};

std::map<CellKey, CellTruth> truth_per_cell(const BuildOptions& o, double* noise_rate) {
  const build::Plan plan = build::make_plan(o);
  MapperConfig c = o.config;
  c.partition.semantic_filter = c.partition.dynamic_filter = false;
  const LabelTable table = LabelTable::semantickitti();
  build::ScanPreparer prep(plan, c, table);
  std::map<CellKey, CellTruth> cells;
  const build::TraversalPlan& t = plan.traversals.front();
  std::uint64_t nonstatic = 0, mislabelled = 0;
  build::PreparedScan ps;
  for (std::uint64_t g = 0; g < plan.total_scans; ++g) {
    prep.prepare(g, false, &ps);
    const std::vector<char> truth = test::read_bytes(t.dir + "/truth/velodyne_left/" + std::to_string(ps.stamp_us) + ".truth");
    EXPECT_EQ(truth.size(), 3 * ps.scan.points_world.size());
    EXPECT_EQ(ps.labels.size(), ps.scan.points_world.size());
    for (std::size_t i = 0; i < ps.scan.points_world.size(); ++i) {
      CellTruth& cell = cells[cell_key_of(ps.scan.points_world[i], o.config.map.voxel_size)];
      const int cls = truth[3 * i];
      const bool labelled_static = table.class_of(ps.labels[i]) == DynamicClass::kStatic;
      ++cell.cls[cls];
      if (cls == 0) {
        cell.static_labelled_static += labelled_static;
        continue;
      }
      ++nonstatic;
      cell.nonstatic_labelled_static += labelled_static;
      mislabelled += labelled_static;
    }
  }
  *noise_rate = static_cast<double>(mislabelled) / nonstatic;
  return cells;
}

TEST(MapBuild, StaticMapKeepsSemiStaticOutAndBaselineKeepsTheParkedCars) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_static_vs_baseline");
  BuildOptions base = options(trav, (dir / "baseline.h5").string(), ClassSet::all());
  BuildOptions stat = options(trav, (dir / "static.h5").string(), ClassSet::static_only());
  base.poses = stat.poses = PoseSource::kTruth;  // cells line up with the truth placement below
  build_map(base);
  build_map(stat);
  double noise = 0.0;
  const std::map<CellKey, CellTruth> truth = truth_per_cell(base, &noise);
  const auto occupied = [&](const std::string& path) {  // cells with a Gaussian (n ≥ 5, log-odds > 0)
    std::map<CellKey, NdtCell> out;
    for (const Submap& s : read_all(path)) {
      for (std::size_t i = 0; i < s.keys.size(); ++i) {
        if (s.cells[i].n >= 5 && s.cells[i].log_odds > 0.0f) out.emplace(s.keys[i], s.cells[i]);
      }
    }
    return out;
  };
  const std::map<CellKey, NdtCell> b = occupied(base.output), s = occupied(stat.output);
  // Baseline: the parked cars of the day (cells where semi-static points dominate, well seen).
  // Some of their cells are carved empty by rays grazing a car's roof or sides through the part
  // of the 0.6 m voxel they leave free, as in NDT-OM: most, not all, remain.
  std::size_t parked = 0, parked_in_baseline = 0;
  for (const auto& [key, c] : truth) {
    if (c.cls[1] < 20 || c.cls[1] < 4 * (c.cls[0] + c.cls[2])) continue;
    ++parked;
    parked_in_baseline += b.count(key);
  }
  ASSERT_GT(parked, 200u);
  // Since the cars have glass above the belt line (the simulator's car model), rays that pass a car's
  // windows and return from inside or beyond carve more of its cells: 391 of 809 (0.48) remain,
  // measured 2026-12-18; with the opaque box cars before, more than 0.75 did.
  EXPECT_GT(parked_in_baseline, 0.4 * parked) << parked_in_baseline << " of " << parked;
  // Static map: only static-labelled points are fused (a cell never holds more), so a cell holding
  // mostly semi-static or dynamic points comes from label noise alone, and such cells are rarer
  // than in the baseline.
  std::size_t nonstatic_b = 0, nonstatic_s = 0, unexplained = 0;
  for (const auto& [key, cell] : b) nonstatic_b += truth.count(key) && truth.at(key).nonstatic();
  for (const auto& [key, cell] : s) {
    ASSERT_TRUE(truth.count(key));
    const CellTruth& t = truth.at(key);
    unexplained += cell.n > t.static_labelled_static + t.nonstatic_labelled_static;
    nonstatic_s += t.nonstatic_in_static_map();
  }
  EXPECT_GT(noise, 0.01);  // the preset's label noise (vehicle edges labelled building, ...)
  EXPECT_LT(noise, 0.3);
  ASSERT_GT(nonstatic_b, 300u);
  EXPECT_EQ(unexplained, 0u);
  EXPECT_LT(nonstatic_s, 0.5 * nonstatic_b) << nonstatic_s << " of the baseline's " << nonstatic_b << "; label noise " << noise;
  EXPECT_GT(s.size(), 0.7 * b.size());
}

// ---- The same scans as a RobotCar traversal, a KITTI sequence and a PCD folder (source.h) ----

/// The first `n` scans of `traversal` written as a KITTI sequence (z up, Tr of KITTI 00, camera
/// poses) and a PCD folder (z up, labels in the scans, TUM poses at full precision), each scan
/// stamped and posed at mid-sweep: the pose the RobotCar build places an undeskewed sweep with.
void write_other_layouts(const std::string& traversal, std::size_t n, double scan_period, const fs::path& kitti, const fs::path& pcd) {
  const std::unique_ptr<Source> rc = open_source(traversal);
  const SensorTrajectory truth(read_tum(traversal + "/truth/poses_velodyne.tum"), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity();  // KITTI 00's axes: camera z = lidar x, x = −y, y = −z
  Tr.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  Tr.translation() = Eigen::Vector3d(-0.012, -0.054, -0.292);
  const Eigen::Isometry3d F = z_up_to_z_down();
  fs::create_directories(kitti / "velodyne");
  fs::create_directories(kitti / "labels");
  fs::create_directories(pcd);
  std::string times, poses, tum;
  char line[256];
  for (std::size_t k = 0; k < n; ++k) {
    const Timestamp stamp = rc->stamps()[k], mid = stamp + static_cast<Timestamp>(scan_period * 5e5);
    const VelodyneScan scan = rc->read_scan(stamp);
    const std::vector<std::uint32_t> labels = rc->read_scan_labels(stamp, scan.size());
    char name[16];
    std::snprintf(name, sizeof name, "%06zu", k);
    PcdScan up;
    for (const Eigen::Vector3f& p : scan.points_sensor) up.points.emplace_back(p.x(), -p.y(), -p.z());
    up.intensity = scan.intensity;
    up.labels = labels;
    std::ofstream bin(kitti / "velodyne" / (std::string(name) + ".bin"), std::ios::binary);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const float v[4] = {up.points[i].x(), up.points[i].y(), up.points[i].z(), scan.intensity[i]};
      bin.write(reinterpret_cast<const char*>(v), 16);
    }
    write_labels((kitti / "labels" / (std::string(name) + ".label")).string(), labels);
    write_pcd_scan((pcd / (std::string(name) + ".pcd")).string(), up, "binary");
    const Eigen::Isometry3d T_up = F * truth.T_world_sensor(mid) * F;  // z-up world and sensor
    std::snprintf(line, sizeof line, "%.6f\n", static_cast<double>(mid) * 1e-6);
    times += line;
    poses += kitti_matrix_line(Tr * T_up * Eigen::Isometry3d(Tr.matrix().inverse())) + "\n";
    const Eigen::Quaterniond q(T_up.linear());
    const Eigen::Vector3d t = T_up.translation();
    std::snprintf(line, sizeof line, "%.6f %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<double>(mid) * 1e-6, t.x(), t.y(), t.z(),
                  q.x(), q.y(), q.z(), q.w());
    tum += line;
  }
  test::write_text(kitti / "times.txt", times);
  test::write_text(kitti / "poses.txt", poses);
  test::write_text(kitti / "calib.txt", "Tr: " + kitti_matrix_line(Tr) + "\n");
  test::write_text(pcd.parent_path() / "pcd_poses.tum", tum);
}

/// Cell by cell: the same keys, point counts and classes; means, scatters and log-odds within
/// float tolerance (mean 1e-5 m, scatter 1e-3 m², log-odds 1e-4).
void expect_same_cells_within(const std::string& a, const std::string& b) {
  const std::vector<Submap> sa = read_all(a), sb = read_all(b);
  std::array<double, 3> worst{};
  EXPECT_EQ(sa.size(), sb.size());
  std::size_t cells = 0;
  for (std::size_t i = 0; i < std::min(sa.size(), sb.size()); ++i) {
    EXPECT_EQ(sa[i].keys, sb[i].keys) << "submap " << submap_group_name(sa[i].key);
    if (sa[i].keys != sb[i].keys) continue;
    for (std::size_t j = 0; j < sa[i].cells.size(); ++j) {
      const NdtCell &x = sa[i].cells[j], &y = sb[i].cells[j];
      EXPECT_EQ(x.n, y.n);
      EXPECT_EQ(x.class_points, y.class_points);
      for (int c = 0; c < 3; ++c) worst[0] = std::max(worst[0], static_cast<double>(std::abs(x.mean[c] - y.mean[c])));
      for (int c = 0; c < 6; ++c) worst[1] = std::max(worst[1], static_cast<double>(std::abs(x.scatter[c] - y.scatter[c])));
      worst[2] = std::max(worst[2], static_cast<double>(std::abs(x.log_odds - y.log_odds)));
    }
    cells += sa[i].cells.size();
  }
  EXPECT_GT(cells, 1000u);
  EXPECT_LT(worst[0], 1e-5);
  EXPECT_LT(worst[1], 1e-3);
  EXPECT_LT(worst[2], 1e-4);
}

TEST(MapBuild, TheSameScansAsRobotCarKittiAndPcdGiveTheSameMap) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("same_map_three_layouts");
  BuildOptions rc = options(trav, (dir / "robotcar.h5").string(), ClassSet::all());
  rc.poses = PoseSource::kTruth;
  rc.max_scans = 20;
  rc.config.deskew = false;                   // KITTI and PCD scans are one pose per scan
  rc.config.partition.dynamic_filter = false; // its odometry differs: RobotCar's INS, the others' poses
  write_other_layouts(trav, 20, rc.config.scan_period, dir / "kitti", dir / "pcdseq" / "pcd");
  build_map(rc);
  BuildOptions kitti = rc, pcd = rc;
  kitti.traversals = {(dir / "kitti").string()};
  kitti.poses = PoseSource::kGroundTruth;
  kitti.output = (dir / "kitti.h5").string();
  pcd.traversals = {(dir / "pcdseq").string()};
  pcd.poses = PoseSource::kGroundTruth;
  pcd.source.poses_tum = (dir / "pcdseq" / "pcd_poses.tum").string();
  pcd.output = (dir / "pcd.h5").string();
  EXPECT_NE(build_map(kitti).poses_used.find("inv(Tr)"), std::string::npos);
  build_map(pcd);
  expect_same_cells_within(rc.output, kitti.output);
  expect_same_cells_within(rc.output, pcd.output);
}

TEST(MapBuild, OneAndTwoThreadsWriteTheSameCells) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_threads");
  BuildOptions one = options(trav, (dir / "one.h5").string(), ClassSet::static_only());
  BuildOptions two = one;
  two.output = (dir / "two.h5").string();
  two.config.map.num_threads = 2;
  one.max_scans = two.max_scans = 150;
  build_map(one);
  build_map(two);
  expect_same_cells(one.output, two.output);
}

TEST(MapBuild, TheBuildJobAndMapBuilderFromTheSameScansGiveTheSameMap) {
  // The build job streams submaps out behind the vehicle through MapBuilder; a MapBuilder holding
  // the whole map, fed the job's prepared scans, must give the same cells to the bit.
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_job_vs_map_builder");
  BuildOptions job = options(trav, (dir / "job.h5").string(), ClassSet::static_only());
  job.max_scans = 120;
  build_map(job);
  const build::Plan plan = build::make_plan(job);
  build::ScanPreparer prep(plan, job.config, LabelTable::semantickitti());
  NdtOmConfig mc = job.config.map;
  mc.map_classes = job.map_classes;
  MapBuilder builder(mc);
  build::PreparedScan ps;
  for (std::uint64_t g = 0; g < plan.total_scans; ++g) {
    prep.prepare(g, false, &ps);
    builder.insert(ps.scan);
  }
  write_map((dir / "map_builder.h5").string(), builder.finish());
  expect_same_cells(job.output, (dir / "map_builder.h5").string());
  EXPECT_GT(ArchiveReader(job.output).index().size(), 1u);  // several submaps (the streaming itself: tests/ndt_om/map_builder_test.cc)
}

/// Runs the CLI with `args`; returns its pid (the caller waits).
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(STEADYMAP_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(MapBuild, ABuildKilledWithSigkillAndResumedWritesTheSameArchive) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_kill_resume");
  const std::string whole = (dir / "whole.h5").string(), resumed = (dir / "resumed.h5").string();
  const std::vector<std::string> common = {STEADYMAP_CLI, "build", "--traversal", trav, "--map-type", "baseline", "-q",
                                           "--max-scans", "240", "--threads", "2"};
  std::vector<std::string> a = common;
  a.insert(a.end(), {"-o", whole});
  ASSERT_EQ(wait_exit(spawn(a)), 0);

  std::vector<std::string> b = common;
  b.insert(b.end(), {"--checkpoint-every", "30", "-o", resumed});
  const pid_t pid = spawn(b);
  const std::string state = resumed + ".checkpoint/state.bin";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::uint64_t reached = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!fs::exists(state)) continue;
    try {
      reached = load_checkpoint_state(state).next_scan;
    } catch (const InputError&) {
      continue;
    }
    if (reached >= 90) break;
  }
  kill(pid, SIGKILL);
  ASSERT_EQ(wait_exit(pid), -SIGKILL);
  ASSERT_GE(reached, 90u);
  ASSERT_LT(reached, 240u) << "the build finished before it could be killed";
  ASSERT_FALSE(fs::exists(resumed)) << "a killed build must not leave an archive";

  std::vector<std::string> c = b;
  c.push_back("--resume");
  ASSERT_EQ(wait_exit(spawn(c)), 0);
  expect_same_cells(whole, resumed);
  EXPECT_FALSE(fs::exists(resumed + ".checkpoint"));
  EXPECT_TRUE(test::no_temporary_files(dir));
}

TEST(MapBuild, TwoBuildsOfOneOutputAtOnceTheSecondRefuses) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_one_writer");
  const std::string out = (dir / "map.h5").string();
  const std::vector<std::string> build = {STEADYMAP_CLI, "build", "--traversal", trav, "--map-type", "baseline", "-q",
                                          "--max-scans", "240", "--checkpoint-every", "30", "-o", out};
  const pid_t first = spawn(build);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out + ".checkpoint") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(fs::exists(out + ".lock")) << "the first build holds no lock";
  EXPECT_EQ(wait_exit(spawn(build)), 2) << "a second build of the same output must refuse";
  EXPECT_EQ(wait_exit(first), 0) << "the first build must not be disturbed";
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".lock"));
  EXPECT_TRUE(test::no_temporary_files(dir));
}

TEST(MapBuild, ALockedOutputIsRefusedNamingTheHolder) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_locked_output");
  BuildOptions o = options(trav, (dir / "map.h5").string(), ClassSet::all());
  o.max_scans = 20;
  const ExclusiveLock holder(o.output, "output");
  try {
    build_map(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(getpid())), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.output));
}

TEST(MapBuild, ResumeRefusesACheckpointOfAnotherBuild) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_resume_mismatch");
  BuildOptions o = options(trav, (dir / "map.h5").string(), ClassSet::all());
  o.max_scans = 20;
  CheckpointState bogus;
  bogus.fingerprint = "something else";
  fs::create_directories(o.output + ".checkpoint");
  save_checkpoint_state(o.output + ".checkpoint/state.bin", bogus);
  o.resume = true;
  try {
    build_map(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other traversals or options"), std::string::npos) << e.what();
  }
}

/// InputError text of a build that must fail; the output must not exist afterwards.
std::string build_error(const BuildOptions& o) {
  try {
    build_map(o);
  } catch (const InputError& e) {
    EXPECT_FALSE(fs::exists(o.output));
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(MapBuild, RealSampleGetsABaselineAndAStaticMapFromAutoLabelsAndNoneIsRefused) {
  const std::string real = test::shared_data("oxford_radar_robotcar_2019-01-10-14-36-48-partial").string();
  const fs::path dir = test::scratch_dir("mapper_real");
  BuildOptions o = options(real, (dir / "baseline.h5").string(), ClassSet::all());
  const BuildSummary s = build_map(o);
  EXPECT_EQ(s.scans, 65u);
  EXPECT_EQ(s.points_fused, s.points);
  const ArchiveReader r(o.output);
  EXPECT_GT(r.total_cells(), 5000u);
  EXPECT_EQ(r.metadata().georeference.utm_zone, "30U");
  EXPECT_EQ(r.metadata().map_classes, ClassSet::all());
  ASSERT_EQ(r.metadata().sources.size(), 1u);
  EXPECT_EQ(r.metadata().sources[0].name, "oxford_radar_robotcar_2019-01-10-14-36-48-partial");
  EXPECT_NE(r.metadata().extra.at("poses").find("align-gt"), std::string::npos);
  // The sample has no labels: the default is the auto labeller, whose cars stay out of a static map.
  BuildOptions st = options(real, (dir / "static.h5").string(), ClassSet::static_only());
  const BuildSummary ss = build_map(st);
  EXPECT_EQ(ss.scans, 65u);
  EXPECT_LT(ss.points_fused, 0.99 * ss.points);
  EXPECT_GT(ss.points_fused, 0.9 * ss.points);
  const ArchiveReader rs(st.output);
  EXPECT_EQ(rs.metadata().map_classes, ClassSet::static_only());
  EXPECT_LT(rs.total_cells(), r.total_cells());
  EXPECT_NE(rs.metadata().extra.at("labels").find("auto: steadymap's geometric labeller"), std::string::npos);
  EXPECT_NE(rs.metadata().extra.at("labels").find("the traversal has no labels"), std::string::npos);
  EXPECT_NE(rs.metadata().extra.at("partition").find("semantic filter on"), std::string::npos);
  // --labels none: as without the auto labeller, a static map is refused, naming why.
  st.output = (dir / "none.h5").string();
  st.labels = LabelSelection::parse("none");
  const std::string what = build_error(st);
  EXPECT_NE(what.find("--labels none gives no labels"), std::string::npos) << what;
  EXPECT_NE(what.find("map classes S need a label for every scan"), std::string::npos) << what;
}

/// The traversal without its labels: every entry but velodyne_left_labels/ linked into `dir`.
std::string unlabelled_copy(const std::string& traversal, const fs::path& dir) {
  const fs::path out = dir / fs::path(traversal).filename();
  fs::create_directories(out);
  for (const auto& e : fs::directory_iterator(traversal)) {
    if (e.path().filename() != "velodyne_left_labels") fs::create_symlink(fs::absolute(e.path()), out / e.path().filename());
  }
  return out.string();
}

TEST(MapBuild, ATraversalWithoutLabelsGetsAStaticMapFromAutoLabels) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_auto_labels");
  const std::string bare = unlabelled_copy(trav, dir / "bare");
  BuildOptions automatic = options(bare, (dir / "auto.h5").string(), ClassSet::static_only());
  automatic.max_scans = 60;
  automatic.labels = LabelSelection::parse("auto");
  const BuildSummary s = build_map(automatic);
  BuildOptions by_default = automatic;  // no labels: the default is auto
  by_default.labels = {};
  by_default.output = (dir / "default.h5").string();
  build_map(by_default);
  expect_same_cells(automatic.output, by_default.output);
  BuildOptions labelled = automatic;  // --labels auto ignores the traversal's label files
  labelled.traversals = {trav};
  labelled.output = (dir / "labelled_auto.h5").string();
  build_map(labelled);
  expect_same_cells(automatic.output, labelled.output);
  BuildOptions network = labelled;  // the traversal's network-like labels give another map
  network.labels = {};
  network.output = (dir / "network.h5").string();
  const BuildSummary n = build_map(network);
  EXPECT_NE(s.points_fused, n.points_fused);
  // The auto labels keep parked cars out: 459 898 of 460 540 points were fused with 0.95 · points as
  // the bound, measured 2026-12-18 on the towns with frontage-limited parking.
  EXPECT_LT(s.points_fused, 0.97 * s.points);
  EXPECT_NE(ArchiveReader(automatic.output).metadata().extra.at("labels").find("auto:"), std::string::npos);
  EXPECT_NE(ArchiveReader(network.output).metadata().extra.at("labels").find("velodyne_left_labels (60 of 60 scans)"),
            std::string::npos);
  // Against the simulator's truth: most parked-car points are labelled car, few static ones are.
  PartitionScoreOptions score;
  score.traversal = bare;
  score.max_scans = 60;
  score.labels = LabelSelection::parse("auto");
  const LabelAgreement a = score_labels_against_truth(score);
  EXPECT_GT(a.car, 10000u);
  // 0.207 measured 2026-12-18 (0.806 before): the simulated cars' glass above the belt line returns
  // from inside or not at all, so the labeller, which wants a car's top at >= 0.8 m, misses most of
  // them. On the real SemanticKITTI cars it finds 0.918 (AutoLabelsOnRealScans).
  EXPECT_GT(a.car_recall(), 0.15) << "of " << a.car << " car points";
  EXPECT_GT(a.static_recall(), 0.85) << "static precision " << a.static_precision();
}

TEST(MapBuild, LabelsNoneOrAFolderMissingAFileRefuseAStaticMap) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("mapper_label_folder");
  BuildOptions o = options(trav, (dir / "none.h5").string(), ClassSet::static_only());
  o.max_scans = 10;
  o.labels = LabelSelection::parse("none");
  const std::string none = build_error(o);
  EXPECT_NE(none.find("--labels none gives no labels"), std::string::npos) << none;
  // A folder of the traversal's label files, all but the 5th scan's.
  const fs::path labels = dir / "labels";
  fs::create_directories(labels);
  const Traversal t(trav);
  const Timestamp fifth = t.velodyne_stamps()[4];
  for (std::size_t k = 0; k < 10; ++k) {
    const Timestamp stamp = t.velodyne_stamps()[k];
    if (stamp != fifth) fs::create_symlink(fs::absolute(t.labels_path(stamp)), labels / (std::to_string(stamp) + ".label"));
  }
  o.labels = LabelSelection::parse(labels.string());
  o.output = (dir / "folder.h5").string();
  const std::string missing = build_error(o);
  EXPECT_NE(missing.find((labels / (std::to_string(fifth) + ".label")).string()), std::string::npos) << missing;
  EXPECT_NE(missing.find("1 of 10 scans have no label file"), std::string::npos) << missing;
  // With the file there, the folder gives the map of the traversal's own labels.
  fs::create_symlink(fs::absolute(t.labels_path(fifth)), labels / (std::to_string(fifth) + ".label"));
  build_map(o);
  BuildOptions own = o;
  own.labels = {};
  own.output = (dir / "own.h5").string();
  build_map(own);
  expect_same_cells(o.output, own.output);
}

TEST(Localize, AMethodWithLabelsIsRefusedWithLabelsNone) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("localize_labels_none");
  BuildOptions b = options(trav, (dir / "map.h5").string(), ClassSet::all());
  b.max_scans = 20;
  build_map(b);
  LocalizeOptions o;
  o.map = b.output;
  o.traversal = trav;
  o.method = LocalizeMethod::kStatic;
  o.output = (dir / "out.tum").string();
  o.max_scans = 5;
  o.labels = LabelSelection::parse("none");
  try {
    run_localize(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--labels none gives no labels"), std::string::npos) << what;
    EXPECT_NE(what.find("method static uses the semantic filter"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(o.output));
  o.labels = LabelSelection::parse("auto");  // the auto labeller gives them
  EXPECT_EQ(run_localize(o).scans, 5u);
}

// A thread of its own prepares the scans (read, deskew, labels, partition) while the
// filter runs. The estimate must not depend on how far ahead it gets (a filter that waits on every
// fifth scan lets the queue fill; one that does not keeps them in step) nor on the scoring threads.
TEST(Localize, TheEstimateDoesNotDependOnTheThreadsNorOnHowFarTheScanPreparationRunsAhead) {
  const std::string trav = tiny_traversal();
  const fs::path dir = test::scratch_dir("localize_threads");
  BuildOptions b = options(trav, (dir / "map.h5").string(), ClassSet::parse("S"));
  build_map(b);
  const auto run = [&](std::uint64_t threads, bool filter_waits, const std::string& name) {
    LocalizeOptions o;
    o.map = b.output;
    o.traversal = trav;
    o.method = LocalizeMethod::kCombined;  // the dynamic filter keeps tracks from scan to scan
    o.threads = threads;
    o.particles = 200;
    o.max_scans = 120;
    o.init = LocalizeInit::kGaussian;
    o.output = (dir / (name + ".tum")).string();
    const LocalizeSummary s = run_localize(o, [&](const LocalizeProgress& p) {
      if (filter_waits && p.scans_done % 5 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    });
    EXPECT_TRUE(s.written);
    EXPECT_EQ(s.scans, 120u);
    EXPECT_LT(s.points_kept, s.points);  // the method dropped the semi-static and moving points
    EXPECT_GT(s.prepare_seconds, 0.0);
    return test::read_bytes(o.output);
  };
  const std::vector<char> two = run(2, false, "two"), two_waiting = run(2, true, "two_waiting"), one = run(1, true, "one");
  ASSERT_FALSE(two.empty());
  EXPECT_EQ(two_waiting, two);
  EXPECT_EQ(one, two);
}

TEST(PartitionScore, TinyTraversalScoresAboveTheFloor) {
  PartitionScoreOptions o;
  o.traversal = tiny_traversal();
  const PartitionScore s = score_partition(o);
  EXPECT_GT(s.scans, 250u);
  EXPECT_GT(s.truth_dynamic, 1000u);
  // Regression floors well under the measured values (see the README for the full-preset scores).
  EXPECT_GT(s.SA, 0.96);
  EXPECT_GT(s.DA, 0.6);
  EXPECT_GT(s.semi_static_recall, 0.7);
}

// `filtered` runs the dynamic filter with the traversal's labels, as `combined` (and
// partition-score) do, so on the same scans both make the same dynamic-filter decision: the same
// clusters, the same moving clusters and points. Filtered keeps every point but the moving ones
// ({S, E}); before the fix it ran the filter without labels (every cluster movable).
TEST(MethodFilter, FilteredAndCombinedSeeTheSameDynamicFilterDecision) {
  const Traversal t(tiny_traversal());
  const SensorTrajectory odometry = ins_odometry(t, world_frame_of(t), "");
  const MapperConfig mapper;
  ASSERT_TRUE(needs_labels(LocalizeMethod::kFiltered));  // the localize job reads them for filtered
  MethodFilter filtered(LocalizeMethod::kFiltered, mapper.partition), combined(LocalizeMethod::kCombined, mapper.partition);
  ASSERT_NE(filtered.partitioner(), nullptr);
  EXPECT_FALSE(filtered.partitioner()->config().semantic_filter);
  EXPECT_TRUE(filtered.partitioner()->config().dynamic_filter);
  std::size_t scans = 0, moving_points = 0, moving_clusters = 0;
  for (Timestamp s : t.velodyne_stamps()) {
    if (!odometry.covers(s)) continue;
    const VelodyneScan scan = t.read_scan(s);
    const Eigen::Isometry3d T = odometry.T_world_sensor(s);
    const std::vector<std::uint32_t> labels = t.read_scan_labels(s, scan.size());
    const std::size_t kept = filtered.select(s, scan.points_sensor, T, &labels).size();
    combined.select(s, scan.points_sensor, T, &labels);
    const DynamicFilterStats& a = filtered.dynamic_stats();
    const DynamicFilterStats& b = combined.dynamic_stats();
    ASSERT_EQ(a.clusters, b.clusters) << "scan " << s;
    ASSERT_EQ(a.moving_clusters, b.moving_clusters) << "scan " << s;
    ASSERT_EQ(a.moving_points, b.moving_points) << "scan " << s;
    ASSERT_EQ(filtered.partitioner()->dynamic_filter().cluster_of(), combined.partitioner()->dynamic_filter().cluster_of());
    ASSERT_EQ(kept, scan.size() - a.moving_points) << "scan " << s;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      // A point the dynamic filter moves is D in both; every other point of filtered is S.
      if (filtered.classes()[i] == DynamicClass::kDynamic) {
        ASSERT_EQ(combined.classes()[i], DynamicClass::kDynamic);
      }
    }
    ++scans, moving_points += a.moving_points, moving_clusters += a.moving_clusters;
  }
  EXPECT_GT(scans, 100u);
  EXPECT_GT(moving_clusters, 0u);  // the tiny world's traffic is found: the comparison is not vacuous
  EXPECT_GT(moving_points, 0u);
}

}  // namespace
}  // namespace steadymap
