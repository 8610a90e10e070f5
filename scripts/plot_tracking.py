#!/usr/bin/python3
"""Plots a tracking run of scripts/tracking_on_server.py: DIR/tracking.png with the histograms of
the ball's and the other players' estimate errors and the errors over time.
Runs with Debian's /usr/bin/python3 and python3-matplotlib."""
import csv, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(d):
    errs = list(csv.DictReader(open(os.path.join(d, "errors.csv"))))
    ball = [r for r in errs if r["what"] == "ball"]
    players = [r for r in errs if r["what"] != "ball"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 5))
    bins = [0.02 * i for i in range(41)]
    a.hist([min(float(r["error_m"]), 0.8) for r in ball], bins=bins, alpha=0.6, label=f"ball ({len(ball)} cycles)")
    a.hist([min(float(r["error_m"]), 0.8) for r in players], bins=bins, alpha=0.6, label=f"players ({len(players)} cycle-players)")
    a.set_xlabel("estimate error (m; the last bin holds everything above 0.8)"); a.set_ylabel("cycles"); a.legend()
    a.set_title("error of the ball and player estimates")
    b.plot([float(r["t_s"]) for r in ball], [float(r["error_m"]) for r in ball], "r.", ms=1, label="ball")
    b.plot([float(r["t_s"]) for r in players], [float(r["error_m"]) for r in players], "b.", ms=1, label="players")
    b.set_xlabel("time (s)"); b.set_ylabel("error (m)"); b.legend(); b.set_title("over the run (kicks every 8 s, moves every 20 s)")
    fig.tight_layout()
    out = os.path.join(d, "tracking.png")
    fig.savefig(out, dpi=110)
    print("plot:", out)


if __name__ == "__main__":
    main(sys.argv[1])
