#!/usr/bin/env python3
"""Measures strider-agent --formation on a server: moved away from its formation position, does
it walk back and face the ball?

It starts a fresh sync-mode server (rcssserver3d-sync, built by scripts/build-rcssserver3d.sh, or
strider-sim --sync) with one strider-agent --formation --steer-port 0 (and the given agent flags)
as player 1; the agent beams to its start pose of config/agent.yaml (its formation
position), stands SETTLE_S, then PlayOn with the ball at the centre spot. Then --trials times:
the trainer moves the robot to a random spot of its half, facing a random way (and every other
trial the agent is also asked to fall, "fall front|back", so it gets up first); after --wait-s
of game time, the distance from the torso to the formation position and the angle between its
heading and the direction of the ball, from the monitor.

  scripts/formation_on_server.py [--server rcssserver3d|strider-sim] [--trials N]
      [--wait-s S] [--seed S] [--out DIR] -- AGENT FLAGS
Writes DIR/formation.csv (one row per trial) and prints the distances and angles.
"""
import csv, math, os, random, sys

import yaml

from simspark_monitor import ROOT, Session, player, session_parser


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--wait-s", type=float, default=40.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="runs/formation_on_server")
    a = ap.parse_args(own)
    os.makedirs(a.out, exist_ok=True)
    start = yaml.safe_load(open(a.config))["agent"]["start"]
    home = (start["x_m"][0], start["y_m"][0])  # player 1's start pose
    rng = random.Random(a.seed)
    flags = ["--formation", "--steer-port", "0"] + agent_flags
    s = Session(a.server, a.agent, flags, os.path.join(a.out, "logs"), a.config)
    rows = []
    try:
        for _ in range(int(a.settle_s / 0.02)): player(s.mon)
        s.mon.send("(ball (pos 0 0 0.042) (vel 0 0 0))")
        s.mon.send("(playMode PlayOn)")
        for i in range(a.trials):
            s.mon.send("(time 0)")  # the game clock never reaches half time (300 s), where it would stop
            x, y, yaw = rng.uniform(-13.0, -2.0), rng.uniform(-8.0, 8.0), rng.uniform(-math.pi, math.pi)
            s.mon.send(f"(agent (unum 1) (team Left) (move {x:.3f} {y:.3f} 0.385 {math.degrees(yaw) - 90.0:.2f}))")
            fall = i % 2 == 1
            t0, p = player(s.mon)
            if fall: s.steer("fall " + rng.choice(["front", "back"]))
            t = t0
            while t - t0 < a.wait_s:
                t, p = player(s.mon)
            dist = math.hypot(p.x - home[0], p.y - home[1])
            to_ball = math.atan2(-p.y, -p.x)
            face = math.degrees(abs(math.atan2(math.sin(to_ball - p.yaw), math.cos(to_ball - p.yaw))))
            rows.append(dict(trial=i, from_x=x, from_y=y, fall=fall, start_dist=math.hypot(x - home[0], y - home[1]),
                             end_dist=dist, face_error_deg=face, upright=p.z > 0.25))
            print(f"trial {i}: from ({x:.1f}, {y:.1f}) {rows[-1]['start_dist']:.1f} m away{' with a fall' if fall else ''}: "
                  f"after {a.wait_s:g} s {dist:.2f} m from the formation position, {face:.0f} deg off the ball, "
                  f"{'standing' if p.z > 0.25 else 'DOWN'}", flush=True)
    finally:
        s.close()
    with open(os.path.join(a.out, "formation.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys())); w.writeheader(); w.writerows(rows)
    d = sorted(r["end_dist"] for r in rows); fe = sorted(r["face_error_deg"] for r in rows)
    print(f"{len(rows)} trials: end distance median {d[len(d) // 2]:.2f} m, max {d[-1]:.2f} m; facing error median "
          f"{fe[len(fe) // 2]:.0f} deg, max {fe[-1]:.0f} deg; {sum(r['upright'] for r in rows)} standing")


if __name__ == "__main__":
    main()
