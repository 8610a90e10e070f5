#!/usr/bin/python3
"""Plots a localisation run of scripts/localization_on_server.py: DIR/localization.png with the
monitor's track against the agent's estimate (field frame) and the position error over time.
Runs with Debian's /usr/bin/python3 and python3-matplotlib."""
import csv, os, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(d):
    truth = list(csv.DictReader(open(os.path.join(d, "truth.csv"))))
    est = [r for r in csv.DictReader(open(os.path.join(d, "agent", "agent.csv"))) if r["localised"] == "1"]
    errs = list(csv.DictReader(open(os.path.join(d, "errors.csv"))))
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 5))
    a.plot([float(r["x_m"]) for r in truth], [float(r["y_m"]) for r in truth], "k-", lw=1.5, label="monitor (truth)")
    a.plot([float(r["x_m"]) for r in est], [float(r["y_m"]) for r in est], "r-", lw=0.8, alpha=0.8, label="agent's estimate")
    a.set_xlabel("x (m)"); a.set_ylabel("y (m)"); a.set_aspect("equal"); a.legend(); a.set_title("track on the field")
    b.plot([float(r["t_s"]) for r in errs], [float(r["position_error_m"]) for r in errs], "b.", ms=1, label="position error")
    b.plot([float(r["t_s"]) for r in errs], [float(r["position_sd_m"]) for r in errs], "g-", lw=0.8, label="estimated SD")
    b.set_xlabel("time (s)"); b.set_ylabel("m"); b.legend(); b.set_title("position error over the run")
    fig.tight_layout()
    out = os.path.join(d, "localization.png")
    fig.savefig(out, dpi=110)
    print("plot:", out)


if __name__ == "__main__":
    main(sys.argv[1])
