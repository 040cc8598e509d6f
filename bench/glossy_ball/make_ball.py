#!/usr/bin/env python3
"""Writes ball.obj: a UV sphere of radius 0.3 m at (0, 0, 0.5), 72 segments by 70 rings
(9,936 triangles once the poles' degenerate ones are dropped), wound outward. The
glossy-mesh benchmark (run.sh) puts it in a room once silver and once matte."""
import math
import os

NU, NV, R, C = 72, 71, 0.3, (0.0, 0.0, 0.5)


def main():
    vs = []
    for j in range(NV):
        th = math.pi * j / (NV - 1)
        for i in range(NU):
            ph = 2 * math.pi * i / NU
            vs.append((C[0] + R * math.sin(th) * math.cos(ph),
                       C[1] + R * math.sin(th) * math.sin(ph), C[2] + R * math.cos(th)))
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ball.obj")
    with open(out, "w") as f:
        for v in vs:
            f.write("v %.6f %.6f %.6f\n" % v)
        for j in range(NV - 1):
            for i in range(NU):
                a, b = j * NU + i, j * NU + (i + 1) % NU
                c, d = a + NU, b + NU
                for t in ((a, c, b), (b, c, d)):
                    p, q, r = (vs[k] for k in t)
                    u = [q[k] - p[k] for k in range(3)]
                    w = [r[k] - p[k] for k in range(3)]
                    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0])
                    if sum(x * x for x in n) < 1e-20:
                        continue  # degenerate at a pole
                    m = [(p[k] + q[k] + r[k]) / 3 - C[k] for k in range(3)]
                    if sum(n[k] * m[k] for k in range(3)) < 0:
                        t = (t[0], t[2], t[1])
                    f.write("f %d %d %d\n" % tuple(k + 1 for k in t))


if __name__ == "__main__":
    main()
