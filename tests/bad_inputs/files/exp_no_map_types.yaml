map_types: []
