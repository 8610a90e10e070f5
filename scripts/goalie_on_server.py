#!/usr/bin/env python3
"""The goalkeeper on the league's server: shots at the goal, saved or not.

A fresh rcssserver3d-sync and one strider-agent as number 1 of the left team (its beam pose before
the goal). The trainer puts the ball 4-6 m out in front of the goal and rolls it at a random
point between the posts, arriving there at 1-3 m/s (a rolling ball loses 1.6 m/s per metre); a
shot is saved when the ball does not cross the goal line between the posts within 4 s. Between
shots the goalie has 4 s to get back to its spot (and up, after a dive). The same shots (the same
seed) with --play (the goalie positions itself and dives) and without (it stands on its beam pose)
tell what positioning and the dive add.

  scripts/goalie_on_server.py [--shots 30] [--seed 1] [--log-dir runs/goalie] [-- AGENT FLAGS]
Prints the saves of each run (the agents' cycle logs in LOG_DIR/playing/agent, LOG_DIR/standing/agent) and the agent's falls and get-ups (a dive is a deliberate fall).
"""
import math, os, random, re, sys

from simspark_monitor import Session, player, session_parser


def shots(n, seed):
    """(x0, y0, vx, vy): from 4-6 m out, at a point between the posts, arriving at 1-3 m/s (a rolling
    ball loses 1.6 m/s per metre: v(x) = v0 - 1.6 x)."""
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        x0, y0 = -15.0 + rng.uniform(4.0, 6.0), rng.uniform(-2.5, 2.5)
        ty = rng.uniform(-0.95, 0.95)
        d = math.hypot(-15.0 - x0, ty - y0)
        speed = rng.uniform(1.0, 3.0) + 1.6 * d
        out.append((x0, y0, speed * (-15.0 - x0) / d, speed * (ty - y0) / d))
    return out


def run(args, agent_flags, log_dir, plan):
    s = Session(args.server, args.agent, agent_flags, log_dir, args.config)
    try:
        s.kick_off(args.settle_s)
        saved = goals = 0
        for k, (x0, y0, vx, vy) in enumerate(plan):
            s.mon.send("(playMode PlayOn)")
            t0, _ = player(s.mon)
            while player(s.mon)[0] - t0 < 4.0: pass  # back on its spot
            s.mon.send(f"(ball (pos {x0:.3f} {y0:.3f} 0.042) (vel {vx:.3f} {vy:.3f} 0))")
            t0, _ = player(s.mon)
            goal = False
            while True:
                t, g = player(s.mon)
                b = s.mon.ball
                if b and b[0] < -15.0 and abs(b[1]) < 1.05: goal = True
                if goal or t - t0 > 4.0: break
            goals += goal
            saved += not goal
            print(f"  shot {k + 1:2}: from ({x0:.2f}, {y0:.2f}) at {math.hypot(vx, vy):.1f} m/s -> "
                  f"{'goal' if goal else 'saved'}", flush=True)
    finally:
        s.close()
    return saved, goals, open(s.agent_log).read()


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--shots", type=int, default=30)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--log-dir", default="runs/goalie")
    a = ap.parse_args(own)
    plan = shots(a.shots, a.seed)
    results = {}
    for name, flags in (("playing (--play)", ["--play"] + agent_flags), ("standing", agent_flags)):
        print(f"{name}:", flush=True)
        d = os.path.join(a.log_dir, name.split()[0])
        saved, goals, log = run(a, flags + ["--log-dir", os.path.join(d, "agent")], d, plan)
        m = re.search(r"motion: \w+, (\d+) falls, (\d+) get-ups", log)
        results[name] = (saved, goals, m.group(1) if m else "?", m.group(2) if m else "?")
    print(f"{a.shots} shots (seed {a.seed}):")
    for name, (saved, goals, falls, getups) in results.items():
        print(f"  {name:18} saved {saved:2} of {a.shots} ({100 * saved / a.shots:.0f} %), falls {falls}, get-ups {getups}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
