// steadymap merge: NDT-OM maps of one world frame, voxel size and tiling into one (exact cell merge).
#include <cstdio>
#include <memory>

#include "archive_checks.h"
#include "commands.h"
#include "output_roles.h"
#include "steadymap/pipeline/map_merge.h"

namespace steadymap::cli {

void add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge",
                                 "Merge NDT-OM maps of one world frame, voxel size and tiling (e.g. one per traversal) into one map, "
                                 "submap by submap (exit 2 with the reason when they cannot be merged)");
  auto o = std::make_shared<MergeOptions>();
  reads(cmd->add_option("inputs", o->inputs, "Input maps (.h5), fused in this order"))->required();
  writes(cmd->add_option("-o,--output", o->output, "Output archive (.h5), written atomically"))->required();
  cmd->callback([o] {
    for (const std::string& in : o->inputs) refuse_format1_map(in);
    o->command_line = "steadymap merge";
    for (const std::string& in : o->inputs) o->command_line += " " + in;
    o->command_line += " -o " + o->output;
    const MergeSummary s = merge_maps(*o);
    std::printf("wrote %s: %zu maps merged, %zu submaps, %zu cells (%zu cells in the inputs)\n", o->output.c_str(), s.inputs, s.submaps,
                s.cells, s.cells_in);
    std::printf("time %.1f s, peak RSS %.0f MB\n", s.seconds, s.peak_rss_mb);
  });
}

}  // namespace steadymap::cli
