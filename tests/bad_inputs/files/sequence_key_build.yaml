map:
  [voxel_size]: 0.6
