#!/usr/bin/python3
"""Box plot of planning times per group, planner and backend from `armada bench planning` CSV.

A panel per group (the CSV's `group` column: a problem list's group, or its scene files'
folder; older files: the scene). A run over more groups than fit side by side (a list of
hundreds of one-problem scenes without groups) is drawn as one panel of all its runs."""
import csv
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MAX_PANELS = 12
PANEL_INCHES = 4


def main(csv_path, png_path):
    groups = OrderedDict()
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            planner = row["planner"] + ("/d" if row.get("mode") == "discrete" else "")
            key = (row.get("group") or row["scene"], planner, row["backend"])
            groups.setdefault(key, []).append(float(row["planning_time_s"]))
    if not groups:
        sys.exit("plot_planning: no runs in " + csv_path)
    panels = list(OrderedDict.fromkeys(k[0] for k in groups))
    if len(panels) > MAX_PANELS:
        merged = OrderedDict()
        for (_, planner, backend), times in groups.items():
            merged.setdefault(("all %d groups" % len(panels), planner, backend), []).extend(times)
        groups = merged
        panels = list(OrderedDict.fromkeys(k[0] for k in groups))
    fig, axes = plt.subplots(1, len(panels), figsize=(PANEL_INCHES * len(panels), 4),
                             squeeze=False)
    for ax, panel in zip(axes[0], panels):
        keys = [k for k in groups if k[0] == panel]
        ax.boxplot([groups[k] for k in keys], labels=[k[1] + "\n" + k[2] for k in keys])
        ax.set_yscale("log")
        ax.set_title(panel)
        ax.set_ylabel("planning time (s)")
        ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)
    print("plot_planning: wrote " + png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_planning.py RUNS.csv OUT.png")
    main(sys.argv[1], sys.argv[2])
