map_types: [baseline]
methods: [baseline]
cluster:
  memory: 4 GB
