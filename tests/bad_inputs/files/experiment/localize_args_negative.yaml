map_types: [baseline]
methods: [baseline]
localize_args: [--particles, "-5"]
