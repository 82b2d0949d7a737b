// The auto labeller (mapper/partition/auto_labels.h) against real labels: every labelled
// SemanticKITTI scan of ../shared/data/semantickitti, as a table (docs/RESULTS.md, "Label-free
// partition"); with --traversal SIM, also a simulated traversal against its truth ids.
// Usage: bench_auto_labels [DATA_DIR] [--traversal SIM_TRAVERSAL] (DATA_DIR default: the shared data folder).
#include <cstdio>
#include <exception>
#include <string>

#include "steadymap/pipeline/auto_label_score.h"

int main(int argc, char** argv) {
  using namespace steadymap;
  std::string data = STEADYMAP_SHARED_DATA, traversal;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--traversal" && i + 1 < argc) traversal = argv[++i];
    else data = a;
  }
  const std::string kitti = data + "/semantickitti/";
  MapperConfig config;
  config.partition.dynamic.ground.sensor_height = kKittiSensorHeight;
  const char* scans[][2] = {{"spvnas_sample/000000", "spvnas_sample/000000"},
                            {"ssc_seq08_loop_pair/000720", "ssc_seq08_loop_pair/000720"},
                            {"ssc_seq08_loop_pair/001500", "ssc_seq08_loop_pair/001500"},
                            {"mmdet3d_tiny/sequences/00/velodyne/000000", "mmdet3d_tiny/sequences/00/labels/000000"}};
  try {
    std::fputs(label_agreement_header().c_str(), stdout);
    LabelAgreement full;
    for (const auto& s : scans) {
      const LabelAgreement a = score_auto_labels_semantickitti(kitti + s[0] + ".bin", kitti + s[1] + ".label", config);
      std::fputs(label_agreement_row(s[0], a).c_str(), stdout);
      if (a.points > 1000) full += a;
    }
    std::fputs(label_agreement_row("the three full scans", full).c_str(), stdout);
    if (!traversal.empty()) {
      PartitionScoreOptions o;
      o.traversal = traversal;
      o.poses = PoseSource::kTruth;
      o.labels = LabelSelection::parse("auto");
      std::fputs(label_agreement_row("simulated: auto labels", score_labels_against_truth(o)).c_str(), stdout);
      o.labels = LabelSelection::parse("");
      std::fputs(label_agreement_row("simulated: its network-like labels", score_labels_against_truth(o)).c_str(), stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_auto_labels: %s\n", e.what());
    return 2;
  }
  return 0;
}
