#!/usr/bin/python3
"""Pictures of a scene's geometry, from the JSON `stokeslux check` writes: PREFIX_top.png
(seen from above: x, y) and PREFIX_side.png (seen from the side: x, z), every surface's
outline, the lights (stars) and the detectors (dots; grids as their outline).

usage: plot_scene.py GEOMETRY.json PREFIX
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402


def view(geometry, axes, labels, title, path):
    a, b = axes
    fig, ax = plt.subplots(figsize=(8, 7))
    polys = [[(p[a], p[b]) for p in s] for s in geometry["surfaces"]]
    ax.add_collection(PolyCollection(polys, facecolors="none", edgecolors="0.35",
                                     linewidths=0.6))
    for g in geometry["grids"]:
        o = g["outline"] + g["outline"][:1]
        ax.plot([p[a] for p in o], [p[b] for p in o], color="C0", lw=1, ls="--")
        ax.annotate(g["name"], (o[0][a], o[0][b]), fontsize=7, color="C0")
    if geometry["detectors"]:
        ax.plot([d["position"][a] for d in geometry["detectors"]],
                [d["position"][b] for d in geometry["detectors"]], "o", color="C0", ms=4,
                label="detectors")
        for d in geometry["detectors"]:
            ax.annotate(d["name"], (d["position"][a], d["position"][b]), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
    if geometry["lights"]:
        ax.plot([l["position"][a] for l in geometry["lights"]],
                [l["position"][b] for l in geometry["lights"]], "*", color="gold",
                markeredgecolor="black", ms=13, label="lights")
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper right", fontsize=7)
    ax.grid(alpha=0.2)
    fig.tight_layout()
    replace_atomically(path, lambda tmp: fig.savefig(tmp, dpi=110))
    plt.close(fig)


def main(json_path, prefix):
    with open(json_path) as f:
        geometry = json.load(f)
    name = os.path.basename(prefix)
    view(geometry, (0, 1), ("x (m)", "y (m)"), f"{name}: seen from above", f"{prefix}_top.png")
    view(geometry, (0, 2), ("x (m)", "z (m)"), f"{name}: seen from the side (looking along +y)",
         f"{prefix}_side.png")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
