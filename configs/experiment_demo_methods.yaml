# The many-world matrix, steadymap profile, all four methods (finding 2 for filtered and static);
# the paper profile's four-method matrix does not fit a session on 2 cores (configs/experiment_demo.yaml).
# Use with: steadymap experiment --config configs/experiment_demo_methods.yaml --data W1 --data W2 ... --out OUT --jobs 2
map_types: [baseline, static]
methods: [baseline, filtered, static, combined]
mapping_traversals: 1
localizers:
  steadymap: default
particles: 500
seed: 1
threads_per_job: 1
