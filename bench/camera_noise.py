#!/usr/bin/env python3
"""Camera noise per unit of time: renders a camera scene with the Python module of one
build (and, with --old, of another, alternated run by run), and prints per build the
medians over --runs seeds of the render's seconds and of its pixels' mean relative
variance (S0_err / S0 squared, over the pixels with S0 > 0), their product (lower is
sooner to a given noise), the median pixel's, and the image's mean luminance over the
runs with its standard error.

    bench/camera_noise.py SCENE --module BUILD/python [--old OLD_BUILD/python]
        [--samples 16] [--runs 3] [--threads 2] [--set KEY=VALUE ...]

Each build needs its Python module (cmake -DSTOKESLUX_PYTHON=ON). The seconds include
the module's loading of the scene (a few per cent).
"""
import argparse
import json
import statistics
import subprocess
import sys

RENDER = r'''
import json, sys, time
sys.path.insert(0, sys.argv[1])
import numpy as np
import stokeslux as sl
scene = sl.Scene.load(sys.argv[2])
scene.set('detectors.0.samples', int(sys.argv[3]))
for kv in sys.argv[6:]:
    key, value = kv.split('=', 1)
    try:
        value = float(value)
    except ValueError:
        pass
    scene.set(key, value)
t0 = time.time()
result = scene.run(histories=1, seed=int(sys.argv[4]), threads=int(sys.argv[5]))
seconds = time.time() - t0
camera = result.camera()
S, E = camera._arrays['S0'], camera._arrays['S0_err']
lit = S > 0
rel = (E[lit] / S[lit]) ** 2
print(json.dumps([seconds, float(rel.mean()), float(np.median(rel)), float(S.mean()),
                  float(np.sqrt((E ** 2).sum()) / S.size)]))
'''


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("scene")
    p.add_argument("--module", required=True)
    p.add_argument("--old")
    p.add_argument("--samples", type=int, default=16)
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--set", action="append", default=[])
    a = p.parse_args()
    builds = {"new": a.module, **({"old": a.old} if a.old else {})}
    results = {k: [] for k in builds}
    for run in range(a.runs):
        for name, module in reversed(list(builds.items())):
            out = subprocess.run([sys.executable, "-c", RENDER, module, a.scene, str(a.samples),
                                  str(11 + run), str(a.threads)] + a.set,
                                 check=True, capture_output=True, text=True).stdout
            results[name].append(json.loads(out))
    for name, rows in results.items():
        t, v, m = (statistics.median(r[i] for r in rows) for i in range(3))
        # The image's mean over the runs (independent seeds) with its standard error.
        mean = statistics.mean(r[3] for r in rows)
        err = sum(r[4] ** 2 for r in rows) ** 0.5 / len(rows)
        print(f"{name}: {t:.3f} s, mean relative variance {v:.5f} (x time {v * t:.5f}), "
              f"median {m:.5f}, mean S0 {mean:.4f} +- {err:.4f} cd/m^2")


if __name__ == "__main__":
    main()
