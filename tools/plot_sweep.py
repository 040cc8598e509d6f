#!/usr/bin/python3
"""Plots a `stokeslux sweep` CSV: illuminance at every point detector, and every grid's
average E_avg (its points are not plotted one by one), against the swept parameter with
and without polarization (error bars: one standard error), the pure local estimate beside
the complete one when the CSV has both, and the relative difference dE / E_scalar of the
point detectors in a second panel. Values that are not numbers (file names, positions)
are placed in their order and labelled.

usage: plot_sweep.py SWEEP.csv OUT.png
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402


def main(csv_path, png_path):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{csv_path}: no rows")
    param = rows[0]["param"]
    values = list(dict.fromkeys(r["value"] for r in rows))
    try:
        position = {v: float(v) for v in values}
        labels = None
    except ValueError:  # file names, lists: in their order
        position = {v: float(i) for i, v in enumerate(values)}
        labels = values
    kind = lambda r: r.get("kind", "point")  # noqa: E731
    series = list(dict.fromkeys((kind(r), r["detector"]) for r in rows))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 8), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 2]})
    cmap = plt.get_cmap("tab10")
    for i, (k, name) in enumerate(series):
        rs = [r for r in rows if r["detector"] == name and kind(r) == k]
        x = [position[r["value"]] for r in rs]
        col = cmap(i % 10)
        if k == "grid":
            name = f"{name} E_avg"
        for key, marker, ls, what in (("E_pol", "o", "-", "polarized"), ("E_scalar", "x", "--", "scalar")):
            if all(r[key] for r in rs):
                top.errorbar(x, [float(r[key]) for r in rs], yerr=[float(r[key + "_err"]) for r in rs],
                             color=col, marker=marker, ms=4, capsize=3, ls=ls,
                             label=f"{name} {what}")
        if all(r["E_pol_local"] for r in rs) and rs[0]["estimator"] != "local" and k == "point":
            top.plot(x, [float(r["E_pol_local"]) for r in rs], color=col, ls=":", lw=1.2,
                     label=f"{name} local estimate" if i == 0 else None)
        if k == "grid" or not all(r["rel_diff"] for r in rs):
            continue
        bottom.errorbar(x, [100 * float(r["rel_diff"]) for r in rs],
                        yerr=[100 * float(r["rel_diff_err"]) for r in rs], color=col, marker="o",
                        ms=4, capsize=3, label=name)
    top.set_ylabel("illuminance E (lx)")
    top.set_title(f"{os.path.basename(csv_path)}: sweep of {param}\n"
                  "solid: with polarization, dashed: without, dotted: the paper's pure local "
                  "estimate (error bars: 1 s.e.)")
    top.grid(alpha=0.3)
    top.legend(fontsize=7, ncol=3)
    bottom.axhline(0, color="black", lw=0.8)
    bottom.set_ylabel("(E_pol - E_scalar) / E_scalar (%)")
    bottom.set_xlabel(param)
    if labels:
        bottom.set_xticks(range(len(labels)))
        bottom.set_xticklabels(labels, rotation=20, fontsize=8)
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize=7, ncol=5)
    fig.tight_layout()
    replace_atomically(png_path, lambda tmp: fig.savefig(tmp, dpi=110))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
