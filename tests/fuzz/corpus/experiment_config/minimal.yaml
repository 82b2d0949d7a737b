data_dir: data
map_types: [baseline]
methods: [static]
particles: 10
seed: 3
build_args: ["--voxel", "1.0"]
