# The paper's experiment (§V): every mapping traversal × map type × method × localisation traversal.
# Use with: steadymap experiment --config configs/experiment.yaml --data DATA_DIR --out OUT_DIR --jobs 2
# where DATA_DIR was written by `steadymap simulate --preset demo|paper --out DATA_DIR`.
# Several worlds: --data D1 --data D2 ... (the folder names name the worlds).
# On a cluster: --emit slurm DIR (then DIR/submit.sh) or --emit parallel DIR (then DIR/run.sh); the
# resources per task are the `cluster:` keys (`steadymap config dump experiment` lists them).
# Two localiser profiles: `paper` is the paper's NDT-MCL with every steadymap addition
# off (configs/localizer_paper.yaml, docs/LOCALIZER_PROFILES.md); `steadymap` the defaults, with
# the additions (refinement, search particles, coarse level, roughening, re-seeding, ...).
# Every run is scored against the truth (ate_truth) and the aligned radar ground truth (ate_gt).
map_types: [baseline, static]
methods: [baseline, filtered, static, combined]
localizers:
  paper: localizer_paper.yaml   # relative to this file's folder (as data_dir)
  steadymap: default
particles: 500        # particles of the `steadymap` profile's runs (a profile file sets its own)
seed: 1               # base seed; the k-th localisation traversal of a world uses seed + 1000·k (every map type, method and profile: paired)
threads_per_job: 1    # with --jobs 2 both cores are busy
