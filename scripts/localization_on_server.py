#!/usr/bin/env python3
"""Measures strider-agent's self-localisation on a server against the monitor's ground truth.

It starts a fresh sync-mode server (rcssserver3d-sync, built by scripts/build-rcssserver3d.sh, or
strider-sim --sync) and one strider-agent (--steer-port 0 --log-dir, and the given agent flags)
as player 1; the agent beams itself (config/agent.yaml's start pose; --start X Y: the trainer then
puts it there), stands SETTLE_S, then PlayOn.
It then steers a course of --minutes: walking straight, turning both ways at 30-60 deg/s, walking
sideways and back, standing, and every --fall-every-s a deliberate fall (the get-up follows),
each held a few seconds (seeded). A run past 300 s crosses half time: the server stops the clock
in BeforeKickOff, the agent beams back to its start pose, and the script kicks off again. The monitor's torso (x, y, yaw) is recorded every cycle with its
game time; the agent's DIR/agent.csv has its estimate per cycle; the two are joined on the game
time. Reported: median, 95th percentile and largest position and heading error over the cycles
the agent was localised in PlayOn (excluding the first 2 s and the cycles it was down or getting
up: the monitor's torso then is not the standing pose the estimate describes), and how they change
over the run (no divergence: the last minute's median against the first's).

  scripts/localization_on_server.py [--server rcssserver3d|strider-sim] [--minutes M] [--seed S]
      [--start X Y] [--out DIR] -- AGENT FLAGS
Writes DIR/truth.csv, DIR/agent/agent.csv, DIR/errors.csv and, with /usr/bin/python3 and
matplotlib, DIR/localization.png (the two tracks and the error over time).
"""
import csv, math, os, random, subprocess, sys

from simspark_monitor import ROOT, Session, player, session_parser


def course(rng, minutes, fall_every_s):
    """(start time, datagram) pairs over the run."""
    out, t, next_fall = [], 0.0, fall_every_s
    moves = ["walk 1 0 0", "walk 1 0 {r}", "walk 1 0 -{r}", "walk 0.5 0 {r}", "walk 0 0.6 0", "walk 0 -0.6 0",
             "walk 0.6 0 0", "stop"]
    while t < 60.0 * minutes:
        if fall_every_s > 0 and t >= next_fall:
            out.append((t, "fall " + rng.choice(["front", "back", "left", "right"])))
            t += 8.0; next_fall += fall_every_s
            continue
        m = rng.choice(moves).format(r=f"{math.radians(rng.uniform(30, 60)):.4f}")
        out.append((t, m)); t += rng.uniform(3.0, 6.0)
    return out


class CourseSteering:
    """Sends a course's datagrams to the session's agent as game time passes, and prints each minute."""

    def __init__(self, session, plan, minutes):
        self.s, self.plan, self.end_s, self.k, self.last_s = session, plan, 60.0 * minutes, 0, 0.0

    def step(self, elapsed_s):
        """Steers what is due by elapsed_s (game time since the start); True once the course is over."""
        while self.k < len(self.plan) and elapsed_s >= self.plan[self.k][0]:
            self.s.steer(self.plan[self.k][1]); self.k += 1
        if int(elapsed_s / 60.0) != int(self.last_s / 60.0): print(f"{elapsed_s:.0f} s", flush=True)
        self.last_s = elapsed_s
        return elapsed_s >= self.end_s


def main():
    ap, own, agent_flags = session_parser(__doc__)
    ap.add_argument("--minutes", type=float, default=5.0)
    ap.add_argument("--fall-every-s", type=float, default=60.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--start", type=float, nargs=2, metavar=("X", "Y"),
                    help="the trainer puts player 1 here before PlayOn (default: where it beams); the agent is not "
                         "told, its world model finds it")
    ap.add_argument("--out", default="runs/localization_on_server")
    ap.add_argument("--analyse", action="store_true", help="only join and report an earlier run in --out")
    a = ap.parse_args(own)
    if a.analyse:
        return analyse(a.out, a.minutes, course(random.Random(a.seed), a.minutes, a.fall_every_s))
    os.makedirs(a.out, exist_ok=True)
    log_dir = os.path.join(a.out, "agent")
    s = Session(a.server, a.agent, ["--steer-port", "0", "--log-dir", log_dir] + agent_flags,
                os.path.join(a.out, "logs"), a.config)
    truth = []
    try:
        if a.start: s.place(a.start[0], a.start[1], 0.0)
        s.kick_off(a.settle_s)
        steering = CourseSteering(s, course(random.Random(a.seed), a.minutes, a.fall_every_s), a.minutes)
        t0, p = player(s.mon)
        last_t, stalled = t0, 0
        while True:
            t, p = player(s.mon)
            if p is not None: truth.append((t, p.x, p.y, p.yaw, p.z))
            # Half time (game time 300 s): the server stops the clock in BeforeKickOff; the agent
            # beams to its start pose (the kick-off reset) and the trainer kicks off again.
            stalled = stalled + 1 if t == last_t else 0
            if stalled >= 25:
                s.mon.send("(playMode PlayOn)"); stalled = 0
            if steering.step(t - t0): break
            last_t = t
    finally:
        s.close()
    with open(os.path.join(a.out, "truth.csv"), "w", newline="") as f:
        w = csv.writer(f); w.writerow(["game_time_s", "x_m", "y_m", "yaw_rad", "z_m"]); w.writerows(truth)
    return analyse(a.out, a.minutes, course(random.Random(a.seed), a.minutes, a.fall_every_s))


def analyse(out, minutes, plan):
    """Joins DIR/truth.csv and DIR/agent/agent.csv on the game time: DIR/errors.csv, the figures, the plot."""
    truth = [tuple(float(r[k]) for k in ("game_time_s", "x_m", "y_m", "yaw_rad", "z_m"))
             for r in csv.DictReader(open(os.path.join(out, "truth.csv")))]
    t0 = truth[0][0]
    rows = list(csv.DictReader(open(os.path.join(out, "agent", "agent.csv"))))
    # The agent's row of each cycle of play (in BeforeKickOff the game clock stands still, and a
    # beam moves the robot: game times do not tell those cycles apart).
    by_time = {round(float(r["game_time_s"]) / 0.02): r for r in rows if r["play_mode"] == "PlayOn"}
    errs = []
    frozen = {t for (t, *_), (u, *_) in zip(truth, truth[1:]) if t == u}  # the clock stood still
    for t, x, y, yaw, z in truth:  # every monitor sample with the agent's estimate of that cycle
        if t in frozen: continue
        r = by_time.get(round(t / 0.02))
        if r is None or t - t0 < 2.0 or z < 0.25: continue
        if r["localised"] != "1" or r["motion"] != "walk": continue
        e = math.hypot(float(r["x_m"]) - x, float(r["y_m"]) - y)
        h = abs(math.atan2(math.sin(float(r["theta_rad"]) - yaw), math.cos(float(r["theta_rad"]) - yaw)))
        errs.append((t - t0, e, h, float(r["position_sd_m"])))
    with open(os.path.join(out, "errors.csv"), "w", newline="") as f:
        w = csv.writer(f); w.writerow(["t_s", "position_error_m", "heading_error_rad", "position_sd_m"]); w.writerows(errs)
    if not errs:
        print("no localised cycles to compare"); return 1

    def q(v, f):
        v = sorted(v); return v[int(f * (len(v) - 1))]
    pe, he = [e[1] for e in errs], [math.degrees(e[2]) for e in errs]
    print(f"{len(errs)} monitor samples compared ({len(truth)} taken, {len(rows)} agent cycles logged, {minutes:g} min)")
    print(f"position error: median {q(pe, .5):.3f} m, 95th percentile {q(pe, .95):.3f} m, max {max(pe):.3f} m")
    print(f"heading error:  median {q(he, .5):.2f} deg, 95th percentile {q(he, .95):.2f} deg, max {max(he):.2f} deg")
    first = [e[1] for e in errs if e[0] < 60.0]; last = [e[1] for e in errs if e[0] >= 60.0 * (minutes - 1)]
    if first and last: print(f"median position error, first minute {q(first, .5):.3f} m, last minute {q(last, .5):.3f} m")
    falls = sum(1 for _, m in plan if m.startswith("fall"))
    print(f"falls asked for: {falls}; errors: {os.path.join(out, 'errors.csv')}")
    plot = os.path.join(ROOT, "scripts/plot_localization.py")
    if os.path.exists("/usr/bin/python3"):
        subprocess.run(["/usr/bin/python3", plot, out], check=False)
    return 0




if __name__ == "__main__":
    sys.exit(main())
