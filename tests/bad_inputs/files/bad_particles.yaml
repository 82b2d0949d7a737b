map_types: [baseline]
particles: -5
