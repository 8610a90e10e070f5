#!/usr/bin/env bash
# Trains the residual policy the way the paper does (sections 6 and 8.3) on the GA-tuned
# two-mass walk (params/walk_ga_two_mass.yaml): stage 1, the 8 arm residuals
# (params/train/ppo.yaml), then stage 2, arms and COM height, from stage 1's network
# (params/train/ppo_stage2.yaml). Each stage prints a line per update, resumes from its
# checkpoint when run again, and writes curve.csv, curve.png and policy.txt into OUT/arms and
# OUT/arms_com_height, and best/ (checkpoint and policy.txt), its best evaluation of the mean
# action; stage 2 starts from stage 1's best/, and best/policy.txt is each stage's result. Then
# both are compared with the walk alone in the stability and straight scenarios
# (OUT/compare-*). Installs the packages first (libtorch among them).
#   scripts/train.sh [OUT]        (default runs/train)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
out=${1:-runs/train}
walk=params/walk_ga_two_mass.yaml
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
run_stage params/train/ppo.yaml "$out/arms"
run_stage params/train/ppo_stage2.yaml "$out/arms_com_height" --from "$out/arms/best"
for stage in arms arms_com_height; do
  for scenario in stability straight; do
    "$bin/scenario/strider-scenario" "$scenario" --params "$walk" --episodes 100 \
      --compare-policy "$out/$stage/best/policy.txt" --out "$out/compare-$stage-$scenario"
  done
done
