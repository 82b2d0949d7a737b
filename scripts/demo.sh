#!/usr/bin/env bash
# The README's main job on the embedded default: installs dependencies, builds, simulates the demo
# preset (a town over several days), builds baseline and static maps of the two mapping days,
# localises every other traversal with the paper's four methods in each map, and prints the results
# table (paper Table III layout) with the figures' paths. Re-running resumes (finished work is kept).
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
"$BIN" experiment --config configs/experiment.yaml --data "$OUT/data" --out "$OUT/experiment" --jobs 2
echo "[steadymap] demo finished in $(( $(date +%s) - start )) s (after the build); outputs in $OUT/experiment"
