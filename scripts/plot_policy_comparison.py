#!/usr/bin/python3
"""Plots of a strider-scenario policy comparison (strider-scenario stability|straight --compare-policy FILE).

  /usr/bin/python3 scripts/plot_policy_comparison.py DIR

DIR holds what the comparison wrote: comparison.csv (metric, unit, baseline, policy) and
baseline/ and policy/, each with metrics.json and episodes.csv (straight also sections.csv).
Every number plotted is read from these files.

stability: stability_comparison.png, episode length and mean speed per episode, baseline against
  the policy (boxes, every episode as a dot, mean +- SD as a bar; episodes stopped by the time cap
  drawn as open dots), the paper's Table 5 as a figure; stability_survival.png, the share of
  episodes still going against time and the rate at which they end, per second of episode time,
  in the windows of end_rate.csv (those fewer than 10 episodes reach are left out).
straight: straight_speed_histogram.png, the mean speed of the successful episodes (the paper's
  Figure 10); straight_displacement.png, the angular displacement of the arm joints (sum) and of
  all joints per 1 m section of the path, mean +- SD over the successful episodes (Figure 11; in
  degrees as the paper's).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ARMS = ("baseline", "policy")
COLOURS = {"baseline": "tab:blue", "policy": "tab:red"}
MIN_GOING = 10  # stability_survival.png leaves out the windows fewer episodes reach


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def read_comparison(path):
    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out[r["metric"]] = {a: (float(r[a]) if r[a] != "" else None) for a in ARMS}
    return out


def arm_label(arm, policy_name):
    return "baseline (no policy)" if arm == "baseline" else "policy " + policy_name


def plot_stability(d, comparison, policy_name):
    eps = {a: read_table(os.path.join(d, a, "episodes.csv")) for a in ARMS}
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.5))
    for ax, col, mean_key, sd_key, ylabel in (
            (axes[0], "length_s", "length_mean", "length_sd", "episode length (s)"),
            (axes[1], "speed_m_s", "speed_mean", "speed_sd", "mean speed (m/s)")):
        data = [eps[a][col] for a in ARMS]
        ax.boxplot(data, positions=[1, 2], widths=0.5, showfliers=False)
        for i, a in enumerate(ARMS):
            capped = eps[a]["reached_cap"]
            for v, c in zip(eps[a][col], capped):
                ax.plot(1 + i + 0.3, v, "o", ms=4, color=COLOURS[a],
                        mfc="none" if c == 1 else COLOURS[a], alpha=0.7)
            m, s = comparison[mean_key][a], comparison[sd_key][a]
            ax.errorbar(1 + i - 0.35, m, yerr=s, fmt="s", color=COLOURS[a], capsize=5,
                        label="%s: %.3g +- %.3g" % (arm_label(a, policy_name), m, s))
        ax.set_xticks([1, 2])
        ax.set_xticklabels([arm_label(a, policy_name) for a in ARMS], fontsize=8)
        ax.set_ylabel(ylabel)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=1)
    n = comparison["episodes"]["baseline"]
    cap = comparison["time_cap"]["baseline"]
    title = ("stability: %d episodes per arm, same seeds; time cap %.1f s reached by %d (baseline) and %d "
             "(policy) episodes (open dots)" % (n, cap, comparison["reached_cap"]["baseline"],
                                                comparison["reached_cap"]["policy"]))
    stopped = comparison.get("ended_emergency", {"baseline": 0, "policy": 0})
    if stopped["baseline"] or stopped["policy"]:
        title += "\nended where the walk entered its emergency state: %d (baseline), %d (policy)" % (
            stopped["baseline"], stopped["policy"])
    frozen = comparison.get("ended_frozen", {"baseline": 0, "policy": 0})
    if frozen["baseline"] or frozen["policy"]:
        title += "\nended at a self-collision freeze: %d (baseline), %d (policy)" % (
            frozen["baseline"], frozen["policy"])
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "stability_comparison.png"), dpi=120)
    plt.close(fig)


def plot_survival(d, comparison, policy_name):
    eps = {a: read_table(os.path.join(d, a, "episodes.csv")) for a in ARMS}
    rates = {a: read_table(os.path.join(d, a, "end_rate.csv")) for a in ARMS}
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for a in ARMS:
        lengths = sorted(eps[a]["length_s"])
        n = len(lengths)
        # Share still going after each episode's end (the capped ones all end at the cap).
        axes[0].step([0.0] + lengths, [1.0] + [(n - i - 1) / n for i in range(n)], where="post", color=COLOURS[a],
                     label="%s (mean %.3g s)" % (arm_label(a, policy_name), comparison["length_mean"][a]))
        r = rates[a]
        keep = [i for i, g in enumerate(r["going"]) if g >= MIN_GOING]
        axes[1].plot([0.5 * (r["start_s"][i] + r["end_s"][i]) for i in keep], [r["rate_per_s"][i] for i in keep],
                     "o-", color=COLOURS[a], label=arm_label(a, policy_name))
    axes[0].set_xlabel("time (s)")
    axes[0].set_ylabel("share of episodes still going")
    axes[1].set_xlabel("time (s), windows of end_rate.csv")
    axes[1].set_ylabel("ends per second of episode time")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("stability: %d episodes per arm, time cap %.1f s; end rate over windows with %d or more episodes "
                 "going" % (comparison["episodes"]["baseline"], comparison["time_cap"]["baseline"], MIN_GOING),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "stability_survival.png"), dpi=120)
    plt.close(fig)


def plot_straight(d, comparison, policy_name):
    eps = {a: read_table(os.path.join(d, a, "episodes.csv")) for a in ARMS}
    speeds = {a: [v for v, ok in zip(eps[a]["speed_m_s"], eps[a]["success"]) if ok == 1] for a in ARMS}
    everything = speeds["baseline"] + speeds["policy"]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    if everything:
        lo, hi = min(everything), max(everything)
        width = max((hi - lo) / 20.0, 0.001)
        bins = [lo - width / 2 + k * width for k in range(int(math.ceil((hi - lo) / width)) + 2)]
        for a in ARMS:
            if speeds[a]:
                ax.hist(speeds[a], bins=bins, color=COLOURS[a], alpha=0.6,
                        label="%s: %d successful, mean %.3f m/s" % (arm_label(a, policy_name), len(speeds[a]),
                                                                   sum(speeds[a]) / len(speeds[a])))
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no successful episode in either arm", ha="center", transform=ax.transAxes)
    ax.set_xlabel("mean speed over the path (m/s)")
    ax.set_ylabel("episodes")
    ax.set_title("straight %.1f m: mean speed of the successful episodes (paper, Figure 10)"
                 % comparison["length"]["baseline"], fontsize=9)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "straight_speed_histogram.png"), dpi=120)
    plt.close(fig)

    sections = {}
    for a in ARMS:
        p = os.path.join(d, a, "sections.csv")
        sections[a] = read_table(p) if os.path.exists(p) else {}
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, group, title in ((axes[0], "arm", "arm joints (sum)"), (axes[1], "all", "all joints (sum)")):
        drawn = False
        for i, a in enumerate(ARMS):
            s = sections[a]
            if not s or not s.get("start_m"):
                continue
            starts, ends = s["start_m"], s["end_m"]
            means = [math.degrees(v) for v in s[group + "_displacement_mean_rad"]]
            sds = [math.degrees(v) for v in s[group + "_displacement_sd_rad"]]
            w = [(e - b) * 0.4 for b, e in zip(starts, ends)]
            x = [b + (e - b) * (0.3 if i == 0 else 0.7) for b, e in zip(starts, ends)]
            ax.bar(x, means, width=w, yerr=sds, capsize=3, color=COLOURS[a], alpha=0.75,
                   label="%s (%d successful)" % (arm_label(a, policy_name), s["successful_episodes"][0]))
            drawn = True
        if not drawn:
            ax.text(0.5, 0.5, "no successful episode", ha="center", transform=ax.transAxes)
        ax.set_xlabel("distance along the path (m), 1 m sections")
        ax.set_ylabel("angular displacement (deg), mean +- SD")
        ax.set_title(title, fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        if drawn:
            ax.set_ylim(0, ax.get_ylim()[1] * 1.25)
            ax.legend(fontsize=8, loc="upper center")
    fig.suptitle("straight: angular displacement per section of the path, successful episodes (paper, Figure 11)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "straight_displacement.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="the comparison's output directory")
    args = ap.parse_args()
    comparison = read_comparison(os.path.join(args.dir, "comparison.csv"))
    with open(os.path.join(args.dir, "baseline", "metrics.json")) as f:
        scenario = json.load(f)["scenario"]
    policy_name = ""
    txt = os.path.join(args.dir, "comparison.txt")
    if os.path.exists(txt):
        with open(txt) as f:
            first = f.readline().strip()
        policy_name = first[len("policy: "):] if first.startswith("policy: ") else ""
    if scenario == "stability":
        plot_stability(args.dir, comparison, policy_name)
        plot_survival(args.dir, comparison, policy_name)
    elif scenario == "straight":
        plot_straight(args.dir, comparison, policy_name)
    else:
        print("plot_policy_comparison.py: no comparison plots for scenario %s" % scenario, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
