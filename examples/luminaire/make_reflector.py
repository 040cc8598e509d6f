#!/usr/bin/env python3
"""Writes reflector.obj: the faceted parabolic reflector of the downlight example, a
surface of revolution about the z axis from radius 0.06 m at z = 2.62 m (around the lamp)
to 0.18 m at the mouth, z = 2.40 m, in 48 segments and 6 rings. Open at both ends; its
triangles reflect on both sides (rough aluminium in luminaire.yaml).

    python3 make_reflector.py > reflector.obj
"""
import math

SEGMENTS, RINGS = 48, 6
Z_TOP, Z_MOUTH, R_TOP, R_MOUTH = 2.62, 2.40, 0.06, 0.18


def radius(t):
    # A parabola r^2 = a (z0 - z) + b through both ends: the profile of a downlight reflector.
    return math.sqrt(R_TOP ** 2 + (R_MOUTH ** 2 - R_TOP ** 2) * t)


print("# stokeslux luminaire example: parabolic reflector (make_reflector.py)")
print("g reflector")
for i in range(RINGS + 1):
    t = i / RINGS
    z = Z_TOP + (Z_MOUTH - Z_TOP) * t
    r = radius(t)
    for j in range(SEGMENTS):
        phi = 2 * math.pi * j / SEGMENTS
        print(f"v {r * math.cos(phi):.6f} {r * math.sin(phi):.6f} {z:.6f}")
for i in range(RINGS):
    for j in range(SEGMENTS):
        a = i * SEGMENTS + j + 1
        b = i * SEGMENTS + (j + 1) % SEGMENTS + 1
        c, d = a + SEGMENTS, b + SEGMENTS
        # Wound so that the normals face the axis (the reflecting side).
        print(f"f {a} {c} {b}")
        print(f"f {b} {c} {d}")
