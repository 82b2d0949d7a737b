# The paper's NDT-MCL (§VI-C; Saarinen et al. 2013 and its reference implementation) and nothing
# else: `steadymap localize --config configs/localizer_paper.yaml`, or in an experiment config
# `localizers: {paper: localizer_paper.yaml, steadymap: default}` (relative to that config's folder).
# Every steadymap addition is switched off here (docs/LOCALIZER_PROFILES.md lists them with what,
# why, switch, default and measured effect; a test asserts each off). Print the effective
# configuration with `steadymap localize --print-config --config configs/localizer_paper.yaml`.
# What stays is the paper's: state x, y, ψ (z, roll, pitch from the odometry), Table II motion
# noise, the uniform ±20 m × [0, 2π) start (the localize job's default --init), the D2D score of
# the scan NDT against the map cell that contains each scan cell mean, ESS-triggered systematic
# resampling.
localizer:
  # The paper states no particle count. Chosen from the particle sweep (scripts/paper_experiment.sh
  # sweep, docs/RESULTS.md "Particle sweep", 2026-12-17): converged runs of 3 at 500 / 1000 / 2000 /
  # 5000 / 10000 particles: 0 / 0 / 1 / 1 / 2, at ~10 s per 500 particles per 1200-scan run.
  # 2000 is the smallest count at which the method converges at all; 10000 converges more often
  # at 5x the cost, which the six-world matrix cannot afford on 2 cores (~4 h instead of ~1 h).
  num_particles: 2000
  search_particles: 0                 # off: the search uses num_particles
  motion:                             # Table II: σ = trans·|Δt| + yaw·|Δψ| + offset
    x: {trans_coeff: 0.100, yaw_coeff: 0.05, offset: 0.005}
    y: {trans_coeff: 0.050, yaw_coeff: 0.05, offset: 0.005}
    yaw: {trans_coeff: 0.001, yaw_coeff: 0.05, offset: 0.001}
  measurement:
    model: d2d                        # score = 1 + Σ (d3 + d4·exp(−d2·l/2)), weight ×= score
    neighbours: containing            # the reference: only the map cell that contains T·m
    max_scan_cells: 0                 # off: every scan cell is scored
    shared_rotation_max_yaw_std: 0    # off: every particle rotates the scan covariances exactly
    coarse_until_converged: false     # off: always the map's resolution
  resampling:
    ess_fraction: 0.5
    every_update_while_searching: false  # off: ESS-triggered at every phase
  roughening:
    enabled: false
  status:
    recovery_enabled: false           # off: no re-seeding; the status is a report only
  refinement:
    enabled: false
    shift_particles: false
    max_correction_z: 0               # off: no z fit
    ground_height_while_lost: false
  map:
    coarse_factor: 1                  # no coarse level kept (none is used)
