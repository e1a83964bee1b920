#!/usr/bin/env python3
"""Draws `agvroute bench faults --csv FILE` as a figure: the share of fault-free tasks each solver
keeps, against the per-step delay probability and against the mean number of AGVs down, one
panel pair per plant.

    plot_faults.py FAULTS.csv OUT.png
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    plants = list(dict.fromkeys(r["plant"] for r in rows))
    fig, axes = plt.subplots(len(plants), 2, figsize=(10, 3.6 * len(plants)), squeeze=False)
    for p, plant in enumerate(plants):
        delay, down = defaultdict(list), defaultdict(list)
        for r in rows:
            if r["plant"] != plant:
                continue
            share = 100 * float(r["share_of_fault_free"])
            if float(r["breakdown_rate"]) == 0:
                delay[r["solver"]].append((100 * float(r["delay_prob"]), share))
            if float(r["delay_prob"]) == 0:
                down[r["solver"]].append((float(r["agvs_down"]), share))
        for ax, series, label in ((axes[p][0], delay, "per-step delay probability (%)"),
                                  (axes[p][1], down, "AGVs down on average")):
            for solver, points in series.items():
                points.sort()
                ax.plot([x for x, _ in points], [y for _, y in points], marker="o", label=solver)
            ax.set_xlabel(label)
            ax.set_ylabel("tasks kept (% of fault-free)")
            ax.set_title(plant)
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
        axes[p][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
