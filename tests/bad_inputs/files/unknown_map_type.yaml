map_types: [nosuchmap]
