#!/usr/bin/env bash
# Builds Strider in Release and runs every Google Benchmark (bench_*), printing medians.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DSTRIDER_TESTS=OFF >/dev/null
cmake --build build/release -j"$(nproc)"
for b in $(find build/release/tests -name "bench_*" -type f -executable | sort); do
  echo "== $(basename "$b")"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
done
