#pragma once
// Tracks of clusters across consecutive scans for the dynamic filter. Cluster centroids are in the
// world frame (placed with the odometry T_world_sensor), so objects that stand still keep their
// position while the vehicle moves. Each scan's clusters are associated with the tracks of the
// previous scans: the prediction of a track (last position + velocity · Δt) must lie within the
// gate of the cluster and, when labels are known, both must agree on movability. Pairs are taken
// greedily by increasing distance. The centroid of a cluster also moves when more or less of the
// object is seen (a parked car coming out of occlusion grows from one end), so a track's motion
// comes from its points: each observation's points are registered onto the next ones
// (cluster_motion.h) and the shifts are chained into a registered path, whose least-squares
// velocity over the last velocity_window gives the speed. A movable track becomes moving when that
// speed exceeds moving_speed by speed_confidence standard errors of the fit (the scatter of the
// path about the line, at least position_noise: the odometry jitters by centimetres per scan), and
// stops being moving below stop_speed (hysteresis). Each registration starts from no motion, or
// from the track's motion when the track is moving, or when that motion is significant and the
// centroid velocity (which cannot feed back on itself) agrees with it; otherwise a registration
// that slides along an object's sides keeps its start and a false motion sustains itself. The
// centroid velocity also predicts where to look for the track in the next scan.
// Labels of motion classes (moving-car etc., LabelTable class dynamic) are evidence on their own:
// a movable track whose last velocity_window holds at least label_motion_points of them, and at
// least label_motion_share of its labelled points, is moving at any speed (slow starters, tracks
// too young for a velocity). Once the labeller has been seen to give them, their absence is
// evidence too: a window of label_still_points labelled points without one is not moving, however
// fast its registration says it goes (parked cars whose sides slide, false associations). A
// labeller without motion classes gives neither.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/pose.h"
#include "steadymap/partition/cluster_motion.h"

namespace steadymap {

struct TrackerConfig {
  double gate = 1.5;                ///< Largest distance between a track's prediction and a cluster [m].
  double max_unseen = 0.35;         ///< A track not seen for this long is dropped [s].
  double velocity_window = 1.0;     ///< Positions used for the velocity fit [s].
  double min_velocity_span = 0.09;  ///< A velocity needs positions spanning at least this [s] (3 scans at 20 Hz).
  int min_observations = 2;         ///< Observations before a track may be moving.
  double moving_speed = 1.5;        ///< A track faster than this is moving [m/s] (vehicle-sized clusters).
  double stop_speed = 0.8;          ///< A moving track slower than this stops moving [m/s].
  double small_extent = 1.5;        ///< Clusters with a shorter longest side are person-sized [m] ...
  double moving_speed_small = 0.5;  ///< ... and move above this [m/s] (their registration is tighter).
  double stop_speed_small = 0.3;    ///< ... and stop below this [m/s].
  double icp_radius_start = 1.0;    ///< Correspondence radius of the first registration iteration [m].
  double icp_radius_end = 0.3;      ///< ... of the last one [m].
  int icp_iterations = 20;          ///< Point-to-point ICP converges slowly where points slide along a side.
  double icp_min_inliers = 0.3;     ///< Below this share of matched points the centroid shift is used instead.
  double icp_line_weight = 0.0;     ///< Point-to-line weight of the registration (0 = point to point; see cluster_motion.h).
  bool icp_from_motion = true;      ///< Start the registration at the track's motion when moving, or significant and the centroid agrees (else at no motion).
  double position_noise = 0.03;     ///< Least scatter assumed of a registered position (odometry jitter) [m].
  double speed_confidence = 2.0;    ///< Standard errors by which a speed must exceed a threshold to start moving [1].
  int max_points = 200;             ///< Points kept per observation for registration (evenly subsampled).
  double label_motion_share = 0.01; ///< A movable track whose window (or last observation) has at least this share of motion-labelled points [1] ...
  int label_motion_points = 2;      ///< ... and at least this many is moving, whatever its speed (0 = never).
  int label_still_points = 100;     ///< Once motion labels were seen, a window of this many labelled points without one is not moving (0 = never).
  std::string validate() const;
};

/// What the tracker needs of a cluster.
struct TrackedCluster {
  Eigen::Vector3d centroid_world = Eigen::Vector3d::Zero();  ///< [m, world]
  std::vector<Eigen::Vector2f> points_xy;                    ///< Its points, horizontal [m, world].
  double extent = 0.0;                                       ///< Longest side of its horizontal bounding box [m].
  bool movable = true;        ///< From its labels (or the policy for unlabelled scans).
  bool labelled = false;      ///< Whether labels decided `movable`.
  std::uint32_t motion_labels = 0;  ///< Points whose label is a motion class (moving-car etc.: LabelTable dynamic).
};

struct Track {
  std::uint64_t id = 0;
  std::vector<Timestamp> stamps_us;           ///< Observation times, oldest first.
  std::vector<Eigen::Vector3d> positions;     ///< Centroids at those times [m, world].
  std::vector<Eigen::Vector2d> registered;    ///< Registered path at those times [m, world xy].
  std::vector<Eigen::Vector2f> last_points;   ///< Points of the last observation (subsampled) [m, world xy].
  std::vector<std::uint32_t> point_counts;    ///< Labelled points of the observations (0 when unlabelled).
  std::vector<std::uint32_t> motion_labels;   ///< Motion-labelled points of the observations.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< Of the centroid [m/s, world]
  Eigen::Vector2d motion = Eigen::Vector2d::Zero();    ///< Of the registered path [m/s, world xy]
  double speed = 0.0;                         ///< |motion| [m/s].
  double extent = 0.0;                        ///< Of the last observation [m].
  bool velocity_valid = false;
  bool movable = true;
  bool labelled = false;
  bool moving = false;
  std::uint32_t observations = 0;
};

class ClusterTracker {
 public:
  explicit ClusterTracker(const TrackerConfig& config = {});
  /// Associates the clusters of the scan at `stamp_us` and returns, per cluster, whether it is a
  /// moving, movable object. Stamps must increase.
  std::vector<std::uint8_t> update(Timestamp stamp_us, const std::vector<TrackedCluster>& clusters);
  const std::vector<Track>& tracks() const { return tracks_; }
  /// Per cluster of the last update: the id of its track (in tracks(); for scoring and debugging).
  const std::vector<std::uint64_t>& last_track_ids() const { return last_track_ids_; }
  /// Checkpoint state.
  std::uint64_t next_id() const { return next_id_; }
  Timestamp last_stamp() const { return last_stamp_; }
  bool motion_labels_seen() const { return motion_labels_seen_; }
  void restore(std::vector<Track> tracks, std::uint64_t next_id, Timestamp last_stamp, bool motion_labels_seen = false);

 private:
  enum class LabelEvidence { kNone, kMoving, kStill };
  /// What the motion labels of the track's window (the observation `c` included) say.
  LabelEvidence label_evidence(const Track& track, const TrackedCluster& c) const;
  void observe(Track* track, Timestamp stamp_us, const TrackedCluster& cluster) const;
  /// Whether the track's registered motion differs from standing still by more than
  /// speed_confidence standard errors.
  bool motion_is_significant(const Track& track) const;
  /// Shift of the track's last points onto `points` (see the header comment for the start).
  Registration register_motion(const Track& track, const std::vector<Eigen::Vector2f>& points, double dt) const;
  TrackerConfig config_;
  std::vector<Track> tracks_;
  std::vector<std::uint64_t> last_track_ids_;
  std::uint64_t next_id_ = 1;
  Timestamp last_stamp_ = 0;
  bool motion_labels_seen_ = false;  // a labelled cluster had a motion-labelled point
};

}  // namespace steadymap
