map_types: [baseline, static]
particles: -1
