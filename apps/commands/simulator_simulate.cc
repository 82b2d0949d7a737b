#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "progress.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/simulate.h"

namespace steadymap::cli {

void add_simulate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate", "Write a simulated multi-day data set in the Oxford Radar RobotCar layout (with labels and truth)");
  struct Options {
    std::string preset = "tiny", out;
    std::uint64_t seed = 1;
    bool no_raw_png = false, raw_png = false, quiet = false;
    int days = 0, threads = 0;
    double gt_error = sim::NavConfig{}.gt_slow_xy;
    // The world's parameters no real data fixes (CONVENTIONS 1.5.2): the sensitivity runs' settings.
    std::vector<double> parking_occupancy{sim::ParkingConfig{}.occupancy_min, sim::ParkingConfig{}.occupancy_max};
    double parking_turnover = sim::ParkingConfig{}.same_day_turnover;
    double long_stay_presence = sim::ParkingConfig{}.long_stay_presence;
    double label_noise = 1.0, traffic_density = 1.0;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--preset", o->preset, "tiny (tests), demo (the README's job) or paper (the paper's 9 traversals)")
      ->capture_default_str();
  writes_folder(cmd->add_option("--out", o->out, "Output folder: one traversal folder per drive, preset.json, world_frame.json"))->required();
  checked(cmd->add_option("--seed", o->seed, "Random seed; the same seed and preset give byte-identical files"), {0, 1.8e19, "", false, true})->capture_default_str();
  cmd->add_flag("--no-raw-png", o->no_raw_png, "Do not write velodyne_left/<stamp>.png (the raw scans, ~10% of the disk use)");
  cmd->add_flag("--raw-png", o->raw_png, "Write the raw .png scans even where the preset does not (demo)");
  auto* days_option = cmd->add_option("--days", o->days, "Number of days (default: the preset's; first and last day get the mapping traversals)");
  checked(cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)"), {1, 256, "", false, true});
  checked(cmd->add_option("--gt-error", o->gt_error,
                          "Stationary sigma per axis [m] of the slow absolute error of gt/radar_odometry.csv (the real "
                          "loop closure's 1.55 m / 2 by default; CONVENTIONS 1.5.1)"),
          {0, 100, "m", false, false})
      ->capture_default_str();
  auto* occupancy_option = checked(cmd->add_option("--parking-occupancy", o->parking_occupancy,
                          "Share of short-stay bays occupied, drawn per day in [MIN, MAX] (CONVENTIONS 1.5.2)")
              ->expected(2),
          {0, 1, "", false, false})
      ->capture_default_str();
  auto* turnover_option = checked(cmd->add_option("--parking-turnover", o->parking_turnover,
                          "Share of short-stay bays re-drawn for a later traversal of the same day (CONVENTIONS 1.5.2)"),
          {0, 1, "", false, false})
      ->capture_default_str();
  auto* presence_option = checked(cmd->add_option("--long-stay-presence", o->long_stay_presence,
                          "Probability that a long-stay vehicle is in its bay on a day (CONVENTIONS 1.5.2)"),
          {0, 1, "", false, false})
      ->capture_default_str();
  checked(cmd->add_option("--label-noise", o->label_noise,
                          "Factor on the network-like labels' confusion rates (edge, vehicle, missed object, person, "
                          "static as car, ground; CONVENTIONS 1.5.2)"),
          {0, 4, "", false, false})
      ->capture_default_str();
  checked(cmd->add_option("--traffic-density", o->traffic_density,
                          "Factor on the moving vehicles per metre of lane, both directions (CONVENTIONS 1.5.2)"),
          {0.25, 4, "", false, false})
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress display");
  cmd->callback([o, days_option, occupancy_option, turnover_option, presence_option] {
    if (days_option->count() > 0 && (o->days < 1 || o->days > 3650)) {
      throw InputError("--days: expected a number of days >= 1 (at most 3650), found " + std::to_string(o->days));
    }
    sim::SimulationConfig config = sim::preset_config(o->preset);
    config.seed = o->seed;
    if (o->days > 0) sim::set_days(&config, o->days);
    if (o->raw_png) config.raw_png = true;
    if (o->no_raw_png) config.raw_png = false;
    config.threads = o->threads;
    config.nav.gt_slow_xy = o->gt_error;
    // Each setting replaces the preset's value only when given: without them the files are the preset's.
    if (occupancy_option->count() > 0) {
      if (o->parking_occupancy[0] > o->parking_occupancy[1]) {
        throw InputError("--parking-occupancy: expected MIN <= MAX, found " + std::to_string(o->parking_occupancy[0]) + " " +
                         std::to_string(o->parking_occupancy[1]));
      }
      config.parking.occupancy_min = o->parking_occupancy[0];
      config.parking.occupancy_max = o->parking_occupancy[1];
    }
    if (turnover_option->count() > 0) config.parking.same_day_turnover = o->parking_turnover;
    if (presence_option->count() > 0) config.parking.long_stay_presence = o->long_stay_presence;
    if (o->label_noise != 1.0) {  // 1: the preset's rates exactly
      for (double* rate : {&config.labels.edge_confusion, &config.labels.vehicle_confusion, &config.labels.object_miss,
                           &config.labels.person_confusion, &config.labels.static_as_car, &config.labels.ground_confusion}) {
        *rate = std::min(1.0, *rate * o->label_noise);
      }
    }
    if (o->traffic_density != 1.0) {
      config.traffic.same_direction_spacing /= o->traffic_density;
      config.traffic.oncoming_spacing /= o->traffic_density;
    }
    // The one progress display over the scans of all traversals (the ETA is the whole job's).
    sim::ProgressFn progress;
    if (!o->quiet) {
      auto display = std::make_shared<Progress>("simulate", "scans", false);
      progress = [display](const sim::SimulationProgress& p) { display->update(p.scans_done, p.scans_total, p.detail); };
    }
    const sim::SimulationSummary s = sim::simulate(config, o->out, progress);
    std::size_t scans = 0, points = 0;
    for (std::size_t i = 0; i < s.traversals.size(); ++i) {
      const sim::TraversalSummary& t = s.traversals[i];
      scans += t.scans;
      points += t.points;
      char line[256];
      std::snprintf(line, sizeof line, "[%zu/%zu] %s: day %d%s, %zu scans (%.1f k points/scan), %.0f m, %.1f s, %.0f MB", i + 1,
                    s.traversals.size(), t.name.c_str(), t.day, t.mapping ? " (mapping)" : "", t.scans,
                    t.scans ? t.points / 1000.0 / t.scans : 0.0, t.length_m, t.seconds, t.bytes / 1e6);
      std::cout << line << "\n";
    }
    std::cout << "simulated " << s.traversals.size() << " traversals (" << scans << " scans, "
              << (scans ? points / scans : 0) << " points/scan) in " << s.seconds << " s, " << s.bytes / 1000000
              << " MB, into " << o->out << "\n";
  });
}

}  // namespace steadymap::cli
