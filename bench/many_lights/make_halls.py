#!/usr/bin/env python3
"""Writes the many-lights benchmark's halls: a 100 m x 40 m x 6 m hall lit by N luminaires
(the office's wide downlight, on a grid under the ceiling, 10,000 lm in all whatever N),
with a 20 x 10 work-plane grid, for N = 10, 100 and 1,000:

    bench/many_lights/make_halls.py OUTDIR
    bench/compare_binaries.py OLD NEW --scene OUTDIR/hall_1000.yaml --histories 20000 \\
        --estimators backward

A run's cost per history should not grow with N where a history picks one light (the
backward walk's next-event estimation, `direct`); `local` and `complete` start a path at
every light per history (stratified), so theirs grows with N by design and is compared per
path (histories x N).
"""
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
IES = ROOT / "examples" / "office" / "downlight_wide.ies"


# Luminaires along the hall and across it, 2.5 : 1 as the hall.
GRIDS = {10: (5, 2), 100: (20, 5), 1000: (50, 20)}


def hall(n):
    nx, ny = GRIDS[n]
    lines = ["materials:",
             "  wall: {type: lambert, reflectance: 0.5}",
             "surfaces:",
             "  - {type: box, min: [0, 0, 0], max: [100, 40, 6], material: wall, facing: inward}",
             "lights:"]
    for i in range(nx):
        for j in range(ny):
            lines.append(f"  - {{type: luminaire, file: {IES}, position: "
                         f"[{(i + 0.5) * 100 / nx:.4f}, {(j + 0.5) * 40 / ny:.4f}, 5.9], "
                         f"flux: {10000 / n:.6g}}}")
    lines += ["detectors:",
              "  - {type: grid, name: g, corner: [2, 2, 0.8], u: [96, 0, 0], v: [0, 36, 0], "
              "nx: 20, ny: 10}",
              "simulation: {histories: 20000}", ""]
    return "\n".join(lines)


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    out.mkdir(parents=True, exist_ok=True)
    for n in (10, 100, 1000):
        (out / f"hall_{n}.yaml").write_text(hall(n))
        print(out / f"hall_{n}.yaml")


if __name__ == "__main__":
    main()
