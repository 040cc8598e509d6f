#!/usr/bin/env python3
"""Histories per second with 1 and 2 MPI ranks of 1 and 2 threads each, and the parallel
efficiency against one rank of one thread; and the cost of a checkpoint every round. The
layouts are alternated, --runs times each, and the medians printed (the machine is shared:
ratios within one run are what to quote).

    bench/mpi_speed.py BINARY [--runs 3] [--histories 60000] [SCENE]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def rate(binary, scene, ranks, threads, histories, tmp, extra=()):
    out = Path(tmp) / "speed.json"
    cmd = [binary, "run", str(scene), "--quiet", "--histories", str(histories), "--threads",
           str(threads), "--out", str(out), *extra]
    if ranks:
        cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-n", str(ranks)] + cmd
    subprocess.run(cmd, check=True, capture_output=True, env=ENV)
    return json.loads(out.read_text())["histories_per_second"]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("binary")
    p.add_argument("scene", nargs="?", default=str(ROOT / "examples/paper_room.yaml"))
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--histories", type=int, default=60000)
    a = p.parse_args()
    cores = os.cpu_count() or 1
    # (label, ranks under mpirun or None for a plain process, threads, extra options)
    layouts = [("1 process x 1 thread", None, 1, ()), ("1 process x 2 threads", None, 2, ()),
               ("2 ranks x 1 thread", 2, 1, ()), ("2 ranks x 2 threads", 2, 2, ()),
               ("1 rank x 2 threads (mpirun)", 1, 2, ())]
    with tempfile.TemporaryDirectory() as tmp:
        ck = str(Path(tmp) / "run.ckpt")
        layouts.append(("1 process x 2 threads, checkpoint every round", None, 2,
                        ("--checkpoint", ck, "--checkpoint-every", "0")))
        seen = {label: [] for label, *_ in layouts}
        for _ in range(a.runs):
            for label, ranks, threads, extra in layouts:
                seen[label].append(rate(a.binary, a.scene, ranks, threads, a.histories, tmp, extra))
    base = statistics.median(seen[layouts[0][0]])
    print(f"{a.scene}, {a.histories} histories, {a.runs} runs each, {cores} cores")
    for label, ranks, threads, extra in layouts:
        m = statistics.median(seen[label])
        used = min(cores, (ranks or 1) * threads)
        print(f"  {label:48s} {m:9.0f} histories/s  x{m / base:4.2f}  "
              f"efficiency {m / base / used:4.0%} of {used} core(s)")


if __name__ == "__main__":
    main()
