#!/usr/bin/python3
"""Compares walks on the stability course: each episode's path speed, falls marked.

Reads course.csv files written by scripts/steer_on_server.py course (columns episode, length_s,
fell, speed_m_s), one per walk, and draws one column of points per file: the episode's mean
speed along its path, a fallen episode as a red cross. The label under each column gives the
episodes, the falls and the walking time per fall.

usage: scripts/plot_courses.py LABEL=DIR/course.csv [LABEL=...] --out FILE.png [--title T]
Needs matplotlib: run with /usr/bin/python3.
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no episodes")
    return [(float(r["length_s"]), r["fell"] == "1", float(r["speed_m_s"])) for r in rows]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="LABEL=PATH/course.csv")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="Stability course: path speed per episode")
    a = ap.parse_args()
    fig, ax = plt.subplots(figsize=(max(6.0, 1.3 * len(a.runs)), 4.2))
    labels = []
    for i, spec in enumerate(a.runs):
        label, sep, path = spec.partition("=")
        if not sep:
            print(f"plot_courses: '{spec}' is not LABEL=PATH", file=sys.stderr)
            return 2
        try:
            episodes = read(path)
        except (OSError, KeyError, ValueError) as e:
            print(f"plot_courses: {e}", file=sys.stderr)
            return 2
        falls = sum(1 for _, fell, _ in episodes if fell)
        walked = sum(length for length, _, _ in episodes)
        per_fall = f"{walked / falls:.0f} s/fall" if falls else f"no fall in {walked:.0f} s"
        spread = [0.25 * ((k % 9) / 8.0 - 0.5) for k in range(len(episodes))]
        for (length, fell, speed), dx in zip(episodes, spread):
            if fell:
                ax.plot(i + dx, speed, "x", color="tab:red", ms=6)
            else:
                ax.plot(i + dx, speed, "o", color="tab:blue", ms=3)
        labels.append(f"{label}\n{len(episodes)} ep., {falls} falls\n{per_fall}")
    ax.set_xticks(range(len(a.runs)))
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_ylabel("mean speed along the path (m/s)")
    ax.set_title(a.title)
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
