#!/usr/bin/env bash
# Starts a team of Strider agents against a SimSpark server, in the background, as teams ship
# them for matches: unums 1..N, one log per agent, pids recorded for scripts/kill.sh. The agents
# play (--play: number 1 keeps goal, the striker dribbles the ball to the opponent goal, the others
# take positions for the play mode; STRIDER_BEHAVIOUR=formation only walks back to the formation
# position, =stand only stands at it). Each
# agent's robot type is config/agent.yaml's agent.robot_types for its unum (the server fields at
# most 7 robots of one type per team). For rcssserver3d's competition mode (real time) pass
# STRIDER_AGENT_ARGS=--realtime.
#
#   scripts/start.sh HOST PORT TEAM [N]        N defaults to 11
#
# Environment: STRIDER_AGENT (the strider-agent binary; default: the first found under build/),
# STRIDER_AGENT_ARGS (extra flags for every agent, e.g. "--type 2 --realtime"),
# STRIDER_LOG_DIR (default: runs/agents/<UTC time>-<TEAM>), STRIDER_BEHAVIOUR (play, formation or
# stand; default play), STRIDER_CYCLE_LOGS=1 (each agent also writes LOG_DIR/agent_N/agent.csv,
# --log-dir), STRIDER_FIRST_UNUM (start only unums FIRST..N; default 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  echo "usage: $0 HOST PORT TEAM [N]" >&2
  exit 2
fi
host=$1
port=$2
team=$3
count=${4:-11}
case $port in
  ''|*[!0-9]*) echo "start.sh: PORT must be a number, got '$port'" >&2; exit 2 ;;
esac
case $count in
  ''|*[!0-9]*) echo "start.sh: N must be a number in 1..11, got '$count'" >&2; exit 2 ;;
esac
if [ "$count" -lt 1 ] || [ "$count" -gt 11 ]; then
  echo "start.sh: N must be in 1..11, got $count" >&2
  exit 2
fi

agent=${STRIDER_AGENT:-}
if [ -z "$agent" ]; then
  for dir in build/release build build/asan build/debug; do
    if [ -x "$root/$dir/src/apps/agent/strider-agent" ]; then
      agent="$root/$dir/src/apps/agent/strider-agent"
      break
    fi
  done
fi
if [ -z "$agent" ] || [ ! -x "$agent" ]; then
  echo "start.sh: strider-agent not found (build it, or set STRIDER_AGENT)" >&2
  exit 2
fi

logdir=${STRIDER_LOG_DIR:-$root/runs/agents/$(date -u +%Y%m%d-%H%M%S)-$team}
mkdir -p "$logdir" "$root/runs/agents"
pidfile="$root/runs/agents/running.pids"

read -r -a extra <<< "${STRIDER_AGENT_ARGS:-}"
case ${STRIDER_BEHAVIOUR:-play} in
  play) behaviour=(--play) ;;
  formation) behaviour=(--formation) ;;
  stand) behaviour=() ;;
  *) echo "start.sh: STRIDER_BEHAVIOUR must be play, formation or stand, got '${STRIDER_BEHAVIOUR}'" >&2; exit 2 ;;
esac
first=${STRIDER_FIRST_UNUM:-1}
case $first in
  ''|*[!0-9]*) echo "start.sh: STRIDER_FIRST_UNUM must be a number in 1..N, got '$first'" >&2; exit 2 ;;
esac
for unum in $(seq "$first" "$count"); do
  cycle_log=()
  if [ "${STRIDER_CYCLE_LOGS:-0}" = 1 ]; then
    mkdir -p "$logdir/agent_$unum"
    cycle_log=(--log-dir "$logdir/agent_$unum")
  fi
  "$agent" --host "$host" --port "$port" --team "$team" --unum "$unum" \
    --config "$root/config/agent.yaml" --params "$root/params" "${behaviour[@]}" "${cycle_log[@]}" "${extra[@]}" \
    > "$logdir/agent_$unum.log" 2>&1 &
  echo "$!" >> "$pidfile"
  # The server builds each robot at the same spot and moves it to its start slot only once its
  # init is realised: one at a time, in the order of unums.
  sleep 0.2
done
echo "started $count agents of team $team against $host:$port; logs in $logdir; stop with scripts/kill.sh"
