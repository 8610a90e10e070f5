#!/usr/bin/python3
"""Plots the fitness evolution of a strider-optimize run (the paper's Figure 8).

usage: scripts/plot_fitness.py runs/optimize/fitness.csv [--out fitness.png] [--log]

The CSV has the columns generation,evaluations,best,mean,worst (one row per generation).
Needs matplotlib: run with /usr/bin/python3.
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="fitness.csv written by strider-optimize")
    parser.add_argument("--out", default=None, help="image file (default: the CSV path with .png)")
    parser.add_argument("--log", action="store_true", help="logarithmic fitness axis (positive fitness only)")
    parser.add_argument("--x", choices=["generation", "evaluations"], default="generation")
    args = parser.parse_args()

    columns = {"generation": [], "evaluations": [], "best": [], "mean": [], "worst": []}
    with open(args.csv, newline="") as f:
        reader = csv.DictReader(f)
        missing = set(columns) - set(reader.fieldnames or [])
        if missing:
            print(f"{args.csv}: missing columns {sorted(missing)}", file=sys.stderr)
            return 1
        for row in reader:
            for key in columns:
                columns[key].append(float(row[key]))
    if not columns["generation"]:
        print(f"{args.csv}: no generations", file=sys.stderr)
        return 1

    fig, ax = plt.subplots(figsize=(7, 4))
    x = columns[args.x]
    ax.fill_between(x, columns["best"], columns["worst"], alpha=0.2, label="best to worst")
    ax.plot(x, columns["mean"], label="mean")
    ax.plot(x, columns["best"], label="best")
    ax.set_xlabel(args.x)
    ax.set_ylabel("fitness (lower is better)")
    if args.log:
        ax.set_yscale("log")
    ax.set_title("Evolution of the fitness")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out = args.out or (args.csv.rsplit(".", 1)[0] + ".png")
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
