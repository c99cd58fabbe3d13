#!/usr/bin/python3
"""Bar chart of TPG build times per scene, method and backend from `armada bench tpg` CSV."""
import csv
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    groups = OrderedDict()
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            if "@" in row["instance"] or row["status"] != "success":
                continue  # the length study and refusals are in the table, not here
            label = "%s %s\n%s thr" % (row["method"], row["backend"], row["threads"])
            key = (row["scene"] + " " + row["planner"], label)
            groups.setdefault(key, []).append(float(row["build_s"]))
    if not groups:
        sys.exit("plot_tpg: no successful builds in " + csv_path)
    panels = list(OrderedDict.fromkeys(k[0] for k in groups))
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 4), squeeze=False)
    for ax, panel in zip(axes[0], panels):
        keys = [k for k in groups if k[0] == panel]
        means = [sum(groups[k]) / len(groups[k]) for k in keys]
        ax.bar(range(len(keys)), means, color=["C0", "C1", "C3", "C2"][: len(keys)])
        ax.set_xticks(range(len(keys)))
        ax.set_xticklabels([k[1] for k in keys], fontsize=7)
        ax.set_yscale("log")
        ax.set_title(panel, fontsize=9)
        ax.set_ylabel("mean build time (s)")
        ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)
    print("plot_tpg: wrote " + png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_tpg.py RUNS.csv OUT.png")
    main(sys.argv[1], sys.argv[2])
