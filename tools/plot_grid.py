#!/usr/bin/python3
"""False-colour pictures of stokeslux calculation grids, from the grid tables a run writes
(`run --out FILE.json` writes FILE_GRID.csv per grid and calls this tool).

For every GRID.csv: GRID_E_pol.png and GRID_E_scalar.png (illuminance with a colour scale
in lux and iso-lux lines labelled in whole lux) and GRID_rel_diff.png (the relative
difference (E_pol - E_scalar) / E_scalar in per cent on a diverging scale, grey where it
is smaller than two standard errors). Horizontal grids are drawn in room coordinates
seen from above, with the outline of the scene's surfaces and the lights' positions;
other grids along their own u and v axes.

usage: plot_grid.py [--no-smooth] [--into FOLDER] GRID.csv ...

--into FOLDER writes the pictures there (same names) instead of beside the tables.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402


# The columns a picture needs (a grid of a million points is read as these arrays only).
NEEDED = ("i", "j", "x", "y", "E_pol", "E_scalar", "rel_diff", "rel_diff_err", "excluded")


def read_grid(path):
    """The grid's description (the '#' lines) and the columns it needs by name, as
    ny x nx arrays indexed [j, i] (j along v, i along u)."""
    meta = {"lights": []}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                header = line.strip().split(",")
                break
            key, _, value = line[1:].partition(":")
            key, value = key.strip(), value.strip()
            if key == "light":
                meta["lights"].append([float(x) for x in value.split()])
            elif key in ("grid", "estimator"):
                meta[key] = value
            elif " " in key:  # several names, as many values
                for k, v in zip(key.split(), value.split()):
                    meta[k] = float(v)
            else:
                meta[key] = [float(x) for x in value.split()]
        wanted = [c for c in NEEDED if c in header]
        table = np.loadtxt(f, delimiter=",", usecols=[header.index(c) for c in wanted], ndmin=2)
    nx, ny = int(meta["nx"]), int(meta["ny"])
    i, j = table[:, 0].astype(int), table[:, 1].astype(int)
    columns = {}
    for k, name in enumerate(wanted):
        a = np.full((ny, nx), np.nan)
        a[j, i] = table[:, k]
        columns[name] = a
    # Points left out of the grid's metrics (inside solids, facing into surfaces, excluded)
    # are not drawn: grey, like a point without a value.
    if "excluded" in columns:
        out = columns.pop("excluded") == 1
        for name in columns:
            if name not in ("i", "j", "x", "y"):
                columns[name][out] = np.nan
    return meta, columns


def save(fig, path):
    replace_atomically(path, lambda tmp: fig.savefig(tmp, dpi=110))
    plt.close(fig)


def whole_lux_levels(values):
    lo, hi = np.nanmin(values), np.nanmax(values)
    levels = MaxNLocator(nbins=8, integer=True).tick_values(lo, hi)
    return [v for v in levels if lo < v < hi]


def picture(meta, columns, values, title, unit, path, smooth, diverging=False, mask=None):
    u, v = np.array(meta["u"]), np.array(meta["v"])
    normal = np.cross(u, v)
    horizontal = abs(normal[2]) > 0.999 * np.linalg.norm(normal)
    if horizontal:
        X, Y = columns["x"], columns["y"]
        xlabel, ylabel = "x (m)", "y (m)"
    else:  # along the grid's own axes
        nx, ny = values.shape[1], values.shape[0]
        lu, lv = np.linalg.norm(u), np.linalg.norm(v)
        X, Y = np.meshgrid((np.arange(nx) + 0.5) * lu / nx, (np.arange(ny) + 0.5) * lv / ny)
        xlabel, ylabel = "along u (m)", "along v (m)"
    width = np.nanmax(X) - np.nanmin(X) or 1.0
    height = np.nanmax(Y) - np.nanmin(Y) or 1.0
    box = meta.get("scene_box") if horizontal else None
    if box:
        width, height = max(width, box[3] - box[0]), max(height, box[4] - box[1])
    fig, ax = plt.subplots(figsize=(7, min(12, 7 * height / width * 0.9 + 1.2)))
    shown = np.ma.masked_invalid(values if mask is None else np.where(mask, np.nan, values))
    cmap = plt.get_cmap("RdBu_r" if diverging else "inferno").copy()
    cmap.set_bad("lightgrey")
    kw = {}
    if diverging:
        span = np.nanmax(np.abs(values)) or 1.0
        kw = {"vmin": -span, "vmax": span}
    shading = "gouraud" if smooth and values.shape[0] > 1 and values.shape[1] > 1 else "nearest"
    im = ax.pcolormesh(X, Y, shown, cmap=cmap, shading=shading, **kw)
    if not diverging and values.shape[0] > 1 and values.shape[1] > 1:
        levels = whole_lux_levels(values)
        if levels:
            cs = ax.contour(X, Y, np.ma.masked_invalid(values), levels=levels, colors="white",
                            linewidths=0.8)
            ax.clabel(cs, fmt="%d", fontsize=7)
    if box:
        ax.add_patch(plt.Rectangle((box[0], box[1]), box[3] - box[0], box[4] - box[1],
                                   fill=False, edgecolor="black", linewidth=1.2))
        if meta["lights"]:
            lx = [p[0] for p in meta["lights"]]
            ly = [p[1] for p in meta["lights"]]
            ax.plot(lx, ly, marker="*", color="gold", markeredgecolor="black", markersize=12,
                    linestyle="none", label="lights")
            ax.legend(loc="upper right", fontsize=7)
        ax.set_xlim(box[0] - 0.02 * width, box[3] + 0.02 * width)
        ax.set_ylim(box[1] - 0.02 * height, box[4] + 0.02 * height)
    ax.set_aspect("equal")
    bar = fig.colorbar(im, ax=ax, shrink=0.85)
    bar.set_label(unit)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    save(fig, path)


def plot(path, smooth, into=None):
    meta, columns = read_grid(path)
    base = path[:-4] if path.endswith(".csv") else path
    if into:
        base = os.path.join(into, os.path.basename(base))
    name = meta.get("grid", os.path.basename(base))
    for key, suffix, label in (("E_pol", "pol", "with polarization"),
                               ("E_scalar", "scalar", "without polarization")):
        if key not in columns or f"E_avg_{suffix}" not in meta:
            continue
        title = (f"{name}: illuminance {label} (lx)\n"
                 f"E_avg {meta['E_avg_' + suffix]:.4g} ± {meta['E_avg_' + suffix + '_err']:.2g} lx, "
                 f"U0 {meta['U0_' + suffix]:.3f}, {meta.get('estimator', '')}, "
                 f"{int(meta['histories'][0])} histories")
        picture(meta, columns, columns[key], title, "illuminance (lx)", f"{base}_{key}.png", smooth)
    if "rel_diff" in columns:
        rel, err = 100 * columns["rel_diff"], 100 * columns["rel_diff_err"]
        hidden = np.abs(rel) < 2 * err
        title = (f"{name}: (E_pol - E_scalar) / E_scalar (%), typical error {np.nanmedian(err):.2g} %\n"
                 f"grey: within 2 standard errors of 0 ({int(hidden.sum())} of {hidden.size} points)")
        picture(meta, columns, rel, title, "relative difference (%)", f"{base}_rel_diff.png",
                smooth, diverging=True, mask=hidden)


def main(argv):
    smooth = "--no-smooth" not in argv
    argv = [a for a in argv if a != "--no-smooth"]
    into = None
    if len(argv) >= 2 and argv[0] == "--into":
        into, argv = argv[1], argv[2:]
    if not argv or any(p.startswith("-") for p in argv):
        sys.exit(__doc__)
    for p in argv:
        plot(p, smooth, into)


if __name__ == "__main__":
    main(sys.argv[1:])
