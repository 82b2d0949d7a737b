#include "steadymap/partition/auto_labels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "steadymap/formats/core/error.h"

namespace steadymap {

std::string VehiclePriors::validate() const {
  if (!(max_length > 0.0)) return "auto_labels.vehicle_max_length must be > 0";
  if (!(max_width > 0.0 && max_width <= max_length)) return "auto_labels.vehicle_max_width must be in (0, vehicle_max_length]";
  if (!(max_car_height > 0.0 && max_car_height <= max_height)) return "auto_labels.vehicle_max_car_height must be in (0, vehicle_max_height]";
  if (!(min_van_length >= 0.0 && min_van_length <= max_length)) return "auto_labels.vehicle_min_van_length must be in [0, vehicle_max_length]";
  if (!(min_visible_top > 0.0 && min_visible_top < max_height)) return "auto_labels.vehicle_min_visible_top must be in (0, vehicle_max_height)";
  if (!(min_visible_side >= 0.0 && min_visible_side <= max_length)) return "auto_labels.vehicle_min_visible_side must be in [0, vehicle_max_length]";
  if (!(max_clearance >= 0.0 && max_clearance < min_visible_top)) return "auto_labels.vehicle_max_clearance must be in [0, vehicle_min_visible_top)";
  if (!(max_lorry_length >= max_length)) return "auto_labels.vehicle_max_lorry_length must be >= vehicle_max_length";
  if (!(max_lorry_height >= max_height)) return "auto_labels.vehicle_max_lorry_height must be >= vehicle_max_height";
  if (!(min_lorry_length >= 0.0 && min_lorry_length <= max_lorry_length)) return "auto_labels.vehicle_min_lorry_length must be in [0, vehicle_max_lorry_length]";
  return "";
}

std::string StructureCues::validate() const {
  if (!(ring_step_deg > 0.0 && ring_step_deg <= 10.0)) return "auto_labels.structure.ring_step_deg must be in (0, 10]";
  if (!(scatter_step > 0.0)) return "auto_labels.structure.scatter_step must be > 0 m";
  if (!(max_scatter >= 0.0 && max_scatter <= 1.0)) return "auto_labels.structure.max_scatter must be in [0, 1]";
  if (min_scatter_points < 1) return "auto_labels.structure.min_scatter_points must be >= 1";
  if (!(low_band_top > 0.0 && body_band_top > low_band_top)) return "auto_labels.structure.low_band_top must be in (0, body_band_top)";
  if (!(min_low_share >= 0.0 && min_low_share <= 1.0)) return "auto_labels.structure.min_low_share must be in [0, 1]";
  if (!(min_body_share >= 0.0 && min_body_share <= 1.0)) return "auto_labels.structure.min_body_share must be in [0, 1]";
  if (!(column_size > 0.0)) return "auto_labels.structure.column_size must be > 0 m";
  if (!(sill_height > 0.0 && sill_height < low_band_top)) return "auto_labels.structure.sill_height must be in (0, low_band_top)";
  if (!(max_grounded_share >= 0.0 && max_grounded_share <= 1.0)) return "auto_labels.structure.max_grounded_share must be in [0, 1]";
  return "";
}

std::string PersonPriors::validate() const {
  if (!(min_height > 0.0 && min_height < max_height)) return "auto_labels.person_min_height must be in (0, person_max_height)";
  if (!(max_side > 0.0)) return "auto_labels.person_max_side must be > 0";
  if (!(max_clearance >= 0.0 && max_clearance < min_height)) return "auto_labels.person_max_clearance must be in [0, person_min_height)";
  return "";
}

std::string AutoLabelConfig::validate() const {
  if (std::string e = vehicle.validate(); !e.empty()) return e;
  if (std::string e = structure.validate(); !e.empty()) return e;
  if (std::string e = person.validate(); !e.empty()) return e;
  if (!(size_tolerance >= 0.0 && size_tolerance < 1.0)) return "auto_labels.size_tolerance must be in [0, 1) m";
  if (min_points < 2) return "auto_labels.min_points must be >= 2";
  if (!(angle_step_deg > 0.0 && angle_step_deg <= 15.0)) return "auto_labels.angle_step_deg must be in (0, 15]";
  if (!(box_margin >= 0.0 && box_margin < 1.0)) return "auto_labels.box_margin must be in [0, 1) m";
  if (!(vehicle_floor >= 0.0 && vehicle_floor < vehicle.max_clearance + 1.0)) return "auto_labels.vehicle_floor must be >= 0 m";
  if (!(split_cell_size >= 0.0)) return "auto_labels.split_cell_size must be >= 0 m";
  return "";
}

AutoLabeller::AutoLabeller(const AutoLabelConfig& config, const GroundConfig& ground, const ClusterConfig& cluster)
    : config_(config), ground_config_(ground), cluster_config_(cluster) {
  for (const std::string& e : {config.validate(), ground.validate(), cluster.validate()}) {
    if (!e.empty()) throw InputError("auto labels config: " + e);
  }
}

bool AutoLabeller::vehicle_sized(const ClusterShape& s) const {
  if (s.points < static_cast<std::uint32_t>(config_.min_points)) return false;
  const double tol = config_.size_tolerance;
  const VehiclePriors& v = config_.vehicle;
  const Footprint& f = s.footprint;
  if (!(s.bottom <= v.max_clearance + tol && s.top >= v.min_visible_top - tol && f.width <= v.max_width + tol &&
        f.length >= v.min_visible_side - tol)) {
    return false;
  }
  // A car; taller than a car, a van, whose visible side must be van-long (an end-on van looks like
  // a tree); taller or longer than a van, a lorry or a bus, lorry-long.
  const bool car_or_van = f.length <= v.max_length + tol &&
                          (s.top <= v.max_car_height + tol || (s.top <= v.max_height + tol && f.length >= v.min_van_length - tol));
  const bool lorry = f.length <= v.max_lorry_length + tol && s.top <= v.max_lorry_height + tol && f.length >= v.min_lorry_length - tol;
  return car_or_van || lorry;
}

std::uint32_t AutoLabeller::classify(const ClusterShape& s) const {
  const StructureCues& c = config_.structure;
  const bool structure = (s.scatter < 0.0 || s.scatter <= c.max_scatter) && s.low_share >= c.min_low_share &&
                         s.body_share >= c.min_body_share && s.grounded_share <= c.max_grounded_share;
  if (structure && vehicle_sized(s)) return auto_label::kCar;
  if (s.points < static_cast<std::uint32_t>(config_.min_points)) return auto_label::kOther;
  const double tol = config_.size_tolerance;
  const Footprint& f = s.footprint;
  const PersonPriors& p = config_.person;
  const bool person = config_.persons && s.bottom <= p.max_clearance + tol && s.top >= p.min_height - tol &&
                      s.top <= p.max_height + tol && f.length <= p.max_side + tol;
  return person ? auto_label::kPerson : auto_label::kOther;
}

void AutoLabeller::label(const std::vector<Eigen::Vector3f>& points_sensor, const Eigen::Isometry3d& T_world_sensor,
                         std::vector<std::uint32_t>* labels, AutoLabelStats* stats) {
  level_points(points_sensor, T_world_sensor, &level_);
  segment_ground(level_, ground_config_, &ground_);
  ClusterConfig coarse = cluster_config_;
  if (config_.split_cell_size > 0.0) coarse.max_extent = std::numeric_limits<double>::max();  // long ones are split below
  cluster_points(level_, ground_.height_above_ground, nullptr, coarse, &cluster_of_, &clusters_);
  flag_scattered(level_, cluster_of_, config_.structure, &scattered_);
  const double body_top = config_.vehicle.max_lorry_height + config_.size_tolerance;
  const double step = config_.angle_step_deg * 3.141592653589793 / 180.0;
  measure(nullptr, cluster_of_, clusters_.size(), body_top, step, &shapes_);
  cluster_labels_.resize(clusters_.size());
  for (std::size_t c = 0; c < clusters_.size(); ++c) cluster_labels_[c] = classify(shapes_[c]);
  AutoLabelStats st;
  st.clusters = clusters_.size();
  if (config_.split_cell_size > 0.0) split_oversize(body_top, step);
  st.parts = clusters_.size() - st.clusters;
  for (std::uint32_t l : cluster_labels_) {
    st.vehicles += l == auto_label::kCar;
    st.persons += l == auto_label::kPerson;
  }
  labels->assign(level_.size(), auto_label::kOther);
  for (std::size_t i = 0; i < level_.size(); ++i) {
    const std::int32_t c = cluster_of_[i];
    const bool object = c >= 0 && cluster_labels_[c] != auto_label::kOther;
    if (object && (cluster_labels_[c] != auto_label::kCar || ground_.height_above_ground[i] >= config_.vehicle_floor)) {
      (*labels)[i] = cluster_labels_[c];
    } else if (ground_.is_ground[i]) {
      (*labels)[i] = auto_label::kGround;
    }
  }
  if (config_.box_margin > 0.0) fill_vehicle_boxes(labels);
  for (std::uint32_t l : *labels) {
    st.car_points += l == auto_label::kCar;
    st.person_points += l == auto_label::kPerson;
    st.ground_points += l == auto_label::kGround;
  }
  if (stats) *stats = st;
}

void AutoLabeller::split_oversize(double body_top, double angle_step) {
  const double tol = config_.size_tolerance;
  const std::size_t n_clusters = clusters_.size();
  std::vector<std::vector<std::uint32_t>> members(n_clusters);
  for (std::size_t i = 0; i < cluster_of_.size(); ++i) {
    if (cluster_of_[i] >= 0) members[cluster_of_[i]].push_back(static_cast<std::uint32_t>(i));
  }
  ClusterConfig fine = cluster_config_;
  fine.cell_size = config_.split_cell_size;
  fine.foot_cell_size = std::min(fine.foot_cell_size, config_.split_cell_size);
  std::vector<Eigen::Vector3f> points;
  std::vector<float> hag;
  std::vector<std::int32_t> part_of;
  std::vector<Cluster> parts;
  std::vector<ClusterShape> part_shapes;
  for (std::size_t c = 0; c < n_clusters; ++c) {
    // Vehicles stay whole; so do clusters that fit inside a car's box (nothing to split off).
    const Footprint& f = shapes_[c].footprint;
    if (cluster_labels_[c] == auto_label::kCar || members[c].size() < 2 * static_cast<std::size_t>(config_.min_points)) continue;
    if (f.length <= config_.vehicle.min_visible_side + tol && f.width <= config_.vehicle.max_width + tol) continue;
    points.clear();
    hag.clear();
    for (std::uint32_t i : members[c]) {
      points.push_back(level_[i]);
      hag.push_back(ground_.height_above_ground[i]);
    }
    cluster_points(points, hag, nullptr, fine, &part_of, &parts);
    measure(&members[c], part_of, parts.size(), body_top, angle_step, &part_shapes);
    const std::int32_t first = static_cast<std::int32_t>(clusters_.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
      clusters_.push_back(parts[k]);
      shapes_.push_back(part_shapes[k]);
      cluster_labels_.push_back(classify(part_shapes[k]));
    }
    for (std::size_t j = 0; j < members[c].size(); ++j) {
      if (part_of[j] >= 0) cluster_of_[members[c][j]] = first + part_of[j];
    }
  }
}

void AutoLabeller::fill_vehicle_boxes(std::vector<std::uint32_t>* labels) const {
  struct Box {
    Eigen::Vector2d centre, axis;  // axis: unit vector of the long side
    double half_length, half_width, top;
    Eigen::Vector2d lo, hi;        // bounds of the box [level xy]
  };
  std::vector<Box> boxes;
  const double m = config_.box_margin;
  for (std::size_t c = 0; c < shapes_.size(); ++c) {
    if (cluster_labels_[c] != auto_label::kCar) continue;
    const Footprint& f = shapes_[c].footprint;
    Box b{f.centre, Eigen::Vector2d(std::cos(f.heading), std::sin(f.heading)), 0.5 * f.length + m, 0.5 * f.width + m, shapes_[c].top, {}, {}};
    const double r = std::hypot(b.half_length, b.half_width);
    b.lo = b.centre.array() - r;
    b.hi = b.centre.array() + r;
    boxes.push_back(b);
  }
  for (std::size_t i = 0; i < level_.size(); ++i) {
    const float h = ground_.height_above_ground[i];
    if ((*labels)[i] == auto_label::kCar || !std::isfinite(h) || h < config_.vehicle_floor) continue;
    const Eigen::Vector2d p = level_[i].head<2>().cast<double>();
    for (const Box& b : boxes) {
      if (h > b.top || (p.array() < b.lo.array()).any() || (p.array() > b.hi.array()).any()) continue;
      const Eigen::Vector2d d = p - b.centre;
      const double along = d.dot(b.axis), across = b.axis.x() * d.y() - b.axis.y() * d.x();
      if (std::abs(along) <= b.half_length && std::abs(across) <= b.half_width) {
        (*labels)[i] = auto_label::kCar;
        break;
      }
    }
  }
}

}  // namespace steadymap
