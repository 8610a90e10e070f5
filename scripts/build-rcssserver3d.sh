#!/usr/bin/env bash
# Builds the league's server, rcssserver3d 0.7.3, from the shared sources into a cache folder
# outside the checkout (about 12 minutes on 2 cores; a finished build is reused at no cost) and
# prints that folder. The tests, scenarios and tools find the server there.
#
#   scripts/build-rcssserver3d.sh            prints the prefix, e.g. ~/.cache/strider/rcssserver3d
#
# Environment: STRIDER_RCSSSERVER3D (the prefix; default ${XDG_CACHE_HOME:-~/.cache}/strider/
# rcssserver3d), STRIDER_SHARED_DIR (default: ../shared beside the checkout).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
prefix=${STRIDER_RCSSSERVER3D:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/strider/rcssserver3d}
shared=${STRIDER_SHARED_DIR:-$root/../shared}
build="$shared/simspark/server/build.sh"
if [ ! -f "$prefix/.complete" ]; then
  [ -f "$build" ] || { echo "build-rcssserver3d: $build not found (set STRIDER_SHARED_DIR)" >&2; exit 1; }
  start=$(date +%s)
  bash "$build" "$prefix" >&2
  echo "build-rcssserver3d: built in $prefix in $(( $(date +%s) - start )) s" >&2
fi
for f in bin/rcssserver3d-sync bin/rcssserver3d-match; do
  [ -x "$prefix/$f" ] || { echo "build-rcssserver3d: $prefix/$f missing" >&2; exit 1; }
done
echo "$prefix"
