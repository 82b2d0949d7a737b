#include "toy_world.h"

#include "../known_answer.h"

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

namespace steadymap::test {
namespace {

void add_box(ToyWorld* w, double x0, double y0, double x1, double y1) {
  const Eigen::Vector2d c[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int i = 0; i < 4; ++i) w->walls.push_back({c[i], c[(i + 1) % 4]});
}

/// A rectangle of half sizes (hx, hy) turned by angle around its centre.
void add_turned_box(ToyWorld* w, const Eigen::Vector2d& centre, double hx, double hy, double angle) {
  const Eigen::Rotation2Dd R(angle);
  const Eigen::Vector2d c[4] = {centre + R * Eigen::Vector2d(-hx, -hy), centre + R * Eigen::Vector2d(hx, -hy),
                                centre + R * Eigen::Vector2d(hx, hy), centre + R * Eigen::Vector2d(-hx, hy)};
  for (int i = 0; i < 4; ++i) w->walls.push_back({c[i], c[(i + 1) % 4]});
}

}  // namespace

ToyWorld make_toy_world() {
  ToyWorld w;
  std::mt19937 rng(5);  // fixed: the world is part of the tests' known answers
  std::uniform_real_distribution<double> half(4.0, 7.5), turn(-0.35, 0.35), unit(0.0, 1.0);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i == 2 && j == 1) continue;  // a park: no building
      // One or two turned buildings per block, each kept inside the block [25i + 1, 25i + 16].
      const int count = (i + 2 * j) % 3 == 0 ? 2 : 1;
      for (int b = 0; b < count; ++b) {
        const double hx = half(rng) / count, hy = half(rng), a = turn(rng);
        const double ex = hx * std::abs(std::cos(a)) + hy * std::abs(std::sin(a));
        const double ey = hx * std::abs(std::sin(a)) + hy * std::abs(std::cos(a));
        const double lo_x = 25.0 * i + 1.0 + ex + b * 7.5, hi_x = 25.0 * i + 16.0 - ex - (count - 1 - b) * 7.5;
        const double lo_y = 25.0 * j + 1.0 + ey, hi_y = 25.0 * j + 16.0 - ey;
        const Eigen::Vector2d centre(lo_x + std::max(0.0, hi_x - lo_x) * unit(rng),
                                     lo_y + std::max(0.0, hi_y - lo_y) * unit(rng));
        add_turned_box(&w, centre, hx, hy, a);
      }
    }
  }
  // Poles and a fence in the park, placed irregularly.
  const double poles[][2] = {{18.5, 30.0}, {18.5, 47.0}, {23.5, 58.0}, {43.0, 68.5}, {61.0, 73.5},
                             {73.5, 40.0}, {68.5, 27.0}, {36.0, 18.5}, {54.0, 33.0}, {58.0, 40.0}};
  for (const auto& p : poles) add_box(&w, p[0] - 0.25, p[1] - 0.25, p[0] + 0.25, p[1] + 0.25);
  w.walls.push_back({{52.0, 30.0}, {52.0, 38.0}});
  w.walls.push_back({{52.0, 38.0}, {57.0, 41.0}});
  return w;
}

ArchiveMetadata write_toy_archive(const ToyWorld& world, const std::string& path, int free_cells) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::unordered_map<CellKey, PointBatch, CellKeyHash> batches;
  const double v = world.voxel_size;
  auto add_point = [&](const Eigen::Vector3d& p) {
    const CellKey k = cell_key_of(p, v);
    batches.try_emplace(k, cell_center(k, v)).first->second.add(p);
  };
  for (const Wall& wall : world.walls) {
    const Eigen::Vector2d d = wall.b - wall.a;
    const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
    const int n_along = static_cast<int>(d.norm() / 0.05), n_up = static_cast<int>(world.wall_height / 0.05);
    for (int a = 0; a < n_along; ++a) {  // half-step offsets keep samples off the cell borders
      for (int u = 0; u < n_up; ++u) {
        const Eigen::Vector2d xy = wall.a + d * ((a + 0.5) / n_along) + normal * noise(rng);
        add_point({xy.x(), xy.y(), -0.05 * (u + 0.5)});
      }
    }
  }
  if (world.ground) {  // 0.15 m grid over the walls' extent and 5 m around it, σ = 1 cm about z = 0
    Eigen::AlignedBox2d box;
    for (const Wall& wall : world.walls) box.extend(wall.a).extend(wall.b);
    for (double x = box.min().x() - 5.0; x < box.max().x() + 5.0; x += 0.15) {
      for (double y = box.min().y() - 5.0; y < box.max().y() + 5.0; y += 0.15) add_point({x, y, 0.5 * noise(rng)});
    }
  }
  ArchiveMetadata m;
  m.voxel_size = v;
  m.tiling.size = {world.tile_size, world.tile_size, 20.0};
  m.tiling.origin = {0.0, 0.0, -10.0};
  m.map_classes = ClassSet::static_only();
  m.sources = {{"toy-world", 0, 1}};
  std::map<TileKey, Submap> submaps;
  auto add_cell = [&](const CellKey& k, const PointBatch& b, float log_odds) {
    NdtCell c;
    merge_statistics(&c, b.n(), b.mean_offset(), b.scatter());
    c.log_odds = log_odds;
    c.class_points = {b.n(), 0u, 0u};
    Submap& s = submaps[m.tiling.tile_of_cell(k, v)];
    s.key = m.tiling.tile_of_cell(k, v);
    s.keys.push_back(k);
    s.cells.push_back(c);
  };
  for (const auto& [k, b] : batches) add_cell(k, b, static_cast<float>(std::min(25.0, 0.405465 * b.n())));
  for (int i = 0; i < free_cells; ++i) {  // the ghost wall: Gaussians that are not occupied
    const Eigen::Vector3d centre(-3.0, 0.6 * i, -1.5);
    const CellKey k = cell_key_of(centre, v);
    PointBatch b(cell_center(k, v));
    for (int j = 0; j < 10; ++j) b.add(cell_center(k, v) + Eigen::Vector3d(0.01 * j, 0.2 * std::sin(j), 0.1 * std::cos(j)));
    add_cell(k, b, -1.0f);
  }
  std::vector<Submap> list;
  for (auto& [key, s] : submaps) list.push_back(std::move(s));
  write_archive(path, m, std::move(list));
  return m;
}

std::vector<Eigen::Vector3f> simulate_scan(const ToyWorld& world, const Eigen::Isometry3d& T_world_vehicle, unsigned seed,
                                           int azimuths, double max_range) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Eigen::Vector3f> points;
  const Eigen::Vector3d o = T_world_vehicle.translation();
  const double kDeg = M_PI / 180.0;
  for (int ring = 0; ring < 32; ++ring) {
    const double el = (-30.0 + 40.0 * ring / 31.0) * kDeg;  // HDL-32E: −30° … +10°
    for (int j = 0; j < azimuths; ++j) {
      const double az = 2.0 * M_PI * j / azimuths;
      const Eigen::Vector3d d_v(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
      const Eigen::Vector3d d = T_world_vehicle.rotation() * d_v;
      double t_max = max_range;
      if (d.z() > 1e-9) t_max = std::min(t_max, -o.z() / d.z());  // the ground (z = 0) stops the ray
      double t_hit = std::numeric_limits<double>::infinity();
      for (const Wall& w : world.walls) {
        const Eigen::Vector2d e = w.b - w.a;
        const double den = d.x() * (-e.y()) - d.y() * (-e.x());
        if (std::abs(den) < 1e-12) continue;
        const Eigen::Vector2d r(w.a.x() - o.x(), w.a.y() - o.y());
        const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
        const double u = (d.x() * r.y() - d.y() * r.x()) / den;
        if (t <= 0.0 || t >= t_max || t >= t_hit || u < 0.0 || u > 1.0) continue;
        const double z = o.z() + t * d.z();
        if (z < -world.wall_height || z > 0.0) continue;
        t_hit = t;
      }
      if (std::isfinite(t_hit)) {
        points.push_back((d_v * (t_hit + noise(rng))).cast<float>());
      } else if (world.ground && d.z() > 1e-9 && t_max < max_range) {
        points.push_back((d_v * (t_max + noise(rng))).cast<float>());
      }
    }
  }
  return points;
}

Eigen::Isometry3d vehicle_pose(const ToyWorld& world, double x, double y, double yaw) {
  return se3_from_xyzrpy(x, y, -world.sensor_height, 0.0, 0.0, yaw);
}

std::vector<Eigen::Isometry3d> toy_drive(const ToyWorld& world, double step) {
  // A loop around the inner blocks: 40 m straights joined by right-angle turns of radius 5 m.
  struct Piece {
    double length, curvature;
  };
  const double arc = M_PI / 2.0 * 5.0;
  const Piece pieces[] = {{40, 0}, {arc, -0.2}, {40, 0}, {arc, -0.2}, {40, 0}, {arc, -0.2}, {40, 0}, {arc, -0.2}};
  double x = 21.0, y = 26.0, yaw = M_PI / 2.0, s_total = 0.0;
  std::vector<Eigen::Isometry3d> poses;
  auto emit = [&] {
    const double roll = 0.01 * std::cos(s_total / 7.0), pitch = 0.01 * std::sin(s_total / 10.0);
    poses.push_back(se3_from_xyzrpy(x, y, -world.sensor_height, roll, pitch, yaw));
  };
  emit();
  double carry = 0.0;  // distance already walked towards the next emitted pose
  for (const Piece& p : pieces) {
    double left = p.length;
    while (left > 1e-9) {
      const double ds = std::min(left, step - carry);
      if (p.curvature == 0.0) {
        x += ds * std::cos(yaw);
        y += ds * std::sin(yaw);
      } else {
        const double yaw1 = yaw + p.curvature * ds;
        x += (std::sin(yaw1) - std::sin(yaw)) / p.curvature;
        y -= (std::cos(yaw1) - std::cos(yaw)) / p.curvature;
        yaw = yaw1;
      }
      left -= ds;
      carry += ds;
      s_total += ds;
      if (carry >= step - 1e-9) {
        emit();
        carry = 0.0;
      }
    }
  }
  // Known answer: four straights and four quarter turns close the loop at the start pose.
  const double gap = std::hypot(x - 21.0, y - 26.0), yaw_gap = std::abs(wrap_angle(yaw - M_PI / 2.0));
  assert_known_answer(gap <= 1e-6 && yaw_gap <= 1e-9, "toy_drive: the loop closes at (21, 26, π/2); it ends " +
                                                          std::to_string(gap) + " m and " + std::to_string(yaw_gap) + " rad away");
  return poses;
}

std::vector<Eigen::Isometry3d> drifting_odometry(const std::vector<Eigen::Isometry3d>& drive, double scale_error,
                                                 double yaw_bias) {
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 1; i < drive.size(); ++i) {
    Eigen::Isometry3d d = drive[i - 1].inverse() * drive[i];
    d.translation() *= 1.0 + scale_error;
    d.linear() = d.linear() * Eigen::AngleAxisd(yaw_bias, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.push_back(d);
  }
  return out;
}

}  // namespace steadymap::test
