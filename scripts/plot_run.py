#!/usr/bin/python3
"""Plots of one strider-scenario run: reads run.csv (and metrics.json) and writes PNGs.

  /usr/bin/python3 scripts/plot_run.py RUN.csv [--metrics metrics.json] [--out DIR]
  /usr/bin/python3 scripts/plot_run.py --turn-table turn.csv --out DIR   (scripts/steer_on_server.py's)

Writes: path.png (torso path on the field; for omni coloured by command segment, with the
segment's command and achieved velocity), com_zmp.png (reference and estimated COM and ZMP in the
walk's plan frame), torso.png (torso height and tilt against time), joints.png (leg joint targets
and angles). For the tables metrics.json lists (controller-noise's noise.csv): noise_estimator.png
(the paper's Figure 4: measured, estimated and reference states) and noise_controller.png
(Figure 5: the true state against its reference, planned and commanded ZMP); for turn's turn.csv:
turn.png (achieved against commanded turn rate at each forward speed, falls marked).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for k in rows[0].keys() if rows else []:
        vals = []
        for r in rows:
            try:
                vals.append(float(r[k]))
            except ValueError:
                vals.append(r[k])
        cols[k] = vals
    return cols


def plot_path(c, metrics, out):
    fig, ax = plt.subplots(figsize=(8, 6))
    x, y = c["torso_x_m"], c["torso_y_m"]
    segs = (metrics or {}).get("segments", [])
    if segs:
        colours = plt.cm.tab10.colors
        for i, s in enumerate(segs):
            idx = [k for k, t in enumerate(c["time_s"]) if s["t0_s"] <= t < s["t1_s"]]
            if not idx:
                continue
            label = "%.0f-%.0f s: X=%.2f Y=%.2f a=%.0f deg  (got %.2f, %.2f m/s, %.0f deg/s)" % (
                s["t0_s"], s["t1_s"], s["x_m"], s["y_m"], s["alpha_rad"] * 57.29578,
                s["forward_m_s"], s["lateral_m_s"], s["yaw_rate_rad_s"] * 57.29578)
            ax.plot([x[k] for k in idx], [y[k] for k in idx], color=colours[i % 10], label=label)
        ax.legend(fontsize=7, loc="best")
    else:
        ax.plot(x, y, label="torso")
    falls = [k for k, f in enumerate(c["fallen"]) if f == 1]
    ax.plot([x[0]], [y[0]], "go", label="start")
    if falls:
        ax.plot([x[falls[0]]], [y[falls[0]]], "rx", markersize=12, label="fall")
    ax.set_xlabel("field x (m)")
    ax.set_ylabel("field y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True)
    name = (metrics or {}).get("scenario", "")
    ax.set_title("%s: torso path (ground truth)" % name)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "path.png"), dpi=110)
    plt.close(fig)


def plot_com_zmp(c, out):
    t = c["time_s"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for ax, a in zip(axes, ("x", "y")):
        ax.plot(t, c["com_ref_%s_m" % a], label="COM reference")
        ax.plot(t, c["com_est_%s_m" % a], label="COM estimated")
        ax.plot(t, c["zmp_ref_%s_m" % a], label="ZMP reference", alpha=0.7)
        ax.plot(t, c["zmp_cmd_%s_m" % a], label="ZMP commanded (LQG)", alpha=0.7)
        ax.set_ylabel("%s in the plan frame (m)" % a)
        ax.grid(True)
    axes[0].legend(fontsize=8, ncol=4)
    axes[1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "com_zmp.png"), dpi=110)
    plt.close(fig)


def plot_torso(c, out):
    t = c["time_s"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 5), sharex=True)
    axes[0].plot(t, c["torso_z_m"])
    axes[0].set_ylabel("torso height (m)")
    axes[1].plot(t, [v * 57.29578 for v in c["torso_tilt_rad"]])
    axes[1].set_ylabel("torso tilt (deg)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(True)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "torso.png"), dpi=110)
    plt.close(fig)


def plot_joints(c, out):
    t = c["time_s"]
    joints = ["LHipPitch", "LKnee", "LAnklePitch", "RHipPitch", "RKnee", "RAnklePitch"]
    joints = [j for j in joints if "angle_%s_rad" % j in c]
    if not joints:
        return
    fig, axes = plt.subplots(len(joints), 1, figsize=(10, 1.6 * len(joints)), sharex=True)
    for ax, j in zip(axes, joints):
        ax.plot(t, c["target_%s_rad" % j], label="target")
        ax.plot(t, c["angle_%s_rad" % j], label="angle")
        ax.set_ylabel(j, fontsize=8)
        ax.grid(True)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "joints.png"), dpi=100)
    plt.close(fig)


def plot_noise(c, out):
    t = c["time_s"]
    states = [s for s in ("com", "com_velocity", "torso", "torso_velocity") if "reference_%s_x" % s in c]
    units = {"com": "m", "com_velocity": "m/s", "torso": "rad", "torso_velocity": "rad/s"}
    fig, axes = plt.subplots(len(states), 2, figsize=(12, 2.4 * len(states)), sharex=True, squeeze=False)
    for i, s in enumerate(states):
        for j, (a, light, solid) in enumerate((("x", "lightskyblue", "tab:blue"), ("y", "lightsalmon", "tab:red"))):
            ax = axes[i][j]
            ax.plot(t, c["measured_%s_%s" % (s, a)], color=light, lw=0.8, label="measured")
            ax.plot(t, c["estimated_%s_%s" % (s, a)], color=solid, lw=1.4, label="estimated")
            ax.plot(t, c["reference_%s_%s" % (s, a)], "k--", lw=1.0, label="reference")
            ax.set_ylabel("%s %s (%s)" % (s.replace("_", " "), a, units[s]), fontsize=8)
            ax.grid(True)
    axes[0][0].legend(fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("state estimator with measurement noise N(0, 6.25e-4) (paper, Figure 4)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "noise_estimator.png"), dpi=100)
    plt.close(fig)

    fig, axes = plt.subplots(2, 2, figsize=(12, 6), sharex=True)
    for j, a in enumerate(("x", "y")):
        ax = axes[0][j]
        ax.plot(t, c["true_com_%s" % a], label="COM (true)")
        ax.plot(t, c["reference_com_%s" % a], "k--", label="COM reference")
        ax.set_ylabel("COM %s (m)" % a)
        ax.grid(True)
        ax = axes[1][j]
        ax.plot(t, c["zmp_commanded_%s" % a], label="ZMP commanded (LQG)")
        ax.plot(t, c["zmp_reference_%s" % a], "k--", label="ZMP planned")
        ax.set_ylabel("ZMP %s (m)" % a)
        ax.set_xlabel("time (s)")
        ax.grid(True)
    axes[0][0].legend(fontsize=8)
    axes[1][0].legend(fontsize=8)
    fig.suptitle("controller tracking the references with measurement noise N(0, 6.25e-4) (paper, Figure 5)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "noise_controller.png"), dpi=100)
    plt.close(fig)


def plot_turn(t, out):
    fig, ax = plt.subplots(figsize=(7, 6))
    top = max(abs(v) for v in t["cmd_rate_deg_s"]) * 1.1
    ax.plot([-top, top], [-top, top], color="0.7", lw=1, label="achieved = commanded")
    for frac in sorted(set(t["forward_fraction"]), reverse=True):
        idx = [i for i, f in enumerate(t["forward_fraction"]) if f == frac]
        idx.sort(key=lambda i: t["cmd_rate_deg_s"][i])
        cmd = [t["cmd_rate_deg_s"][i] for i in idx]
        got = [t["achieved_rate_deg_s"][i] for i in idx]
        (line,) = ax.plot(cmd, got, "o-", label="forward x %.2f" % frac)
        fell = [i for i in idx if t["fell"][i] > 0.5]
        ax.plot([t["cmd_rate_deg_s"][i] for i in fell], [t["achieved_rate_deg_s"][i] for i in fell], "x",
                color=line.get_color(), ms=12, mew=2)
    ax.set_xlabel("commanded turn rate (deg/s)")
    ax.set_ylabel("achieved turn rate (deg/s)")
    ax.set_title("turn: achieved against commanded rate (x: fell during the trial)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "turn.png"), dpi=100)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv", nargs="?")
    p.add_argument("--metrics")
    p.add_argument("--out")
    p.add_argument("--turn-table", help="plot this turn table alone (turn.png)")
    a = p.parse_args()
    if a.turn_table:
        out = a.out or os.path.dirname(os.path.abspath(a.turn_table))
        os.makedirs(out, exist_ok=True)
        plot_turn(read_csv(a.turn_table), out)
        return 0
    if not a.csv:
        p.error("RUN.csv or --turn-table is required")
    out = a.out or os.path.dirname(os.path.abspath(a.csv))
    os.makedirs(out, exist_ok=True)
    c = read_csv(a.csv)
    metrics = None
    if a.metrics and os.path.exists(a.metrics):
        with open(a.metrics) as f:
            metrics = json.load(f)
    tables = (metrics or {}).get("tables", [])
    for name in tables:
        t = read_csv(os.path.join(os.path.dirname(os.path.abspath(a.csv)), name))
        if name == "noise.csv" and t:
            plot_noise(t, out)
        if name == "turn.csv" and t:
            plot_turn(t, out)
    if not c:
        if tables:
            return 0
        print("plot_run.py: %s has no rows" % a.csv, file=sys.stderr)
        return 1
    plot_path(c, metrics, out)
    plot_com_zmp(c, out)
    plot_torso(c, out)
    plot_joints(c, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
