#!/usr/bin/env python3
"""Learning curve of a strider-train run (the paper's Figure 9): mean return of the last 100
episodes, their mean length and speed, against environment steps; where the run evaluated its
deterministic policy (run.evaluate_every_updates), those figures as points, the best one ringed.

usage: /usr/bin/python3 scripts/plot_training.py RUN/curve.csv OUT.png [LABEL]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("plot_training: no rows in " + sys.argv[1], file=sys.stderr)
        return 1
    label = sys.argv[3] if len(sys.argv) > 3 else "PPO"
    steps = [int(r["steps"]) / 1e6 for r in rows]
    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    ax[0].plot(steps, [float(r["mean_return"]) for r in rows], label=label)
    ax[0].set_ylabel("avg. return (eq. 11)")
    ax[0].legend(loc="upper left")
    ax[1].plot(steps, [float(r["mean_length_s"]) for r in rows])
    ax[1].set_ylabel("episode length (s)")
    ax[2].plot(steps, [float(r["mean_speed_m_s"]) for r in rows])
    ax[2].set_ylabel("speed (m/s)")
    ax[2].set_xlabel("million time steps")
    evaluated = [r for r in rows if r.get("eval_return")]
    if evaluated:
        es = [int(r["steps"]) / 1e6 for r in evaluated]
        best = max(range(len(evaluated)), key=lambda i: float(evaluated[i]["eval_return"]))
        for a, key in zip(ax, ("eval_return", "eval_length_s", "eval_speed_m_s")):
            ys = [float(r[key]) for r in evaluated]
            a.plot(es, ys, "o", ms=3, color="tab:orange", label="mean action (evaluation)")
            a.plot([es[best]], [ys[best]], "o", ms=9, mfc="none", color="tab:red", label="best")
        ax[0].legend(loc="upper left")
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
