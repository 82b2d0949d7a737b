map_types: [baseline]
methods: [baseline]
cluster:
  time: 99:99:99
