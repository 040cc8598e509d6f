#!/usr/bin/env python3
"""Speed of two stokeslux binaries on the same scene, runs alternated (old, new, old, ...),
so that a shared machine's drift hits both alike. Prints the median histories per second
of each and their ratio, per estimator.

    bench/compare_binaries.py OLD_BINARY NEW_BINARY [--runs 5] [--histories 200000]
        [--threads 1] [--scene examples/paper_room.yaml] [--set KEY=VALUE ...]
"""
import argparse
import re
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def speed(binary, scene, estimator, histories, threads, sets):
    cmd = [binary, "run", str(scene), "--histories", str(histories), "--threads", str(threads),
           "--set", f"simulation.estimator={estimator}", "--set", "simulation.compare_mirror=0"]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    m = re.search(r"\(([0-9.e+]+) histories/s\)", out)
    if not m:
        sys.exit(f"no speed in the output of {' '.join(cmd)}")
    return float(m.group(1))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--histories", type=int, default=200000)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--scene", default=str(ROOT / "examples" / "paper_room.yaml"))
    p.add_argument("--estimators", default="local,complete,backward")
    p.add_argument("--set", action="append", default=[])
    a = p.parse_args()
    print(f"{'estimator':<10} {'old hist/s':>12} {'new hist/s':>12} {'new / old':>10}   "
          f"(medians of {a.runs} alternated runs, {a.histories} histories, {a.threads} thread(s))")
    for est in a.estimators.split(","):
        old, new = [], []
        for _ in range(a.runs):
            old.append(speed(a.old, a.scene, est, a.histories, a.threads, a.set))
            new.append(speed(a.new, a.scene, est, a.histories, a.threads, a.set))
        mo, mn = statistics.median(old), statistics.median(new)
        print(f"{est:<10} {mo:>12.4g} {mn:>12.4g} {mn / mo:>10.3f}")


if __name__ == "__main__":
    main()
