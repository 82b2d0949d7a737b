# The paper's experiment on the `paper` preset (2 mapping traversals × 2 map types × 4 methods × 7
# localisation traversals = 112 runs):
#   steadymap simulate --preset paper --out DATA --no-raw-png
#   steadymap experiment --config configs/experiment_paper.yaml --data DATA --out OUT --jobs 2
# Deviation from the paper, on purpose: the filter starts from a Gaussian (σ 1 m, 0.1 rad) around the
# INS pose of the first scan, not uniformly in ±20 m × [0, 2π). With 500–2000 particles the uniform
# start does not converge on the paper town: its first kilometre is a straight street whose scans
# match along-track shifts of 20–40 m almost as well as the true pose (see README, Status).
map_types: [baseline, static]
methods: [baseline, filtered, static, combined]
particles: 500
seed: 1
threads_per_job: 1
localize_args: [--init, gaussian]
