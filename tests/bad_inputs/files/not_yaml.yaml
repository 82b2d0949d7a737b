map_types: [baseline
