#!/usr/bin/python3
"""The plotting tools' files: a link planted at the target is replaced, not written through;
a failed write leaves the old target and no temporary file; the mode is the user's."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED:", what)


with tempfile.TemporaryDirectory() as d:
    victim, target = os.path.join(d, "victim"), os.path.join(d, "out.png")
    with open(victim, "w") as f:
        f.write("precious")
    os.symlink(victim, target)
    # The old tools wrote OUT.tmp.png first: a link there was written through.
    os.symlink(victim, target + ".tmp.png")

    def write(tmp):
        with open(tmp, "w") as f:
            f.write("picture")

    replace_atomically(target, write)
    with open(victim) as f:
        check(f.read() == "precious", "the linked file is untouched")
    check(not os.path.islink(target), "the link is replaced by the new file")
    with open(target) as f:
        check(f.read() == "picture", "the new file is in place")
    mask = os.umask(0)
    os.umask(mask)
    check(os.stat(target).st_mode & 0o777 == 0o666 & ~mask, "the user's mode")

    def fail(tmp):
        with open(tmp, "w") as f:
            f.write("half")
        raise RuntimeError("plot failed")

    try:
        replace_atomically(target, fail)
        check(False, "the error passes through")
    except RuntimeError:
        pass
    with open(target) as f:
        check(f.read() == "picture", "a failed write keeps the old file")
    check(sorted(os.listdir(d)) == ["out.png", "out.png.tmp.png", "victim"],
          f"no temporary file is left: {os.listdir(d)}")

print("FAILED" if failures else "passed")
sys.exit(1 if failures else 0)
