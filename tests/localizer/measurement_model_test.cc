// The D2D score of NDT-MCL and the normalised log-likelihood against hand-computed values on a
// one-cell map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "measurement_model.h"
#include "steadymap/formats/io/archive.h"
#include "test_util.h"

namespace steadymap::internal {
namespace {

/// A map with one occupied cell around p = (6.3, 0.3, −1.5) (a vertical wall patch facing x).
struct OneCellMap {
  OneCellMap() {
    const auto dir = test::scratch_dir("localizer_one_cell_map_" + std::to_string(::getpid()));  // parallel ctest processes
    path = (dir / "one.h5").string();
    ArchiveMetadata m;
    const CellKey key = cell_key_of({6.3, 0.3, -1.5}, m.voxel_size);
    PointBatch batch(cell_center(key, m.voxel_size));
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) batch.add({6.3 + 0.01 * ((i + j) % 3 - 1), 0.06 + 0.1 * i, -1.75 + 0.1 * j});
    }
    NdtCell cell;
    merge_statistics(&cell, batch.n(), batch.mean_offset(), batch.scatter());
    cell.log_odds = 5.0f;
    EXPECT_TRUE(cell_gaussian(cell, m.gaussian, &mean_offset, &cov));
    mean_world = cell_center(key, m.voxel_size) + mean_offset;
    write_archive(path, m, {Submap{m.tiling.tile_of_cell(key, m.voxel_size), {key}, {cell}}});
    view = std::make_unique<NdtMapView>(path);
    view->prepare(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)));
    std::filesystem::remove_all(dir);  // the view holds what it needs in memory
  }
  std::string path;
  Eigen::Vector3d mean_offset, mean_world;
  Eigen::Matrix3d cov;
  std::unique_ptr<NdtMapView> view;
};

TEST(MeasurementModel, D2dScoreOfOnePairMatchesTheFormula) {
  OneCellMap map;
  MeasurementConfig config;
  MeasurementModel model(config, *map.view, false);
  // A scan cell 0.1 m in front of the wall, seen from a particle at (1, 0.2) facing +x... rotated by 0.05.
  ScanCell c;
  c.mean_vehicle = {5.25, 0.05, -1.5};
  c.cov_vehicle = Eigen::Vector3d(0.002, 0.03, 0.03).asDiagonal();
  const SharedAttitude level{0.0, 0.0, 0.0};
  const auto scan = prepare_scan({c}, level);
  const double x = 1.0, y = 0.2, yaw = 0.05;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d q = R * c.mean_vehicle + Eigen::Vector3d(x, y, 0);
  ASSERT_EQ(cell_key_of(q, 0.6), cell_key_of(map.mean_world, 0.6));
  const Eigen::Vector3d d = map.mean_world - q;
  const double l = d.dot((map.cov + R * c.cov_vehicle * R.transpose()).inverse() * d);
  const ParticleFit fit = model.score(x, y, yaw, scan);
  EXPECT_NEAR(fit.log_weight_increment, std::log(1.0 + 0.1 + 0.9 * std::exp(-0.05 * l / 2.0)), 1e-6);
  EXPECT_EQ(fit.inliers, l < 9.0 ? 1u : 0u);
  // Far from the cell: no pair, score 1, log 0.
  EXPECT_EQ(model.score(x + 10.0, y, yaw, scan).log_weight_increment, 0.0);

  MeasurementConfig ll = config;
  ll.model = ScoreModel::kNormalizedLogLik;
  MeasurementModel loglik(ll, *map.view, false);
  EXPECT_NEAR(loglik.score(x, y, yaw, scan).log_weight_increment, ll.loglik_scale * -0.5 * std::min(l, 9.0), 1e-6);
  EXPECT_NEAR(loglik.score(x + 10.0, y, yaw, scan).log_weight_increment, ll.loglik_scale * -0.5 * 9.0, 1e-12);
}

TEST(MeasurementModel, FaceNeighboursFindTheCellNextDoor) {
  OneCellMap map;
  MeasurementConfig config;
  ScanCell c;
  c.mean_vehicle = map.mean_world + Eigen::Vector3d(-0.6, 0.0, 0.0);  // one cell short of the wall
  c.cov_vehicle = Eigen::Vector3d(0.01, 0.03, 0.03).asDiagonal();
  const auto scan = prepare_scan({c}, SharedAttitude{});
  MeasurementModel containing(config, *map.view, false);
  EXPECT_EQ(containing.score(0.0, 0.0, 0.0, scan).log_weight_increment, 0.0);
  config.neighbours = MapNeighbours::kFaces;
  MeasurementModel faces(config, *map.view, false);
  EXPECT_GT(faces.score(0.0, 0.0, 0.0, scan).log_weight_increment, std::log(1.1) - 1e-9);
}

TEST(MeasurementModel, RollPitchAndHeightComeFromTheSharedAttitude) {
  OneCellMap map;
  ScanCell c;
  c.mean_vehicle = {5.0, 0.0, 0.0};
  c.cov_vehicle = Eigen::Matrix3d::Identity() * 0.01;
  const SharedAttitude attitude{-1.5, 0.0, 0.1};
  const auto scan = prepare_scan({c}, attitude);
  const Eigen::Vector3d expected = attitude.rotation() * c.mean_vehicle + Eigen::Vector3d(0, 0, -1.5);
  EXPECT_NEAR(scan[0].ax, expected.x(), 1e-12);
  EXPECT_NEAR(scan[0].az, expected.z(), 1e-12);
}

}  // namespace
}  // namespace steadymap::internal
