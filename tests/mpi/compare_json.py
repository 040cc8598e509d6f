#!/usr/bin/env python3
"""Compares two results JSON files number for number, leaving out what depends on the
machine (times, rates, figures of merit, threads and ranks). Exit 0 when every other
value is identical; else prints the first few differences and exits 1."""
import json
import sys

# Keys whose values are clocks or the machine's layout, not results.
MACHINE = {"seconds", "threads", "ranks", "histories_per_second", "FOM", "FOM_trend",
           "FOM_trend_ok", "passed", "scene"}


def walk(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k in MACHINE:
                continue
            if k not in a or k not in b:
                out.append(f"{path}.{k}: only in one file")
                continue
            walk(a[k], b[k], f"{path}.{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{path}: {len(a)} items vs {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", out)
    elif a != b and not (a != a and b != b):  # NaN equals NaN here
        out.append(f"{path}: {a!r} vs {b!r}")


def main():
    with open(sys.argv[1]) as f:
        a = json.load(f)
    with open(sys.argv[2]) as f:
        b = json.load(f)
    out = []
    walk(a, b, "", out)
    for line in out[:10]:
        print(line)
    if out:
        print(f"{len(out)} values differ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
