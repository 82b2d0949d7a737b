map:
  submap_size: [1e308, 200, 20]
