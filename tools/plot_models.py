#!/usr/bin/python3
"""Plots the three surface models of a `stokeslux sweep` CSV made with
simulation.compare_mirror: polarized Fresnel (E_pol), scalar Fresnel (E_scalar) and the
constant-reflectance mirror (E_mirror), all on the same paths, against the swept parameter,
at the centre detector and averaged over the corners; below, the polarization effect
(E_pol - E_scalar) / E_scalar and the angular effect (E_scalar - E_mirror) / E_mirror in
per cent. Error bars: one standard error.

usage: plot_models.py SWEEP.csv OUT.png [CENTRE_DETECTOR]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402


def main(csv_path, png_path, centre="P22"):
    with open(csv_path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["E_mirror"]]
    if not rows:
        sys.exit(f"{csv_path}: no E_mirror column values (run the sweep with compare_mirror)")
    param = rows[0]["param"]
    names = list(dict.fromkeys(r["detector"] for r in rows))
    if centre not in names:
        centre = names[len(names) // 2]
    corners = [n for n in names if n in ("P11", "P31", "P13", "P33")] or [names[0]]
    values = sorted({float(r["value"]) for r in rows})

    def series(group, key):
        means, errs = [], []
        for v in values:
            rs = [r for r in rows if float(r["value"]) == v and r["detector"] in group]
            means.append(sum(float(r[key]) for r in rs) / len(rs))
            # Correlated points: the mean's error is at most the mean of the errors.
            errs.append(sum(float(r[key + "_err"]) for r in rs) / len(rs))
        return means, errs

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 8), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 2]})
    styles = {"E_pol": ("polarized Fresnel", "C0", "o-"), "E_scalar": ("scalar Fresnel", "C1", "s--"),
              "E_mirror": ("constant mirror (scalar)", "C3", "^-.")}
    for group, label, alpha in (([centre], f"centre {centre}", 1.0), (corners, "corners", 0.55)):
        for key, (name, colour, fmt) in styles.items():
            m, e = series(group, key)
            top.errorbar(values, m, yerr=e, fmt=fmt, color=colour, alpha=alpha, capsize=3,
                         ms=4, label=f"{name}, {label}")
    top.set_ylabel("illuminance E (lx)")
    top.set_title(f"{os.path.basename(csv_path)}: three surface models on the same paths\n"
                  f"(error bars: 1 s.e.; corner curves fainter)")
    top.grid(alpha=0.3)
    top.legend(fontsize=7, ncol=2)
    for group, label, alpha in (([centre], f"centre {centre}", 1.0), (corners, "corners", 0.55)):
        pol, pol_e = series(group, "dE")
        sc, _ = series(group, "E_scalar")
        ang, ang_e = series(group, "dE_angular")
        mir, _ = series(group, "E_mirror")
        bottom.errorbar(values, [100 * a / b for a, b in zip(pol, sc)],
                        yerr=[100 * a / b for a, b in zip(pol_e, sc)], fmt="o-", color="C0",
                        alpha=alpha, capsize=3, ms=4, label=f"polarization effect, {label}")
        bottom.errorbar(values, [100 * a / b for a, b in zip(ang, mir)],
                        yerr=[100 * a / b for a, b in zip(ang_e, mir)], fmt="^-.", color="C3",
                        alpha=alpha, capsize=3, ms=4, label=f"Fresnel vs mirror, {label}")
    bottom.axhline(0, color="black", lw=0.8)
    bottom.set_ylabel("difference (%)")
    bottom.set_xlabel(param)
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize=7)
    fig.tight_layout()
    replace_atomically(png_path, lambda tmp: fig.savefig(tmp, dpi=110))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
