#!/usr/bin/python3
"""False-colour pictures of the calculation grids in a stokeslux results JSON.

For every grid: PREFIX_GRID_E_pol.png, PREFIX_GRID_E_scalar.png (illuminance with a colour
scale in lux and labelled iso-lux contour lines) and PREFIX_GRID_rel_diff.png (the relative
difference (E_pol - E_scalar) / E_scalar in per cent, on a diverging scale).

usage: plot_grid.py RESULTS.json PREFIX
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def grid_values(grid, detectors, key):
    nx, ny, first = grid["nx"], grid["ny"], grid["first_detector"]
    values = np.zeros((ny, nx))
    for i in range(nx):
        for j in range(ny):
            values[j, i] = detectors[first + i * ny + j].get(key, float("nan"))
    return values


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def picture(grid, values, title, unit, path, diverging=False):
    lu = math.sqrt(sum(c * c for c in grid["u"]))
    lv = math.sqrt(sum(c * c for c in grid["v"]))
    extent = (0, lu, 0, lv)
    fig, ax = plt.subplots(figsize=(7, 7 * lv / lu * 0.9 + 1.2))
    if diverging:
        span = np.nanmax(np.abs(values)) or 1.0
        im = ax.imshow(values, origin="lower", extent=extent, cmap="RdBu_r", vmin=-span,
                       vmax=span, interpolation="bilinear")
    else:
        im = ax.imshow(values, origin="lower", extent=extent, cmap="inferno",
                       interpolation="bilinear")
    nx, ny = grid["nx"], grid["ny"]
    if nx > 1 and ny > 1 and np.nanmax(values) > np.nanmin(values):
        x = (np.arange(nx) + 0.5) * lu / nx
        y = (np.arange(ny) + 0.5) * lv / ny
        cs = ax.contour(x, y, values, levels=8, colors="white" if not diverging else "black",
                        linewidths=0.8)
        ax.clabel(cs, fmt="%.3g", fontsize=7)
    bar = fig.colorbar(im, ax=ax, shrink=0.85)
    bar.set_label(unit)
    ax.set_xlabel("along u (m)")
    ax.set_ylabel("along v (m)")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    save(fig, path)


# The keys a picture needs; everything else in a detector's record (checks, local parts,
# errors of other quantities) is dropped while parsing, so a grid of a million points
# does not hold a million full records.
KEPT = {"E_pol", "E_scalar", "rel_diff", "rel_diff_err"}


def slim(pairs):
    d = dict(pairs)
    if "position" in d and "normal" in d:  # a detector's record
        return {k: d[k] for k in KEPT if k in d}
    if "passed" in d and "VOV" in d:  # its checks
        return None
    return d


def main(json_path, prefix):
    with open(json_path) as f:
        results = json.load(f, object_pairs_hook=slim)
    detectors = results["detectors"]
    for grid in results.get("grids", []):
        name = grid["name"]
        base = f"{prefix}_{name}"
        for key, label in (("E_pol", "with polarization"), ("E_scalar", "without polarization")):
            if key not in detectors[grid["first_detector"]]:
                continue
            suffix = "pol" if key == "E_pol" else "scalar"
            title = (f"{name}: illuminance {label} (lx)\n"
                     f"E_avg {grid['E_avg_' + suffix]:.4g} ± {grid['E_avg_' + suffix + '_err']:.2g} lx, "
                     f"U0 {grid['U0_' + suffix]:.3f}, {results['estimator']}, "
                     f"{results['histories']} histories")
            picture(grid, grid_values(grid, detectors, key), title, "illuminance (lx)",
                    f"{base}_{key}.png")
        if "rel_diff" in detectors[grid["first_detector"]]:
            rel = 100 * grid_values(grid, detectors, "rel_diff")
            err = 100 * grid_values(grid, detectors, "rel_diff_err")
            title = (f"{name}: (E_pol - E_scalar) / E_scalar (%)\n"
                     f"typical standard error {np.nanmedian(err):.2g} %")
            picture(grid, rel, title, "relative difference (%)", f"{base}_rel_diff.png",
                    diverging=True)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
