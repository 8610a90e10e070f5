#!/usr/bin/env python3
"""The kick on the league's server: kicks of strider-agent, steered over UDP, measured by the monitor.

A fresh rcssserver3d-sync and one strider-agent (player 1, --steer-port 0). Before each kick the
trainer puts the ball at rest before one of the robot's feet (the feet in turn; 0.13-0.19 m ahead
of the foot's centre and up to 0.02 m to either side of it, the `kick` scenario's grid, from the
robot's pose on the monitor), the agent is sent `kick left` or `kick right`, and the ball is
watched until it lies still. Each kick's travel and its direction from the robot's heading go to
LOG_DIR/kicks.csv (the kick scenario's columns), a summary to stdout, and the plot
(scripts/plot_kicks.py) to LOG_DIR/kicks.png.

  scripts/kick_on_server.py [--kicks 50] [--ahead M] [--log-dir runs/kick-server] [-- AGENT FLAGS]
"""
import csv, math, os, re, subprocess, sys

from match import Game
from simspark_monitor import ROOT, Session, player, session_parser

BALL_R = 0.042
FOOT_Y = 0.055      # the feet's centres beside the torso's
FOOT_X = -0.004     # ... and behind it, in the walk's stance


def placement(k):
    """(foot, ahead, inside) of kick k: the kick scenario's grid (src/scenario/scenarios/kick.cpp)."""
    foot = "left" if k % 2 == 0 else "right"
    j = k // 2
    return foot, 0.13 + 0.015 * (j % 5), -0.02 + 0.01 * ((j // 5 + 2 * j) % 5)


GAME = Game()  # the play mode and score from the monitor's headers


def state(mon, unum=1, side="matLeft"):
    """player() that also keeps the monitor's header fields in GAME."""
    _, robots = mon.full_state(GAME.read)
    return next((r for r in robots if r.unum == unum and r.side == side), None)


def wait_cycles(mon, n):
    for _ in range(n): state(mon)


def standing(mon):
    r = state(mon)
    return r is not None and r.up_z > 0.8 and r.z > 0.25


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--kicks", type=int, default=50)
    ap.add_argument("--ahead", type=float, help="every ball this far ahead of the foot's centre (m), instead of the grid")
    ap.add_argument("--log-dir", default="runs/kick-server")
    a = ap.parse_args(own)
    s = Session(a.server, a.agent, ["--steer-port", "0"] + agent_flags, a.log_dir, a.config)
    rows, falls = [], 0
    try:
        s.kick_off(a.settle_s)
        for k in range(a.kicks):
            foot, ahead, inside = placement(k)
            if a.ahead is not None: ahead = a.ahead
            s.mon.send("(time 0)(playMode PlayOn)")  # the game clock held off half time
            # Up (a fall's get-up, the last kick's hand-back to the walk), then still a moment.
            for _ in range(1500):
                if standing(s.mon): break
            wait_cycles(s.mon, 25)
            r = state(s.mon)
            c, sn = math.cos(r.yaw), math.sin(r.yaw)
            side = FOOT_Y - inside if foot == "left" else -(FOOT_Y - inside)
            fx, fy = FOOT_X + ahead, side
            bx, by = r.x + c * fx - sn * fy, r.y + sn * fx + c * fy
            for _ in range(3):
                s.mon.send(f"(ball (pos {bx:.4f} {by:.4f} {BALL_R}) (vel 0 0 0))")
                state(s.mon)
            s.steer(f"kick {foot}")
            last, still, fell = (bx, by), 0, False
            for cyc in range(400):  # monitor full states, several cycles apart
                rr = state(s.mon)
                if rr is not None and rr.up_z < 0.5: fell = True
                b = s.mon.ball
                if b is None: continue
                moved = math.hypot(b[0] - last[0], b[1] - last[1])
                still = still + 1 if moved < 0.002 else 0
                last = (b[0], b[1])
                if cyc > 150 and still >= 10: break
            falls += fell
            dx, dy = last[0] - bx, last[1] - by
            dist = math.hypot(dx, dy)
            fwd, lat = c * dx + sn * dy, -sn * dx + c * dy
            direction = math.degrees(math.atan2(lat, fwd)) if dist > 1e-6 else 0.0
            rows.append({"foot": 0 if foot == "left" else 1, "ball_ahead_m": ahead, "ball_inside_m": inside,
                         "fell": int(fell), "distance_m": round(dist, 4), "forward_m": round(fwd, 4),
                         "direction_deg": round(direction, 2), "robot_x": round(r.x, 3), "robot_y": round(r.y, 3),
                         "ball_end_x": round(last[0], 3), "ball_end_y": round(last[1], 3)})
            print(f"  kick {k + 1:2} ({foot:5}, ball {ahead:.3f} ahead, {inside:+.2f} inside): {dist:.2f} m, "
                  f"{direction:+.1f} deg{', fell' if fell else ''} ({GAME.mode} at {GAME.time:.1f} s)", flush=True)
    finally:
        s.close()
    path = os.path.join(a.log_dir, "kicks.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    d = [r["distance_m"] for r in rows]
    g = [r["direction_deg"] for r in rows]
    mean = lambda v: sum(v) / len(v)
    sd = lambda v: math.sqrt(sum((x - mean(v)) ** 2 for x in v) / max(1, len(v) - 1))
    good = sum(1 for r in rows if r["distance_m"] > 1.0 and abs(r["direction_deg"]) < 15.0)
    log = open(s.agent_log).read()
    m = re.search(r"motion: \w+, (\d+) falls", log)
    print(f"{len(rows)} kicks on {a.server}: ball {mean(d):.2f} +- {sd(d):.2f} m, direction {mean(g):+.1f} +- "
          f"{sd(g):.1f} deg; {good} beyond 1 m within 15 deg; falls {falls} (agent: {m.group(1) if m else '?'})")
    print(f"table: {path}")
    plot = os.path.join(ROOT, "scripts/plot_kicks.py")
    if subprocess.call(["/usr/bin/python3", plot, path, os.path.join(a.log_dir, "kicks.png")]) == 0:
        print(f"plot: {os.path.join(a.log_dir, 'kicks.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
