#!/usr/bin/env bash
# Trains the residual policy the way the paper does (sections 6 and 8.3): stage 1, the 8 arm
# residuals, then stage 2, arms and COM height, from stage 1's network. Each stage prints a line
# per update, resumes from its checkpoint when run again, and writes curve.csv, curve.png and
# policy.txt into OUT/arms and OUT/arms_com_height, and best/ (checkpoint and policy.txt), its best
# evaluation of the mean action; stage 2 starts from stage 1's best/, and best/policy.txt is each
# stage's result. Then both are compared with the walk alone in the stability and straight
# scenarios (OUT/compare-*). Installs the packages first (libtorch among them).
#   scripts/train.sh [OUT]          the walk the shipped policies were trained on (params/walk_ga_speed.yaml,
#                                   the default walk), params/train/ppo.yaml then ppo_stage2.yaml
#                                   (default OUT runs/train)
#   scripts/train.sh --fast [OUT]   its 0.09 m step (params/walk_ga_two_mass_fast.yaml),
#                                   params/train/ppo_fast.yaml then ppo_fast_stage2.yaml (runs/train_fast)
set -euo pipefail
cd "$(dirname "$0")/.."
walk=params/walk_ga_speed.yaml
stage1=params/train/ppo.yaml
stage2=params/train/ppo_stage2.yaml
out=runs/train
compare_flags=()
if [ "${1:-}" = "--fast" ]; then
  shift
  walk=params/walk_ga_two_mass_fast.yaml
  stage1=params/train/ppo_fast.yaml
  stage2=params/train/ppo_fast_stage2.yaml
  out=runs/train_fast
  compare_flags=(--no-emergency)  # trained on the paper's rule: the walk's Emergency trigger off
fi
out=${1:-$out}
scripts/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DSTRIDER_TESTS=OFF -DSTRIDER_BENCH=OFF -DSTRIDER_TRAIN=ON >/dev/null
cmake --build build/release -j"$(nproc)" --target strider-train strider-scenario
bin=build/release/src/apps
run_stage() {  # CONFIG DIR [--from CHECKPOINT]
  local config=$1 dir=$2
  shift 2
  if [ -f "$dir/checkpoint/state.txt" ]; then
    "$bin/train/strider-train" --config "$config" --walk "$walk" --out "$dir" --resume
  else
    "$bin/train/strider-train" --config "$config" --walk "$walk" --out "$dir" "$@"
  fi
}
run_stage "$stage1" "$out/arms"
run_stage "$stage2" "$out/arms_com_height" --from "$out/arms/best"
for stage in arms arms_com_height; do
  for scenario in stability straight; do
    "$bin/scenario/strider-scenario" "$scenario" --params "$walk" --episodes 100 "${compare_flags[@]}" \
      --compare-policy "$out/$stage/best/policy.txt" --out "$out/compare-$stage-$scenario"
  done
done
