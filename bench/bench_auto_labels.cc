// The auto labeller (mapper/partition/auto_labels.h) against real labels: every labelled
// SemanticKITTI scan of ../shared/data/semantickitti, as a table (docs/RESULTS.md, "Label-free
// partition"), then the three full scans without the split of oversize clusters and with persons;
// with --traversal SIM, also a simulated traversal's auto and network-like labels against its truth.
// Usage: bench_auto_labels [DATA_DIR] [--traversal SIM_TRAVERSAL] (DATA_DIR: the shared data folder).
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

#include "steadymap/pipeline/auto_label_score.h"

namespace {

using namespace steadymap;

const char* const kScans[][2] = {{"spvnas_sample/000000", "spvnas_sample/000000"},
                                 {"ssc_seq08_loop_pair/000720", "ssc_seq08_loop_pair/000720"},
                                 {"ssc_seq08_loop_pair/001500", "ssc_seq08_loop_pair/001500"},
                                 {"mmdet3d_tiny/sequences/00/velodyne/000000", "mmdet3d_tiny/sequences/00/labels/000000"}};

/// Scores every scan (rows when `print`); returns the three full scans together.
LabelAgreement score_scans(const std::string& kitti, const MapperConfig& config, bool print, double* ms_per_scan = nullptr) {
  LabelAgreement full;
  double ms = 0.0;
  for (const auto& s : kScans) {
    const auto start = std::chrono::steady_clock::now();
    const LabelAgreement a = score_auto_labels_semantickitti(kitti + s[0] + ".bin", kitti + s[1] + ".label", config);
    if (print) std::fputs(label_agreement_row(s[0], a).c_str(), stdout);
    if (a.points < 1000) continue;  // the 50-point sample
    full += a;
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 3.0;
  }
  if (ms_per_scan) *ms_per_scan = ms;
  return full;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = STEADYMAP_SHARED_DATA, traversal;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--traversal" && i + 1 < argc) traversal = argv[++i];
    else data = a;
  }
  const std::string kitti = data + "/semantickitti/";
  MapperConfig config;
  config.partition.dynamic.ground.sensor_height = kKittiSensorHeight;
  try {
    std::fputs(label_agreement_header().c_str(), stdout);
    double ms = 0.0;
    std::fputs(label_agreement_row("the three full scans", score_scans(kitti, config, true, &ms)).c_str(), stdout);
    MapperConfig no_split = config;
    no_split.auto_labels.split_cell_size = 0.0;
    std::fputs(label_agreement_row("the three, no split (split_cell_size 0)", score_scans(kitti, no_split, false)).c_str(), stdout);
    MapperConfig persons = config;
    persons.auto_labels.persons = true;
    const LabelAgreement p = score_scans(kitti, persons, false);
    std::fputs(label_agreement_row("the three, persons on", p).c_str(), stdout);
    std::printf("persons on: person recall %.3f of %llu points, person precision %.3f; labeller %.0f ms per full scan (read, label, score)\n",
                p.person_recall(), static_cast<unsigned long long>(p.person), p.person_precision(), ms);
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
