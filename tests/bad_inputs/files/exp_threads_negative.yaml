map_types: [baseline]
methods: [baseline]
threads_per_job: -3
