#!/usr/bin/env python3
"""Runs every bad input of this folder through the stokeslux binary and checks the answer.

  run.py STOKESLUX [--sanitized]

Each NAME in expected.txt is one case: a scene (.yaml) is run as
`stokeslux run NAME --out OUT/result.json`; a mesh (.obj) or photometric file (.ies,
.ldt) is named by a small scene of its own that is run the same way; an .args file holds
a command line, run in a folder with copies of valid/ (room.yaml, mesh.obj, light.ies)
and an empty OUT/. Every case must exit with status 2 within the time bound, print the
expected fragment in its message and no "internal error", and leave no file behind.
Address space is capped at 2 GB (RLIMIT_AS); under ASan, which reserves terabytes of
shadow memory, the cap is ASan's malloc_limit_mb instead.
"""
import concurrent.futures
import os
import pathlib
import resource
import shlex
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
LIMIT_BYTES = 2 << 30
WRAPPER = """materials:
  wall: {{type: lambert, reflectance: 0.5}}
surfaces:
  - {{type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}}
{surface}lights:
  - {light}
detectors:
  - {{name: floor, position: [1, 1, 0], normal: [0, 0, 1]}}
simulation: {{histories: 1000, seed: 1}}
"""


def read_cases():
    cases = []
    for line in (HERE / "expected.txt").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        name, fragment = line.split(": ", 1)
        cases.append((name, fragment))
    return cases


def command_for(exe, name, work):
    path = HERE / name
    suffix = path.suffix
    if suffix == ".args":
        return [exe] + shlex.split(path.read_text().strip())
    if suffix == ".yaml":
        scene = path
    else:
        if suffix == ".obj":
            surface = f"  - {{type: mesh, file: {path}, material: wall}}\n"
            light = "{type: point, position: [1, 1, 1.9], flux: 1000}"
        else:
            surface = ""
            light = f"{{type: luminaire, file: {path}, position: [1, 1, 1.9]}}"
        scene = work / "wrapper.yaml"
        scene.write_text(WRAPPER.format(surface=surface, light=light))
    return [exe, "run", str(scene), "--out", "OUT/result.json", "--threads", "1"]


def files_under(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def run_case(exe, sanitized, name, fragment):
    with tempfile.TemporaryDirectory(prefix="stokeslux_bad_") as tmp:
        work = pathlib.Path(tmp)
        for f in (HERE / "valid").iterdir():
            shutil.copy(f, work / f.name)
        (work / "OUT").mkdir()
        cmd = command_for(exe, name, work)
        before = files_under(work)
        env = dict(os.environ)
        limit = None
        if sanitized:
            env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "detect_leaks=0") + \
                f":malloc_limit_mb={LIMIT_BYTES >> 20}:allocator_may_return_null=0"
        else:
            def limit():
                resource.setrlimit(resource.RLIMIT_AS, (LIMIT_BYTES, LIMIT_BYTES))
        timeout = 120 if sanitized else 30
        try:
            r = subprocess.run(cmd, cwd=work, env=env, preexec_fn=limit, capture_output=True,
                               text=True, errors="replace", timeout=timeout)
        except subprocess.TimeoutExpired:
            return f"{name}: no answer within {timeout} s"
        out = r.stdout + r.stderr
        problems = []
        if r.returncode != 2:
            problems.append(f"exit status {r.returncode}, not 2")
        if fragment not in out:
            problems.append(f"message lacks '{fragment}'")
        if "internal error" in out:
            problems.append("an internal error")
        left = sorted(set(files_under(work)) - set(before) - {"wrapper.yaml"})
        if left:
            problems.append(f"left files behind: {left}")
        changed = [f.name for f in (HERE / "valid").iterdir()
                   if (work / f.name).read_bytes() != f.read_bytes()]
        if changed:
            problems.append(f"changed its inputs: {changed}")
        if problems:
            return f"{name}: {'; '.join(problems)}\n    $ {shlex.join(cmd)}\n    " + \
                "\n    ".join(out.strip().splitlines()[-5:])
        return None


def main():
    exe = str(pathlib.Path(sys.argv[1]).resolve())
    sanitized = "--sanitized" in sys.argv[2:]
    cases = read_cases()
    listed = {n for n, _ in cases}
    on_disk = {p.name for p in HERE.iterdir()
               if p.is_file() and p.suffix in (".yaml", ".obj", ".ies", ".ldt", ".args")}
    failures = [f"{n}: in expected.txt but not in the folder" for n in sorted(listed - on_disk)]
    failures += [f"{n}: in the folder but not in expected.txt" for n in sorted(on_disk - listed)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for result in pool.map(lambda c: run_case(exe, sanitized, *c), cases):
            if result:
                failures.append(result)
    print(f"{len(cases)} bad inputs, {len(failures)} failures")
    for f in failures:
        print(f)
    return 1 if failures or len(cases) < 100 else 0


if __name__ == "__main__":
    sys.exit(main())
