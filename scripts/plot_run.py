#!/usr/bin/python3
"""Plots of one strider-scenario run: reads run.csv (and metrics.json) and writes PNGs.

  /usr/bin/python3 scripts/plot_run.py RUN.csv [--metrics metrics.json] [--out DIR]

Writes: path.png (torso path on the field; for omni coloured by command segment, with the
segment's command and achieved velocity), com_zmp.png (reference and estimated COM and ZMP in the
walk's plan frame), torso.png (torso height and tilt against time), joints.png (leg joint targets
and angles).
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


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("--metrics")
    p.add_argument("--out")
    a = p.parse_args()
    out = a.out or os.path.dirname(os.path.abspath(a.csv))
    os.makedirs(out, exist_ok=True)
    c = read_csv(a.csv)
    if not c:
        print("plot_run.py: %s has no rows" % a.csv, file=sys.stderr)
        return 1
    metrics = None
    if a.metrics and os.path.exists(a.metrics):
        with open(a.metrics) as f:
            metrics = json.load(f)
    plot_path(c, metrics, out)
    plot_com_zmp(c, out)
    plot_torso(c, out)
    plot_joints(c, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
