#!/usr/bin/env python3
"""Camera rendering speed: each camera scene rendered --runs times (after one warm-up run),
printing the median seconds per million pixel samples of each camera (from the results
JSON's `cameras`). Alternate two binaries by giving --old: the ratio new / old is printed.

    bench/camera_speed.py BINARY [--old OLD_BINARY] [--runs 3] [--threads 2] [SCENE ...]
"""
import argparse
import json
import statistics
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENES = [ROOT / "examples/cameras/paper_room_corner.yaml",
          ROOT / "examples/window_room/window_room_camera.yaml",
          ROOT / "examples/office/office_camera.yaml",
          ROOT / "examples/classroom/classroom_camera.yaml"]


def seconds_per_million(binary, scene, threads, tmp):
    out = Path(tmp) / "bench.json"
    subprocess.run([binary, "run", str(scene), "--quiet", "--threads", str(threads), "--out",
                    str(out)], check=True, capture_output=True)
    cams = json.loads(out.read_text())["cameras"]
    return [c["seconds"] / (c["width"] * c["height"] * c["samples"] / 1e6) for c in cams]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("binary")
    p.add_argument("scenes", nargs="*", default=[str(s) for s in SCENES])
    p.add_argument("--old")
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for scene in a.scenes:
            binaries = [a.binary] + ([a.old] if a.old else [])
            for b in binaries:
                seconds_per_million(b, scene, a.threads, tmp)  # warm-up
            times = {b: [] for b in binaries}
            for _ in range(a.runs):
                for b in binaries:
                    times[b].append(seconds_per_million(b, scene, a.threads, tmp)[0])
            new = statistics.median(times[a.binary])
            line = f"{Path(scene).name:<28} {new:8.3f} s per 10^6 pixel samples"
            if a.old:
                old = statistics.median(times[a.old])
                line += f"  (old {old:.3f}, new / old {new / old:.3f})"
            print(line)


if __name__ == "__main__":
    main()
