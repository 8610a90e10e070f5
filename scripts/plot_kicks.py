#!/usr/bin/python3
"""Plots kicks: where each ball came to rest, in the kicking robot's frame at the kick (x along
its heading, y to its left; left-foot and right-foot kicks apart), and the distances' histogram.
Reads a kick table with the columns foot, fell, distance_m, direction_deg (strider-scenario kick's
kick.csv, scripts/kick_on_server.py's kicks.csv); several tables plot side by side in one figure.
Runs with Debian's /usr/bin/python3 and python3-matplotlib.

  plot_kicks.py TABLE.csv [TABLE.csv ...] OUT.png
"""
import csv, math, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(tables, out):
    fig, axes = plt.subplots(2, len(tables), figsize=(6 * len(tables), 9), squeeze=False)
    for i, t in enumerate(tables):
        rows = list(csv.DictReader(open(t)))
        a, b = axes[0][i], axes[1][i]
        for foot, colour, name in ((0, "tab:blue", "left foot"), (1, "tab:red", "right foot")):
            sel = [r for r in rows if int(float(r["foot"])) == foot]
            d = [float(r["distance_m"]) for r in sel]
            g = [math.radians(float(r["direction_deg"])) for r in sel]
            fell = [int(float(r["fell"])) for r in sel]
            a.scatter([x * math.cos(y) for x, y in zip(d, g)], [x * math.sin(y) for x, y in zip(d, g)], c=colour,
                      s=[60 if f else 18 for f in fell], marker="o", alpha=0.7, label=f"{name} ({len(sel)})")
        a.plot([0], [0], "k^", ms=9, label="the ball's start")
        a.axhline(0, color="grey", lw=0.5)
        a.set_xlabel("along the heading (m)"); a.set_ylabel("to the left (m)"); a.set_aspect("equal")
        a.set_title(os.path.basename(os.path.dirname(os.path.abspath(t))) + ": where the balls stopped")
        a.legend(loc="upper left", fontsize=8)
        b.hist([float(r["distance_m"]) for r in rows], bins=20, color="tab:green")
        b.set_xlabel("ball travel (m)"); b.set_ylabel("kicks"); b.set_title(f"{len(rows)} kicks")
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:-1], sys.argv[-1])
