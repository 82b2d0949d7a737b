#!/usr/bin/env bash
# Issue 17 §5: the paper's experiment at scale. NOT run by any test or by demo.sh (hours on 2 cores).
#   1. particle sweep of the paper profile (500, 1000, 2000, 5000, 10000) on one demo world, maps
#      of its first mapping traversal, baseline map + baseline method, its 3 localisation traversals:
#      convergence rate, time to convergence and ATE against the count (results per count in
#      OUT/sweep/pN/results.csv, columns converged, convergence_s, ate_truth, ate_gt);
#   2. the demo matrix on 6 worlds (simulate seeds 9101..9106, used by no test) for both profiles;
#   3. the paper preset with the paper profile: one mapping traversal's maps (baseline, static) ×
#      4 methods × 7 traversals = 56 runs (`mapping_traversals: 1`; the full 112 do not fit a
#      session on 2 cores).
# Usage: scripts/paper_experiment.sh [OUT] [sweep|worlds|paper|all]   (default: paper_out all)
# Resumable: every step is an `experiment` run, which skips finished jobs.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-paper_out}
STEP=${2:-all}
BIN=${STEADYMAP_BIN:-build/bin/steadymap}
JOBS=${STEADYMAP_JOBS:-2}
WORLD_SEEDS="9101 9102 9103 9104 9105 9106"
SWEEP_COUNTS="500 1000 2000 5000 10000"
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)  # absolute: the generated configs name files by absolute path

simulate() {  # preset seed folder
  if [ ! -f "$3/preset.json" ]; then "$BIN" simulate --preset "$1" --seed "$2" --out "$3" --no-raw-png --quiet; fi
}

if [ "$STEP" = sweep ] || [ "$STEP" = all ]; then
  simulate demo 9101 "$OUT/worlds/w9101"
  for n in $SWEEP_COUNTS; do
    sed "s/^  num_particles: .*/  num_particles: $n/" configs/localizer_paper.yaml > "$OUT/localizer_paper_p$n.yaml"
    cat > "$OUT/sweep_p$n.yaml" <<YAML
map_types: [baseline]
methods: [baseline]
mapping_traversals: 1
localizers: {paper_p$n: $OUT/localizer_paper_p$n.yaml}
seed: 1
threads_per_job: 1
YAML
    echo "[paper_experiment] sweep: $n particles"
    "$BIN" experiment --config "$OUT/sweep_p$n.yaml" --data "$OUT/worlds/w9101" --out "$OUT/sweep/p$n" --jobs "$JOBS"
  done
fi

if [ "$STEP" = worlds ] || [ "$STEP" = all ]; then
  data=()
  for s in $WORLD_SEEDS; do
    simulate demo "$s" "$OUT/worlds/w$s"
    data+=(--data "$OUT/worlds/w$s")
  done
  echo "[paper_experiment] 6 worlds x both profiles (configs/experiment.yaml)"
  "$BIN" experiment --config configs/experiment.yaml "${data[@]}" --out "$OUT/worlds_experiment" --jobs "$JOBS"
fi

if [ "$STEP" = paper ] || [ "$STEP" = all ]; then
  simulate paper 9201 "$OUT/paper_world/p9201"
  cat > "$OUT/paper_preset.yaml" <<YAML
map_types: [baseline, static]
methods: [baseline, filtered, static, combined]
mapping_traversals: 1
localizers: {paper: $PWD/configs/localizer_paper.yaml}
seed: 1
threads_per_job: 1
YAML
  "$BIN" experiment --config "$OUT/paper_preset.yaml" --data "$OUT/paper_world/p9201" --out "$OUT/paper_experiment" --jobs "$JOBS"
fi
