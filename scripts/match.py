#!/usr/bin/env python3
"""A match of Strider on the league's server: the `match` scenario.

Starts rcssserver3d-match (competition mode, real time; --sync: rcssserver3d-sync, as fast as the
agents answer) on free loopback ports, team Strider with scripts/start.sh (--play), and an opponent:
  --opponent none      nobody
  --opponent stand     a Strider team that only stands at its formation (STRIDER_BEHAVIOUR=stand)
  --opponent strider   a second Strider team that plays
The script is the referee a match has: it kicks off the first half for Strider (left) and the
second for the opponent (right), as the league's referee does. It follows the game through the
monitor port and reports the score, ball possession (the share of PlayOn time in which a team's
robot was nearest the ball), falls and get-ups per team (torso up axis below 0.5 / back above 0.8),
the longest time a robot lay, kick-offs not taken within 15 s, and the agents' localisation error
(their cycle logs against the monitor). It writes DIR/match.csv (the monitor samples),
DIR/summary.txt and, with /usr/bin/python3 and matplotlib, DIR/match.png (the players' and the
ball's paths) via scripts/plot_match.py.

  scripts/match.py [--opponent none|stand|strider] [--players 11] [--halves 1] [--half-s 300]
                   [--sync] [--log-dir runs/match/...] [--agent PATH]
Exit status 0 when the match ran to its end with every agent alive, 1 otherwise.
"""
import argparse, bisect, csv, math, os, re, signal, statistics, subprocess, sys, time

from simspark_monitor import ROOT, Monitor, free_port, rcssserver3d_prefix, wait_for_port

HEADER = {k: re.compile(r"\(" + k + r" ([^)]*)\)") for k in ("time", "half", "score_left", "score_right", "play_mode")}
# The server's fouls (SoccerRuleAspect::EFoulType), sent to monitors as (foul INDEX TYPE TEAM UNUM).
# A foul that takes the player off the field is recorded every cycle while the server holds it in
# the air (FoulHoldTime, 0.5 s) and once more when it puts it outside: one incident, 26 records.
FOUL_TYPES = ["crowding", "touching", "illegal defence", "illegal attack", "incapable", "kick-off", "charging",
              "self-collision"]
FOUL = re.compile(r"\(foul (\d+) (\d+) (\d+) (\d+)\)")
PLAY_MODES = ["BeforeKickOff", "KickOff_Left", "KickOff_Right", "PlayOn", "KickIn_Left", "KickIn_Right",
              "corner_kick_left", "corner_kick_right", "goal_kick_left", "goal_kick_right", "offside_left",
              "offside_right", "GameOver", "Goal_Left", "Goal_Right", "free_kick_left", "free_kick_right",
              "direct_free_kick_left", "direct_free_kick_right", "pass_left", "pass_right"]


class Game:
    """The monitor's header fields, kept from every message read (updates carry only what changed)."""

    def __init__(self):
        self.time, self.half, self.score = 0.0, 1, [0, 0]
        self.mode = "BeforeKickOff"
        self.fouls = {}  # index -> (type, team index 1 left / 2 right, unum)

    def read(self, m):
        head = m[:m.find("(RSG")] if "(RSG" in m else m[:400]
        for k, rx in HEADER.items():
            g = rx.search(head)
            if not g: continue
            v = g.group(1)
            if k == "time": self.time = float(v)
            elif k == "half": self.half = int(v)
            elif k == "score_left": self.score[0] = int(v)
            elif k == "score_right": self.score[1] = int(v)
            elif k == "play_mode": self.mode = PLAY_MODES[int(v)] if v.isdigit() and int(v) < len(PLAY_MODES) else v
        if "(foul " in m:
            for g in FOUL.finditer(m):
                self.fouls[int(g.group(1))] = (int(g.group(2)), int(g.group(3)), int(g.group(4)))


def full_state(mon, game):
    """Monitor.full_state, keeping the game's header fields of every message read on the way: (ball, torsos)."""
    _, robots = mon.full_state(game.read)
    return mon.ball, robots


def start_team(team, side, port, count, behaviour, log_dir, agent_args, mon, game):
    """The team as scripts/start.sh starts it. A sync-mode server stalls when robots are created
    while others are still catching up, so there start.sh starts one player at a time (START_UNUM),
    each once the one before is numbered."""
    env = dict(os.environ, STRIDER_AGENT_ARGS=agent_args, STRIDER_BEHAVIOUR=behaviour, STRIDER_CYCLE_LOGS="1",
               STRIDER_LOG_DIR=os.path.join(log_dir, team))
    start = os.path.join(ROOT, "scripts/start.sh")
    if "--sync" not in agent_args:
        subprocess.run([start, "127.0.0.1", str(port), team, str(count)], env=env, check=True, stdout=subprocess.DEVNULL)
        return
    for unum in range(1, count + 1):
        subprocess.run([start, "127.0.0.1", str(port), team, str(unum)], env=dict(env, STRIDER_FIRST_UNUM=str(unum)),
                       check=True, stdout=subprocess.DEVNULL)
        end = time.time() + 30.0
        while time.time() < end:
            _, robots = full_state(mon, game)
            if any(r.unum == unum and r.side == side for r in robots): break


def localisation_errors(log_dir, team, side, samples):
    """Per agent of the team: the position errors of its estimate against the monitor's torso, at the
    monitor's samples of PlayOn (matched by game time)."""
    errors = []
    for unum in range(1, 12):
        path = os.path.join(log_dir, team, f"agent_{unum}", "agent.csv")
        if not os.path.exists(path): continue
        rows = [r for r in csv.DictReader(open(path)) if r["localised"] == "1" and r["play_mode"] == "PlayOn"]
        if not rows: continue
        times = [float(r["game_time_s"]) for r in rows]
        for s in samples:
            if s["mode"] != "PlayOn" or (side, unum) not in s["robots"]: continue
            i = bisect.bisect_left(times, s["t"])
            if i >= len(times) or abs(times[i] - s["t"]) > 0.03: continue
            x, y, _ = s["robots"][(side, unum)]
            errors.append(math.hypot(float(rows[i]["x_m"]) - x, float(rows[i]["y_m"]) - y))
    return errors


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--opponent", choices=["none", "stand", "strider"], default="none")
    ap.add_argument("--players", type=int, default=11, help="players per team (1..11)")
    ap.add_argument("--halves", type=int, choices=[1, 2], default=1)
    ap.add_argument("--half-s", type=float, default=300.0, help="game time of a half (the server's is 300 s)")
    ap.add_argument("--sync", action="store_true", help="rcssserver3d-sync and --sync agents: as fast as they answer")
    ap.add_argument("--log-dir", default=os.path.join(ROOT, "runs/match", time.strftime("%Y%m%d-%H%M%S")))
    a = ap.parse_args()
    if not 1 <= a.players <= 11: ap.error("--players must be in 1..11")
    os.makedirs(a.log_dir, exist_ok=True)
    prefix = rcssserver3d_prefix()
    agent_port, monitor_port = free_port(), free_port()
    server_bin = "rcssserver3d-sync" if a.sync else "rcssserver3d-match"
    env = dict(os.environ, SIMSPARK_MONITOR_STEP="0.04")
    server = subprocess.Popen([os.path.join(prefix, "bin", server_bin), "--agent-port", str(agent_port),
                               "--server-port", str(monitor_port)], env=env,
                              stdout=open(os.path.join(a.log_dir, "server.log"), "w"), stderr=subprocess.STDOUT)
    agent_args = "--sync" if a.sync else "--realtime"
    teams = [("Strider", "matLeft", "play")]
    if a.opponent != "none":
        teams.append(("Opponent", "matRight", "strider" if a.opponent == "strider" else "stand"))
    pidfile = os.path.join(ROOT, "runs/agents/running.pids")
    failures, notes = [], []
    samples = []
    try:
        wait_for_port(agent_port)
        if os.path.exists(pidfile): os.remove(pidfile)
        mon = Monitor(monitor_port)
        game = Game()
        for team, side, behaviour in teams:
            start_team(team, side, agent_port, a.players, "play" if behaviour == "strider" else behaviour, a.log_dir,
                       agent_args, mon, game)
        expected = a.players * len(teams)
        start = time.time()
        while True:
            _, robots = full_state(mon, game)
            numbered = sum(1 for r in robots if r.unum > 0)
            if numbered >= expected or time.time() - start > 90: break
        print(f"{numbered} of {expected} robots numbered after {time.time() - start:.1f} s", flush=True)
        if numbered < expected: failures.append(f"only {numbered} of {expected} robots numbered")
        settle = time.time()
        while time.time() - settle < 3.0: full_state(mon, game)  # standing at their beam poses
        mon.send("(kickOff Left)")
        end_s = a.half_s * a.halves
        kicked_second = False
        down_since, falls, getups, longest_down = {}, {}, {}, {}
        kickoff_since, missed_kickoffs = None, 0
        free_kicks, last_mode = {"left": 0, "right": 0}, None  # free kicks awarded to each side
        last_print = 0.0
        while True:
            ball, robots = full_state(mon, game)
            t = game.time
            if game.half == 2 and game.mode == "BeforeKickOff" and not kicked_second and a.halves == 2:
                settle = time.time()
                while time.time() - settle < 3.0: full_state(mon, game)
                mon.send("(kickOff Right)")
                kicked_second = True
                continue
            sample = {"t": t, "mode": game.mode, "half": game.half, "score": tuple(game.score), "ball": ball,
                      "robots": {(r.side, r.unum): (r.x, r.y, r.up_z) for r in robots if r.unum > 0}}
            samples.append(sample)
            for key, (_, _, up) in sample["robots"].items():
                if key not in down_since and up < 0.5:
                    down_since[key] = t; falls[key[0]] = falls.get(key[0], 0) + 1
                elif key in down_since and up > 0.8:
                    longest_down[key] = max(longest_down.get(key, 0.0), t - down_since.pop(key))
                    getups[key[0]] = getups.get(key[0], 0) + 1
            if game.mode != last_mode and "free_kick" in game.mode:
                free_kicks["left" if game.mode.endswith("left") else "right"] += 1
            last_mode = game.mode
            if game.mode.startswith("KickOff"):
                if kickoff_since is None: kickoff_since = t
                elif t - kickoff_since > 15.0:
                    missed_kickoffs += 1; kickoff_since = -1e9
            else:
                kickoff_since = None
            if time.time() - last_print > 10.0:
                last_print = time.time()
                print(f"  game {t:6.1f} s  half {game.half}  {game.mode:14}  score {game.score[0]}:{game.score[1]}",
                      flush=True)
            if t >= end_s - 0.05 or game.mode == "GameOver" or (a.halves == 1 and game.half == 2):
                break
            if server.poll() is not None:
                failures.append("the server ended"); break
        for key, since in down_since.items():
            longest_down[key] = max(longest_down.get(key, 0.0), samples[-1]["t"] - since)
        subprocess.run([os.path.join(ROOT, "scripts/kill.sh")], check=True, stdout=subprocess.DEVNULL)
        time.sleep(2.0)
    finally:
        try: Monitor.send(mon, "(killsim)")
        except Exception: pass
        try: server.wait(5)
        except Exception:
            server.send_signal(signal.SIGINT)
            try: server.wait(5)
            except subprocess.TimeoutExpired: server.kill()

    with open(os.path.join(a.log_dir, "match.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["t_s", "half", "play_mode", "score_left", "score_right", "who", "x_m", "y_m", "up_z"])
        for s in samples:
            if s["ball"]: w.writerow([s["t"], s["half"], s["mode"], *s["score"], "ball", s["ball"][0], s["ball"][1], ""])
            for (side, unum), (x, y, up) in sorted(s["robots"].items()):
                w.writerow([s["t"], s["half"], s["mode"], *s["score"], f"{side[3]}{unum}", x, y, up])
    lines = [f"match: Strider vs {a.opponent}, {a.players} a side, {a.halves} half(s) of {a.half_s:.0f} s, "
             f"{'rcssserver3d-sync' if a.sync else 'rcssserver3d-match (real time)'}"]
    last = samples[-1] if samples else {"t": 0.0, "score": (0, 0)}
    lines.append(f"score {last['score'][0]}:{last['score'][1]} at game time {last['t']:.1f} s")
    play = [s for s in samples if s["mode"] == "PlayOn" and s["ball"] and s["robots"]]
    near = {"matLeft": 0, "matRight": 0}
    for s in play:
        bx, by = s["ball"][:2]
        side = min(s["robots"].items(), key=lambda kv: math.hypot(kv[1][0] - bx, kv[1][1] - by))[0][0]
        near[side] += 1
    if play:
        lines.append(f"possession (nearest robot to the ball, PlayOn): Strider {100 * near['matLeft'] / len(play):.0f} %"
                     + (f", opponent {100 * near['matRight'] / len(play):.0f} %" if len(teams) > 1 else ""))
    for team, side, _ in teams:
        lying = [v for k, v in longest_down.items() if k[0] == side]
        lines.append(f"{team}: {falls.get(side, 0)} falls, {getups.get(side, 0)} get-ups, longest time down "
                     f"{max(lying, default=0.0):.1f} s")
        errs = sorted(localisation_errors(a.log_dir, team, side, samples))
        if errs:
            lines.append(f"{team}: localisation error over {len(errs)} samples: median {statistics.median(errs):.3f} m, "
                         f"p95 {errs[int(0.95 * (len(errs) - 1))]:.3f} m")
        for unum in range(1, a.players + 1):
            log = os.path.join(a.log_dir, team, f"agent_{unum}.log")
            text = open(log).read() if os.path.exists(log) else ""
            if "done after" not in text and "stopped" not in text and "signal" not in text:
                failures.append(f"{team} {unum}: no clean end ({text.strip().splitlines()[-1:] if text else 'no log'})")
    lines.append(f"kick-offs not taken within 15 s: {missed_kickoffs}")
    lines.append(f"free kicks awarded: to Strider {free_kicks['left']}, to the opponent {free_kicks['right']}")
    for team, side, _ in teams:
        index = 1 if side == "matLeft" else 2
        records = {}  # (type, unum) -> the records' indices
        for i, (kind, t_index, unum) in game.fouls.items():
            if t_index == index: records.setdefault((kind, unum), []).append(i)
        kinds = {}
        for (kind, unum), ids in records.items():
            ids.sort()
            incidents = 1 + sum(1 for a_, b_ in zip(ids, ids[1:]) if b_ - a_ > 3)  # a held player's records are consecutive
            name = FOUL_TYPES[kind] if kind < len(FOUL_TYPES) else str(kind)
            kinds[name] = kinds.get(name, 0) + incidents
        lines.append(f"{team}: fouls the server called (incidents): "
                     + (", ".join(f"{n} {k}" for k, n in sorted(kinds.items())) or "none"))
    if any(v > 15.0 for v in longest_down.values()):
        notes.append("a robot lay more than 15 s")
    summary = "\n".join(lines + [f"FAILED: {f}" for f in failures] + [f"note: {n}" for n in notes])
    open(os.path.join(a.log_dir, "summary.txt"), "w").write(summary + "\n")
    print(summary)
    plot = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/plot_match.py"), a.log_dir])
    if plot.returncode != 0: print("(no plot: /usr/bin/python3 with matplotlib is needed)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
