#!/usr/bin/python3
"""Plots a `stokeslux sweep` CSV: illuminance at every detector against the swept
parameter with and without polarization (error bars: one standard error), the pure local
estimate beside the complete one when the CSV has both, and the relative difference
dE / E_scalar in a second panel.

usage: plot_sweep.py SWEEP.csv OUT.png
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{csv_path}: no rows")
    param = rows[0]["param"]
    detectors = list(dict.fromkeys(r["detector"] for r in rows))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 8), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 2]})
    cmap = plt.get_cmap("tab10")
    for i, name in enumerate(detectors):
        rs = [r for r in rows if r["detector"] == name]
        x = [float(r["value"]) for r in rs]
        col = cmap(i % 10)
        top.errorbar(x, [float(r["E_pol"]) for r in rs], yerr=[float(r["E_pol_err"]) for r in rs],
                     color=col, marker="o", ms=4, capsize=3, label=f"{name} polarized")
        top.errorbar(x, [float(r["E_scalar"]) for r in rs],
                     yerr=[float(r["E_scalar_err"]) for r in rs], color=col, marker="x", ms=5,
                     capsize=3, ls="--", label=f"{name} scalar")
        if all(r["E_pol_local"] for r in rs) and rs[0]["estimator"] != "local":
            top.plot(x, [float(r["E_pol_local"]) for r in rs], color=col, ls=":", lw=1.2,
                     label=f"{name} local estimate" if i == 0 else None)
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
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize=7, ncol=5)
    fig.tight_layout()
    tmp = png_path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
