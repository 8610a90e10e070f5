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

  scripts/steer_on_server.py turn|course [--server rcssserver3d|strider-sim] [--episodes N]
      [--seed S] [--out DIR] -- AGENT FLAGS (e.g. --walk-params params/walk_ga_two_mass.yaml)
Writes DIR/turn.csv or DIR/course.csv (one row per trial) and, with /usr/bin/python3 and
matplotlib, DIR/turn.png (achieved against commanded rate).
"""
import argparse, csv, math, os, random, subprocess, sys, time

from simspark_monitor import ROOT, Session, add_session_arguments, player, split_agent_flags

FALL_Z = 0.3   # the course's end (the paper's, as strider-scenario stability)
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
    s = start(a, agent_flags, f"turn_{vx:g}_{rate_deg_s:+g}", -8.0, 0.0, 0.0)
    try:
        s.steer(f"walk {vx:g} 0 0")
        t0, p = player(s.mon)
        turning = False
        yaw_prev, turned, measured, fwd = p.yaw, 0.0, 0.0, 0.0
        prev = p
        while True:
            t, p = player(s.mon)
            if p.z < TURN_FALL_Z: return dict(fell=True, fall_time=t - t0, rate=turned / measured if measured else 0.0,
                                         measured=measured, fwd=fwd / measured if measured else 0.0)
            if not turning and t - t0 >= 2.0:
                s.steer(f"walk {vx:g} 0 {math.radians(rate_deg_s):.6f}"); turning = True
            if t - t0 >= 4.0:  # the last 8 s of the turn
                dt = t - prev_t
                turned += unwrap(p.yaw - prev.yaw); measured += dt
                fwd += (p.x - prev.x) * math.cos(prev.yaw) + (p.y - prev.y) * math.sin(prev.yaw)
            prev, prev_t = p, t
            if t - t0 >= 12.0:
                return dict(fell=False, fall_time=-1.0, rate=turned / measured, measured=measured, fwd=fwd / measured)
    finally:
        s.close()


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


def write(a, name, rows):
    with open(os.path.join(a.out, name), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader(); w.writerows(rows)


def main():
    argv, agent_flags = split_agent_flags(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_session_arguments(ap)
    ap.add_argument("what", choices=["turn", "course"])
    ap.add_argument("--forward", type=float, nargs="+", default=[1.0, 0.5, 0.0])
    ap.add_argument("--rates-deg-s", type=float, nargs="+", default=[15, 30, 45, 60, 90])
    ap.add_argument("--episodes", type=int, default=30)
    ap.add_argument("--cap-s", type=float, default=120.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=None)
    a = ap.parse_args(argv)
    a.out = a.out or os.path.join(ROOT, "runs/steer_on_server", a.what)
    os.makedirs(a.out, exist_ok=True)
    t = time.time()
    falls = run_turn(a, agent_flags) if a.what == "turn" else run_course(a, agent_flags)
    print(f"wall time {time.time() - t:.0f} s; tables in {a.out}")
    return 0 if falls == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
