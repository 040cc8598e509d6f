#!/usr/bin/env python3
"""Writes the rooms benchmark's luminaire room (bench/rooms/README.md):

    bench/rooms/make_rooms.py OUTDIR

  luminaire_room.yaml  8 m x 6 m x 3 m, Lambertian floor 0.2, walls 0.5, ceiling 0.7, six
                       recessed linear luminaires (t5_linear.ies, 2 rows of 3 along x,
                       4,300 lm each) at 2.98 m, and the EN 12464-1 work plane at 0.8 m:
                       20 x 15 points at a 0.4 m pitch, the outer ring 0.2 m from the walls.
  t5_linear.ies        the luminaires' photometry: an IES LM-63-2002 file of a linear
                       luminaire for two T5 lamps (1.2 m x 0.2 m opening), written here from
                       a formula, not measured: across the lamps (C90) a broad cos^0.8
                       distribution, along them (C0) a narrower cos^1.6, blended in between
                       by cos^2 C / sin^2 C, nothing above the horizontal.
"""
import math
import pathlib
import sys

GAMMAS = [2.5 * i for i in range(73)]  # 0 to 180 degrees
PLANES = [7.5 * i for i in range(13)]  # C0 to C90 (quadrant symmetry)


def intensity(c_deg, g_deg):
    g = math.radians(g_deg)
    if g_deg >= 90:
        return 0.0
    along, across = math.cos(g) ** 1.6, math.cos(g) ** 0.8
    c = math.radians(c_deg)
    return 1000.0 * (math.cos(c) ** 2 * along + math.sin(c) ** 2 * across)


def write_ies(path):
    lines = ["IESNA:LM-63-2002",
             "[TEST] stokeslux rooms benchmark (written by make_rooms.py, not measured)",
             "[LUMINAIRE] linear 2 x T5, recessed, opal cover: a formula, see make_rooms.py",
             "TILT=NONE",
             # lamps, lumens per lamp (-1: absolute), multiplier, vertical angles, horizontal
             # angles, photometric type C, units metres, width, length, height
             f"1 -1 1.0 {len(GAMMAS)} {len(PLANES)} 1 2 0.2 1.2 0.0",
             "1.0 1.0 56",
             " ".join(f"{g:g}" for g in GAMMAS),
             " ".join(f"{c:g}" for c in PLANES)]
    for c in PLANES:
        lines.append(" ".join(f"{intensity(c, g):.6g}" for g in GAMMAS))
    path.write_text("\n".join(lines) + "\n")


def room():
    lines = ["# The rooms benchmark's luminaire room: written by bench/rooms/make_rooms.py.",
             "materials:",
             "  floor: {type: lambert, reflectance: 0.2}",
             "  wall: {type: lambert, reflectance: 0.5}",
             "  ceiling: {type: lambert, reflectance: 0.7}",
             "surfaces:",
             "  - {type: rect, center: [4, 3, 0], u: [4, 0, 0], v: [0, 3, 0], material: floor}",
             "  - {type: rect, center: [4, 3, 3], u: [0, 3, 0], v: [4, 0, 0], material: ceiling}",
             "  - {type: rect, center: [4, 0, 1.5], u: [0, 0, 1.5], v: [4, 0, 0], material: wall}",
             "  - {type: rect, center: [4, 6, 1.5], u: [4, 0, 0], v: [0, 0, 1.5], material: wall}",
             "  - {type: rect, center: [0, 3, 1.5], u: [0, 3, 0], v: [0, 0, 1.5], material: wall}",
             "  - {type: rect, center: [8, 3, 1.5], u: [0, 0, 1.5], v: [0, 3, 0], material: wall}",
             "lights:"]
    for x in (4 / 3, 4, 20 / 3):
        for y in (1.5, 4.5):
            lines.append(f"  - {{type: luminaire, file: t5_linear.ies, position: [{x:.6g}, {y:g}, "
                         "2.98], flux: 4300}")
    lines += ["detectors:",
              "  - {type: grid, name: workplane, corner: [0, 0, 0.8], u: [8, 0, 0], "
              "v: [0, 6, 0], nx: 20, ny: 15}",
              "simulation: {histories: 20000, seed: 1}", ""]
    return "\n".join(lines)


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    out.mkdir(parents=True, exist_ok=True)
    write_ies(out / "t5_linear.ies")
    (out / "luminaire_room.yaml").write_text(room())
    print(out / "luminaire_room.yaml")


if __name__ == "__main__":
    main()
