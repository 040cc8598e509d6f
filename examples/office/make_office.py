#!/usr/bin/python3
"""Writes the office example's geometry and luminaire files (run once; the outputs are
committed): office.obj, a 5 m x 4 m x 3 m room with a window in the west wall, and two
IES LM-63-2002 files of rotationally symmetric downlights.

  downlight_wide.ies    I(gamma) = 1000 cos(gamma) cd below the horizon: a Lambertian
                        downlight (flux pi * 1000 = 3142 lm), nothing upwards
  downlight_narrow.ies  I(gamma) = 2000 cos^4(gamma) cd: a spot with a 2 x 32 degree
                        half-intensity beam (flux 2 pi * 2000 / 5 = 2513 lm)
"""
import math

W, D, H = 5.0, 4.0, 3.0            # x, y, z extent of the room
WIN = (1.0, 3.0, 1.0, 2.2)         # window in the wall x = 0: y0, y1, z0, z1

vertices = {}  # position -> 1-based index: shared corners make a closed, welded mesh
faces = []     # (group, [vertex indices])


def vertex(p):
    if p not in vertices:
        vertices[p] = len(vertices) + 1
    return vertices[p]


# Every face is cut along the same planes, so all edges meet exactly (no T-junctions) and
# the window is one cell of the west wall. Normals face into the room (either winding
# would do: triangles reflect on both sides).
XS, YS, ZS = [0.0, W], [0.0, WIN[0], WIN[1], D], [0.0, WIN[2], WIN[3], H]


def grid(group_of, fixed_axis, value, a_cuts, b_cuts, flip):
    for i in range(len(a_cuts) - 1):
        for j in range(len(b_cuts) - 1):
            corners = []
            for a, b in ((a_cuts[i], b_cuts[j]), (a_cuts[i + 1], b_cuts[j]),
                         (a_cuts[i + 1], b_cuts[j + 1]), (a_cuts[i], b_cuts[j + 1])):
                p = [0.0, 0.0, 0.0]
                p[fixed_axis] = value
                p[(fixed_axis + 1) % 3] = a
                p[(fixed_axis + 2) % 3] = b
                corners.append(vertex(tuple(p)))
            faces.append((group_of(i, j), corners[::-1] if flip else corners))


grid(lambda i, j: "floor", 2, 0.0, XS, YS, False)
grid(lambda i, j: "ceiling", 2, H, XS, YS, True)
grid(lambda i, j: "walls", 1, 0.0, ZS, XS, False)
grid(lambda i, j: "walls", 1, D, ZS, XS, True)
grid(lambda i, j: "walls", 0, W, YS, ZS, True)
grid(lambda i, j: "window" if (i, j) == (1, 1) else "walls", 0, 0.0, YS, ZS, False)

with open("office.obj", "w") as f:
    f.write("# stokeslux office example: 5 x 4 x 3 m, window in the wall x = 0 (make_office.py)\n")
    for v in sorted(vertices, key=vertices.get):
        f.write("v %g %g %g\n" % v)
    group = None
    for g, idx in faces:
        if g != group:
            f.write(f"g {g}\n")
            group = g
        f.write("f " + " ".join(map(str, idx)) + "\n")


def ies(path, description, intensity):
    gammas = list(range(0, 181, 5))
    with open(path, "w") as f:
        f.write("IESNA:LM-63-2002\n")
        f.write("[TEST] stokeslux example\n[MANUFAC] none (written by make_office.py)\n")
        f.write(f"[LUMINAIRE] {description}\n")
        f.write("TILT=NONE\n")
        f.write(f"1 -1 1.0 {len(gammas)} 1 1 2 0.2 0.2 0.05\n1.0 1.0 25\n")
        f.write(" ".join(str(g) for g in gammas) + "\n0\n")
        f.write(" ".join("%.6g" % intensity(g) for g in gammas) + "\n")


def cos_pow(i0, p):
    return lambda g: i0 * math.cos(math.radians(g)) ** p if g < 90 else 0.0


ies("downlight_wide.ies", "Lambertian downlight, I = 1000 cos(gamma) cd", cos_pow(1000, 1))
ies("downlight_narrow.ies", "spot, I = 2000 cos^4(gamma) cd", cos_pow(2000, 4))
