#!/usr/bin/env bash
# The README's main command: installs the packages, builds Strider in Release and runs the
# paper's omnidirectional-walk scenario (`omni`) on the embedded simulator. It prints the
# scenario's summary and writes the per-cycle CSV, the metrics JSON and the PNG plots to
# runs/omni/ (or the folder given as the first argument).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
out=${1:-runs/omni}
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DSTRIDER_TESTS=OFF -DSTRIDER_BENCH=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target strider-scenario strider-agent strider-sim strider-dump
build/release/src/apps/scenario/strider-scenario omni --world embedded --out "$out"
