#!/usr/bin/env bash
# The paper's experiment at scale. NOT run by any test or by demo.sh (hours on 2 cores).
#   1. particle sweep of the paper profile (500, 1000, 2000, 5000, 10000) on one demo world, maps
#      of its first mapping traversal, baseline map + baseline method, its 3 localisation traversals:
#      convergence rate, time to convergence and ATE against the count (results per count in
#      OUT/sweep/pN/results.csv, columns converged, convergence_s, ate_truth, ate_gt);
#   2. ablation: each steadymap addition switched off alone (the sweep's world and runs);
#   3. the demo preset on 6 worlds (simulate seeds 9101..9106, used by no test): both profiles with
#      baseline and combined, then the steadymap profile with all four methods;
#   4. the paper preset, both profiles, a stated subset: its first two days (--days 2), the day-0
#      mapping traversal's maps (baseline, static) × baseline, combined × the 2 localisation
#      traversals = 8 runs per profile. The full 112 (or 56) paper-profile runs do not fit a
#      session on 2 cores: 400-660 s per run at 2000 particles on these 4200-scan traversals.
# Usage: scripts/paper_experiment.sh [OUT] [sweep|ablation|worlds|paper|all]   (default: paper_out all)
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

simulate() {  # preset seed folder [simulate options]
  if [ ! -f "$3/preset.json" ]; then "$BIN" simulate --preset "$1" --seed "$2" --out "$3" --no-raw-png --quiet "${@:4}"; fi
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

if [ "$STEP" = ablation ] || [ "$STEP" = all ]; then
  # Each steadymap addition switched off alone (docs/LOCALIZER_PROFILES.md, "measured effect"):
  # the same world, maps and runs as the sweep, baseline map + baseline method, 500 particles.
  simulate demo 9101 "$OUT/worlds/w9101"
  mkdir -p "$OUT/ablation"
  profiles="steadymap: default"
  while read -r name yaml; do
    printf 'localizer:\n  num_particles: 500\n  %s\n' "$yaml" > "$OUT/ablation/$name.yaml"
    profiles="$profiles, $name: $OUT/ablation/$name.yaml"
  done <<'LIST'
no_refinement refinement: {enabled: false}
no_cloud_shift refinement: {shift_particles: false}
no_z_fit refinement: {max_correction_z: 0}
no_ground_following refinement: {ground_height_while_lost: false}
no_search_particles search_particles: 0
no_coarse_level measurement: {coarse_until_converged: false}
no_roughening roughening: {enabled: false}
no_search_resampling resampling: {every_update_while_searching: false}
no_reseeding status: {recovery_enabled: false}
no_scan_cell_cap measurement: {max_scan_cells: 0}
no_shared_rotation measurement: {shared_rotation_max_yaw_std: 0}
LIST
  cat > "$OUT/ablation.yaml" <<YAML
map_types: [baseline]
methods: [baseline]
mapping_traversals: 1
localizers: {$profiles}
particles: 500
seed: 1
threads_per_job: 1
YAML
  echo "[paper_experiment] ablation: each addition off alone"
  "$BIN" experiment --config "$OUT/ablation.yaml" --data "$OUT/worlds/w9101" --out "$OUT/ablation_experiment" --jobs "$JOBS"
fi

if [ "$STEP" = worlds ] || [ "$STEP" = all ]; then
  data=()
  for s in $WORLD_SEEDS; do
    simulate demo "$s" "$OUT/worlds/w$s"
    data+=(--data "$OUT/worlds/w$s")
  done
  echo "[paper_experiment] 6 worlds x both profiles, baseline and combined (configs/experiment_demo.yaml)"
  "$BIN" experiment --config configs/experiment_demo.yaml "${data[@]}" --out "$OUT/worlds_experiment" --jobs "$JOBS"
  echo "[paper_experiment] 6 worlds x steadymap profile, all four methods (configs/experiment_demo_methods.yaml)"
  "$BIN" experiment --config configs/experiment_demo_methods.yaml "${data[@]}" --out "$OUT/worlds_methods_experiment" --jobs "$JOBS"
fi

if [ "$STEP" = paper ] || [ "$STEP" = all ]; then
  # The paper preset's town and traversals (4200 scans of ~23 k points each), its first two days
  # only (--days 2: day 0 mapping + localisation, day 1 mapping + localisation; 9 GB instead of
  # 20 GB), maps of the day-0 mapping traversal, baseline and combined, both profiles: 16 runs.
  simulate paper 9201 "$OUT/paper_world/p9201" --days 2
  cat > "$OUT/paper_preset.yaml" <<YAML
map_types: [baseline, static]
methods: [baseline, combined]
mapping_traversals: 1
localizers: {paper: $PWD/configs/localizer_paper.yaml, steadymap: default}
particles: 500
seed: 1
threads_per_job: 1
YAML
  "$BIN" experiment --config "$OUT/paper_preset.yaml" --data "$OUT/paper_world/p9201" --out "$OUT/paper_experiment" --jobs "$JOBS"
fi
