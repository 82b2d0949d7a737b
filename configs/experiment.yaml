# The paper's experiment (§V): every mapping traversal × map type × method × localisation traversal.
# Use with: steadymap experiment --config configs/experiment.yaml --data DATA_DIR --out OUT_DIR --jobs 2
# where DATA_DIR was written by `steadymap simulate --preset demo|paper --out DATA_DIR`.
# The localiser runs with its defaults, including the refinement of the estimate (RefinementConfig);
# for the paper's plain NDT-MCL add `localize_args: [--config, FILE]` with FILE holding
# `localizer: {refinement: {enabled: false}}`.
map_types: [baseline, static]
methods: [baseline, filtered, static, combined]
particles: 500        # NDT-MCL particles per run (paper: reference implementations use 100–500)
seed: 1               # base seed; run k uses seed + 1000·k
threads_per_job: 1    # with --jobs 2 both cores are busy
