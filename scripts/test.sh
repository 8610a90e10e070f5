#!/usr/bin/env bash
# The README's test command: installs the packages, builds Strider in Debug with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs every test; builds the libFuzzer
# targets with clang and runs each for STRIDER_FUZZ_SECONDS (default 60). The league's server,
# rcssserver3d, is built first into its cache folder (scripts/build-rcssserver3d.sh: about 12
# minutes once, reused after) and the tests on it must run (STRIDER_REQUIRE_RCSSSERVER3D=1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)

echo "== rcssserver3d"
STRIDER_RCSSSERVER3D=$(scripts/build-rcssserver3d.sh)
export STRIDER_RCSSSERVER3D STRIDER_REQUIRE_RCSSSERVER3D=1
echo "rcssserver3d in $STRIDER_RCSSSERVER3D"

echo "== Debug + ASan + UBSan build"
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Debug -DSTRIDER_SANITIZE=ON -DSTRIDER_WERROR=ON \
  -DSTRIDER_BENCH=OFF >/dev/null
cmake --build build/asan -j"$jobs"
echo "== Tests (ASan + UBSan)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build/asan --output-on-failure -j"$jobs"

echo "== Fuzzers (clang, libFuzzer)"
cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSTRIDER_FUZZ=ON -DSTRIDER_TESTS=OFF -DSTRIDER_BENCH=OFF >/dev/null
cmake --build build/fuzz -j"$jobs" --target strider_fuzzers
seconds=${STRIDER_FUZZ_SECONDS:-60}
for fuzzer in $(find build/fuzz/tests -name "fuzz_*" -type f -executable | sort); do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  corpus="build/fuzz/corpus/$name"
  mkdir -p "$corpus"
  seeds="tests/fuzz/seeds/${name#fuzz_}"
  echo "-- $name for ${seconds}s"
  "$fuzzer" -max_total_time="$seconds" -print_final_stats=1 "$corpus" $( [ -d "$seeds" ] && echo "$seeds" ) \
    2>&1 | tail -n 12
done
echo "strider: all checks passed"
