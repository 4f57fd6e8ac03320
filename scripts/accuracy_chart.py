#!/usr/bin/python3
"""Draw `tracelab bench --accuracy --csv` as frame time against error.

Log-log, one point per configuration, the Pareto front (no other point is
both faster and more accurate) drawn and labelled. Writes PNG and SVG.

    python3 scripts/accuracy_chart.py out/accuracy.csv docs/figures/accuracy-water

Needs Debian's python3-matplotlib (scripts/accuracy_chart.sh installs it).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        row["best_ms"] = float(row["best_ms"])
        row["rmse"] = float(row["rmse"])
    return rows


def pareto_front(rows):
    """Fastest first; keep each point more accurate than every faster one."""
    front, best = [], math.inf
    for row in sorted(rows, key=lambda r: (r["best_ms"], r["rmse"])):
        if row["rmse"] < best:
            front.append(row)
            best = row["rmse"]
    return front


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: accuracy_chart.py ACCURACY.csv OUTPUT_STEM")
    rows = read_rows(sys.argv[1])
    if not rows:
        sys.exit(sys.argv[1] + ": no rows")
    # A zero error (cannot happen against a noisy reference) would break log axes.
    floor = min(r["rmse"] for r in rows if r["rmse"] > 0) / 2
    for r in rows:
        r["rmse"] = max(r["rmse"], floor)
    front = pareto_front(rows)

    fig, ax = plt.subplots(figsize=(9, 6), dpi=110)
    stages = [r for r in rows if r["label"].startswith(("stage ", "octree "))]
    knobs = [r for r in rows if r not in stages]
    ax.scatter([r["best_ms"] for r in stages], [r["rmse"] for r in stages], marker="s",
               color="tab:gray", label="stages, threads, BVH depths (one image)")
    light = [r for r in knobs if int(r["light_samples"]) > 0]
    point = [r for r in knobs if int(r["light_samples"]) == 0]
    ax.scatter([r["best_ms"] for r in point], [r["rmse"] for r in point], color="tab:blue",
               label="point light, samples per pixel")
    ax.scatter([r["best_ms"] for r in light], [r["rmse"] for r in light], color="tab:orange",
               label="area lights: samples per pixel x light samples")
    ax.step([r["best_ms"] for r in front], [r["rmse"] for r in front], where="post",
            color="tab:red", linewidth=1.5, label="Pareto front")
    for r in front:
        ax.annotate(r["label"], (r["best_ms"], r["rmse"]), textcoords="offset points",
                    xytext=(6, 4), fontsize=8, color="tab:red")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("frame time, ms (k-best)")
    ax.set_ylabel("RMSE against the reference (display values)")
    first = rows[0]
    ax.set_title("tracelab: speed against accuracy, %sx%s" % (first["width"], first["height"]))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    stem = sys.argv[2]
    fig.savefig(stem + ".png")
    fig.savefig(stem + ".svg")
    print("wrote %s.png and %s.svg; Pareto front:" % (stem, stem))
    for r in front:
        print("  %-28s %10.1f ms  rmse %.5f" % (r["label"], r["best_ms"], r["rmse"]))


if __name__ == "__main__":
    main()
