map:
  voxel_size: 1e-9
