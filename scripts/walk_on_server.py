#!/usr/bin/env python3
"""Walks strider-agent straight for a distance on a server, as a user would: measured from outside.

Starts a fresh server (rcssserver3d-sync, built by scripts/build-rcssserver3d.sh, or strider-sim
--sync), one strider-agent with the given flags as player 1, which beams to its pose in
BeforeKickOff (with --move the trainer then moves it to (-10, 0) facing +x), lets it stand
SETTLE_S, kicks off (PlayOn) and follows the torso on
the monitor until it has gone DISTANCE_M along x, fallen (torso below 0.25 m) or TIMEOUT_S of
game time passed. Repeats --runs times (a fresh server each) and prints one line per run and the
mean: time, speed, lateral deviation, heading change, falls; LOG_DIR/runs.csv holds the runs.

  scripts/walk_on_server.py [--server rcssserver3d|strider-sim] [--runs 3] [--distance-m 10]
      -- AGENT FLAGS (e.g. --walk-params params/walk_ga_two_mass.yaml --walk 1 0 0)
"""
import argparse, csv, math, os, sys

from simspark_monitor import ROOT, Session, add_session_arguments, player, split_agent_flags


def one_run(a, agent_flags, run):
    session = Session(a.server, a.agent, agent_flags, os.path.join(a.log_dir, f"run{run}"), a.config)
    try:
        mon = session.mon
        if a.move: session.place(-10.0, 0.0, 0.0)
        for _ in range(int(a.settle_s / 0.02)): player(mon)
        mon.send("(playMode PlayOn)")
        t0, start = player(mon)
        x0, y0, yaw0 = start.x, start.y, start.yaw
        while True:
            t, p = player(mon)
            result = dict(fell=p.z < 0.25, time=t - t0, dx=p.x - x0, dy=p.y - y0, dyaw=p.yaw - yaw0)
            if result["fell"] or result["dx"] >= a.distance_m: break
            if t - t0 > a.timeout_s:
                result["timeout"] = True; break
        result["dyaw"] = math.degrees(math.atan2(math.sin(result["dyaw"]), math.cos(result["dyaw"])))
        return result
    finally:
        session.close()


def main():
    argv, agent_flags = split_agent_flags(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_session_arguments(ap)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--distance-m", type=float, default=10.0)
    ap.add_argument("--timeout-s", type=float, default=60.0)
    ap.add_argument("--move", action="store_true",
                    help="place the robot at (-10, 0) with the trainer (default: where it beams, player 1's pose)")
    ap.add_argument("--log-dir", default=os.path.join(ROOT, "runs/walk_on_server"))
    a = ap.parse_args(argv)
    results = []
    for run in range(a.runs):
        r = one_run(a, agent_flags, run)
        results.append(r)
        state = "FELL" if r["fell"] else ("timeout" if r.get("timeout") else "reached")
        print(f"run {run}: {state} after {r['time']:.2f} s, {r['dx']:.2f} m forward ({r['dx'] / r['time']:.3f} m/s), "
              f"{r['dy']:+.2f} m to the left, heading {r['dyaw']:+.1f} deg", flush=True)
    with open(os.path.join(a.log_dir, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "state", "fell", "time_s", "forward_m", "speed_m_s", "lateral_m", "heading_deg"])
        for run, r in enumerate(results):
            w.writerow([run, "FELL" if r["fell"] else ("timeout" if r.get("timeout") else "reached"), int(r["fell"]),
                        r["time"], r["dx"], r["dx"] / r["time"], r["dy"], r["dyaw"]])
    falls = sum(r["fell"] for r in results)
    ok = [r for r in results if not r["fell"] and not r.get("timeout")]
    if ok:
        t = sum(r["time"] for r in ok) / len(ok); v = sum(r["dx"] / r["time"] for r in ok) / len(ok)
        dy = sum(abs(r["dy"]) for r in ok) / len(ok)
        print(f"{a.server}: {len(ok)} of {len(results)} reached {a.distance_m:g} m, mean {t:.2f} s, {v:.3f} m/s, "
              f"|lateral| {dy:.2f} m; {falls} falls")
    else:
        print(f"{a.server}: none of {len(results)} reached {a.distance_m:g} m; {falls} falls")
    return 0 if falls == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
