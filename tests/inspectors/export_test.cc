// Exports read back by the real tools: PCL's PCD and PLY readers, OctoMap's readBinary. (beluga's
// layout is read back by h5py in io_cli_test.py.) The only PCL unit of the inspectors tests.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <pcl/PolygonMesh.h>

#include "io_test_maps.h"
#include "steadymap/inspectors/diff.h"
#include "steadymap/inspectors/exporters.h"
#include "steadymap/inspectors/render_palette.h"
#include "test_util.h"

namespace steadymap {
namespace {

class ExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("export");
    street_ = testing::make_street_maps();
    testing::write_baseline_map(path("baseline.h5"), street_);
    testing::write_static_map(path("static.h5"), street_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::size_t baseline_cells() const { return street_.static_keys.size() + street_.car_keys.size() + street_.mixed_keys.size(); }
  std::filesystem::path dir_;
  testing::StreetMaps street_;
};

std::vector<std::string> field_names(const pcl::PCLPointCloud2& cloud) {
  std::vector<std::string> names;
  for (const auto& f : cloud.fields) names.push_back(f.name);
  return names;
}

/// The point of `cloud` nearest to p, and its distance.
template <typename PointT>
std::pair<const PointT*, double> nearest(const pcl::PointCloud<PointT>& cloud, const Eigen::Vector3d& p) {
  const PointT* best = nullptr;
  double d_best = 1e30;
  for (const PointT& q : cloud) {
    const double d = (Eigen::Vector3d(q.x, q.y, q.z) - p).norm();
    if (d < d_best) d_best = d, best = &q;
  }
  return {best, d_best};
}

TEST_F(ExportTest, PcdIsReadByPcl) {
  const ExportStats stats = export_map(path("baseline.h5"), path("baseline.pcd"), ExportFormat::kPcd);
  EXPECT_EQ(stats.written, baseline_cells());
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(path("baseline.pcd"), blob), 0);
  EXPECT_EQ(blob.width * blob.height, baseline_cells());
  EXPECT_EQ(field_names(blob), (std::vector<std::string>{"x", "y", "z", "rgb", "dynamic_class", "n", "log_odds", "occupancy",
                                                          "s_points", "e_points", "d_points"}));
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  const NdtCell& car = street_.car_cells[0];
  const auto [point, distance] = nearest(cloud, car.mean_world(street_.car_keys[0], 0.6));
  EXPECT_LT(distance, 1e-5);  // float32 of the world mean
  EXPECT_EQ((Rgb{point->r, point->g, point->b}), kSemiStaticColor);
  pcl::PointCloud<pcl::PointXYZ> plain;  // Readers that know only x y z also work.
  ASSERT_EQ(pcl::io::loadPCDFile(path("baseline.pcd"), plain), 0);
  EXPECT_EQ(plain.size(), baseline_cells());
}

TEST_F(ExportTest, PlyIsReadByPcl) {
  const ExportStats stats = export_map(path("baseline.h5"), path("baseline.ply"), ExportFormat::kPly);
  EXPECT_EQ(stats.written, baseline_cells());
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPLYFile(path("baseline.ply"), blob), 0);
  EXPECT_EQ(blob.width * blob.height, baseline_cells());
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  const auto [point, distance] = nearest(cloud, street_.static_cells[0].mean_world(street_.static_keys[0], 0.6));
  EXPECT_LT(distance, 1e-5);
  EXPECT_EQ((Rgb{point->r, point->g, point->b}), kStaticColor);
}

TEST_F(ExportTest, DiffCellsAsPointsAreReadByPcl) {
  for (const std::string name : {"diff.ply", "diff.pcd"}) {
    auto sink = make_point_sink(path(name), diff_point_fields());
    const DiffResult r = diff_archives(path("baseline.h5"), path("static.h5"), {}, sink.get());
    EXPECT_EQ(r.points_written, street_.car_keys.size() + street_.mixed_keys.size());
    pcl::PCLPointCloud2 blob;
    const int rc = name == "diff.ply" ? pcl::io::loadPLYFile(path(name), blob) : pcl::io::loadPCDFile(path(name), blob);
    ASSERT_EQ(rc, 0) << name;
    EXPECT_EQ(blob.width * blob.height, r.points_written) << name;
  }
  EXPECT_TRUE(test::no_temporary_files(dir_));
}

TEST_F(ExportTest, OctomapIsReadByOctomap) {
  // Make one cell free and one unknown to see all three kinds.
  std::vector<NdtCell> cells = street_.static_cells;
  cells[0].log_odds = -1.5f;
  cells[1].log_odds = 0.0f;
  testing::write_cells(path("occ.h5"), testing::test_metadata(ClassSet::static_only()), street_.static_keys, cells);
  const ExportStats stats = export_map(path("occ.h5"), path("occ.bt"), ExportFormat::kOctomap);
  EXPECT_EQ(stats.occupied, cells.size() - 2);
  EXPECT_EQ(stats.free, 1u);
  EXPECT_EQ(stats.skipped, 1u);
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(path("occ.bt")));
  EXPECT_NEAR(tree.getResolution(), 0.6, 1e-12);
  std::uint64_t occupied = 0, free = 0;  // In voxels at the finest depth (pruned leaves hold 8^k).
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const std::uint64_t voxels = 1ull << (3 * (tree.getTreeDepth() - it.getDepth()));
    (tree.isNodeOccupied(*it) ? occupied : free) += voxels;
  }
  EXPECT_EQ(occupied, stats.occupied);
  EXPECT_EQ(free, stats.free);
  const auto state = [&](const CellKey& k) {
    const Eigen::Vector3d c = cell_center(k, 0.6);
    const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
    return node ? (tree.isNodeOccupied(node) ? 1 : 0) : -1;
  };
  EXPECT_EQ(state(street_.static_keys[0]), 0);
  EXPECT_EQ(state(street_.static_keys[1]), -1);
  EXPECT_EQ(state(street_.static_keys[2]), 1);
}

TEST_F(ExportTest, OctomapFullTreeKeepsTheLogOddsAndFlipsToFlu) {
  std::vector<NdtCell> cells = street_.static_cells;
  cells[0].log_odds = -1.5f;
  cells[2].log_odds = 12.25f;  // beyond OctoMap's default clamp (3.5): must survive
  testing::write_cells(path("lo.h5"), testing::test_metadata(ClassSet::static_only()), street_.static_keys, cells);
  for (const MapFrame frame : {MapFrame::kFrd, MapFrame::kFlu}) {
    const std::string out = path(std::string("lo_") + to_string(frame) + ".ot");
    export_map(path("lo.h5"), out, ExportFormat::kOctomapFull, CellSelection::kWithPoints, frame);
    std::unique_ptr<octomap::AbstractOcTree> tree_any(octomap::AbstractOcTree::read(out));
    auto* tree = dynamic_cast<octomap::OcTree*>(tree_any.get());
    ASSERT_NE(tree, nullptr);
    for (const std::size_t i : {std::size_t{0}, std::size_t{2}}) {
      const Eigen::Vector3d c = to_frame(frame, cell_center(street_.static_keys[i], 0.6));
      const octomap::OcTreeNode* node = tree->search(c.x(), c.y(), c.z());
      ASSERT_NE(node, nullptr) << to_string(frame) << " cell " << i;
      EXPECT_FLOAT_EQ(node->getLogOdds(), cells[i].log_odds) << to_string(frame) << " cell " << i;
    }
  }
  EXPECT_EQ(parse_export_format("ot"), ExportFormat::kOctomapFull);
}

TEST_F(ExportTest, EllipsoidMeshIsReadByPclAndSitsAtSigma) {
  const double sigma = 2.0;
  const ExportStats stats = export_map(path("baseline.h5"), path("ellipsoids.ply"), ExportFormat::kEllipsoids,
                                       CellSelection::kWithPoints, MapFrame::kFlu, sigma);
  ASSERT_GT(stats.written, 0u);
  pcl::PolygonMesh mesh;
  ASSERT_EQ(pcl::io::loadPLYFile(path("ellipsoids.ply"), mesh), 0);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  ASSERT_EQ(vertices.size(), 12 * stats.written);
  ASSERT_EQ(mesh.polygons.size(), 20 * stats.written);
  // The first written cell: every vertex lies at Mahalanobis distance sigma from its Gaussian (flu).
  const ArchiveReader reader(path("baseline.h5"));
  for (const SubmapInfo& info : reader.index()) {
    const Submap submap = to_frame(MapFrame::kFlu, reader.load_submap(info.key));
    for (std::size_t i = 0; i < submap.cells.size(); ++i) {
      Eigen::Vector3d offset;
      Eigen::Matrix3d cov;
      if (!(submap.cells[i].log_odds > 0) || !cell_gaussian(submap.cells[i], reader.metadata().gaussian, &offset, &cov)) continue;
      const Eigen::Vector3d mean = cell_center(submap.keys[i], reader.metadata().voxel_size) + offset;
      for (int v = 0; v < 12; ++v) {
        const Eigen::Vector3d d = vertices[v].getVector3fMap().cast<double>() - mean;
        EXPECT_NEAR(std::sqrt(d.dot(cov.inverse() * d)), sigma, 1e-3);
      }
      for (int f = 0; f < 20; ++f) EXPECT_LT(mesh.polygons[f].vertices[2], 12u);
      return;
    }
  }
  FAIL() << "no cell with a Gaussian";
}

}  // namespace
}  // namespace steadymap
