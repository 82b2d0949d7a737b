// `steadymap localize`: parses the options, shows progress and prints the summary; the job is
// run_localize (pipeline/localize_job.h).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "commands/archive_checks.h"
#include "commands/commands.h"
#include "commands/number_checks.h"
#include "output_roles.h"
#include "progress.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/pipeline/localize_job.h"

namespace steadymap::cli {

namespace {

struct Args {
  LocalizeOptions options;
  std::string method = "combined";
  std::string labels;
  std::string init = "uniform";
  bool quiet = false;
  bool json = false;
};

/// The one progress display (progress.h) with the filter's status.
LocalizeProgressFn progress_printer() {
  auto display = std::make_shared<Progress>("localize", "scans", false);
  return [display](const LocalizeProgress& p) {
    char detail[96];
    std::snprintf(detail, sizeof detail, "%s, match %.0f%%", p.status.c_str(), 100.0 * p.match_fraction);
    display->update(p.scans_done, p.scans_total, detail);
  };
}

void print_summary(const LocalizeOptions& o, const LocalizeSummary& s) {
  std::printf("wrote %s: %llu poses (method %s, initial pose from %s)\n", o.output.c_str(),
              static_cast<unsigned long long>(s.scans), to_string(o.method), s.init_pose_source.c_str());
  std::printf("points %llu, kept by the method %llu (%.1f%%); scans outside the INS span %llu; odometry gaps %llu\n",
              static_cast<unsigned long long>(s.points), static_cast<unsigned long long>(s.points_kept),
              s.points ? 100.0 * s.points_kept / s.points : 0.0, static_cast<unsigned long long>(s.scans_without_odometry),
              static_cast<unsigned long long>(s.odometry_gaps));
  std::printf("status per scan: tracking %llu, initializing %llu, lost %llu (%llu episodes); final status %s\n",
              static_cast<unsigned long long>(s.tracking), static_cast<unsigned long long>(s.initializing),
              static_cast<unsigned long long>(s.lost), static_cast<unsigned long long>(s.lost_episodes), s.final_status.c_str());
  const double per_scan = s.scans ? 1e3 / static_cast<double>(s.scans) : 0.0;
  std::printf("time %.1f s (%.2f ms per scan), filter %.2f ms per scan, scan preparation %.2f ms per scan beside it\n", s.seconds,
              s.seconds * per_scan, s.filter_seconds * per_scan, s.prepare_seconds * per_scan);
  std::printf("on the map: %.0f%% of %llu positions (%s); points matching the map after convergence: ", 100.0 * s.on_map_share,
              static_cast<unsigned long long>(s.on_map_positions), s.on_map_position_source.c_str());
  if (s.match_fraction_scans > 0) {
    std::printf("median %.0f%% over %llu scans\n", 100.0 * s.match_fraction_median, static_cast<unsigned long long>(s.match_fraction_scans));
  } else {
    std::printf("none (no scan reached tracking)\n");
  }
  if (s.has_evaluation) {
    std::printf("ATE RMSE %.3f m over %zu poses; converged %s", s.ate_rmse, s.associated, s.converged ? "yes" : "no");
    if (s.converged) std::printf(" after %.1f s, ATE RMSE from then on %.3f m", s.convergence_time, s.ate_rmse_converged);
    std::printf("; ATE RMSE of the last quarter %.3f m\n", s.ate_rmse_last_quarter);
  }
}

}  // namespace

void add_localize_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("localize", "NDT-MCL localisation of a traversal in a map (paper §V, Table I methods)");
  LocalizeOptions& o = args->options;
  reads(cmd->add_option("--map", o.map, "Map archive (.h5)"))->required();
  reads_folder(cmd->add_option("--traversal", o.traversal, "Sequence folder: RobotCar traversal (velodyne_left, gps/ins.csv), KITTI sequence or PCD scans; labels: see --labels"))->required();
  cmd->add_option("--format", o.source.format, kFormatHelp);
  add_bag_options(cmd, &o.source);
  reads(cmd->add_option("--poses", o.source.poses_tum, "KITTI/PCD: the sensor poses from this TUM file (z up, like VIEWPOINT) instead of poses.txt / VIEWPOINT"));
  reads(cmd->add_option("--odometry", o.odometry, "KITTI/PCD: odometry T_world_sensor (TUM, the project's z-down frames); default: the source's poses "
                                            "with noise (2 % of the distance in x and y, yaw 0.001 rad/m + 2 % of the turn)"));
  checked(cmd->add_option("--odometry-seed", o.odometry_noise.seed, "Seed of the noise of the odometry derived from the poses (default 1)"), {0, 1.8e19, "", false, true});
  cmd->add_option("--method", args->method, "baseline (all points), filtered (dynamic filter), static (semantic filter), combined (both)")
      ->capture_default_str();
  reads_folder(cmd->add_option("--labels", args->labels, kLabelsHelp));
  checked(cmd->add_option("--particles", o.particles, "Particles (default: config, 500)"), {1, 1e6, "", false, true});
  CLI::Option* seed = checked(cmd->add_option("--seed", o.seed, "Random seed (default: config, 1)"), {0, 1.8e19, "", false, true});
  checked(cmd->add_option("--threads", o.threads, "Threads for scoring (default: config, 2); results do not depend on it"), {1, 256, "", false, true});
  reads(cmd->add_option("--config", o.config, "YAML: sections localizer (NdtMclConfig keys), quality, and partition, auto_labels, ground, cluster, tracker as in the build's config"));
  reads(cmd->add_option("--reference", o.reference, "Reference trajectory (TUM) for the initial pose and the ATE"));
  cmd->add_option("--init", args->init, "uniform (±extent, [0, 2π): the paper) or gaussian (σ 1 m, 0.1 rad)")->capture_default_str();
  checked(cmd->add_option("--init-extent", o.init_extent, "Half side of the uniform initialisation [m]"), {0, 1e5, "m"})->capture_default_str();
  checked(cmd->add_option("--init-yaw-extent", o.init_yaw_extent,
                          "Half width of the uniform yaw interval around the initial yaw [rad] (π: all of [0, 2π), the paper)"),
          {0, 2 * M_PI, "rad", /*lo_open=*/true})
      ->capture_default_str();
  reads_folder(cmd->add_option("--extrinsics", o.extrinsics, "Extrinsics folder; default <traversal>/extrinsics, else the SDK values"));
  checked(cmd->add_option("--start-scan", o.start_scan, "Start at the K-th scan within the INS span (the initial pose is taken there)"), NumberRange{0, 1e12, "", false, true});
  checked(cmd->add_option("--max-scans", o.max_scans, "Localise at most N scans (0 = all)"), NumberRange{0, 1e12, "", false, true});
  writes(cmd->add_option("--log", o.log, "CSV with one line per scan: status, estimate, spread, match, filter time, point match, message (CONVENTIONS §4.1)"));
  cmd->add_flag("-q,--quiet", args->quiet, "No progress display");
  cmd->add_flag("--strict", o.strict,
                "Exit 1 (and write nothing) when the localisation did not work: never converged, ended lost, "
                "started more than 30 m from every map cell, or the traversal is not on the map or does not match it "
                "(config section quality: the share of its positions on the map, before localising, and the median "
                "share of the scan points that match the map)");
  cmd->add_flag("--json", args->json, "Print the summary as JSON instead of text (CONVENTIONS §4.1), also when --strict fails");
  writes(cmd->add_option("-o,--output", o.output, "Estimated trajectory (TUM, T_world_velodyne)"))->required();
  // Declared last: its callback runs after the other options are set, and before the required
  // options are checked (as --help), so `localize --print-config [--config FILE]` needs no map.
  cmd->add_flag_callback("--print-config", [args, seed, cmd] {
    // Before the unknown arguments would be reported: a config printed for them would look valid.
    if (!cmd->remaining().empty()) throw CLI::ExtrasError("localize", cmd->remaining());
    args->options.seed_given = seed->count() > 0;
    std::fputs(dump_localize_config_yaml(effective_localize_config(args->options)).c_str(), stdout);
    throw CLI::Success();
  }, "Print the effective configuration (defaults, --config, --particles, --threads, --seed) as YAML and exit");
  cmd->callback([args, seed] {
    refuse_format1_map(args->options.map);
    args->options.method = parse_localize_method(args->method);
    args->options.labels = LabelSelection::parse(args->labels);
    args->options.init = parse_localize_init(args->init);
    args->options.seed_given = seed->count() > 0;
    const LocalizeSummary summary = run_localize(args->options, args->quiet ? LocalizeProgressFn{} : progress_printer());
    if (args->json) std::fputs(localize_summary_json(args->options, summary).c_str(), stdout);
    else if (summary.written) print_summary(args->options, summary);
    if (!summary.failure.empty()) {
      std::fprintf(stderr, "steadymap: warning: localisation did not work: %s%s\n", summary.failure.c_str(),
                   args->options.strict ? " (--strict: nothing written)" : "");
      if (args->options.strict) throw ExitCode{1};
    }
  });
}

}  // namespace steadymap::cli
