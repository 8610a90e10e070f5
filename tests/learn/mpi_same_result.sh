#!/usr/bin/env bash
# An MPI run of strider-optimize with 2 ranks on one machine gives the same result as 1 rank
# with the same seed (fitness.csv and best.yaml byte for byte).
#   mpi_same_result.sh MPIEXEC STRIDER_OPTIMIZE CONFIG WORKDIR
set -euo pipefail
mpiexec=$1 optimize=$2 config=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# OpenMPI's own start-up allocations are not Strider's: no leak report for them.
export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0
"$optimize" --config "$config" --generations 6 --threads 1 --out "$work/one" > "$work/one.log"
"$mpiexec" --oversubscribe -np 2 "$optimize" --config "$config" --generations 6 --threads 1 --out "$work/two" > "$work/two.log"
grep -q "evaluated on 2 MPI ranks" "$work/two.log" || { echo "the 2-rank run did not use 2 ranks:"; cat "$work/two.log"; exit 1; }
cmp "$work/one/fitness.csv" "$work/two/fitness.csv"
cmp "$work/one/best.yaml" "$work/two/best.yaml"
echo "1 rank and 2 ranks: identical fitness.csv and best.yaml ($(wc -l < "$work/one/fitness.csv") lines)"
