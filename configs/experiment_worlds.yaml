# The many-world matrix of docs/RESULTS.md (issue 17 §5): both localiser profiles on several simulated
# worlds, the maps of each world's first mapping traversal, baseline and combined (the methods of
# the paper's finding 3 and of finding 1 for both; finding 2 for combined). Paper-profile runs cost
# ~20x a steadymap run (every scan cell of every particle scored): this is what fits a session on
# 2 cores. configs/experiment_worlds_methods.yaml adds filtered and static for the steadymap profile.
# Use with: steadymap experiment --config configs/experiment_worlds.yaml --data W1 --data W2 ... --out OUT --jobs 2
# (scripts/paper_experiment.sh worlds: world seeds 9101..9106, used by no test).
map_types: [baseline, static]
methods: [baseline, combined]
mapping_traversals: 1
localizers:
  paper: localizer_paper.yaml   # relative to this file's folder
  steadymap: default
particles: 500        # particles of the `steadymap` profile's runs (a profile file sets its own)
seed: 1               # base seed; the k-th localisation traversal of a world uses seed + 1000·k (paired)
threads_per_job: 1    # with --jobs 2 both cores are busy
