#pragma once
// One function per subcommand: it adds the subcommand to the app, parses nothing itself, and in its
// callback calls the library that does the work. Errors are thrown as InputError and printed by main.
#include <CLI/CLI.hpp>

#include "steadymap/converters/source.h"

namespace steadymap::cli {

/// Thrown by a callback that finished its work but must end with another status than 0, e.g. `diff`
/// exits 1 when the maps differ (like diff(1)); main returns `code` and prints nothing.
struct ExitCode {
  int code = 0;
};

// inspectors_*.cc
void add_inspect_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_diff_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_migrate_command(CLI::App& app);
void add_realism_command(CLI::App& app);  ///< realism: simulated vs real scans

// converters_*.cc: align-gt, cloud
void add_converters_commands(CLI::App& app);

// simulator_*.cc
void add_simulate_command(CLI::App& app);

/// The help of --labels (build, localize, partition-score); pipeline/labels.h parses the choice.
inline constexpr const char* kLabelsHelp =
    "Per-point labels: auto (from geometry: vehicles, ground, the rest static), DIR (a folder of <stamp>.label "
    "files; NNNNNN.label after the scan for kitti and pcd) or none; default: the source's labels if present "
    "(velodyne_left_labels/, KITTI labels/, a PCD label field), else auto";

/// The help of --format (every command that reads a sequence), from the registry of formats
/// (converters/source.h).
inline const std::string kFormatHelp = source_format_help();

/// The options of a bag (--format mcap; converters/source.h), on every command that reads a sequence.
inline void add_bag_options(CLI::App* cmd, SourceOptions* o) {
  cmd->add_option("--topic", o->cloud_topic, "mcap: the sensor_msgs/PointCloud2 topic of the scans; default: the bag's only one");
  cmd->add_option("--poses-topic", o->poses_topic,
                  "mcap: the poses from this nav_msgs/Odometry topic, or tf (/tf + /tf_static); default: the bag's only Odometry topic, else tf");
  cmd->add_option("--odometry-topic", o->odometry_topic, "mcap: the odometry from this Odometry topic or tf; default: the poses'");
  cmd->add_option("--bag-frame", o->fixed_frame, "mcap with tf: the fixed frame (the parent of the lidar's moving frame); default: whatever it is");
}

// pipeline_*.cc: build, partition-score, localize, merge
void add_pipeline_commands(CLI::App& app);
void add_config_command(CLI::App& app);  ///< config dump build|localize|experiment

// experiment_*.cc
void add_experiment_command(CLI::App& app);

}  // namespace steadymap::cli
