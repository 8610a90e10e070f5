#!/usr/bin/env python3
"""How fast the walk asks the leg joints to move, and how fast they move.

Reads a scenario's per-cycle log (strider-scenario ... --out DIR: DIR/run.csv) and prints, for
the leg pitch joints over a time window of one episode:
  - the share of cycles a joint moved at (near) its speed limit, and its peak speed;
  - per cycle of the step (0 = the step's first cycle), the mean target rate and the mean
    measured rate of the swing leg and of the stance leg.
A joint whose target rate is far above its limit lags its target: the walk's realised steps are
then shorter than its planned ones.

    python3 scripts/joint_speed.py runs/scenario/max-speed/run.csv [--from 6 --to 14] [--limit 6.14]
"""
import argparse
import csv
import sys

JOINTS = ("HipPitch", "Knee", "AnklePitch")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_csv")
    ap.add_argument("--episode", default="0")
    ap.add_argument("--from", dest="t0", type=float, default=6.0, help="window start, s (default 6)")
    ap.add_argument("--to", dest="t1", type=float, default=14.0, help="window end, s (default 14)")
    ap.add_argument("--limit", type=float, default=6.1395, help="the joints' speed limit, rad/s (NAO: 6.14)")
    ap.add_argument("--cycle", type=float, default=0.02, help="cycle, s")
    a = ap.parse_args()

    with open(a.run_csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["episode"] == a.episode]
    if len(rows) < 3:
        sys.exit(f"{a.run_csv}: episode {a.episode} has fewer than 3 cycles")
    t = [float(r["time_s"]) for r in rows]
    left_supports = [r["support_left"] == "1" for r in rows]
    stepping = [r["walk_state"] in ("SingleSupport", "DoubleSupport") for r in rows]
    # The cycle's index in its step: 0 where the support foot changed.
    index = [0] * len(rows)
    for i in range(1, len(rows)):
        index[i] = 0 if left_supports[i] != left_supports[i - 1] else index[i - 1] + 1
    window = [i for i in range(1, len(rows)) if a.t0 <= t[i] <= a.t1 and stepping[i] and stepping[i - 1]]
    if not window:
        sys.exit(f"{a.run_csv}: no walking cycles between {a.t0} and {a.t1} s")

    def rate(i, kind, side, joint):
        key = f"{kind}_{side}{joint}_rad"
        return (float(rows[i][key]) - float(rows[i - 1][key])) / a.cycle

    print(f"{a.run_csv}, episode {a.episode}, {t[window[0]]:.2f}-{t[window[-1]]:.2f} s, {len(window)} cycles walking")
    print(f"{'joint':<14}{'at >= 90 % of the limit':>24}{'peak':>10}")
    for side in "LR":
        for joint in JOINTS:
            speeds = [abs(rate(i, "angle", side, joint)) for i in window]
            near = sum(s >= 0.9 * a.limit for s in speeds) / len(speeds)
            print(f"{side + joint:<14}{100 * near:>23.1f}%{max(speeds):>8.2f} rad/s")
    print("\nmean rate per cycle of the step, rad/s: target / measured")
    for joint in JOINTS:
        print(joint)
        for k in range(max(index) + 1):
            sel = [i for i in window if index[i] == k]
            if len(sel) < 3:
                continue
            swing = [("R" if left_supports[i] else "L", i) for i in sel]
            stance = [("L" if left_supports[i] else "R", i) for i in sel]
            mean = lambda pairs, kind: sum(rate(i, kind, s, joint) for s, i in pairs) / len(pairs)
            print(f"  cycle {k}: swing {mean(swing, 'target'):7.2f} / {mean(swing, 'angle'):6.2f}"
                  f"   stance {mean(stance, 'target'):7.2f} / {mean(stance, 'angle'):6.2f}   ({len(sel)} cycles)")


if __name__ == "__main__":
    main()
