#pragma once
// A label-free substitute for a segmentation network: per point a SemanticKITTI id from geometry
// alone, so that the semantic filter (LabelTable) turns it into S / E / D like a network's labels.
// The scan is levelled with its pose and split into ground (ground_segmentation.h) and object
// clusters (clustering.h, without labels), the functions the dynamic filter runs. Then:
//  - a cluster standing on the ground whose oriented footprint (L-shape fit, footprint.h) and height
//    fit the size priors of road vehicles is a car (10), and so is every point inside its footprint
//    (+ box_margin) up to its top: wheels and the underside, which the ground segmentation may take
//    for ground;
//  - a cluster larger than any vehicle may be a vehicle touching a hedge, a wall or another
//    vehicle: its points are clustered again on a grid of split_cell_size and each part is tested.
//    Parts 2√2 · split_cell_size apart (0.57 m) are always separated: parked vehicles stand at
//    least that far from their neighbours, to open a door;
//  - with `persons` on, a cluster standing on the ground whose footprint and height fit a standing
//    adult is a person (30); off by default (unreliable: see docs/RESULTS.md);
//  - ground points are road (40); every other point is other-object (99): a static id that claims
//    nothing about what the object is (a building, a pole, vegetation, ...).
// No motion ids (252 ...): motion is the dynamic filter's job. A labeller without motion ids gives
// the tracker no label evidence (cluster_tracker.h).
//
// Size priors (VehiclePriors), from real vehicle dimensions:
//  - width: at most 2.55 m, the EU maximum width of motor vehicles (Council Directive 96/53/EC,
//    Annex I §1.2); passenger cars are 1.5–2.1 m wide without mirrors (small city car to large SUV);
//  - length: 3.5 m (small city car) to 6.5 m (long-wheelbase panel van);
//  - height: 1.2 m (low sports car) to 2.8 m (high-roof panel van); the EU maximum is 4 m (Annex I
//    §1.3), reached by buses and lorries, which are outside these priors. The visible top may be
//    lower: the beltline, about 0.8 m on a low car, where the beam passes the glass.
// A scan sees an object from one side: the visible footprint is at most the vehicle's, and may be
// much shorter (the rear only, or a part left by an occluder); the priors bound the visible box from
// above and need only one side of at least min_visible_side.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/partition/clustering.h"
#include "steadymap/partition/footprint.h"
#include "steadymap/partition/ground_segmentation.h"

namespace steadymap {

/// SemanticKITTI ids the auto labeller gives.
namespace auto_label {
constexpr std::uint32_t kCar = 10;
constexpr std::uint32_t kPerson = 30;
constexpr std::uint32_t kGround = 40;  ///< road
constexpr std::uint32_t kOther = 99;   ///< other-object (static)
}  // namespace auto_label

/// Dimensions of road vehicles, cars to vans (see the header comment for the sources).
struct VehiclePriors {
  double max_length = 6.5;        ///< Longest vehicle [m] (long-wheelbase van).
  double max_width = 2.55;        ///< Widest vehicle [m] (96/53/EC Annex I §1.2).
  double max_height = 2.8;        ///< Highest vehicle roof above the ground [m] (high-roof van).
  double max_car_height = 2.0;    ///< Highest passenger car (large SUV) [m]; taller vehicles are vans ...
  double min_van_length = 4.5;    ///< ... at least this long, and must show this much of their side [m].
  /// Lowest visible top [m]: a low car's beltline (the lower edge of its side windows). Roofs start
  /// at 1.2 m (sports cars), but glass passes the beam and a roof seen from afar, at grazing
  /// incidence, returns little: the highest return of a car may be its beltline.
  double min_visible_top = 0.8;
  double min_visible_side = 1.5;  ///< The longer visible side is at least the narrowest car's width [m].
  double max_clearance = 0.6;     ///< A vehicle's lowest points (wheels, bumpers) lie at most this above the ground [m].
  std::string validate() const;
};

/// Standing adults: stature about 1.5–1.9 m, shoulders about 0.4–0.5 m wide.
struct PersonPriors {
  double min_height = 1.4;     ///< Lowest head above the ground [m].
  double max_height = 2.0;     ///< Highest head above the ground [m].
  double max_side = 1.0;       ///< Longest side of the footprint (shoulders, arms, a bag) [m].
  double max_clearance = 0.5;  ///< Lowest points (feet, legs) at most this above the ground [m].
  std::string validate() const;
};

struct AutoLabelConfig {
  VehiclePriors vehicle;
  PersonPriors person;
  bool persons = false;          ///< Label standing persons (30); off: they are other-object (see docs/RESULTS.md).
  double size_tolerance = 0.3;   ///< Slack on every size bound: ground-line error, beam width, points on mirrors [m].
  int min_points = 5;            ///< Smaller clusters are never cars or persons (no footprint to fit).
  double angle_step_deg = 1.0;   ///< Heading resolution of the footprint fit [deg] (Zhang et al. 2017: 1°).
  double box_margin = 0.1;       ///< Points this close to a vehicle's footprint, below its top, are part of it [m]; 0 = only its cluster.
  double split_cell_size = 0.2;  ///< Grid on which clusters larger than any vehicle are clustered again [m]; 0 = never.
  std::string validate() const;
};

/// What the labeller found in a scan.
struct AutoLabelStats {
  std::size_t clusters = 0;  ///< Of the clustering.
  std::size_t parts = 0;     ///< Of oversize clusters clustered again.
  std::size_t vehicles = 0, persons = 0;
  std::size_t car_points = 0, person_points = 0, ground_points = 0;
};

/// The measured box of a cluster, which decides its id.
struct ClusterShape {
  Footprint footprint;   ///< Of its body points (level frame xy) [m].
  double top = 0.0;      ///< Highest point above the ground [m].
  double bottom = 0.0;   ///< Lowest point above the ground [m].
  std::uint32_t points = 0;
};

class AutoLabeller {
 public:
  /// ground, cluster: the segmentation and clustering settings (the dynamic filter's, in the
  /// pipeline: same sensor, same scene). Throws InputError when a config is invalid.
  AutoLabeller(const AutoLabelConfig& config, const GroundConfig& ground, const ClusterConfig& cluster);
  /// Labels the points of one scan: points_sensor [m, sensor frame], T_world_sensor its pose (only
  /// the rotation is used: it levels the points, world z down). labels: one per point.
  void label(const std::vector<Eigen::Vector3f>& points_sensor, const Eigen::Isometry3d& T_world_sensor,
             std::vector<std::uint32_t>* labels, AutoLabelStats* stats = nullptr);
  const AutoLabelConfig& config() const { return config_; }
  /// The id a cluster of this shape gets (kCar, kPerson or kOther).
  std::uint32_t classify(const ClusterShape& shape) const;
  /// Of the last labelled scan: the clusters' (and parts') shapes and ids, and each point's
  /// cluster or part (−1: none).
  const std::vector<ClusterShape>& shapes() const { return shapes_; }
  const std::vector<std::uint32_t>& cluster_labels() const { return cluster_labels_; }
  const std::vector<std::int32_t>& cluster_of() const { return cluster_of_; }

 private:
  /// Clusters larger than a vehicle: their points clustered again on split_cell_size, the parts
  /// appended to the clusters (points in no part stay in their cluster).
  void split_oversize(double body_top, double angle_step);
  /// Labels car the points inside a vehicle's footprint (+ box_margin) up to its top.
  void fill_vehicle_boxes(std::vector<std::uint32_t>* labels) const;
  AutoLabelConfig config_;
  GroundConfig ground_config_;
  ClusterConfig cluster_config_;
  // Scratch, reused across scans.
  std::vector<Eigen::Vector3f> level_;
  GroundResult ground_;
  std::vector<std::int32_t> cluster_of_;
  std::vector<Cluster> clusters_;
  std::vector<ClusterShape> shapes_;
  std::vector<std::uint32_t> cluster_labels_;
};

}  // namespace steadymap
