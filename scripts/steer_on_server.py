#!/usr/bin/env python3
"""Steers strider-agent over its UDP port on a server, as a user would, and measures from outside.

Each trial starts a fresh sync-mode server (rcssserver3d-sync, built by
scripts/build-rcssserver3d.sh, or strider-sim --sync) and one strider-agent with --steer-port 0
and the given agent flags as player 1. The trainer's move places the robot in BeforeKickOff, it
stands SETTLE_S, then PlayOn; the torso is followed on the monitor. A fall: torso below 0.3 m.

  turn    For each forward fraction VX in --forward (default 1, 0.5, 0) and each rate in
          --rates-deg-s (default 15 30 45 60 90, both ways): "walk VX 0 0" for 2 s, then
          "walk VX 0 RATE" for 10 s; the achieved rate over its last 8 s against the commanded.
  course  The stability course: a random start and heading in a 2 m square, "walk 1 0 0"; when
          the robot leaves the square and does not face its centre (within 15 deg) it turns at a
          random 30-60 deg/s, either way, until it faces the centre or is back inside. Ends at a
          fall or at --cap-s. Walking time per fall, mean speed along the path.
  hold    Each command of --commands (default: every corner and edge middle of the range, VX, VY
          in -1 0 1 and TURN_RATE in -1.57 0 1.57 rad/s, 27 commands) held --hold-s (60) from a
          stand in a fresh episode: falls, and what the robot did (forward, sideways m/s in its
          own frame, turn rate) over all but the first 2 s.
  commands  Episodes of --episode-s (60) of random commands over the whole range, each held 2-8
          s: "stop" one time in ten, else VX uniform in [-1, 1], VY uniform in [-1, 1] half the
          time (else 0), TURN_RATE uniform in [-1.57, 1.57] rad/s (90 deg/s) 60 % of the time
          (else 0). Falls (and the command and the one before it at each), and the achieved
          motion per command; commands.csv has one row per command held. --corners draws the
          commands from hold's 27 instead: the hardest changes, full speed one way to the other.

  scripts/steer_on_server.py turn|course|hold|commands [--server rcssserver3d|strider-sim] [--episodes N]
      [--seed S] [--out DIR] -- AGENT FLAGS (e.g. --walk-params params/walk_ga_two_mass.yaml)
Writes DIR/turn.csv, DIR/course.csv, DIR/hold.csv or DIR/commands.csv (one row per trial) and, with /usr/bin/python3 and
matplotlib, DIR/turn.png (achieved against commanded rate).
"""
import argparse, csv, math, os, random, subprocess, sys, time

from simspark_monitor import ROOT, Session, add_session_arguments, player, split_agent_flags

FALL_Z = 0.3   # the course's end (the paper's, as strider-scenario stability)
FIELD_X, FIELD_Y = 14.0, 9.5  # an episode ends here (not a fall): the goals stand at x = +-15, the field's sides at y = +-10
TURN_FALL_Z = 0.25  # a fall in the turn trials (as strider-scenario turn; an Emergency crouch is not one)


def unwrap(d):
    return math.atan2(math.sin(d), math.cos(d))


def start(a, agent_flags, name, x, y, yaw):
    s = Session(a.server, a.agent, ["--steer-port", "0"] + agent_flags, os.path.join(a.out, "logs", name), a.config)
    s.place(x, y, yaw)
    for _ in range(int(a.settle_s / 0.02)): player(s.mon)
    s.mon.send("(playMode PlayOn)")
    return s


def turn_trial(a, agent_flags, vx, rate_deg_s):
    """2 s of "walk VX 0 0", then 10 s of the turn, measured over its last 8 s (Segment.SKIP_S)."""
    plan = [(f"walk {vx:g} 0 0", 2.0), (f"walk {vx:g} 0 {math.radians(rate_deg_s):.6f}", 10.0)]
    segs, end = held_commands(a, agent_flags, f"turn_{vx:g}_{rate_deg_s:+g}", plan, at=(-8.0, 0.0))
    n = segs[1].span if len(segs) > 1 else 0.0
    return dict(fell=end["fall_s"] >= 0, fall_time=end["fall_s"], rate=segs[1].turned / n if n else 0.0,
                measured=n, fwd=segs[1].fwd / n if n else 0.0)


def run_turn(a, agent_flags):
    rows = []
    for vx in a.forward:
        for r in a.rates_deg_s:
            for rate in (r, -r):
                res = turn_trial(a, agent_flags, vx, rate)
                got = math.degrees(res["rate"])
                rows.append(dict(forward_fraction=vx, cmd_rate_deg_s=rate, achieved_rate_deg_s=got,
                                 ratio=got / rate, forward_m_s=res["fwd"], covered_s=res["measured"],
                                 fell=int(res["fell"]), fall_time_s=res["fall_time"]))
                print(f"VX {vx:4.2f} {rate:+6.1f} deg/s: got {got:+6.1f} deg/s (ratio {got / rate:4.2f}), "
                      f"{res['fwd']:.3f} m/s forward" + (f", FELL at {res['fall_time']:.1f} s" if res["fell"] else ""),
                      flush=True)
    falls = sum(r["fell"] for r in rows)
    band = sum(1 for r in rows if r["covered_s"] > 0 and 0.9 <= r["ratio"] <= 1.1)
    print(f"{a.server}: {len(rows)} trials, {falls} falls, ratio within 0.9-1.1 in {band}; "
          f"range {min(r['ratio'] for r in rows):.2f} to {max(r['ratio'] for r in rows):.2f}")
    write(a, "turn.csv", rows)
    plot = os.path.join(ROOT, "scripts/plot_run.py")
    if subprocess.run(["/usr/bin/python3", "-c", "import matplotlib"], capture_output=True).returncode == 0:
        subprocess.run(["/usr/bin/python3", plot, "--turn-table", os.path.join(a.out, "turn.csv"), "--out", a.out])
    return falls


def course_episode(a, agent_flags, e, rng):
    x, y, yaw = rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi)
    s = start(a, agent_flags, f"course_{e}", x, y, yaw)
    try:
        s.steer("walk 1 0 0")
        t0, p = player(s.mon)
        prev, path, turning, last_sent = p, 0.0, False, t0
        command = "walk 1 0 0"
        while True:
            t, p = player(s.mon)
            path += math.hypot(p.x - prev.x, p.y - prev.y); prev = p
            if p.z < FALL_Z: return dict(fell=True, length=t - t0, path=path)
            if t - t0 >= a.cap_s: return dict(fell=False, length=t - t0, path=path)
            out = abs(p.x) > 1.0 or abs(p.y) > 1.0
            facing = abs(unwrap(math.atan2(-p.y, -p.x) - p.yaw)) < math.radians(15.0)
            if not turning and out and not facing:
                rate = math.radians(rng.uniform(30.0, 60.0)) * rng.choice((1, -1))
                command, turning = f"walk 1 0 {rate:.6f}", True
                s.steer(command); last_sent = t
            elif turning and (facing or not out):
                command, turning = "walk 1 0 0", False
                s.steer(command); last_sent = t
            elif t - last_sent > 1.0:
                s.steer(command); last_sent = t
    finally:
        s.close()


def run_course(a, agent_flags):
    rng = random.Random(a.seed)
    rows = []
    for e in range(a.episodes):
        r = course_episode(a, agent_flags, e, rng)
        rows.append(dict(episode=e, length_s=r["length"], fell=int(r["fell"]), speed_m_s=r["path"] / max(r["length"], 0.02)))
        print(f"episode {e}: {'FELL after' if r['fell'] else 'cap at'} {r['length']:.1f} s, "
              f"{r['path'] / max(r['length'], 0.02):.3f} m/s", flush=True)
    falls = sum(r["fell"] for r in rows)
    total = sum(r["length_s"] for r in rows)
    n = len(rows)
    mean = total / n
    sd = math.sqrt(sum((r["length_s"] - mean) ** 2 for r in rows) / max(n - 1, 1))
    speed = sum(r["speed_m_s"] * r["length_s"] for r in rows) / total
    per_fall = f"{total / falls:.0f} s of walking per fall" if falls else f"no fall in {total:.0f} s of walking"
    print(f"{a.server}: {n} episodes (cap {a.cap_s:g} s): {falls} falls, length {mean:.1f} +- {sd:.1f} s, "
          f"{per_fall}, {speed:.3f} m/s")
    write(a, "course.csv", rows)
    return falls


def motion(prev, p, dt):
    """Forward and sideways speed in the robot's frame at prev, and the turn rate, from two samples."""
    dx, dy = p.x - prev.x, p.y - prev.y
    c, s = math.cos(prev.yaw), math.sin(prev.yaw)
    return (dx * c + dy * s) / dt, (-dx * s + dy * c) / dt, unwrap(p.yaw - prev.yaw) / dt


class Segment:
    """What the robot did while one command was held: means over the segment after SKIP_S."""
    SKIP_S = 2.0

    def __init__(self, command, t0):
        self.command, self.t0, self.span, self.fwd, self.side, self.turned = command, t0, 0.0, 0.0, 0.0, 0.0

    def add(self, prev, p, t, dt):
        if t - self.t0 < self.SKIP_S or dt <= 0: return
        f, l, w = motion(prev, p, dt)
        self.span += dt; self.fwd += f * dt; self.side += l * dt; self.turned += w * dt

    def row(self, **extra):
        n = max(self.span, 1e-9)
        return dict(command=self.command, **extra, measured_s=round(self.span, 2), forward_m_s=self.fwd / n,
                    sideways_m_s=self.side / n, turn_deg_s=math.degrees(self.turned / n))


def held_commands(a, agent_flags, name, commands, at=None):
    """One episode from a stand at `at` (x, y; start_for's place if None), facing +x: each (command,
    seconds) in turn. Returns the segments and how it ended: fall_s (-1: no fall), end_s and the
    torso's x, y there (an episode also ends at the field's edge)."""
    x, y = at if at is not None else start_for(commands)
    s = start(a, agent_flags, name, x, y, 0.0)
    segs = []
    try:
        t0, p = player(s.mon)
        prev, prev_t, end, last_sent = p, t0, t0, t0
        for command, seconds in commands:
            seg = Segment(command, prev_t); segs.append(seg)
            s.steer(command); last_sent = prev_t
            end += seconds
            while prev_t < end:
                t, p = player(s.mon)
                if p.z < TURN_FALL_Z: return segs, dict(fall_s=t - t0, end_s=t - t0, x=p.x, y=p.y)
                if abs(p.x) > FIELD_X or abs(p.y) > FIELD_Y: return segs, dict(fall_s=-1.0, end_s=t - t0, x=p.x, y=p.y)
                seg.add(prev, p, t, t - prev_t)
                if t - last_sent > 1.0: s.steer(command); last_sent = t
                prev, prev_t = p, t
        return segs, dict(fall_s=-1.0, end_s=prev_t - t0, x=prev.x, y=prev.y)
    finally:
        s.close()


def start_for(commands):
    """Where an episode starts: the centre, or for a single straight command the far end of the
    field's diagonal away from where the command walks (a turn walks a circle)."""
    if len(commands) != 1 or not commands[0][0].startswith("walk"): return 0.0, 0.0
    vx, vy, w = (float(v) for v in commands[0][0].split()[1:4])
    if w != 0.0 or (vx == 0.0 and vy == 0.0): return 0.0, 0.0
    ux, uy = vx * 0.78, vy * 0.18  # the walk's speeds at full command, m/s
    k = min(FIELD_X / abs(ux) if ux else math.inf, FIELD_Y / abs(uy) if uy else math.inf)
    return -ux * k * 0.95, -uy * k * 0.95


def grid_commands():
    return [f"walk {vx:g} {vy:g} {w:g}" for vx in (1, 0, -1) for vy in (0, 1, -1) for w in (0, 1.57, -1.57)]


def run_hold(a, agent_flags):
    rows = []
    for i, command in enumerate(a.commands or grid_commands()):
        segs, end = held_commands(a, agent_flags, f"hold_{i}", [(command, a.hold_s)])
        fall = end["fall_s"]
        r = segs[0].row(fell=int(fall >= 0), fall_time_s=round(fall, 2), held_s=round(end["end_s"], 2),
                        end_x=round(end["x"], 2), end_y=round(end["y"], 2))
        rows.append(r)
        how = f"FELL at {fall:.1f} s" if fall >= 0 else ("no fall" if end["end_s"] >= a.hold_s - 0.1 else
                                                         f"edge at {end['end_s']:.1f} s")
        print(f"{command:24s} {how:16s} at ({end['x']:+.1f}, {end['y']:+.1f}), forward {r['forward_m_s']:+.3f} "
              f"sideways {r['sideways_m_s']:+.3f} m/s, turn {r['turn_deg_s']:+6.1f} deg/s", flush=True)
    falls = sum(r["fell"] for r in rows)
    print(f"{a.server}: {len(rows)} commands held {a.hold_s:g} s each, {falls} falls")
    write(a, "hold.csv", rows)
    return falls


def random_command(rng, corners=False):
    if rng.random() < 0.1: return "stop"
    if corners: return rng.choice(grid_commands())
    vx = rng.uniform(-1, 1)
    vy = rng.uniform(-1, 1) if rng.random() < 0.5 else 0.0
    w = rng.uniform(-1.57, 1.57) if rng.random() < 0.6 else 0.0
    return f"walk {vx:.3f} {vy:.3f} {w:.3f}"


def run_commands(a, agent_flags):
    rng = random.Random(a.seed)
    rows, falls, walked = [], [], 0.0
    for e in range(a.episodes):
        plan, total = [], 0.0
        while total < a.episode_s:
            d = min(rng.uniform(2.0, 8.0), a.episode_s - total)
            plan.append((random_command(rng, a.corners), d)); total += d
        segs, end = held_commands(a, agent_flags, f"commands_{e}", plan)
        fall = end["fall_s"]
        for k, seg in enumerate(segs):
            rows.append(seg.row(episode=e, index=k, hold_s=round(plan[k][1], 2)))
        walked += end["end_s"]
        if fall >= 0:
            before = segs[-2].command if len(segs) > 1 else "(stand)"
            falls.append((e, fall, segs[-1].command, before))
            print(f"episode {e}: FELL at {fall:.1f} s at ({end['x']:+.1f}, {end['y']:+.1f}) under \"{segs[-1].command}\" (after \"{before}\")", flush=True)
        else:
            print(f"episode {e}: no fall in {end['end_s']:.1f} s, {len(segs)} commands" +
                  ("" if end["end_s"] >= a.episode_s - 0.1 else " (the field's edge)"), flush=True)
    per_fall = f"{walked / len(falls):.0f} s per fall" if falls else f"no fall in {walked:.0f} s"
    kind = "corner commands" if a.corners else "random commands"
    print(f"{a.server}: {a.episodes} episodes of {kind}, {len(rows)} commands, {len(falls)} falls, {per_fall}")
    write(a, "commands.csv", rows)
    return len(falls)


def write(a, name, rows):
    with open(os.path.join(a.out, name), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader(); w.writerows(rows)


def main():
    argv, agent_flags = split_agent_flags(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_session_arguments(ap)
    ap.add_argument("what", choices=["turn", "course", "hold", "commands"])
    ap.add_argument("--forward", type=float, nargs="+", default=[1.0, 0.5, 0.0])
    ap.add_argument("--rates-deg-s", type=float, nargs="+", default=[15, 30, 45, 60, 90])
    ap.add_argument("--episodes", type=int, default=30)
    ap.add_argument("--cap-s", type=float, default=120.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--commands", nargs="+", default=None, help='hold: steering datagrams, e.g. "walk 1 0 0.5"')
    ap.add_argument("--hold-s", type=float, default=60.0)
    ap.add_argument("--corners", action="store_true", help="commands: draw from hold's 27 corner commands (and stop)")
    ap.add_argument("--episode-s", type=float, default=60.0)
    ap.add_argument("--out", default=None)
    a = ap.parse_args(argv)
    a.out = a.out or os.path.join(ROOT, "runs/steer_on_server", a.what)
    os.makedirs(a.out, exist_ok=True)
    t = time.time()
    run = dict(turn=run_turn, course=run_course, hold=run_hold, commands=run_commands)[a.what]
    falls = run(a, agent_flags)
    print(f"wall time {time.time() - t:.0f} s; tables in {a.out}")
    return 0 if falls == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
