// The auto labeller on synthetic scans: the footprint fit, the vehicle priors, the split of a car
// touching a hedge, the points inside a vehicle's box, and the config's errors.
#include <gtest/gtest.h>

#include <cmath>

#include "steadymap/partition/auto_labels.h"
#include "steadymap/partition/label_table.h"

namespace steadymap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSensorHeight = 1.9;  // GroundConfig's prior; the sensor frame is z down

/// A synthetic scan in the sensor frame (z down, level): flat ground rings and upright boxes.
struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::vector<int> object;  // per point: −1 ground, else the index of the box it samples

  Scene() {
    for (double r = 2.0; r < 50.0; r += 0.3 + 0.02 * r) {
      for (double a = -kPi; a < kPi; a += 0.005) add(r * std::cos(a), r * std::sin(a), 0.0, -1);
    }
  }
  void add(double x, double y, double height, int id) {
    points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(kSensorHeight - height));
    object.push_back(id);
  }
  /// The four upright sides of a box: footprint centre (x, y), length along the heading `yaw`,
  /// width, sides from `bottom` to `top` above the ground, sampled every 5 cm.
  int add_box(double x, double y, double yaw, double length, double width, double top, double bottom = 0.3) {
    const int id = boxes++;
    const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
    for (double h = bottom; h <= top + 1e-9; h += 0.1) {
      for (double s = -0.5; s <= 0.5 + 1e-9; s += 0.05 / length) {
        for (double side : {-0.5, 0.5}) {
          const Eigen::Vector2d p = Eigen::Vector2d(x, y) + s * length * u + side * width * v;
          add(p.x(), p.y(), h, id);
        }
      }
      for (double s = -0.5; s <= 0.5 + 1e-9; s += 0.05 / width) {
        for (double side : {-0.5, 0.5}) {
          const Eigen::Vector2d p = Eigen::Vector2d(x, y) + side * length * u + s * width * v;
          add(p.x(), p.y(), h, id);
        }
      }
    }
    return id;
  }
  int boxes = 0;
};

/// Share of the points of box `id` that got `label`.
double share(const Scene& s, const std::vector<std::uint32_t>& labels, int id, std::uint32_t label) {
  std::size_t n = 0, hit = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (s.object[i] != id) continue;
    ++n;
    hit += labels[i] == label;
  }
  return n ? static_cast<double>(hit) / static_cast<double>(n) : -1.0;
}

std::vector<std::uint32_t> label(const Scene& s, AutoLabelConfig config = {}, AutoLabelStats* stats = nullptr) {
  AutoLabeller labeller(config, GroundConfig{}, ClusterConfig{});
  std::vector<std::uint32_t> labels;
  labeller.label(s.points, Eigen::Isometry3d::Identity(), &labels, stats);
  EXPECT_EQ(labels.size(), s.points.size());
  return labels;
}

TEST(Footprint, FitsTheRectangleOfAnLShape) {
  // The two sides of a 4.4 × 1.8 m car facing the sensor, turned by 30°.
  const double yaw = 30.0 * kPi / 180.0;
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x()), corner(10.0, 5.0);
  std::vector<Eigen::Vector2f> pts;
  for (double s = 0.0; s <= 4.4 + 1e-9; s += 0.05) pts.push_back((corner + s * u).cast<float>());
  for (double s = 0.05; s <= 1.8 + 1e-9; s += 0.05) pts.push_back((corner + s * v).cast<float>());
  const Footprint f = fit_footprint(pts);
  EXPECT_NEAR(f.length, 4.4, 0.05);
  EXPECT_NEAR(f.width, 1.8, 0.05);
  EXPECT_NEAR(f.heading, yaw, 0.02);
  EXPECT_NEAR((f.centre - (corner + 2.2 * u + 0.9 * v)).norm(), 0.0, 0.05);
}

TEST(Footprint, OnePointIsAZeroBoxAtIt) {
  const Footprint f = fit_footprint({Eigen::Vector2f(3.0f, -1.0f)});
  EXPECT_EQ(f.length, 0.0);
  EXPECT_EQ(f.width, 0.0);
  EXPECT_NEAR(f.centre.x(), 3.0, 1e-6);
  EXPECT_TRUE(fit_footprint({}).centre.isZero());
}

TEST(AutoLabeller, VehiclesAreCarsGroundIsRoadAndTheRestIsStatic) {
  Scene s;
  const int car = s.add_box(12.0, 4.0, 0.4, 4.5, 1.8, 1.5);
  const int van = s.add_box(-15.0, -6.0, 1.2, 6.0, 2.0, 2.6);           // taller than a car, van-long
  const int lorry = s.add_box(20.0, -12.0, 0.0, 10.0, 2.5, 3.6);        // a lorry: 10 m, within the lorry priors
  const int bush = s.add_box(-8.0, 9.0, 0.0, 1.6, 1.4, 2.5, 0.0);       // car-sized but too tall for a car
  const int pole = s.add_box(5.0, -10.0, 0.0, 0.3, 0.3, 4.0, 0.0);
  const int wall = s.add_box(0.0, 25.0, 0.0, 12.0, 0.3, 3.0, 0.0);
  const int floating = s.add_box(-20.0, 15.0, 0.0, 3.0, 2.0, 2.4, 1.6);  // a canopy, not on the ground
  AutoLabelStats stats;
  const std::vector<std::uint32_t> labels = label(s, {}, &stats);
  EXPECT_GT(share(s, labels, car, auto_label::kCar), 0.99);
  EXPECT_GT(share(s, labels, van, auto_label::kCar), 0.99);
  EXPECT_GT(share(s, labels, lorry, auto_label::kCar), 0.99);
  for (int other : {bush, pole, wall, floating}) EXPECT_EQ(share(s, labels, other, auto_label::kCar), 0.0) << "box " << other;
  EXPECT_GT(share(s, labels, wall, auto_label::kOther), 0.85);  // the rest, its foot, is ground
  EXPECT_GT(share(s, labels, -1, auto_label::kGround), 0.98);
  EXPECT_EQ(stats.vehicles, 3u);
  // The labels go through the semantic filter like a network's: cars semi-static, the rest static.
  const LabelTable table = LabelTable::semantickitti();
  EXPECT_EQ(table.class_of(auto_label::kCar), DynamicClass::kSemiStatic);
  EXPECT_EQ(table.class_of(auto_label::kGround), DynamicClass::kStatic);
  EXPECT_EQ(table.class_of(auto_label::kOther), DynamicClass::kStatic);
}

TEST(AutoLabeller, APartialViewShorterThanTheCarIsStillACar) {
  AutoLabeller labeller({}, GroundConfig{}, ClusterConfig{});
  ClusterShape rear;  // the rear of a car seen end-on: 1.8 m wide, 0.2 m deep, roof at 1.45 m
  rear.points = 200;
  rear.top = 1.45;
  rear.bottom = 0.2;
  rear.footprint.length = 1.8;
  rear.footprint.width = 0.2;
  EXPECT_EQ(labeller.classify(rear), auto_label::kCar);
  ClusterShape far = rear;  // from afar only up to the beltline
  far.top = 0.8;
  EXPECT_EQ(labeller.classify(far), auto_label::kCar);
  ClusterShape post = rear;  // a part narrower than any car
  post.footprint.length = 1.0;
  EXPECT_EQ(labeller.classify(post), auto_label::kOther);
  ClusterShape wide = rear;  // wider than the EU maximum
  wide.footprint.width = 3.0;
  EXPECT_EQ(labeller.classify(wide), auto_label::kOther);
  ClusterShape tall = rear;  // an end-on van looks like a tree: left out
  tall.top = 2.6;
  EXPECT_EQ(labeller.classify(tall), auto_label::kOther);
  tall.footprint.length = 5.5;  // a van from the side
  EXPECT_EQ(labeller.classify(tall), auto_label::kCar);
}

TEST(AutoLabeller, ACarAgainstAHedgeIsSplitOffIt) {
  // The car's side at y = 2.05 and the hedge's at y = 2.45: touching 0.4 m cells, apart on 0.2 m ones.
  Scene s;
  const int car = s.add_box(10.0, 1.15, 0.0, 4.4, 1.8, 1.5);
  const int hedge = s.add_box(10.0, 2.95, 0.0, 16.0, 1.0, 1.8, 0.0);
  EXPECT_GT(share(s, label(s), car, auto_label::kCar), 0.99);
  EXPECT_EQ(share(s, label(s), hedge, auto_label::kCar), 0.0);
  AutoLabelConfig no_split;
  no_split.split_cell_size = 0.0;
  EXPECT_EQ(share(s, label(s, no_split), car, auto_label::kCar), 0.0);
}

TEST(AutoLabeller, PointsInsideAVehiclesBoxArePartOfIt) {
  Scene s;
  s.add_box(12.0, 0.0, 0.0, 4.5, 1.8, 1.5);
  const std::size_t under = s.points.size();
  s.add(12.0, 0.5, 0.1, -1);    // a return under the car near the ground, in no cell of the body
  s.add(12.0, 1.6, 0.1, -1);    // the road beside the car
  s.add(12.0, -0.5, 0.02, -1);  // the road under the car, below vehicle_floor
  const std::vector<std::uint32_t> labels = label(s);
  EXPECT_EQ(labels[under], auto_label::kCar);
  EXPECT_EQ(labels[under + 1], auto_label::kGround);
  EXPECT_EQ(labels[under + 2], auto_label::kGround);
  AutoLabelConfig no_box;
  no_box.box_margin = 0.0;
  EXPECT_EQ(label(s, no_box)[under], auto_label::kGround);
}

/// Share of the points of box `id` whose label the semantic filter calls semi-static.
double semi_static_share(const Scene& s, const std::vector<std::uint32_t>& labels, int id) {
  const LabelTable table = LabelTable::semantickitti();
  std::size_t n = 0, hit = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (s.object[i] != id) continue;
    ++n;
    hit += table.class_of(labels[i]) == DynamicClass::kSemiStatic;
  }
  return n ? static_cast<double>(hit) / static_cast<double>(n) : -1.0;
}

TEST(AutoLabellerKnownAnswers, ALorrySizedBoxOnTheGroundIsSemiStatic) {
  // 11 m × 2.55 m × 3.8 m (a rigid lorry near the EU maxima), its body from 0.3 m on its wheels.
  Scene s;
  const int lorry = s.add_box(14.0, -5.0, 0.3, 11.0, 2.55, 3.8, 0.3);
  EXPECT_GT(semi_static_share(s, label(s), lorry), 0.99);
  Scene longer;  // longer than any rigid vehicle: not a vehicle in one piece
  const int train = longer.add_box(14.0, -5.0, 0.3, 14.0, 2.55, 3.8, 0.3);
  EXPECT_EQ(semi_static_share(longer, label(longer), train), 0.0);
}

TEST(AutoLabellerKnownAnswers, ACarSizedBoxWithAGapUnderItIsSemiStaticAndOneStandingOnTheGroundIsNot) {
  Scene s;
  const int car = s.add_box(9.0, 3.0, 0.2, 4.4, 1.8, 1.5, 0.3);   // sills 0.3 m above the road
  const int planter = s.add_box(-9.0, -3.0, 0.2, 4.4, 1.8, 1.5, 0.1);  // the same box down to the ground
  const std::vector<std::uint32_t> labels = label(s);
  EXPECT_GT(semi_static_share(s, labels, car), 0.99);
  EXPECT_EQ(semi_static_share(s, labels, planter), 0.0);
  AutoLabelConfig no_gap;
  no_gap.structure.max_grounded_share = 1.0;
  EXPECT_GT(semi_static_share(s, label(s, no_gap), planter), 0.99);  // the gap cue tells them apart
}

TEST(AutoLabellerKnownAnswers, AHedgeLikeScatteredVolumeOfACarsSizeIsStatic) {
  // Rings as a lidar records them (each ring's points in bearing order, 0.2° apart) over a hedge of
  // a car's size, 4 m × 1.6 m × 1.5 m high, standing 0.35 m off the ground on its stems (so that
  // only the scatter tells it from a car): leaves at depths varying by up to 0.6 m from beam to
  // beam. The same volume with a smooth face is a vehicle.
  for (const bool leafy : {true, false}) {
    Scene s;
    const int hedge = s.boxes++;
    const double range = 10.0, step = 0.2 * kPi / 180.0;
    std::uint32_t lcg = 12345u;
    for (double h = 0.35; h <= 1.5; h += 0.08) {
      for (double a = -0.2; a <= 0.2; a += step) {  // 4 m wide at 10 m
        lcg = lcg * 1664525u + 1013904223u;
        const double depth = leafy ? 0.6 * ((lcg >> 8) % 1000) / 1000.0 : 0.0;
        s.add((range + depth) * std::cos(a), (range + depth) * std::sin(a), h, hedge);
      }
    }
    const double semi = semi_static_share(s, label(s), hedge);
    if (leafy) EXPECT_EQ(semi, 0.0);
    else EXPECT_GT(semi, 0.99);
  }
}

TEST(AutoLabeller, RingNeighboursFlagScatter) {
  // Five points of one cluster on a ring 0.1° apart; the middle one 0.3 m deeper.
  std::vector<Eigen::Vector3f> p;
  for (int k = 0; k < 5; ++k) {
    const double a = k * 0.1 * kPi / 180.0, r = k == 2 ? 10.3 : 10.0;
    p.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), 1.0f);
  }
  std::vector<std::int8_t> flags;
  flag_scattered(p, {0, 0, 0, 0, 0}, StructureCues{}, &flags);
  EXPECT_EQ(flags, (std::vector<std::int8_t>{-1, 1, 1, 1, -1}));  // its neighbours leave their neighbours' mean by 0.15 m
  flag_scattered(p, {0, 0, 1, 0, 0}, StructureCues{}, &flags);   // another cluster between them: no ring neighbours
  EXPECT_EQ(flags, (std::vector<std::int8_t>{-1, -1, -1, -1, -1}));
}

TEST(AutoLabeller, PersonsOnlyWhenAskedFor) {
  Scene s;
  const int person = s.add_box(8.0, -3.0, 0.0, 0.5, 0.4, 1.75, 0.1);
  EXPECT_EQ(share(s, label(s), person, auto_label::kPerson), 0.0);
  EXPECT_GT(share(s, label(s), person, auto_label::kOther), 0.85);
  AutoLabelConfig persons;
  persons.persons = true;
  EXPECT_GT(share(s, label(s, persons), person, auto_label::kPerson), 0.99);
}

TEST(AutoLabeller, ABadConfigIsRefusedNamingTheKey) {
  AutoLabelConfig c;
  c.vehicle.max_width = 7.0;
  EXPECT_NE(c.validate().find("auto_labels.vehicle_max_width"), std::string::npos);
  c = {};
  c.min_points = 1;
  EXPECT_NE(c.validate().find("auto_labels.min_points"), std::string::npos);
  c = {};
  c.vehicle.max_clearance = 0.9;
  EXPECT_NE(c.validate().find("auto_labels.vehicle_max_clearance"), std::string::npos);
  EXPECT_EQ(AutoLabelConfig{}.validate(), "");
  c = {};
  c.angle_step_deg = 0.0;
  try {
    AutoLabeller labeller(c, GroundConfig{}, ClusterConfig{});
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("auto_labels.angle_step_deg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace steadymap
