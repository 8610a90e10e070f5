#!/usr/bin/env python3
"""Measures a residual policy against the walk alone on every scenario, in both worlds, and says
whether it may ship (issue: a policy ships only if it beats the walk alone everywhere).

For each scenario of --scenarios (default max-speed straight omni turn command-tracking stability
push) and each world of --worlds (default embedded rcssserver3d), strider-scenario runs twice with
the same seed, without a policy and with POLICY; "embedded" on the wire perception with the
server's noise, "rcssserver3d" on a fresh rcssserver3d-sync (scripts/build-rcssserver3d.sh) per
run (push in-process only: a server cannot push a robot). With --agent the same comparison through strider-agent on rcssserver3d as a user starts it:
10 m straight (scripts/walk_on_server.py --move) and the stability course over UDP
(scripts/steer_on_server.py course). Writes OUT/comparison.md (one row per scenario and world:
its measures, walk alone against policy, and the verdict) and OUT/comparison.csv.

A row's verdict: "worse" when any of its measures is worse by more than its tolerance, "better"
when none is worse and one is better by more than it, else "same". The policy may ship when no
row is worse and at least one is better.

  scripts/compare_policy.py POLICY [--worlds embedded rcssserver3d] [--scenarios ...] [--seed 1]
      [--params FILE] [--agent] [--course-episodes 15] [--out DIR] [--threads 2] [--reuse]
"""
import argparse, csv, json, os, subprocess, sys, time

from simspark_monitor import ROOT, free_port, start_server, wait_for_port

SCENARIO = os.path.join(ROOT, "build/release/src/apps/scenario/strider-scenario")
ALL = ["max-speed", "straight", "omni", "turn", "command-tracking", "stability", "push"]
OFF_SERVER = {"push"}  # a SimSpark server cannot push a robot: this runs in-process only


def omni_error(m):
    """The omni course's mean tracking error: |forward| + |lateral| error (m/s) plus |turn| error (rad/s) per segment."""
    seg = m["segments"]
    return sum(abs(s["forward_m_s"] - s["cmd_forward_m_s"]) + abs(s["lateral_m_s"] - s["cmd_lateral_m_s"]) +
               abs(s["yaw_rate_rad_s"] - s["cmd_yaw_rate_rad_s"]) for s in seg) / max(len(seg), 1)


def pushes_survived(v):
    return sum(v[f"survived_{d}"] for d in ("front", "back", "left", "right"))


# scenario -> [(label, value(metrics json, values), +1 higher is better / -1 lower is better, tolerance)]
MEASURES = {
    "max-speed": [("falls", lambda m, v: v["falls"], -1, 0), ("speed m/s", lambda m, v: v["speed_mean"], 1, 0.005)],
    "straight": [("arrived", lambda m, v: v["successes"], 1, 0), ("speed m/s", lambda m, v: v["speed_mean"], 1, 0.005)],
    "omni": [("falls", lambda m, v: v["falls"], -1, 0), ("tracking error", lambda m, v: omni_error(m), -1, 0.005)],
    "turn": [("falls", lambda m, v: v["falls"], -1, 0), ("within 0.9-1.1", lambda m, v: v["in_band"], 1, 0)],
    "command-tracking": [("falls", lambda m, v: v["falls"], -1, 0),
                         ("turn error rad/s", lambda m, v: v["turn_error"], -1, 0.005),
                         ("forward error m/s", lambda m, v: v["forward_error"], -1, 0.005)],
    "stability": [("ended", lambda m, v: v["episodes"] - v["reached_cap"], -1, 0),
                  ("speed m/s", lambda m, v: v["speed_mean"], 1, 0.005)],
    "push": [("falls before a push", lambda m, v: v["falls_before_push"], -1, 0),
             ("pushes survived", lambda m, v: pushes_survived(v), 1, 0)],
}


def run_scenario(a, world, scenario, policy, out):
    if a.reuse and os.path.exists(os.path.join(out, "metrics.json")): return read_metrics(out)
    flags = [scenario, "--seed", str(a.seed), "--no-plot", "--out", out]
    if a.params: flags += ["--params", a.params]
    if policy: flags += ["--policy", policy]
    if scenario == "stability": flags += ["--stability-cap-s", str(a.stability_cap_s), "--episodes", str(a.stability_episodes)]
    if world == "embedded":
        subprocess.run([SCENARIO] + flags + ["--threads", str(a.threads), "--wire-perception", "--noise"], check=True,
                       stdout=open(out + ".log", "w"), stderr=subprocess.STDOUT)
    else:
        port, monitor = free_port(), free_port()
        server = start_server("rcssserver3d", port, monitor, out + ".server.log")
        try:
            wait_for_port(port)
            subprocess.run([SCENARIO] + flags + ["--server", "127.0.0.1", "--port", str(port), "--monitor-port",
                                                 str(monitor)], check=True,
                           stdout=open(out + ".log", "w"), stderr=subprocess.STDOUT)
        finally:
            server.kill(); server.wait()
    return read_metrics(out)


def read_metrics(out):
    m = json.load(open(os.path.join(out, "metrics.json")))
    return m, {k: x["value"] for k, x in m["metrics"].items()}


def agent_runs(a, policy, out):
    """Through strider-agent on rcssserver3d: 10 m straight and the stability course; their measures."""
    flags = (["--walk-params", a.params] if a.params else []) + (["--policy", policy] if policy else [])
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/walk_on_server.py"), "--move", "--runs",
                    str(a.straight_runs), "--log-dir", os.path.join(out, "straight"), "--", "--walk", "1", "0", "0"]
                   + flags, capture_output=True, text=True)
    runs = list(csv.DictReader(open(os.path.join(out, "straight", "runs.csv"))))
    arrived = [r for r in runs if r["state"] == "reached"]
    straight = {"falls": sum(int(r["fell"]) for r in runs),
                "speed": sum(float(r["speed_m_s"]) for r in arrived) / max(len(arrived), 1),
                "lateral": sum(abs(float(r["lateral_m"])) for r in arrived) / max(len(arrived), 1)}
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/steer_on_server.py"), "course", "--episodes",
                    str(a.course_episodes), "--seed", str(a.seed), "--out", os.path.join(out, "course"), "--"] + flags,
                   capture_output=True, text=True)
    rows = list(csv.DictReader(open(os.path.join(out, "course", "course.csv"))))
    total = sum(float(r["length_s"]) for r in rows)
    falls = sum(int(r["fell"]) for r in rows)
    course = {"falls": falls, "per_fall": total / falls if falls else float("inf"),
              "speed": sum(float(r["speed_m_s"]) * float(r["length_s"]) for r in rows) / total}
    return straight, course


AGENT_MEASURES = {
    "10 m via strider-agent": [("falls", lambda s, c: s["falls"], -1, 0), ("speed m/s", lambda s, c: s["speed"], 1, 0.005),
                               ("lateral m", lambda s, c: s["lateral"], -1, 0.1)],
    "course via UDP": [("falls", lambda s, c: c["falls"], -1, 0), ("speed m/s", lambda s, c: c["speed"], 1, 0.005)],
}


def verdict(measures, alone, policy):
    worse = any(d * (p - w) < -tol for (_, _, d, tol), w, p in zip(measures, alone, policy))
    better = any(d * (p - w) > tol for (_, _, d, tol), w, p in zip(measures, alone, policy))
    return "worse" if worse else ("better" if better else "same")


def fmt(x):
    return f"{x:.3f}".rstrip("0").rstrip(".") if isinstance(x, float) else str(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policy")
    ap.add_argument("--worlds", nargs="+", choices=["embedded", "rcssserver3d"], default=["embedded", "rcssserver3d"])
    ap.add_argument("--scenarios", nargs="+", choices=ALL, default=ALL)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--params", default=None, help="walk parameters (default: the shipped params/)")
    ap.add_argument("--stability-episodes", type=int, default=30)
    ap.add_argument("--stability-cap-s", type=float, default=120.0)
    ap.add_argument("--agent", action="store_true", help="also through strider-agent on rcssserver3d")
    ap.add_argument("--straight-runs", type=int, default=3)
    ap.add_argument("--course-episodes", type=int, default=15)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--reuse", action="store_true", help="take a run's metrics.json from OUT where one is (resumes a comparison)")
    ap.add_argument("--out", default=os.path.join(ROOT, "runs/compare_policy"))
    a = ap.parse_args()
    a.policy = os.path.abspath(a.policy)
    os.makedirs(a.out, exist_ok=True)
    rows, started = [], time.time()
    for world in a.worlds:
        for scenario in a.scenarios:
            if world != "embedded" and scenario in OFF_SERVER: continue
            results = []
            for arm, policy in (("alone", None), ("policy", a.policy)):
                out = os.path.join(a.out, world, scenario, arm)
                os.makedirs(os.path.dirname(out), exist_ok=True)
                m, v = run_scenario(a, world, scenario, policy, out)
                results.append([f(m, v) for _, f, _, _ in MEASURES[scenario]])
            rows.append((scenario, world, MEASURES[scenario], results[0], results[1]))
            print(f"{world:12s} {scenario:16s} {verdict(*rows[-1][2:])}  ({time.time() - started:.0f} s)", flush=True)
    if a.agent:
        s0, c0 = agent_runs(a, None, os.path.join(a.out, "agent", "alone"))
        s1, c1 = agent_runs(a, a.policy, os.path.join(a.out, "agent", "policy"))
        for name, measures in AGENT_MEASURES.items():
            rows.append((name, "rcssserver3d", measures, [f(s0, c0) for _, f, _, _ in measures],
                         [f(s1, c1) for _, f, _, _ in measures]))
            print(f"{'rcssserver3d':12s} {name:16s} {verdict(*rows[-1][2:])}  ({time.time() - started:.0f} s)", flush=True)
    verdicts = [verdict(m, w, p) for _, _, m, w, p in rows]
    ships = "worse" not in verdicts and "better" in verdicts
    with open(os.path.join(a.out, "comparison.md"), "w") as f:
        f.write(f"Policy `{os.path.relpath(a.policy, ROOT)}`, seed {a.seed}: walk alone / policy\n\n")
        f.write("| scenario | world | measures | walk alone | policy | verdict |\n|---|---|---|---|---|---|\n")
        for (scenario, world, m, w, p), v in zip(rows, verdicts):
            f.write(f"| {scenario} | {world} | {', '.join(x[0] for x in m)} | {', '.join(map(fmt, w))} | "
                    f"{', '.join(map(fmt, p))} | {v} |\n")
        f.write(f"\nShips (no row worse, one better): {'yes' if ships else 'no'}\n")
    with open(os.path.join(a.out, "comparison.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "world", "measure", "walk_alone", "policy", "verdict"])
        for (scenario, world, m, al, po), v in zip(rows, verdicts):
            for (label, _, _, _), x, y in zip(m, al, po): w.writerow([scenario, world, label, x, y, v])
    print(open(os.path.join(a.out, "comparison.md")).read(), end="")
    print(f"wall time {time.time() - started:.0f} s")
    return 0 if ships else 1


if __name__ == "__main__":
    sys.exit(main())
