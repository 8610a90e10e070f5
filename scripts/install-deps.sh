#!/usr/bin/env bash
# Installs the Debian 12 packages Strider builds and runs with (as root, or with sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libode-dev libyaml-cpp-dev libboost-dev libboost-program-options-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  python3-matplotlib
  libopenmpi-dev openmpi-bin
  libtorch-dev
  # libtorch's matrix products go through the system BLAS (libblas.so.3); without this the
  # reference BLAS serves them and a PPO update takes 2.3 times as long (tests/train/bench_train).
  # Serial: the trainer runs one intra-op thread and its own rollout threads.
  libopenblas0-serial
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "strider: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
