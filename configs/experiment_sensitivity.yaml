# The runs of docs/RESULTS.md §1.1 and the sensitivity runs of §1.2 (the world's parameters no real data fixes, CONVENTIONS §1.5.2):
# configs/experiment_demo.yaml's four cells (baseline and static maps of each world's first mapping
# traversal, methods baseline and combined, the other 3 traversals localised from the uniform start)
# with the steadymap profile only. Use with:
#   steadymap experiment --config configs/experiment_sensitivity.yaml --data W1 --data W2 --data W3 --out OUT --jobs 1
# where each W was written by `steadymap simulate --preset demo --seed S --out W --no-raw-png` plus the one setting.
map_types: [baseline, static]
methods: [baseline, combined]
mapping_traversals: 1
localizers:
  steadymap: default
particles: 500        # as configs/experiment_demo.yaml
seed: 1               # base seed; the k-th localisation traversal of a world uses seed + 1000·k (paired)
threads_per_job: 1
