# The main job's experiment (scripts/demo.sh) and the many-world matrix of docs/RESULTS.md
# (scripts/paper_experiment.sh worlds: the same config over six worlds). Both localiser profiles:
# `paper` is the paper's NDT-MCL with every steadymap addition off (configs/localizer_paper.yaml,
# docs/LOCALIZER_PROFILES.md), `steadymap` the defaults with the additions. The maps of each world's
# first mapping traversal (baseline, static), methods baseline and combined (finding 3, finding 1 for
# both, finding 2 for combined): a paper-profile run costs ~4.7x a steadymap run (75 s against 16 s;
# 2000 particles, every scan cell of every particle scored); this keeps one world under 10 min on 2 cores.
# configs/experiment_demo_methods.yaml adds filtered and static for the steadymap profile.
# Every run is scored against the truth (ate_truth) and the aligned radar ground truth (ate_gt).
# Use with: steadymap experiment --config configs/experiment_demo.yaml --data W1 [--data W2 ...] --out OUT --jobs 2
# where each W was written by `steadymap simulate --preset demo --out W` (the folder names name the worlds).
map_types: [baseline, static]
methods: [baseline, combined]
mapping_traversals: 1
localizers:
  paper: localizer_paper.yaml   # relative to this file's folder
  steadymap: default
particles: 500        # particles of the `steadymap` profile's runs (a profile file sets its own)
seed: 1               # base seed; the k-th localisation traversal of a world uses seed + 1000·k (paired)
threads_per_job: 1    # with --jobs 2 both cores are busy
