#!/usr/bin/python3
"""Makespan improvement over time (the paper's shortcutting figure) from `armada bench shortcut`
CSV: per scene, the fraction of the initial makespan removed, averaged over instances, for each
planner and backend, on a log time axis."""
import csv
import sys
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    # (scene, planner, backend) -> time -> list of fractions removed
    curves = OrderedDict()
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            planner = row["planner"] + ("/d" if row.get("mode") == "discrete" else "")
            key = (row["scene"], planner, row["backend"])
            initial = float(row["initial_makespan_s"])
            removed = (initial - float(row["makespan_s"])) / initial if initial > 0 else 0.0
            curves.setdefault(key, defaultdict(list))[float(row["time_s"])].append(removed)
    if not curves:
        sys.exit("plot_shortcut: no runs in " + csv_path)
    scenes = list(OrderedDict.fromkeys(k[0] for k in curves))
    fig, axes = plt.subplots(1, len(scenes), figsize=(4.5 * len(scenes), 3.8), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        for key, by_time in curves.items():
            if key[0] != scene:
                continue
            times = sorted(by_time)
            means = [100.0 * sum(by_time[t]) / len(by_time[t]) for t in times]
            style = "-" if key[2] == "simd" else "--"
            label = key[1] + " " + ("ours" if key[2] == "simd" else key[2])
            ax.plot(times, means, style, label=label)
        ax.set_xscale("log")
        ax.set_title(scene)
        ax.set_xlabel("shortcutting time (s)")
        ax.set_ylabel("makespan removed (%)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)
    print("plot_shortcut: wrote " + png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_shortcut.py CURVES.csv OUT.png")
    main(sys.argv[1], sys.argv[2])
