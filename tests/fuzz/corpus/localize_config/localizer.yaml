localizer:
  num_particles: 250
  seed: 3
  motion:
    x: {trans_coeff: 0.1, yaw_coeff: 0.05, offset: 0.005}
  measurement:
    max_scan_cells: 120
