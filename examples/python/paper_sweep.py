#!/usr/bin/env python3
"""The paper experiment from Python: the paper room swept over the specular fraction a of
its walls, with and without polarization on the same paths; prints the table and plots
E_pol and E_scalar at the centre point, and the polarization effect at every point.

    PYTHONPATH=build/python python3 examples/python/paper_sweep.py [HISTORIES] [OUT.png]
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

import stokeslux

here = os.path.dirname(os.path.abspath(__file__))
histories = int(float(sys.argv[1])) if len(sys.argv) > 1 else 200_000
out = sys.argv[2] if len(sys.argv) > 2 else "paper_sweep.png"

scene = stokeslux.Scene.load(os.path.join(here, "..", "paper_room.yaml"))
rows = []
for a in (0, 0.2, 0.4, 0.6, 0.8, 1):
    res = scene.set("materials.wall.specular_fraction", a).run(histories=histories, progress=True)
    rows.append(res.to_pandas().assign(a=a))
table = pd.concat(rows)
table["effect_%"] = 100 * table["rel_diff"]
table["effect_err_%"] = 100 * table["rel_diff_err"]
print(table.pivot(index="name", columns="a", values="effect_%").round(4).to_string())
print("(polarization effect dE / E_scalar in %; its standard errors up to",
      f"{table['effect_err_%'].max():.4f} %)")

centre = table[table["name"] == "P22"]
fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
top.errorbar(centre["a"], centre["E_pol"], centre["E_pol_err"], marker="o", label="E_pol")
top.errorbar(centre["a"], centre["E_scalar"], centre["E_scalar_err"], marker="s", label="E_scalar")
top.set_ylabel("illuminance at P22 (lx)")
top.legend()
for name, point in table.groupby("name"):
    bottom.errorbar(point["a"], point["effect_%"], point["effect_err_%"], marker=".", label=name)
bottom.set_xlabel("specular fraction a")
bottom.set_ylabel("(E_pol - E_scalar) / E_scalar (%)")
bottom.legend(ncol=3, fontsize="small")
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"plot written to {out}")
