#!/usr/bin/python3
"""Plots a match of scripts/match.py: DIR/match.png with the field, every robot's path (Strider
blue, the opponent red) and the ball's (black), from DIR/match.csv, and the score over game time.
Runs with Debian's /usr/bin/python3 and python3-matplotlib."""
import csv, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(d):
    rows = list(csv.DictReader(open(os.path.join(d, "match.csv"))))
    paths = {}
    for r in rows:
        paths.setdefault(r["who"], ([], []))
        paths[r["who"]][0].append(float(r["x_m"])); paths[r["who"]][1].append(float(r["y_m"]))
    fig, (a, b) = plt.subplots(1, 2, figsize=(15, 5.5), gridspec_kw={"width_ratios": [3, 1]})
    a.plot([-15, 15, 15, -15, -15], [-10, -10, 10, 10, -10], "g-", lw=1)
    a.plot([0, 0], [-10, 10], "g-", lw=1)
    for x in (-15, 15):
        a.plot([x, x], [-1.05, 1.05], "k-", lw=4)
    for who, (xs, ys) in sorted(paths.items()):
        if who == "ball":
            a.plot(xs, ys, "k-", lw=1.2, label="ball")
        else:
            a.plot(xs, ys, "-", color="tab:blue" if who[0] == "L" else "tab:red", lw=0.6, alpha=0.7)
            a.annotate(who[1:], (xs[-1], ys[-1]), fontsize=7, color="tab:blue" if who[0] == "L" else "tab:red")
    a.plot([], [], "-", color="tab:blue", label="Strider (left)"); a.plot([], [], "-", color="tab:red", label="opponent")
    a.set_aspect("equal"); a.set_xlim(-16, 16); a.set_ylim(-10.5, 10.5); a.legend(loc="lower left", fontsize=8)
    a.set_xlabel("x (m)"); a.set_ylabel("y (m)"); a.set_title("paths on the field (monitor)")
    ts, sl, sr = [], [], []
    for r in rows:
        if r["who"] != "ball": continue
        ts.append(float(r["t_s"])); sl.append(int(r["score_left"])); sr.append(int(r["score_right"]))
    b.step(ts, sl, color="tab:blue", label="Strider"); b.step(ts, sr, color="tab:red", label="opponent")
    b.set_xlabel("game time (s)"); b.set_ylabel("goals"); b.legend(); b.set_title("score")
    fig.tight_layout()
    out = os.path.join(d, "match.png")
    fig.savefig(out, dpi=100)
    print("plot:", out)


if __name__ == "__main__":
    main(sys.argv[1])
