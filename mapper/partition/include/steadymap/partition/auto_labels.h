#pragma once
// A label-free substitute for a segmentation network: per point a SemanticKITTI id from geometry
// alone, so that the semantic filter (LabelTable) turns it into S / E / D like a network's labels.
// The scan is levelled with its pose and split into ground (ground_segmentation.h) and object
// clusters (clustering.h, without labels), the functions the dynamic filter runs. Then:
//  - a cluster standing on the ground whose oriented footprint (L-shape fit, footprint.h) and height
//    fit the size priors of road vehicles (cars, vans, lorries, buses: VehiclePriors) and whose
//    surface and vertical profile are a vehicle's (StructureCues) is a vehicle, id 10, and so is
//    every point inside its footprint (+ box_margin) up to its top: wheels and the underside, which
//    the ground segmentation may take for ground; but not its points less than vehicle_floor above
//    the ground line, the road or the pavement under and around it;
//  - a cluster larger than any vehicle, or vehicle-sized but refused, may be a vehicle touching a
//    hedge, a wall or another vehicle: its points are clustered again on a grid of split_cell_size
//    and each part is tested. Parts 2√2 · split_cell_size apart (0.57 m) are always separated:
//    parked vehicles stand at least that far from their neighbours, to open a door;
//  - with `persons` on, a cluster standing on the ground whose footprint and height fit a standing
//    adult is a person (30); off by default (unreliable: see docs/RESULTS.md);
//  - ground points are road (40); every other point is other-object (99): a static id that claims
//    nothing about what the object is (a building, a pole, vegetation, ...).
// No motion ids (252 ...): motion is the dynamic filter's job. A labeller without motion ids gives
// the tracker no label evidence (cluster_tracker.h).
//
// Size priors (VehiclePriors), from published vehicle dimensions:
//  - width: at most 2.55 m, the EU maximum width of motor vehicles (Council Directive 96/53/EC,
//    Annex I §1.2); passenger cars are 1.5–2.1 m wide without mirrors (small city car to large SUV);
//  - length: 3.5 m (small city car) to 6.5 m (long-wheelbase panel van); lorries and buses up to
//    12 m, the EU maximum length of a rigid motor vehicle and of a two-axle bus (96/53/EC Annex I
//    §1.1); longer ones (articulated, 16.5 m) are seen as a tractor and a trailer, split apart;
//  - height: 1.2 m (low sports car) to 2.0 m (large SUV) for cars, 2.8 m (high-roof panel van) for
//    vans, 4 m, the EU maximum (Annex I §1.3), for lorries and buses. The visible top may be lower:
//    the beltline, about 0.8 m on a low car, where the beam passes the glass.
// A scan sees an object from one side: the visible footprint is at most the vehicle's, and may be
// much shorter (the rear only, or a part left by an occluder); the priors bound the visible box from
// above and need only one side of at least min_visible_side. Taller vehicles must show more of their
// side (a van's rear or a lorry's end looks like a tree or a kiosk).
//
// Structure cues (StructureCues) keep vehicle-sized static things static:
//  - scatter: a car's body is smooth sheet metal and glass; a hedge, a bush or a tree returns from
//    leaves at many depths. Along a ring (consecutive points of the scan less than ring_step_deg
//    apart in bearing, both in the cluster), the share of points whose range leaves the mean of its
//    two neighbours' by more than scatter_step; a cluster above max_scatter is vegetation;
//  - vertical profile: a vehicle's body fills the band from its sills to its beltline (low_band_top
//    to body_band_top above the ground) and reaches below low_band_top (doors, bumpers, wheels), as
//    shares of its points up to a car's roof (a lorry's upper body says nothing about them); a
//    hedge top or a canopy over a wall shows nothing low, a low wall or a kerb-side planter nothing
//    at body height;
//  - the gap under the body: a vehicle stands on its wheels, with air between its sills and the
//    road; a wall, a hedge or a bin reaches down to the ground. Of the ground cells (column_size)
//    holding body points, the share holding points just above the ground (vehicle_floor to
//    sill_height) is at most max_grounded_share.
// Sizes and thresholds were set on the tuning scans named in docs/RESULTS.md (§9) and are reported
// apart from the others there.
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

/// Dimensions of road vehicles, cars to buses (see the header comment for the sources).
struct VehiclePriors {
  double max_length = 6.5;        ///< Longest car or van [m] (long-wheelbase van).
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
  double max_lorry_length = 12.0; ///< Longest lorry or bus [m] (96/53/EC Annex I §1.1: rigid vehicle, two-axle bus).
  double max_lorry_height = 4.0;  ///< Highest lorry or bus [m] (96/53/EC Annex I §1.3) ...
  double min_lorry_length = 6.0;  ///< ... taller than a van or longer than one: must show this much of its side [m].
  std::string validate() const;
};

/// What tells a vehicle's body from vegetation, walls and street furniture (header comment).
struct StructureCues {
  double ring_step_deg = 0.6;     ///< Consecutive points at most this far apart in bearing are ring neighbours [deg].
  double scatter_step = 0.1;      ///< A point farther than this from its ring neighbours' mean range is scattered [m].
  double max_scatter = 0.25;      ///< Vehicles have at most this share of scattered points ...
  int min_scatter_points = 10;    ///< ... measured on at least this many points (fewer: not used).
  double low_band_top = 0.6;      ///< Top of the low band (bumpers, sills, wheels) above the ground [m].
  double min_low_share = 0.1;     ///< Vehicles have at least this share of their points up to a car's roof in it.
  double body_band_top = 1.5;     ///< Top of the body band (doors, beltline), from low_band_top [m].
  double min_body_share = 0.25;   ///< Vehicles have at least this share of their points in it.
  double column_size = 0.25;      ///< Ground cells of the gap cue [m] ...
  double sill_height = 0.25;      ///< ... in which body points (low_band_top to 1.2 m) have points from vehicle_floor up to this [m]:
  double max_grounded_share = 0.45;  ///< at most this share of a vehicle's body cells (its wheels; a wall's or a hedge's: all).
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
  StructureCues structure;
  PersonPriors person;
  bool persons = false;          ///< Label standing persons (30); off: they are other-object (see docs/RESULTS.md).
  double size_tolerance = 0.3;   ///< Slack on every size bound: ground-line error, beam width, points on mirrors [m].
  int min_points = 5;            ///< Smaller clusters are never cars or persons (no footprint to fit).
  double angle_step_deg = 1.0;   ///< Heading resolution of the footprint fit [deg] (Zhang et al. 2017: 1°).
  double box_margin = 0.1;       ///< Points this close to a vehicle's footprint, below its top, are part of it [m]; 0 = only its cluster.
  /// Points of a vehicle (its cluster or its box) lower than this above the ground are the road or
  /// the pavement under and around it: a vehicle meets the ground only at its tyres [m].
  double vehicle_floor = 0.05;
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
  double scatter = -1.0;    ///< Share of its ring-neighbour points that are scattered; −1: too few to tell.
  double low_share = 1.0;   ///< Share of its points up to a car's roof (max_car_height + size_tolerance) below structure.low_band_top.
  double body_share = 1.0;  ///< ... from low_band_top to body_band_top.
  double grounded_share = 0.0;  ///< Share of its body cells (gap cue) with points just above the ground.
};

/// Per point of a scan in its order (level frame, origin at the sensor [m]): 1 when its range
/// leaves the mean of its two ring neighbours' (the points before and after it, both in its
/// cluster, within cues.ring_step_deg in bearing) by more than cues.scatter_step, 0 when not, −1
/// without such neighbours (not in a cluster, at a cluster's edge, or a scan not in ring order).
void flag_scattered(const std::vector<Eigen::Vector3f>& p_level, const std::vector<std::int32_t>& cluster_of, const StructureCues& cues,
                    std::vector<std::int8_t>* scattered);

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
  /// Whether a cluster's box fits a vehicle (sizes only, no structure cues).
  bool vehicle_sized(const ClusterShape& shape) const;
  /// Of the last labelled scan: the clusters' (and parts') shapes and ids, and each point's
  /// cluster or part (−1: none).
  const std::vector<ClusterShape>& shapes() const { return shapes_; }
  const std::vector<std::uint32_t>& cluster_labels() const { return cluster_labels_; }
  const std::vector<std::int32_t>& cluster_of() const { return cluster_of_; }

 private:
  /// Clusters larger than a vehicle: their points clustered again on split_cell_size, the parts
  /// appended to the clusters (points in no part stay in their cluster).
  void split_oversize(double body_top, double angle_step);
  /// Measures the shapes of `clusters` clusters of `points` (indices into the scan, cluster_of
  /// their cluster or −1).
  void measure(const std::vector<std::uint32_t>* points, const std::vector<std::int32_t>& cluster_of, std::size_t clusters,
               double body_top, double angle_step, std::vector<ClusterShape>* shapes) const;
  /// Labels car the points inside a vehicle's footprint (+ box_margin) up to its top.
  void fill_vehicle_boxes(std::vector<std::uint32_t>* labels) const;
  AutoLabelConfig config_;
  GroundConfig ground_config_;
  ClusterConfig cluster_config_;
  // Scratch, reused across scans.
  std::vector<Eigen::Vector3f> level_;
  GroundResult ground_;
  std::vector<std::int8_t> scattered_;  ///< Per point: 1 scattered, 0 smooth, −1 no ring neighbours in its cluster.
  std::vector<std::int32_t> cluster_of_;
  std::vector<Cluster> clusters_;
  std::vector<ClusterShape> shapes_;
  std::vector<std::uint32_t> cluster_labels_;
};

}  // namespace steadymap
