#!/usr/bin/python3
"""Figures of an experiment from its results.csv: a box plot like the paper's Fig. 3 (ATE per method,
baseline vs static map) and mean ATE against days between mapping and localisation."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

results_csv, out_dir = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(results_csv)))
if not rows:
    sys.exit("no results in " + results_csv)
methods = [m for m in ["baseline", "filtered", "static", "combined"] if any(r["method"] == m for r in rows)]
map_types = [t for t in ["baseline", "static"] if any(r["map_type"] == t for r in rows)]

# Fig. 3 per localiser profile (ATE against the truth), with the 95 % bootstrap CI of each mean
# from cells.csv (written beside results.csv by the report) marked as a black bar.
cells_path = os.path.join(os.path.dirname(results_csv), "cells.csv")
cells = list(csv.DictReader(open(cells_path))) if os.path.exists(cells_path) else []
profiles = []
for r in rows:
    if r.get("localizer", "") not in profiles:
        profiles.append(r.get("localizer", ""))
for k, profile in enumerate(profiles):
    sel = [r for r in rows if r.get("localizer", "") == profile]
    fig, ax = plt.subplots(figsize=(8, 4))
    data, labels, colours, intervals = [], [], [], []
    for m in methods:
        for t in map_types:
            data.append([float(r["ate_truth"]) for r in sel if r["method"] == m and r["map_type"] == t])
            labels.append("%s\n%s map" % (m, t))
            colours.append("#9ecae1" if t == "baseline" else "#a1d99b")
            cell = [c for c in cells if c["localizer"] == profile and c["reference"] == "truth" and c["method"] == m and
                    c["map_type"] == t]
            intervals.append((float(cell[0]["mean"]), float(cell[0]["ci_low"]), float(cell[0]["ci_high"])) if cell else None)
    box = ax.boxplot(data, labels=labels, patch_artist=True, whis=1.5,
                     medianprops=dict(color="red"), flierprops=dict(marker="+", markeredgecolor="red"))
    for patch, c in zip(box["boxes"], colours):
        patch.set_facecolor(c)
    for i, iv in enumerate(intervals):
        if iv:
            ax.errorbar([i + 1.3], [iv[0]], yerr=[[iv[0] - iv[1]], [iv[2] - iv[0]]], fmt="o", color="black",
                        markersize=3, capsize=3)
    ax.set_ylabel("ATE RMSE against the truth [m]")
    ax.set_title("Profile %s: ATE per method and map type (%d runs; bar: mean, 95 %% CI)" % (profile, len(sel)))
    ax.grid(axis="y", alpha=0.3)
    plt.xticks(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "fig3_%s.png" % (profile or "all")), dpi=110)
    if k == 0:
        fig.savefig(os.path.join(out_dir, "fig3_boxplot.png"), dpi=110)
    plt.close(fig)

# ATE against days since mapping, one line per map type and method, one panel per profile (their
# errors differ by an order of magnitude: one mean over both would say nothing).
fig, axes = plt.subplots(1, len(profiles), figsize=(6 * len(profiles), 4), squeeze=False)
for ax, profile in zip(axes[0], profiles):
    for t in map_types:
        for m in methods:
            sel = [r for r in rows if r["method"] == m and r["map_type"] == t and r.get("localizer", "") == profile]
            days = sorted({int(r["days"]) for r in sel})
            means = [sum(float(r["ate_truth"]) for r in sel if int(r["days"]) == d) /
                     max(1, sum(1 for r in sel if int(r["days"]) == d)) for d in days]
            ax.plot(days, means, marker="o", linestyle="-" if t == "static" else "--", label="%s map, %s" % (t, m))
    ax.set_title("Profile %s" % (profile or "all"))
    ax.set_xlabel("days between mapping and localisation")
    ax.set_ylabel("mean ATE RMSE against the truth [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out_dir, "ate_vs_days.png"), dpi=110)
print("figures written to", out_dir)
