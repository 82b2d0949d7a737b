#!/usr/bin/env bash
# The README's main job on the embedded default. Installs dependencies, builds, then runs the
# pipeline that exists so far (see README "Status").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
OUT=${STEADYMAP_DEMO_OUT:-demo_out}
mkdir -p "$OUT"
BIN=build/bin
echo "[steadymap] the simulator, mapper and localizer are not built yet: writing and inspecting a sample archive"
build/tests/formats/write_sample_archive "$OUT"
"$BIN/steadymap" inspect "$OUT/sample.h5"
