# steadymap build / partition-score configuration: every key with its default (pass a file with
# only the keys you change via --config FILE; unknown keys are errors). Units in comments.
# A test checks that this file parses to exactly the built-in defaults.
map:                        # the NDT-OM builder (mapper/ndt_om/include/steadymap/ndt_om/ndt_om_builder.h)
  voxel_size: 0.6           # cell edge [m] (paper: 0.6)
  submap_size: [200, 200, 20]   # submap extent x, y, z [m], half-open tiles
  submap_origin: [0, 0, -10]    # corner of tile (0, 0, 0) [m, world]
  classes: S,E,D            # δm; the CLI's --map-type / --classes override it
  carve_with_all_rays: true # rays ending on points outside δm still carve free space
  bundle_rays: true         # one ray per distinct end cell (aimed at its points' mean, counted per point)
  track_free_cells: true    # keep the log-odds of cells crossed but never hit (dense NDT-OM semantics)
  drop_statistics_when_free: true  # a cell whose log-odds falls to <= 0 loses its points (reference: drops its Gaussian)
  export_free_cells: false  # also write cells without points to the archive
  num_threads: 2            # ray traversal threads (at most 2 are used); the map does not depend on it. A thread
                            # of its own prepares the scans beside them
occupancy:                  # CONVENTIONS §3; stored in the archive's /parameters
  hit_log_odds: 0.405465    # per point that ends in a cell: log(0.6/0.4)
  miss_log_odds_empty: -0.2 # per ray crossing a cell without a usable Gaussian
  max_ray_length: 200       # farther points are ignored entirely (neither fused nor carving) [m]
  clamp: 25                 # |log-odds| limit
  free_lik_min: 0.3         # Gaussian-aware update skipped below this likelihood
  free_lik_scale: 0.1       # l' = free_lik_scale * lik + 0.5
  sensor_noise: 0.06        # sigma = sensor_noise + range / range_noise_divisor [m]
  range_noise_divisor: 60
  stop_before_hit_cells: 2  # rays stop this many voxels before their end point
gaussian:
  min_points: 5             # fewer points: no Gaussian
  min_eigen_ratio: 0.01     # eigenvalues below ratio * max are raised to it
partition:                  # the partition f_d (mapper/partition/include/steadymap/partition/partition.h)
  semantic_filter: true     # classes from the labels (only where every scan has a label file)
  dynamic_filter: false     # mapping default off, as in the paper; partition-score always runs it
  label_table: ""           # label -> class YAML; "" = built-in SemanticKITTI (mapper/partition/config/labels_semantickitti.yaml)
  movable_fraction: 0.5     # a cluster is movable when this share of its body points (seed heights) has a movable label
  unlabelled_movable: true  # without labels every cluster may be a moving object
auto_labels:                # labels from geometry for traversals without a network's (--labels auto; auto_labels.h).
  # Vehicle size priors from real dimensions: width <= 2.55 m (EU Council Directive 96/53/EC, Annex I
  # 1.2), small car to long van 3.5-6.5 m long, roofs 1.2 m (sports car) to 2.8 m (high-roof van).
  # A scan shows a vehicle from one side: the visible box is bounded from above only.
  vehicle_max_length: 6.5           # longest vehicle (long-wheelbase van) [m]
  vehicle_max_width: 2.55           # widest vehicle (EU Directive 96/53/EC, Annex I) [m]
  vehicle_max_car_height: 2         # highest passenger car (large SUV); taller ones are vans ... [m]
  vehicle_min_van_length: 4.5       # ... which must show at least this much of their side [m]
  vehicle_min_visible_top: 0.8      # lowest visible top: a low car's beltline (glass passes the beam) [m]
  vehicle_max_height: 2.8           # highest vehicle roof above the ground (high-roof van) [m]
  vehicle_min_visible_side: 1.5     # the longer visible side is at least a narrow car's width [m]
  vehicle_max_clearance: 0.6        # a vehicle's lowest points lie at most this above the ground [m]
  vehicle_max_lorry_length: 12      # longest lorry or bus (96/53/EC Annex I: rigid vehicle, two-axle bus) [m]
  vehicle_max_lorry_height: 4       # highest lorry or bus (96/53/EC Annex I) ... [m]
  vehicle_min_lorry_length: 6       # ... taller or longer than a van: must show this much of its side [m]
  persons: false                    # also label standing persons (30); off: unreliable (docs/RESULTS.md)
  person_min_height: 1.4            # lowest head above the ground [m]
  person_max_height: 2              # highest head above the ground [m]
  person_max_side: 1                # longest side of a person's footprint [m]
  person_max_clearance: 0.5         # a person's lowest points lie at most this above the ground [m]
  size_tolerance: 0.3               # slack on every size bound (ground-line error, beam width, mirrors) [m]
  min_points: 5                     # smaller clusters are never vehicles or persons
  angle_step_deg: 1                 # heading resolution of the footprint fit (Zhang et al. 2017) [deg]
  box_margin: 0.1                   # points this close to a vehicle's footprint and below its top are part of it [m]
  vehicle_floor: 0.05               # a vehicle's points lower than this above the ground are the road under it [m]
  split_cell_size: 0.2              # clusters larger than any vehicle are clustered again on this grid (0 = never) [m]
  structure:                        # what tells a vehicle's body from hedges, walls and planters (auto_labels.h)
    ring_step_deg: 0.6              # consecutive points at most this far apart in bearing are ring neighbours [deg]
    scatter_step: 0.1               # a point farther than this from its ring neighbours' mean range is scattered [m]
    max_scatter: 0.25               # vehicles have at most this share of scattered points ...
    min_scatter_points: 10          # ... measured on at least this many points (fewer: not used)
    low_band_top: 0.6               # top of the low band (bumpers, sills, wheels) above the ground [m]
    min_low_share: 0.1              # vehicles have at least this share of their points up to a car's roof in it
    body_band_top: 1.5              # top of the body band (doors, beltline) above the ground [m]
    min_body_share: 0.25            # vehicles have at least this share of their points in it
    column_size: 0.25               # ground cells of the gap cue [m]
    sill_height: 0.25               # a body cell with points from vehicle_floor up to this is grounded [m]
    max_grounded_share: 0.45        # vehicles have at most this share of grounded body cells (their wheels)
ground:                     # ground removal (ground_segmentation.h)
  sectors: 360              # azimuth sectors
  bin_length: 1             # range bin [m]
  max_range: 80             # no ground test beyond [m]
  sensor_height: 1.9        # prior sensor height above the ground [m]
  prior_tolerance: 0.25     # first ground bin within this (+ prior_slope * range) of the prior [m]
  prior_slope: 0.04         # [m per m]
  max_bin_span: 0.4         # a bin spanning more height (a vertical face) anchors no ground [m]
  max_slope: 0.08           # ground slope followed [m per m]
  step_tolerance: 0.08      # step between consecutive ground bins, on top of the slope [m]
  ground_threshold: 0.2     # points less than this above the ground line are ground [m]
cluster:                    # clustering (clustering.h)
  cell_size: 0.4            # horizontal grid; touching cells connect [m]
  min_height: 0.25          # lowest seed point above the ground [m]
  max_height: 2.5           # highest seed point [m]
  column_height: 4.5        # higher points join their cell's cluster up to this [m]
  max_range: 60             # horizontal range of clustering [m]
  min_points: 2             # smaller clusters are dropped ...
  max_extent: 14            # longer clusters are not objects [m]
  join_distance: 1          # ... unless a movable cluster is this close: they join it [m]
  foot_cell_size: 0.25      # low points join the cluster occupying their fine cell [m]
  foot_depth: 2.5           # ... down to this below the ground line [m]; movable-labelled ones also their movable cell_size cell
tracker:                    # cluster tracks and motion (cluster_tracker.h, cluster_motion.h)
  gate: 1.5                 # association gate around a track's prediction [m]
  max_unseen: 0.35          # tracks unseen this long are dropped [s]
  velocity_window: 1        # registered path used for the velocity fit [s]
  min_velocity_span: 0.09   # a velocity needs this much history [s]
  min_observations: 2       # before a track may be moving
  moving_speed: 1.5         # vehicle-sized clusters move above this [m/s]
  stop_speed: 0.8           # ... and stop below this [m/s]
  small_extent: 1.5         # clusters shorter than this are person-sized [m]
  moving_speed_small: 0.5   # person-sized clusters move above this [m/s]
  stop_speed_small: 0.3     # ... and stop below this [m/s]
  icp_radius_start: 1       # registration correspondence radius, first iteration [m]
  icp_radius_end: 0.3       # ... last iteration [m]
  icp_iterations: 20
  icp_min_inliers: 0.3      # below this matched share, the centroid shift is used
  icp_line_weight: 0        # point-to-line weight (0 = point to point)
  icp_from_motion: true     # also register from the track's motion when it is significant and the centroid agrees
  position_noise: 0.03      # least scatter assumed of a registered position (odometry jitter) [m]
  speed_confidence: 2       # a speed must exceed a start threshold by this many standard errors [1]
  max_points: 200           # points kept per observation for registration
  label_motion_share: 0.01  # a movable track whose velocity_window (or last observation) has at least this share of motion-labelled points [1] ...
  label_motion_points: 2    # ... and at least this many (moving-car etc.: label class dynamic) is moving at any speed (0 = never)
  label_still_points: 100   # once motion labels were seen, a window of this many labelled points without one is not moving (0 = never)
build:
  deskew: true              # each point placed with the pose at its own time in the sweep
  scan_period: 0.05         # sweep duration [s] (20 Hz)
