#!/usr/bin/python3
"""TPG execution vs the naive clock replay under delays from `armada bench execution` CSV: per
scene, planner and delay model, the share of runs with any contact and the executed / planned
makespan (mean over successful runs), one bar per mode."""
import csv
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODES = OrderedDict([("tpg", ("TPG executor", "C0")), ("naive", ("naive replay", "C1"))])


def main(csv_path, png_path):
    # (scene, planner, delays) -> mode -> {"runs", "contact", "ratios"}
    groups = OrderedDict()
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["scene"], row["planner"], row["delays"])
            stats = groups.setdefault(key, {}).setdefault(
                row["mode"], {"runs": 0, "contact": 0, "ratios": []})
            stats["runs"] += 1
            stats["contact"] += int(row["contact_ticks"]) > 0
            planned = float(row["planned_s"])
            if row["status"] == "success" and planned > 0:
                stats["ratios"].append(float(row["executed_s"]) / planned)
    if not groups:
        sys.exit("plot_execution: no runs in " + csv_path)
    modes = [m for m in MODES if any(m in g for g in groups.values())]
    modes += list(OrderedDict.fromkeys(m for g in groups.values() for m in g if m not in MODES))
    keys = list(groups)
    width = 0.8 / len(modes)
    fig, (left, right) = plt.subplots(1, 2, figsize=(max(8.0, 1.8 * len(keys) + 2), 4))
    for j, mode in enumerate(modes):
        label, color = MODES.get(mode, (mode, "C%d" % (j + 2)))
        xs = [i + (j - (len(modes) - 1) / 2.0) * width for i in range(len(keys))]
        shares, counts, ratios = [], [], []
        for key in keys:
            s = groups[key].get(mode, {"runs": 0, "contact": 0, "ratios": []})
            shares.append(100.0 * s["contact"] / s["runs"] if s["runs"] else float("nan"))
            counts.append("%d/%d" % (s["contact"], s["runs"]))
            ratios.append(sum(s["ratios"]) / len(s["ratios"]) if s["ratios"] else float("nan"))
        left.bar(xs, shares, width, label=label, color=color)
        for x, share, count in zip(xs, shares, counts):
            if share == share:  # not NaN
                left.text(x, share, count, ha="center", va="bottom", fontsize=7)
        right.bar(xs, ratios, width, label=label, color=color)
    ticks = ["%s %s\n%s" % k for k in keys]
    for ax in (left, right):
        ax.set_xticks(range(len(keys)))
        ax.set_xticklabels(ticks, fontsize=7)
        ax.grid(True, axis="y", alpha=0.3)
    left.set_ylim(0, 110)
    left.set_ylabel("runs with any contact (%)")
    left.set_title("contacts")
    right.axhline(1.0, color="k", linewidth=0.8, alpha=0.5)
    right.set_ylabel("executed / planned makespan")
    right.set_title("makespan (successful runs)")
    # One legend above both panels, clear of the bars.
    fig.legend(*left.get_legend_handles_labels(), loc="upper center", ncol=len(modes), fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(png_path, dpi=120)
    print("plot_execution: wrote " + png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_execution.py RUNS.csv OUT.png")
    main(sys.argv[1], sys.argv[2])
