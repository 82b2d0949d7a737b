#include "steadymap/simulator/simulate.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "truth_text.h"

namespace steadymap::sim {
namespace fs = std::filesystem;

namespace detail {

std::string truth_readme() {
  return R"(Truth of a simulated traversal (steadymap simulator). A real RobotCar traversal has no such folder;
nothing outside truth/ depends on it.

World frame W (paper eq. 3): the frame of the first INS pose of the FIRST traversal of the data set,
i.e. the first row of that traversal's gps/ins.csv (always INS_SOLUTION_GOOD), with the values as
written: T_utm_world = se3(northing, easting, down, roll, pitch, yaw), UTM zone 30U north-east-down,
R = Rz(yaw)·Ry(pitch)·Rx(roll). world_frame.json holds these values, the reference traversal and the
4×4 matrix; the data set's top folder has the same file.

poses_velodyne.tum   true T_world_velo at every scan stamp, TUM "t tx ty tz qx qy qz qw" (t in s).
                     A scan's stamp is the time of its first column. Scans are NOT motion compensated:
                     each column was taken from the pose at its own stamp (the .png stores them).
                     T_world_velo(t) = inv(T_utm_world) · T_utm_ins(t) · inv(T_stereo_ins) · T_stereo_velo
                     with the true (noise-free) INS pose and the extrinsics in ../extrinsics/.
velodyne_left/<stamp>.truth
                     one record per point of ../velodyne_left/<stamp>.bin, same order, no header,
                     3 bytes: uint8 true dynamic class (0 = S static, 1 = E semi-static: parked or
                     stopped vehicle, standing person; 2 = D dynamic: moving faster than 0.3 m/s),
                     uint16 little-endian true SemanticKITTI id (moving objects carry the moving ids:
                     252 car, 254 person, 257 bus, 258 truck). numpy:
                     np.fromfile(path, dtype=[('cls', 'u1'), ('id', '<u2')])
traversal.json       day, mapping flag, seed, counts and the label noise used for
                     ../velodyne_left_labels/ (labels as a segmentation network would give them).
)";
}

std::string traversal_json(const Traversal& trav, const SimulationConfig& c, const std::vector<std::size_t>& points) {
  std::size_t total = 0;
  for (std::size_t p : points) total += p;
  const LabelNoiseConfig& l = c.labels;
  nlohmann::json j = {
      {"name", trav.spec().name},
      {"index", trav.spec().index},
      {"day", trav.spec().day},
      {"index_in_day", trav.spec().index_in_day},
      {"mapping", trav.spec().mapping},
      {"preset", c.preset},
      {"seed", c.seed},
      {"start_us", trav.spec().start_us},
      {"duration_s", trav.duration()},
      {"distance_m", trav.distance_driven()},
      {"scans", points.size()},
      {"points", total},
      {"raw_png", c.raw_png},
      {"parked_vehicles", trav.parked().size()},
      {"traffic_vehicles", trav.traffic().size()},
      {"pedestrians", trav.pedestrians().size()},
      {"label_noise",
       {{"moving_static_id", l.moving_static_id},
        {"edge_width", l.edge_width},
        {"edge_confusion", l.edge_confusion},
        {"vehicle_confusion", l.vehicle_confusion},
        {"object_miss", l.object_miss},
        {"person_confusion", l.person_confusion},
        {"static_as_car", l.static_as_car},
        {"ground_confusion", l.ground_confusion}}},
      {"ground_truth_error",
       {{"slow_xy_m", c.nav.gt_slow_xy},
        {"slow_length_m", c.nav.gt_slow_length},
        {"jitter_x_m", c.nav.gt_jitter_x},
        {"jitter_y_m", c.nav.gt_jitter_y},
        {"jitter_yaw_rad", c.nav.gt_jitter_yaw},
        {"jitter_length_m", c.nav.gt_jitter_length}}}};
  return j.dump(2);
}

}  // namespace detail

std::string WorldFrame::to_json() const {
  const Eigen::Matrix4d T = T_utm_world().matrix();
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  nlohmann::json j = {
      {"definition",
       "paper eq. (3): W is the frame of the first INS pose (first row of gps/ins.csv, as written) of the reference "
       "traversal, the first of the data set; T_utm_world = se3(northing, easting, down, roll, pitch, yaw), "
       "R = Rz(yaw)*Ry(pitch)*Rx(roll); UTM north-east-down"},
      {"reference_traversal", reference_traversal},
      {"stamp_us", origin.stamp_us},
      {"utm_zone", "30U"},
      {"northing", origin.northing},
      {"easting", origin.easting},
      {"down", origin.down},
      {"roll", origin.roll},
      {"pitch", origin.pitch},
      {"yaw", origin.yaw},
      {"T_utm_world", rows}};
  return j.dump(2);
}

namespace {

void write_index(const SimulationConfig& c, const std::string& out_dir, const WorldFrame& world,
                 const std::vector<TraversalSpec>& specs, const SimulationSummary& summary) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    list.push_back({{"name", specs[i].name},
                    {"day", specs[i].day},
                    {"index_in_day", specs[i].index_in_day},
                    {"mapping", specs[i].mapping},
                    {"scans", summary.traversals[i].scans},
                    {"start_us", specs[i].start_us}});
  }
  const nlohmann::json j = {{"format", "steadymap-simulation"}, {"version", 1},          {"preset", c.preset},
                            {"seed", c.seed},                   {"raw_png", c.raw_png}, {"world_frame", "world_frame.json"},
                            {"traversals", list}};
  write_text_atomically(out_dir + "/world_frame.json", [&](std::ostream& o) { o << world.to_json() << "\n"; });
  write_text_atomically(out_dir + "/preset.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

void check_config(const SimulationConfig& c) {
  auto require = [](bool ok, const std::string& field, const std::string& expected, double found) {
    if (!ok) throw InputError(located("simulation config", field, "expected " + expected + ", found " + std::to_string(found)));
  };
  require(!c.schedule.empty(), "schedule", "at least one traversal", 0);
  require(c.lidar.firing_decimation >= 1 && c.lidar.firing_decimation <= 8, "lidar.firing_decimation", "1…8",
          c.lidar.firing_decimation);
  require(c.lidar.min_range >= 0 && c.lidar.max_range > c.lidar.min_range && c.lidar.max_range <= 131.0,
          "lidar.max_range", "min_range < max_range ≤ 131 m (uint16 × 2 mm)", c.lidar.max_range);
  require(c.lidar.range_noise >= 0, "lidar.range_noise", "≥ 0 m", c.lidar.range_noise);
  require(c.nav.ins_period_us > 0 && c.nav.gps_period_us > 0 && c.nav.radar_period_us > 0, "nav.*_period_us", "> 0",
          std::min({c.nav.ins_period_us, c.nav.gps_period_us, c.nav.radar_period_us}));
  for (const auto& [field, v] : {std::pair{"nav.gt_slow_xy", c.nav.gt_slow_xy}, {"nav.gt_jitter_x", c.nav.gt_jitter_x},
                                  {"nav.gt_jitter_y", c.nav.gt_jitter_y}, {"nav.gt_jitter_yaw", c.nav.gt_jitter_yaw}}) {
    require(v >= 0 && v <= 100, field, "0…100 (m or rad)", v);
  }
  require(c.nav.gt_slow_length > 0 && c.nav.gt_jitter_length > 0 && std::isfinite(c.nav.gt_slow_length) && std::isfinite(c.nav.gt_jitter_length),
          "nav.gt_*_length", "a finite length > 0 m", std::min(c.nav.gt_slow_length, c.nav.gt_jitter_length));
  require(c.ego.overlap >= 0, "ego.overlap", "≥ 0 m", c.ego.overlap);
  require(c.threads >= 0, "threads", "≥ 0", c.threads);
  for (std::size_t i = 0; i < c.schedule.size(); ++i) {
    require(c.schedule[i].day >= (i ? c.schedule[i - 1].day : 0), "schedule[" + std::to_string(i) + "].day",
            "days in order from 0", c.schedule[i].day);
  }
}

Town build_checked_town(const SimulationConfig& c) {
  try {
    return build_town(c.town, c.seed);
  } catch (const std::invalid_argument& e) {
    throw InputError(located("simulation config", "town", e.what()));
  }
}

SimulationSummary simulate_into(const SimulationConfig& config, const std::string& out_dir, const ProgressFn& progress,
                                std::vector<std::string>* created);

}  // namespace

SimulationSummary simulate(const SimulationConfig& config, const std::string& out_dir, const ProgressFn& progress) {
  check_config(config);
  std::error_code ec;
  const bool created_out = !fs::exists(out_dir, ec);
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(located(out_dir, "", "cannot create output folder: " + ec.message()));
  // A failed simulation (disk full, ...) removes what it created: the output folder when it
  // made it, else the traversal folders it made in it; what was there before stays.
  std::vector<std::string> created;
  try {
    return simulate_into(config, out_dir, progress, &created);
  } catch (...) {
    if (created_out) {
      fs::remove_all(out_dir, ec);
    } else {
      for (const std::string& path : created) fs::remove_all(path, ec);
    }
    throw;
  }
}

namespace {

SimulationSummary simulate_into(const SimulationConfig& config, const std::string& out_dir, const ProgressFn& progress,
                                std::vector<std::string>* created) {
  std::error_code ec;
  const auto start = std::chrono::steady_clock::now();
  const Town town = build_checked_town(config);
  const std::vector<TraversalSpec> specs = traversal_specs(config);
  // The scan count of every traversal first (building a traversal is cheap, casting its scans is
  // not), so the progress counts over the whole data set.
  std::vector<std::size_t> scans_before(specs.size() + 1, 0);
  if (progress) {
    for (std::size_t i = 0; i < specs.size(); ++i) scans_before[i + 1] = scans_before[i] + Traversal(town, config, specs[i]).scans().size();
  }
  SimulationSummary summary;
  WorldFrame world;
  for (const TraversalSpec& spec : specs) {
    for (const std::string& path : {out_dir + "/" + spec.name, out_dir + "/" + spec.name + ".partial"})
      if (!fs::exists(path, ec)) created->push_back(path);
    const Traversal trav(town, config, spec);
    const auto i = static_cast<std::size_t>(spec.index);
    ProgressFn traversal_progress;
    if (progress) {
      const std::string detail = std::to_string(i + 1) + "/" + std::to_string(specs.size()) + " " + spec.name;
      traversal_progress = [&progress, &scans_before, i, detail](const SimulationProgress& p) {
        progress({scans_before[i] + p.scans_done, scans_before.back(), detail});
      };
    }
    const TraversalSummary s = write_traversal(trav, config, out_dir + "/" + spec.name, &world, spec.index == 0, traversal_progress);
    summary.bytes += s.bytes;
    summary.traversals.push_back(s);
  }
  if (!fs::exists(fs::path(out_dir) / "preset.json", ec)) created->push_back((fs::path(out_dir) / "preset.json").string());
  write_index(config, out_dir, world, specs, summary);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace

}  // namespace steadymap::sim
