// The keys of ScanConfig (scan_config.h), shared by the build's and localize's config files.
#include "steadymap/pipeline/scan_config.h"

#include "scan_config_table.h"

namespace steadymap {

std::string ScanConfig::validate() const {
  if (std::string e = partition.validate(); !e.empty()) return e;
  if (std::string e = auto_labels.validate(); !e.empty()) return e;
  if (!(scan_period > 0.0 && scan_period < 1.0)) return "build.scan_period must be in (0, 1) s";
  return "";
}

void add_scan_config_keys(ScanConfigTable* t, ScanConfig* c) {
  DynamicFilterConfig& d = c->partition.dynamic;
  t->set_section_doc("partition", "the partition f_d (partition.h)");
  t->add("partition.semantic_filter", &c->partition.semantic_filter, "classes from the labels (only where every scan has a label file)");
  t->add("partition.dynamic_filter", &c->partition.dynamic_filter, "mapping default off, as in the paper; partition-score always runs it");
  t->add("partition.label_table", &c->label_table, "label -> class YAML; \"\" = the built-in SemanticKITTI table");
  t->add("partition.movable_fraction", &d.movable_fraction, "a cluster is movable when this share of its body points has a movable label");
  t->add("partition.unlabelled_movable", &d.unlabelled_movable, "without labels every cluster may be a moving object");
  t->set_section_doc("auto_labels", "labels from geometry for traversals without a network's (auto_labels.h)");
  AutoLabelConfig& a = c->auto_labels;
  t->add("auto_labels.vehicle_max_length", &a.vehicle.max_length, "longest vehicle (long-wheelbase van)", "m");
  t->add("auto_labels.vehicle_max_width", &a.vehicle.max_width, "widest vehicle (EU Directive 96/53/EC, Annex I)", "m");
  t->add("auto_labels.vehicle_max_car_height", &a.vehicle.max_car_height, "highest passenger car (large SUV); taller ones are vans ...", "m");
  t->add("auto_labels.vehicle_min_van_length", &a.vehicle.min_van_length, "... which must show at least this much of their side", "m");
  t->add("auto_labels.vehicle_min_visible_top", &a.vehicle.min_visible_top, "lowest visible top: a low car's beltline (glass passes the beam)", "m");
  t->add("auto_labels.vehicle_max_height", &a.vehicle.max_height, "highest vehicle roof above the ground (high-roof van)", "m");
  t->add("auto_labels.vehicle_min_visible_side", &a.vehicle.min_visible_side, "the longer visible side is at least a narrow car's width", "m");
  t->add("auto_labels.vehicle_max_clearance", &a.vehicle.max_clearance, "a vehicle's lowest points lie at most this above the ground", "m");
  t->add("auto_labels.vehicle_max_lorry_length", &a.vehicle.max_lorry_length, "longest lorry or bus (96/53/EC Annex I: rigid vehicle, two-axle bus)", "m");
  t->add("auto_labels.vehicle_max_lorry_height", &a.vehicle.max_lorry_height, "highest lorry or bus (96/53/EC Annex I) ...", "m");
  t->add("auto_labels.vehicle_min_lorry_length", &a.vehicle.min_lorry_length, "... taller or longer than a van: must show this much of its side", "m");
  t->add("auto_labels.persons", &a.persons, "also label standing persons (30)");
  t->add("auto_labels.person_min_height", &a.person.min_height, "lowest head above the ground", "m");
  t->add("auto_labels.person_max_height", &a.person.max_height, "highest head above the ground", "m");
  t->add("auto_labels.person_max_side", &a.person.max_side, "longest side of a person's footprint", "m");
  t->add("auto_labels.person_max_clearance", &a.person.max_clearance, "a person's lowest points lie at most this above the ground", "m");
  t->add("auto_labels.size_tolerance", &a.size_tolerance, "slack on every size bound", "m");
  t->add("auto_labels.min_points", &a.min_points, "smaller clusters are never vehicles or persons");
  t->add("auto_labels.angle_step_deg", &a.angle_step_deg, "heading resolution of the footprint fit", "deg");
  t->add("auto_labels.box_margin", &a.box_margin, "points this close to a vehicle's footprint and below its top are part of it", "m");
  t->add("auto_labels.vehicle_floor", &a.vehicle_floor, "a vehicle's points lower than this above the ground are the road under it", "m");
  t->add("auto_labels.split_cell_size", &a.split_cell_size, "clusters larger than any vehicle are clustered again on this grid (0 = never)", "m");
  StructureCues& s = a.structure;
  t->set_section_doc("auto_labels.structure", "what tells a vehicle's body from hedges, walls and planters (auto_labels.h)");
  t->add("auto_labels.structure.ring_step_deg", &s.ring_step_deg, "consecutive points at most this far apart in bearing are ring neighbours", "deg");
  t->add("auto_labels.structure.scatter_step", &s.scatter_step, "a point farther than this from its ring neighbours' mean range is scattered", "m");
  t->add("auto_labels.structure.max_scatter", &s.max_scatter, "vehicles have at most this share of scattered points ...");
  t->add("auto_labels.structure.min_scatter_points", &s.min_scatter_points, "... measured on at least this many points (fewer: not used)");
  t->add("auto_labels.structure.low_band_top", &s.low_band_top, "top of the low band (bumpers, sills, wheels) above the ground", "m");
  t->add("auto_labels.structure.min_low_share", &s.min_low_share, "vehicles have at least this share of their points up to a car's roof in it");
  t->add("auto_labels.structure.body_band_top", &s.body_band_top, "top of the body band (doors, beltline) above the ground", "m");
  t->add("auto_labels.structure.min_body_share", &s.min_body_share, "vehicles have at least this share of their points in it");
  t->add("auto_labels.structure.column_size", &s.column_size, "ground cells of the gap cue", "m");
  t->add("auto_labels.structure.sill_height", &s.sill_height, "a body cell with points from vehicle_floor up to this is grounded", "m");
  t->add("auto_labels.structure.max_grounded_share", &s.max_grounded_share, "vehicles have at most this share of grounded body cells (their wheels)");
  t->set_section_doc("ground", "ground removal (ground_segmentation.h)");
  t->add("ground.sectors", &d.ground.sectors, "azimuth sectors");
  t->add("ground.bin_length", &d.ground.bin_length, "range bin", "m");
  t->add("ground.max_range", &d.ground.max_range, "no ground test beyond", "m");
  t->add("ground.sensor_height", &d.ground.sensor_height, "prior sensor height above the ground", "m");
  t->add("ground.prior_tolerance", &d.ground.prior_tolerance, "first ground bin within this (+ prior_slope * range) of the prior", "m");
  t->add("ground.prior_slope", &d.ground.prior_slope, "see prior_tolerance", "m per m");
  t->add("ground.max_bin_span", &d.ground.max_bin_span, "a bin spanning more height (a vertical face) anchors no ground", "m");
  t->add("ground.max_slope", &d.ground.max_slope, "ground slope followed", "m per m");
  t->add("ground.step_tolerance", &d.ground.step_tolerance, "step between consecutive ground bins, on top of the slope", "m");
  t->add("ground.ground_threshold", &d.ground.ground_threshold, "points less than this above the ground line are ground", "m");
  t->set_section_doc("cluster", "clustering (clustering.h)");
  t->add("cluster.cell_size", &d.cluster.cell_size, "horizontal grid; touching cells connect", "m");
  t->add("cluster.min_height", &d.cluster.min_height, "lowest seed point above the ground", "m");
  t->add("cluster.max_height", &d.cluster.max_height, "highest seed point", "m");
  t->add("cluster.column_height", &d.cluster.column_height, "higher points join their cell's cluster up to this", "m");
  t->add("cluster.max_range", &d.cluster.max_range, "horizontal range of clustering", "m");
  t->add("cluster.min_points", &d.cluster.min_points, "smaller clusters are dropped ...");
  t->add("cluster.max_extent", &d.cluster.max_extent, "longer clusters are not objects", "m");
  t->add("cluster.join_distance", &d.cluster.join_distance, "... unless a movable cluster is this close: they join it", "m");
  t->add("cluster.foot_cell_size", &d.cluster.foot_cell_size, "low points join the cluster occupying their fine cell", "m");
  t->add("cluster.foot_depth", &d.cluster.foot_depth, "... down to this below the ground line", "m");
  t->set_section_doc("tracker", "cluster tracks and motion (cluster_tracker.h, cluster_motion.h)");
  t->add("tracker.gate", &d.tracker.gate, "association gate around a track's prediction", "m");
  t->add("tracker.max_unseen", &d.tracker.max_unseen, "tracks unseen this long are dropped", "s");
  t->add("tracker.velocity_window", &d.tracker.velocity_window, "registered path used for the velocity fit", "s");
  t->add("tracker.min_velocity_span", &d.tracker.min_velocity_span, "a velocity needs this much history", "s");
  t->add("tracker.min_observations", &d.tracker.min_observations, "before a track may be moving");
  t->add("tracker.moving_speed", &d.tracker.moving_speed, "vehicle-sized clusters move above this", "m/s");
  t->add("tracker.stop_speed", &d.tracker.stop_speed, "... and stop below this", "m/s");
  t->add("tracker.small_extent", &d.tracker.small_extent, "clusters shorter than this are person-sized", "m");
  t->add("tracker.moving_speed_small", &d.tracker.moving_speed_small, "person-sized clusters move above this", "m/s");
  t->add("tracker.stop_speed_small", &d.tracker.stop_speed_small, "... and stop below this", "m/s");
  t->add("tracker.icp_radius_start", &d.tracker.icp_radius_start, "registration correspondence radius, first iteration", "m");
  t->add("tracker.icp_radius_end", &d.tracker.icp_radius_end, "... last iteration", "m");
  t->add("tracker.icp_iterations", &d.tracker.icp_iterations, "registration iterations");
  t->add("tracker.icp_min_inliers", &d.tracker.icp_min_inliers, "below this matched share, the centroid shift is used");
  t->add("tracker.icp_line_weight", &d.tracker.icp_line_weight, "point-to-line weight (0 = point to point)");
  t->add("tracker.icp_from_motion", &d.tracker.icp_from_motion, "also register from the track's motion when significant and the centroid agrees");
  t->add("tracker.max_points", &d.tracker.max_points, "points kept per observation for registration");
  t->add("tracker.position_noise", &d.tracker.position_noise, "least scatter assumed of a registered position (odometry jitter)", "m");
  t->add("tracker.speed_confidence", &d.tracker.speed_confidence, "a speed must exceed a start threshold by this many standard errors", "1");
  t->add("tracker.label_motion_share", &d.tracker.label_motion_share, "share of motion-labelled points that makes a movable track moving ...", "1");
  t->add("tracker.label_motion_points", &d.tracker.label_motion_points, "... with at least this many of them, at any speed (0 = never)");
  t->add("tracker.label_still_points", &d.tracker.label_still_points, "labelled points without motion labels after which it is not moving (0 = never)");
  t->add("build.deskew", &c->deskew, "each point placed with the pose at its own time in the sweep");
  t->add("build.scan_period", &c->scan_period, "sweep duration (20 Hz)", "s");
}

}  // namespace steadymap
