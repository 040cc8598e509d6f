#!/usr/bin/env python3
"""Runs stokeslux under mpirun and checks what the issue of MPI promises:

  ranks    1 process, 2 ranks x 1 thread, 1 rank x 2 threads and 3 ranks give the same JSON
           numbers (complete estimator with its balance, the same with RQMC, a grid with
           glare, a camera, the same with RQMC);
  sweep    a sweep under mpirun writes the same sweep.json as one process;
  sigterm  SIGTERM to every rank (as a batch scheduler sends it) ends every rank with 143,
           rank 0 writes the partial results and a checkpoint, and the run resumed from it
           under mpirun ends bit-identical to one never stopped;
  sigterm_one  SIGTERM to one rank of three: every rank stops and exits 143 (three tries);
  errors   an input error under mpirun: one message, exit 2, nothing written; ranks given
           different scenes, seeds, histories or stopping rules: one message, exit 2.

Usage: mpi_test.py STOKESLUX SOURCE_DIR CASE"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from compare_json import walk  # noqa: E402

EXE, SOURCE, CASE = sys.argv[1], sys.argv[2], sys.argv[3]
ROOM = os.path.join(SOURCE, "examples", "paper_room.yaml")
CLASSROOM = os.path.join(SOURCE, "examples", "classroom", "classroom.yaml")
CAMERA = os.path.join(SOURCE, "examples", "office", "office_camera.yaml")

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
# --bind-to none: a rank's threads may use more than one core.
MPIRUN = ["mpirun", "--oversubscribe", "--bind-to", "none"]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED:", what)


def run(args, ranks=None, timeout=600):
    cmd = ([*MPIRUN, "-n", str(ranks)] if ranks else []) + [EXE, *args]
    p = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout + p.stderr


def same_json(a, b, what):
    with open(a) as f:
        ja = json.load(f)
    with open(b) as f:
        jb = json.load(f)
    out = []
    walk(ja, jb, "", out)
    check(not out, f"{what}: {out[:5]}")


def case_ranks(tmp):
    scenes = [
        ("room", [ROOM, "--histories", "40000"]),
        ("room_rqmc", [ROOM, "--histories", "40000", "--set", "simulation.sampler=rqmc"]),
        ("classroom", [CLASSROOM, "--histories", "3000"]),
        ("camera", [CAMERA, "--set", "detectors.0.width=24", "--set", "detectors.0.height=18",
                    "--set", "detectors.0.samples=2"]),
        ("camera_rqmc", [CAMERA, "--set", "detectors.0.width=24", "--set",
                         "detectors.0.height=18", "--set", "detectors.0.samples=16", "--set",
                         "simulation.sampler=rqmc"]),
    ]
    for name, args in scenes:
        layouts = [("1 process x 2 threads", None, 2), ("2 ranks x 1 thread", 2, 1),
                   ("1 rank x 2 threads", 1, 2), ("3 ranks x 1 thread", 3, 1)]
        first = None
        for label, ranks, threads in layouts:
            out = os.path.join(tmp, f"{name}_{ranks}_{threads}.json")
            rc, text = run([*args_of(args), "-q", "--threads", str(threads),
                            "--out", out], ranks)
            check(rc == 0, f"{name}, {label}: exit {rc}\n{text}")
            if rc != 0:
                continue
            with open(out) as f:
                check(json.load(f)["ranks"] == (ranks or 1), f"{name}, {label}: ranks")
            if first is None:
                first = out
            else:
                same_json(first, out, f"{name}: {label} vs 1 process")


def args_of(args):
    return ["run", *args]


def case_sweep(tmp):
    base = ["sweep", ROOM, "--param", "materials.wall.specular_fraction=0,1",
            "--histories", "6000", "--threads", "1"]
    a, b = os.path.join(tmp, "one"), os.path.join(tmp, "two")
    rc1, t1 = run([*base, "--out", a])
    rc2, t2 = run([*base, "--out", b], 2)
    check(rc1 == 0 and rc2 == 0, f"sweep exits {rc1}, {rc2}\n{t1}\n{t2}")
    if rc1 == 0 and rc2 == 0:
        same_json(os.path.join(a, "sweep.json"), os.path.join(b, "sweep.json"), "sweep")


def ranks_of(p, n):
    """The pids of mpirun p's n ranks (its children), once all run, a second later."""
    deadline = time.time() + 60
    ranks = []
    while time.time() < deadline and len(ranks) < n:
        time.sleep(0.2)
        r = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True)
        ranks = sorted(int(x) for x in r.stdout.split())
    time.sleep(1.0)
    return ranks


def case_sigterm(tmp):
    n = "150000"
    full = os.path.join(tmp, "full.json")
    rc, text = run(["run", ROOM, "--histories", n, "--threads", "2", "-q", "--out", full])
    check(rc == 0, f"uninterrupted run: exit {rc}\n{text}")
    part, ck = os.path.join(tmp, "part.json"), os.path.join(tmp, "run.ckpt")
    cmd = [*MPIRUN, "-n", "2", EXE, "run", ROOM, "--histories", n, "--threads", "1", "-q",
           "--out", part, "--checkpoint", ck]
    p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    # The ranks are mpirun's children (one machine): a scheduler signals each.
    ranks = ranks_of(p, 2)
    for pid in ranks:
        os.kill(pid, signal.SIGTERM)
    try:
        text, _ = p.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        p.kill()
        check(False, "mpirun did not end after SIGTERM")
        return
    check(len(ranks) == 2, f"found the ranks: {ranks}")
    check(p.returncode == 143, f"mpirun exits {p.returncode}, not 143\n{text}")
    check(os.path.exists(part) and os.path.exists(ck), f"partial results and checkpoint\n{text}")
    if not os.path.exists(part):
        return
    with open(part) as f:
        j = json.load(f)
    check(j["stop_reason"] == "interrupted", f"stop_reason {j['stop_reason']}")
    check(0 < j["histories"] < int(n), f"histories {j['histories']}")
    check(text.count("interrupted after") == 1, f"one message\n{text}")
    resumed = os.path.join(tmp, "resumed.json")
    rc, text = run(["run", ROOM, "--histories", n, "--threads", "1", "-q", "--out", resumed,
                    "--resume", ck], 2)
    check(rc == 0, f"resumed run: exit {rc}\n{text}")
    if rc == 0:
        same_json(full, resumed, "resumed under mpirun vs never stopped")


def case_sigterm_one(tmp):
    """SIGTERM to one rank alone: every rank stops at the round's end, rank 0 writes, and
    every rank (so mpirun) exits 143."""
    part = os.path.join(tmp, "part.json")
    cmd = [*MPIRUN, "-n", "3", EXE, "run", ROOM, "--histories", "400000", "--threads", "1",
           "-q", "--out", part]
    for attempt in range(3):
        p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True)
        ranks = ranks_of(p, 3)
        os.kill(ranks[-1], signal.SIGTERM)
        try:
            text, _ = p.communicate(timeout=120)
        except subprocess.TimeoutExpired:
            p.kill()
            check(False, "mpirun did not end after SIGTERM to one rank")
            return
        check(p.returncode == 143, f"try {attempt}: mpirun exits {p.returncode}, not 143\n{text}")
        check(os.path.exists(part), f"try {attempt}: partial results\n{text}")
        if os.path.exists(part):
            os.remove(part)


def case_errors(tmp):
    out = os.path.join(tmp, "bad.json")
    rc, text = run(["run", ROOM, "--set", "materials.wall.diffuse_reflectance=2", "--out", out], 2)
    check(rc == 2, f"input error: exit {rc}\n{text}")
    check(text.count("error:") == 1, f"one message:\n{text}")
    check(not os.path.exists(out), "nothing written")
    # A checkpoint of another scene: refused on every rank alike.
    ck = os.path.join(tmp, "room.ckpt")
    rc, text = run(["run", ROOM, "--histories", "2000", "-q", "--checkpoint", ck])
    check(rc == 0, f"checkpointed run: exit {rc}\n{text}")
    rc, text = run(["run", CLASSROOM, "--histories", "2000", "--resume", ck], 2)
    check(rc == 2 and text.count("another scene") == 1, f"other scene: exit {rc}\n{text}")
    # Ranks given different scenes, files or settings (MPMD: one command line per rank):
    # one message naming what differs, exit 2 on every rank, before any history.
    base = ["run", ROOM, "--histories", "2000", "-q"]
    for other, what in [([*base[:3], "4000", "-q"], "on the histories: 4000 on rank 1"),
                        ([*base, "--seed", "5"], "on the seed: 5 on rank 1"),
                        ([*base, "--set", "materials.wall.diffuse_reflectance=0.4"],
                         "on the scene"),
                        (["run", CLASSROOM, "--histories", "2000", "-q"], "on the scene"),
                        ([*base, "--set", "simulation.estimator=local"], "on the scene"),
                        ([*base, "--set", "simulation.time_limit=100"], "on the time limit")]:
        cmd = [*MPIRUN, "-n", "1", EXE, *base, "--out", out, ":", "-n", "1", EXE, *other]
        p = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=120)
        text = p.stdout + p.stderr
        check(p.returncode == 2 and text.count("the ranks do not agree " + what) == 1,
              f"ranks differing {what}: exit {p.returncode}\n{text}")
        check("histories in" not in text and not os.path.exists(out), f"{what}: nothing run")


with tempfile.TemporaryDirectory(prefix="stokeslux_mpi_") as tmp:
    {"ranks": case_ranks, "sweep": case_sweep, "sigterm": case_sigterm,
     "sigterm_one": case_sigterm_one, "errors": case_errors}[CASE](tmp)
print("FAILED" if failures else "passed", CASE)
sys.exit(1 if failures else 0)
