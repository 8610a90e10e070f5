#!/usr/bin/env bash
# strider-train on 2 MPI ranks on one machine: both ranks train (the curve counts the steps of
# both), their networks stay equal (the trainer checks it after every update and stops
# otherwise), the lead rank writes the policy; and the first checkpoint resumes on 2 ranks.
#   mpi_two_ranks.sh MPIEXEC STRIDER_TRAIN CONFIG WORKDIR
set -euo pipefail
mpiexec=$1 train=$2 config=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# A small run of the shipped settings: 2 environments of 64 steps per rank and update, 2 updates.
source "$(dirname "$0")/small_train_config.sh"
small_train_config "$config" "$work/ppo.yaml"
"$mpiexec" --oversubscribe -np 2 "$train" --config "$work/ppo.yaml" --steps 512 --out "$work/run" 2> "$work/log" ||
  { cat "$work/log"; exit 1; }
grep -q "2 MPI ranks" "$work/log" || { echo "the run did not use 2 ranks:"; cat "$work/log"; exit 1; }
last=$(tail -n 1 "$work/run/curve.csv")
[ "$(cut -d, -f1 <<< "$last")" = 2 ] && [ "$(cut -d, -f2 <<< "$last")" = 512 ] ||
  { echo "expected 2 updates of 2 x 128 steps per rank, curve: $last"; exit 1; }
test -s "$work/run/policy.txt" && test -s "$work/run/checkpoint/state.txt"
# The evaluation after update 2 (3 episodes, split over the ranks) is in the curve and kept.
[ -n "$(cut -d, -f13 <<< "$last")" ] && test -s "$work/run/best/policy.txt" ||
  { echo "no evaluation at update 2 (curve: $last)"; cat "$work/log"; exit 1; }
"$mpiexec" --oversubscribe -np 2 "$train" --config "$work/ppo.yaml" --steps 768 --out "$work/run" --resume 2> "$work/log2" ||
  { cat "$work/log2"; exit 1; }
grep -q "resumed at update 2, 512 steps" "$work/log2" || { cat "$work/log2"; exit 1; }
[ "$(tail -n 1 "$work/run/curve.csv" | cut -d, -f2)" = 768 ] || { cat "$work/run/curve.csv"; exit 1; }
echo "2 MPI ranks: $(($(wc -l < "$work/run/curve.csv") - 1)) updates, 768 steps, networks equal after each"
