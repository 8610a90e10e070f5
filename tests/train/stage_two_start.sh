#!/usr/bin/env bash
# strider-train's stage 2 as scripts/train.sh runs it: a new run --from stage 1's checkpoint, its
# COM-height output exploring from stability.com_height_init_log_std (v, the stage-2 file's) and
# the 8 arm outputs from the stage-1 network (at -1, ppo.init_log_std, after one tiny stage-1
# update). The curve's std is the mean over the active outputs: (8 e^-1 + e^v) / 9, 0.342 for the
# shipped -2, against 0.368 where the setting is not applied; the update of 4 Adam steps moves it
# by about 1e-3.
#   stage_two_start.sh STRIDER_TRAIN STAGE1_CONFIG STAGE2_CONFIG WORKDIR
set -euo pipefail
train=$1 one=$2 two=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "$0")/small_train_config.sh"
small_train_config "$one" "$work/one.yaml"
small_train_config "$two" "$work/two.yaml"
v=$(awk '$1 == "com_height_init_log_std:" { print $2 }' "$work/two.yaml")
awk -v v="$v" 'BEGIN { exit !(v != "" && (v + 1 > 0.5 || v + 1 < -0.5)) }' ||
  { echo "the stage-2 file's COM start ($v) is too near stage 1's -1 for this test to tell them apart"; exit 1; }
"$train" --config "$work/one.yaml" --steps 128 --out "$work/one" 2> "$work/log1" || { cat "$work/log1"; exit 1; }
"$train" --config "$work/two.yaml" --steps 128 --out "$work/two" --from "$work/one/checkpoint" 2> "$work/log2" ||
  { cat "$work/log2"; exit 1; }
std=$(tail -n 1 "$work/two/curve.csv" | cut -d, -f12)
want=$(awk -v v="$v" 'BEGIN { printf "%.4f", (8 * exp(-1) + exp(v)) / 9 }')
awk -v s="$std" -v w="$want" 'BEGIN { d = s - w; exit !(d < 0.005 && d > -0.005) }' ||
  { echo "stage 2's first update explored with a mean std of $std, expected $want (COM output at $v)"; exit 1; }
echo "stage 2 from stage 1: mean std $std after its first update, expected $want (COM output at $v; 0.368 at -1)"
