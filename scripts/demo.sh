#!/usr/bin/env bash
# The README's main job on the embedded default: installs dependencies, builds, simulates the demo
# preset (one world: a town over several days), builds baseline and static maps of its first mapping
# traversal, localises every other traversal with the baseline and combined methods in each map with
# both localiser profiles (paper: the paper's NDT-MCL, 2000 particles; steadymap: with its additions;
# configs/experiment_demo.yaml), scores each run against the truth and the aligned radar ground
# truth, and prints Table III with CIs and the paired findings per profile and reference, with the
# figures' paths. Re-running resumes (finished work is kept). The many-world runs, the particle
# sweep and the ablation are scripts/paper_experiment.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
OUT=${STEADYMAP_DEMO_OUT:-demo_out}
PRESET=${STEADYMAP_DEMO_PRESET:-demo}
BIN=build/bin/steadymap
start=$(date +%s)
if [ ! -f "$OUT/data/preset.json" ]; then
  "$BIN" simulate --preset "$PRESET" --out "$OUT/data" --no-raw-png
fi
"$BIN" experiment --config "${STEADYMAP_DEMO_CONFIG:-configs/experiment_demo.yaml}" --data "$OUT/data" --out "$OUT/experiment" --jobs 2
echo "[steadymap] demo finished in $(( $(date +%s) - start )) s (after the build); outputs in $OUT/experiment"
