// The real SemanticKITTI samples: sizes, the class histograms their labels imply (counted
// independently with Python's array module), z-up geometry, and broken files.
#include "steadymap/converters/semantickitti.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>

#include "converters_test_util.h"

namespace steadymap {
namespace {

std::map<std::uint32_t, std::size_t> histogram(const std::vector<std::uint32_t>& labels) {
  std::map<std::uint32_t, std::size_t> h;
  for (std::uint32_t v : labels) ++h[semantic_of(v)];
  return h;
}

TEST(SemanticKitti, SpvnasSampleHistogram) {
  const std::string base = test::shared_data("semantickitti/spvnas_sample/000000").string();
  const SemanticKittiScan scan = read_semantickitti_bin(base + ".bin");
  ASSERT_EQ(scan.size(), 123389u);
  const auto labels = read_labels(base + ".label", scan.size());
  const auto h = histogram(labels);
  EXPECT_EQ(h.at(0), 4458u);
  EXPECT_EQ(h.at(10), 544u);    // car
  EXPECT_EQ(h.at(40), 20975u);  // road
  EXPECT_EQ(h.at(48), 30092u);  // sidewalk
  EXPECT_EQ(h.at(70), 24514u);  // vegetation
  EXPECT_EQ(h.at(72), 30925u);  // terrain
  EXPECT_EQ(h.at(252), 990u);   // moving car
  EXPECT_EQ(h.at(254), 138u);   // moving person
  EXPECT_EQ(h.size(), 19u);
  std::size_t with_instance = 0;
  for (std::uint32_t v : labels) with_instance += instance_of(v) != 0;
  EXPECT_EQ(with_instance, 1712u);
  // z up: road points lie ~1.7 m below the sensor (KITTI's Velodyne height 1.73 m).
  std::vector<float> road_z;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (semantic_of(labels[i]) == 40) road_z.push_back(scan.points_sensor[i].z());
  }
  std::nth_element(road_z.begin(), road_z.begin() + static_cast<std::ptrdiff_t>(road_z.size() / 2), road_z.end());
  EXPECT_NEAR(road_z[road_z.size() / 2], -1.73f, 0.3f);
}

TEST(SemanticKitti, LoopPairAndTinySample) {
  const std::string dir = test::shared_data("semantickitti/ssc_seq08_loop_pair/").string();
  const auto a = read_semantickitti_bin(dir + "000720.bin");
  const auto b = read_semantickitti_bin(dir + "001500.bin");
  EXPECT_EQ(a.size(), 126661u);
  EXPECT_EQ(b.size(), 126458u);
  const auto ha = histogram(read_labels(dir + "000720.label", a.size()));
  const auto hb = histogram(read_labels(dir + "001500.label", b.size()));
  EXPECT_EQ(ha.at(40), 39937u);
  EXPECT_EQ(ha.at(254), 10u);
  EXPECT_EQ(hb.at(40), 45843u);
  EXPECT_EQ(hb.at(32), 46u);  // motorcyclist
  EXPECT_EQ(hb.at(254), 278u);
  const std::string tiny = test::shared_data("semantickitti/mmdet3d_tiny/sequences/00/").string();
  const auto t = read_semantickitti_bin(tiny + "velodyne/000000.bin");
  ASSERT_EQ(t.size(), 50u);
  const auto ht = histogram(read_labels(tiny + "labels/000000.label", t.size()));
  EXPECT_EQ(ht, (std::map<std::uint32_t, std::size_t>{{0, 2}, {50, 25}, {52, 1}, {70, 17}, {71, 3}, {80, 2}}));
}

TEST(SemanticKitti, BrokenFiles) {
  const auto dir = test::scratch_dir("converters_semantickitti_bad");
  const std::string labels = test::shared_data("semantickitti/mmdet3d_tiny/sequences/00/labels/000000.label").string();
  EXPECT_INPUT_ERROR(read_labels(labels, 51), "000000.label: label count",
                     "expected 51 labels (one per scan point), found 50");
  test::write_bytes(dir / "odd.label", std::vector<char>(7, 0));
  EXPECT_INPUT_ERROR(read_labels((dir / "odd.label").string(), 1), "expected 4·N bytes", "found 7 bytes");
  test::write_bytes(dir / "short.bin", std::vector<char>(20, 0));
  EXPECT_INPUT_ERROR(read_semantickitti_bin((dir / "short.bin").string()), "expected 16·N bytes", "found 20 bytes");
  std::vector<char> nan_bytes(32, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan_bytes.data() + 24, &nan, 4);
  test::write_bytes(dir / "nan.bin", nan_bytes);
  EXPECT_INPUT_ERROR(read_semantickitti_bin((dir / "nan.bin").string()), "byte offset 24 (point 1)", "finite float32");
  EXPECT_INPUT_ERROR(read_labels((dir / "none.label").string(), 3), "none.label", "cannot open label file");
  write_labels((dir / "w.label").string(), {10u | (5u << 16), 252u});
  const auto back = read_labels((dir / "w.label").string(), 2);
  EXPECT_EQ(semantic_of(back[0]), 10u);
  EXPECT_EQ(instance_of(back[0]), 5u);
  EXPECT_EQ(back[1], 252u);
}

}  // namespace
}  // namespace steadymap
