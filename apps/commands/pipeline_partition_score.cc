// steadymap partition-score: the partition f_d of a simulated traversal against its truth.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "steadymap/pipeline/partition_score.h"

namespace steadymap::cli {

void add_partition_score_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("partition-score", "Score the partition f_d (dynamic and semantic filters) against a simulated traversal's truth");
  struct Args {
    std::string traversal, poses = "gt", config, extrinsics, labels;
    std::uint64_t max_scans = 0;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  reads_folder(cmd->add_option("--traversal", a->traversal, "Simulated traversal folder (with truth/; labels: see --labels)"))->required();
  reads_folder(cmd->add_option("--labels", a->labels, kLabelsHelp));
  reads(cmd->add_option("--poses", a->poses, "gt (aligned radar ground truth, default) or truth (simulator poses)"));
  reads(cmd->add_option("--config", a->config, "YAML configuration (partition/ground/cluster/tracker keys apply)"));
  reads_folder(cmd->add_option("--extrinsics", a->extrinsics, "Extrinsics folder; default <traversal>/extrinsics, else the SDK values"));
  checked(cmd->add_option("--max-scans", a->max_scans, "Score at most N scans (0 = all)"), NumberRange{0, 1e12, "", false, true});
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->callback([a] {
    PartitionScoreOptions o;
    o.traversal = a->traversal;
    o.poses = parse_pose_source(a->poses, {PoseSource::kGroundTruth, PoseSource::kTruth}, "--poses");
    o.labels = LabelSelection::parse(a->labels);
    o.extrinsics_dir = a->extrinsics;
    if (!a->config.empty()) o.config = load_mapper_config(a->config);
    o.max_scans = a->max_scans;
    const PartitionScore s = score_partition(o);
    std::printf("%s\n", a->json ? partition_score_to_json(s).c_str() : partition_score_to_text(s).c_str());
  });
}

}  // namespace steadymap::cli
