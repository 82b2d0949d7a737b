#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, runs the whole test suite, then the
# sanitizer suite (ASan+UBSan+LSan on formats, converters, inspectors, the fuzz replays, the limits
# and the CLI bad-input corpus; scripts/test_sanitizers.sh, tests/fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
cd "${STEADYMAP_BUILD_DIR:-build}"
ctest --output-on-failure -j"$(nproc)" --timeout 900
cd ..
scripts/test_sanitizers.sh
