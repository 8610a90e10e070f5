#!/usr/bin/env python3
"""Two full teams of Strider on the league's server in competition mode, as a match starts them.

Starts rcssserver3d-match (scripts/build-rcssserver3d.sh builds it) on free ports, two teams of
11 with scripts/start.sh (--realtime), waits until the monitor shows all 22 robots numbered,
kicks off, follows GAME_S seconds of game time through the monitor (every robot's torso
height), stops the agents (SIGTERM) and the server, and prints per agent: number, type, late
cycles, answer times (median / 99th percentile / max), CPU seconds and resident memory at the
start and the end of the game; exit 1 if a robot was never numbered, fell, or answered late in
more than 1 % of its cycles.

  scripts/full_game_start.py [--game-s 120] [--agent build/release/src/apps/agent/strider-agent]
"""
import argparse, os, re, signal, subprocess, sys, time

from simspark_monitor import ROOT, Monitor, free_port, rcssserver3d_prefix, wait_for_port


def proc_stats(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    cpu = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    rss = 0
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"): rss = int(line.split()[1])
    return cpu, rss


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--game-s", type=float, default=120.0)
    ap.add_argument("--agent", default=os.path.join(ROOT, "build/release/src/apps/agent/strider-agent"))
    ap.add_argument("--log-dir", default=os.path.join(ROOT, "runs/full_game_start"))
    a = ap.parse_args()
    prefix = rcssserver3d_prefix()
    agent_port, monitor_port = free_port(), free_port()
    os.makedirs(a.log_dir, exist_ok=True)
    server = subprocess.Popen([os.path.join(prefix, "bin/rcssserver3d-match"), "--agent-port", str(agent_port),
                               "--server-port", str(monitor_port)],
                              stdout=open(os.path.join(a.log_dir, "server.log"), "w"), stderr=subprocess.STDOUT)
    failures = []
    try:
        wait_for_port(agent_port)
        env = dict(os.environ, STRIDER_AGENT=a.agent, STRIDER_AGENT_ARGS="--realtime")
        pidfile = os.path.join(ROOT, "runs/agents/running.pids")
        if os.path.exists(pidfile): os.remove(pidfile)
        for team in ("Alpha", "Beta"):
            subprocess.run([os.path.join(ROOT, "scripts/start.sh"), "127.0.0.1", str(agent_port), team, "11"],
                           env=dict(env, STRIDER_LOG_DIR=os.path.join(a.log_dir, team)), check=True)
        pids = [int(p) for p in open(pidfile).read().split()]
        mon = Monitor(monitor_port)
        start = time.time()
        while True:
            _, robots = mon.full_state()
            numbered = sum(1 for r in robots if r.unum > 0)
            if numbered == 22 or time.time() - start > 120: break
            time.sleep(0.5)
        print(f"{numbered} of 22 robots numbered {time.time() - start:.1f} s after both teams were started")
        if numbered < 22: failures.append(f"only {numbered} robots numbered")
        time.sleep(3.0)  # standing in BeforeKickOff at their beam poses
        before = {p: proc_stats(p) for p in pids}
        server_before = proc_stats(server.pid)[0]
        mon.send("(playMode KickOff_Left)")
        lowest = {}
        t0 = None
        while True:
            t, robots = mon.full_state()
            if t0 is None: t0 = t
            for r in robots:
                key = (r.side, r.unum); lowest[key] = min(lowest.get(key, 9.0), r.z)
            if t - t0 >= a.game_s: break
            time.sleep(1.0)
        after = {p: proc_stats(p) for p in pids}
        server_cpu = proc_stats(server.pid)[0] - server_before
        print(f"game time {t - t0:.1f} s after the kick-off")
        subprocess.run([os.path.join(ROOT, "scripts/kill.sh")], check=True)
        time.sleep(2.0)
        fallen = [k for k, z in lowest.items() if z < 0.25]
        if fallen: failures.append(f"robots below 0.25 m: {sorted(fallen)}")
        print("team   unum type  cycles  late  late%  answer ms (p50/p99/max)  cpu s  cpu %  rss kB start/end")
        summary_re = re.compile(r"done after (\d+) cycles.*player (\S+), (\d+) late cycles, answer after "
                                r"([\d.]+) / ([\d.]+) / ([\d.]+) ms")
        for team in ("Alpha", "Beta"):
            for unum in range(1, 12):
                pid = pids[(0 if team == "Alpha" else 11) + unum - 1]
                log = open(os.path.join(a.log_dir, team, f"agent_{unum}.log")).read()
                m = summary_re.search(log)
                if not m:
                    failures.append(f"{team} {unum}: no summary"); print(team, unum, "no summary:", log[-300:]); continue
                cycles, late = int(m.group(1)), int(m.group(3))
                cpu = after[pid][0] - before[pid][0]
                print(f"{team:6} {unum:4} {[0,0,0,0,0,0,0,2,2,4,4][unum-1]:4} {cycles:7} {late:5} {100.0*late/cycles:5.2f}"
                      f"  {m.group(4):>6} / {m.group(5):>5} / {m.group(6):>6}     {cpu:6.1f} {100*cpu/(t-t0):5.1f}"
                      f"  {before[pid][1]} / {after[pid][1]}")
                if late > 0.01 * cycles: failures.append(f"{team} {unum}: {late} late cycles of {cycles}")
        print(f"lowest torso height over the game: {min(lowest.values()):.3f} m; server CPU {server_cpu:.1f} s "
              f"({100 * server_cpu / (t - t0):.0f} % of one core)")
    finally:
        server.send_signal(signal.SIGINT)
        try: server.wait(5)
        except subprocess.TimeoutExpired: server.kill()
    if failures:
        print("FAILED:", "; ".join(failures)); return 1
    print("passed: 22 players, all standing, late answers under 1 % of cycles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
