#!/usr/bin/env python3
"""Time to a given RMS error over a scene's grid points, per estimator.

Runs `stokeslux run SCENE` with each estimator, reads the results JSON, and takes the RMS
over the grid's points (without a grid: over every illuminance detector) of the relative
standard error (err / E, polarized) that the run
itself reports. Monte Carlo error falls as 1 / sqrt(work), so the CPU time to an RMS error
e is t (rms / e)^2; runs long enough to be past the start-up cost give a fair figure (the
table prints the rms actually reached). CPU seconds are the run's own seconds (the
simulation, without writing files) times its threads: with one thread, its CPU time.

    bench/rooms/time_to_error.py BINARY SCENE [--estimators complete,backward]
        [--histories 20000] [--threads 1] [--runs 3] [--grid NAME] [--set KEY=VALUE ...]
        [--against OLD_BINARY] [--against-set KEY=VALUE ...]

With --against, the old binary's runs alternate with the new one's (old, new, old, ...) and
both are printed, with the ratio of their times to 1 %. With --against-set instead, the
same binary is run alternately without ("old") and with ("new") those settings (e.g.
simulation.sampler=rqmc). The times to 1 % and 0.3 % scale the run's own time by
(RMS / target)^2, the law of independent histories; where errors fall faster (rqmc), run
near the target's histories for a fair figure.
"""
import argparse
import json
import math
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path


def one_run(binary, scene, estimator, histories, threads, sets, grid):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "r.json"
        cmd = [binary, "run", str(scene), "--histories", str(histories), "--threads",
               str(threads), "--set", f"simulation.estimator={estimator}", "--out", str(out),
               "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed:\n{p.stderr}")
        j = json.loads(out.read_text())
    cpu = j["seconds"] * j["threads"]  # the simulation's own time, pictures left out
    grids = j["grids"]
    if grids:
        g = next((g for g in grids if g["name"] == grid), None) if grid else grids[0]
        if g is None:
            sys.exit(f"{scene} has no grid {grid}")
        points = j["detectors"][g["first_detector"]:g["first_detector"] + g["nx"] * g["ny"]]
        avg, avg_err = g["E_avg_pol"], g["E_avg_pol_err"]
    else:  # no grid: every illuminance detector, and their mean
        points = [d for d in j["detectors"] if "E_pol_err" in d]
        avg = sum(d["E_pol"] for d in points) / len(points)
        avg_err = math.sqrt(sum(d["E_pol_err"] ** 2 for d in points)) / len(points)
    rel = [d["E_pol_err"] / d["E_pol"] for d in points if d["E_pol"] > 0]
    rms = math.sqrt(sum(r * r for r in rel) / len(rel))
    return cpu, j["seconds"], rms, avg, avg_err


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("binary")
    p.add_argument("scene")
    p.add_argument("--estimators", default="complete,backward")
    p.add_argument("--histories", type=int, default=20000)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--grid")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--against")
    p.add_argument("--against-set", action="append", default=[])
    a = p.parse_args()
    # (name, binary, extra settings)
    if a.against:
        binaries = [("old", a.against, []), ("new", a.binary, [])]
    elif a.against_set:
        binaries = [("old", a.binary, []), ("new", a.binary, a.against_set)]
    else:
        binaries = [("", a.binary, [])]
    alternated = len(binaries) > 1
    print(f"{Path(a.scene).name}: {a.histories} histories, {a.threads} thread(s), medians of "
          f"{a.runs} runs" + (" alternated" if alternated else "") +
          (f" (new: {' '.join(a.against_set)})" if a.against_set else ""))
    print(f"{'estimator':<10} {'binary':<6} {'CPU s':>8} {'wall s':>8} {'RMS err':>9} "
          f"{'E_avg (lx)':>18} {'CPU s to 1 %':>13} {'to 0.3 %':>10}")
    for est in a.estimators.split(","):
        runs = {name: [] for name, _, _ in binaries}
        for _ in range(a.runs):
            for name, b, extra in binaries:
                runs[name].append(
                    one_run(b, a.scene, est, a.histories, a.threads, a.set + extra, a.grid))
        to1 = {}
        for name, _, _ in binaries:
            r = runs[name]
            cpu = statistics.median(x[0] for x in r)
            wall = statistics.median(x[1] for x in r)
            rms = statistics.median(x[2] for x in r)
            t1 = statistics.median(x[0] * (x[2] / 0.01) ** 2 for x in r)
            t03 = statistics.median(x[0] * (x[2] / 0.003) ** 2 for x in r)
            to1[name] = t1
            e = f"{r[0][3]:.6g} ± {r[0][4]:.2g}"
            print(f"{est:<10} {name:<6} {cpu:>8.3f} {wall:>8.3f} {100 * rms:>8.3f}% {e:>18} "
                  f"{t1:>13.3f} {t03:>10.3f}")
        if alternated:
            print(f"{est:<10} new/old time to 1 %: {to1['new'] / to1['old']:.3f}")


if __name__ == "__main__":
    main()
