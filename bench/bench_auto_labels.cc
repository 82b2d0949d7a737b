// The auto labeller (mapper/partition/auto_labels.h) against real labels: every labelled
// SemanticKITTI scan of ../shared/data/semantickitti with at least 1000 points, as recorded
// (64 beams) and thinned to 32 beams (every other ring, partition/label_agreement.h), one row per
// scan and pooled over the tuning scans and over the others (docs/RESULTS.md §9); the labeller's
// time per scan (labelling only, one thread); the moving objects' points it keeps out of the
// static class. With --traversal SIM (repeatable), also each simulated traversal's auto and
// network-like labels against its truth: the car table of the pipeline, and every vehicle id
// (vehicle recall, static precision and recall, vehicle precision) with the labeller's time.
// Usage: bench_auto_labels [DATA_DIR] [--traversal SIM_TRAVERSAL ...] (DATA_DIR: the shared data folder).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/partition/auto_labels.h"
#include "steadymap/partition/label_table.h"
#include "steadymap/partition/label_agreement.h"
#include "steadymap/converters/truth.h"
#include "steadymap/pipeline/auto_label_score.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/partition_score.h"
#include "steadymap/pipeline/scan_preparer.h"

namespace {

using namespace steadymap;

struct RealScan {
  const char* name;
  const char* bin;
  const char* label;
  bool tuning;  ///< The labeller's thresholds were set looking at this scan.
};

const RealScan kScans[] = {
    {"segnet4d_street/000000", "segnet4d_street/velodyne/000000", "segnet4d_street/labels/000000", true},
    {"ssc_seq08_loop_pair/000720", "ssc_seq08_loop_pair/000720", "ssc_seq08_loop_pair/000720", true},
    {"segnet4d_street/000001", "segnet4d_street/velodyne/000001", "segnet4d_street/labels/000001", false},
    {"segnet4d_street/000002", "segnet4d_street/velodyne/000002", "segnet4d_street/labels/000002", false},
    {"segnet4d_street/000003", "segnet4d_street/velodyne/000003", "segnet4d_street/labels/000003", false},
    {"spvnas_sample/000000", "spvnas_sample/000000", "spvnas_sample/000000", false},
    {"ssc_seq08_loop_pair/001500", "ssc_seq08_loop_pair/001500", "ssc_seq08_loop_pair/001500", false},
};

void print_row(const std::string& name, const LabelAgreement& a, double ms) {
  std::printf("| %s | %llu | %.3f (%llu) | %.4f | %.4f | %.3f |", name.c_str(), static_cast<unsigned long long>(a.points),
              a.vehicle_recall(), static_cast<unsigned long long>(a.vehicle), a.static_precision(), a.static_recall(),
              a.vehicle_precision());
  if (ms > 0.0) std::printf(" %.1f |\n", ms);
  else std::printf(" |\n");
}

/// Moving objects (252 moving car, 254 moving person) and how many of their points the labels keep out of the static class.
struct Moving {
  std::uint64_t points[2] = {0, 0}, kept_out[2] = {0, 0};
};


}  // namespace

int main(int argc, char** argv) {
  std::string data = STEADYMAP_SHARED_DATA;
  std::vector<std::string> traversals;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--traversal" && i + 1 < argc) traversals.push_back(argv[++i]);
    else data = a;
  }
  const std::string kitti = data + "/semantickitti/";
  MapperConfig config;
  config.partition.dynamic.ground.sensor_height = kKittiSensorHeight;
  const LabelTable table = LabelTable::semantickitti();
  try {
    AutoLabeller labeller(config.auto_labels, config.partition.dynamic.ground, config.partition.dynamic.cluster);
    std::printf("| scan | beams | points | vehicle recall (n) | static precision | static recall | vehicle precision | ms per scan (labeller) |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    LabelAgreement pooled[2][2];  // [tuning][beams 64, 32]
    Moving moving;
    double ms_64 = 0.0, points_64 = 0.0;
    for (const RealScan& s : kScans) {
      const SemanticKittiScan scan = read_semantickitti_bin(kitti + s.bin + ".bin");
      const std::vector<std::uint32_t> reference = read_labels(kitti + s.label + ".label", scan.size());
      const std::vector<int> rings = kitti_rings(scan.points_sensor);
      Eigen::Isometry3d T_level_sensor = Eigen::Isometry3d::Identity();  // KITTI z up → level z down
      T_level_sensor.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix();
      for (int beams : {64, 32}) {
        std::vector<Eigen::Vector3f> points;
        std::vector<std::uint32_t> truth;
        for (std::size_t i = 0; i < scan.size(); ++i) {
          if (beams == 32 && rings[i] % 2) continue;
          points.push_back(scan.points_sensor[i]);
          truth.push_back(reference[i]);
        }
        std::vector<std::uint32_t> labels;
        double best = 1e30;
        for (int repeat = 0; repeat < 3; ++repeat) {  // best of three: the labeller alone, one thread
          const auto start = std::chrono::steady_clock::now();
          labeller.label(points, T_level_sensor, &labels);
          best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        LabelAgreement a;
        tally_agreement(labels, truth, table, &a);
        pooled[s.tuning ? 1 : 0][beams == 64 ? 0 : 1] += a;
        print_row(std::string(s.name) + (s.tuning ? " (tuning)" : "") + " | " + std::to_string(beams), a, best);
        if (beams == 64) {
          ms_64 += best, points_64 += static_cast<double>(points.size());
          for (std::size_t i = 0; i < truth.size(); ++i) {
            const std::uint32_t t = truth[i] & 0xFFFFu;
            if (t != 252 && t != 254) continue;
            const int k = t == 252 ? 0 : 1;
            ++moving.points[k];
            moving.kept_out[k] += table.class_of(labels[i]) != DynamicClass::kStatic;
          }
        }
      }
    }
    const char* beams_name[2] = {"64", "32"};
    for (int b = 0; b < 2; ++b) {
      print_row(std::string("**pooled, held-out scans** | ") + beams_name[b], pooled[0][b], 0.0);
      print_row(std::string("pooled, tuning scans | ") + beams_name[b], pooled[1][b], 0.0);
    }
    const double n_scans = sizeof kScans / sizeof kScans[0];
    std::printf("labeller: %.1f ms per 64-beam scan of %.0f points on average (best of 3, one thread)\n", ms_64 / n_scans,
                points_64 / n_scans);
    std::printf("moving points (64 beams) out of the static class by the labels alone: moving-car (252) %llu of %llu, "
                "moving-person (254) %llu of %llu\n",
                static_cast<unsigned long long>(moving.kept_out[0]), static_cast<unsigned long long>(moving.points[0]),
                static_cast<unsigned long long>(moving.kept_out[1]), static_cast<unsigned long long>(moving.points[1]));
    for (const std::string& traversal : traversals) {
      PartitionScoreOptions o;
      o.traversal = traversal;
      o.poses = PoseSource::kTruth;
      o.labels = LabelSelection::parse("auto");
      std::printf("\nsimulated traversal %s\n", traversal.c_str());
      // The traversal's auto labels and its network-like ones against its truth ids, every vehicle id;
      // ms: the labels' time per scan (reading, deskew and labelling; wall clock).
      const std::uint64_t scans = std::max<std::uint64_t>(1, build::make_plan(scoring_build_options(o)).total_scans);
      LabelAgreement agreement[2];
      double ms[2] = {0.0, 0.0};
      for (int k = 0; k < 2; ++k) {
        o.labels = LabelSelection::parse(k == 0 ? "auto" : "");
        const auto start = std::chrono::steady_clock::now();
        agreement[k] = score_labels_against_truth(o);
        ms[k] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / static_cast<double>(scans);
      }
      std::fputs(label_agreement_header().c_str(), stdout);
      std::fputs(label_agreement_row("simulated: auto labels", agreement[0]).c_str(), stdout);
      std::fputs(label_agreement_row("simulated: its network-like labels", agreement[1]).c_str(), stdout);
      std::printf("\n| labels | points | vehicle recall (n) | static precision | static recall | vehicle precision | ms per scan (read, deskew, label) |\n");
      std::printf("|---|---|---|---|---|---|---|\n");
      print_row("auto", agreement[0], ms[0]);
      print_row("network-like", agreement[1], ms[1]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_auto_labels: %s\n", e.what());
    return 2;
  }
  return 0;
}
