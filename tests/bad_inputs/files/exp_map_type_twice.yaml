map_types: [baseline, baseline]
