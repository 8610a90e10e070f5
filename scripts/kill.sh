#!/usr/bin/env bash
# Stops the agents that scripts/start.sh started (by the pids it recorded), as teams ship it.
#   scripts/kill.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
pidfile="$root/runs/agents/running.pids"
if [ ! -f "$pidfile" ]; then
  echo "kill.sh: no running agents recorded ($pidfile)"
  exit 0
fi
stopped=0
while read -r pid; do
  [ -n "$pid" ] || continue
  # Only a process that is still a strider-agent (a pid may have been reused).
  if [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "strider-agent" ]; then
    kill "$pid" 2>/dev/null && stopped=$((stopped + 1))
  fi
done < "$pidfile"
rm -f "$pidfile"
echo "stopped $stopped agents"
