map_types: [baseline]
methods: [baseline]
