#!/usr/bin/python3
"""Checks that paper_summary.py draws only the conclusions its numbers support."""
import csv
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
COLUMNS = ["param", "value", "detector", "E_pol", "E_pol_err", "E_scalar", "E_scalar_err", "dE",
           "dE_err", "rel_diff", "rel_diff_err", "missed", "missed_err", "E_mirror",
           "E_mirror_err", "dE_angular", "dE_angular_err"]


def summary(angular, pol, pol_err, reflectance=0.5, values=(0.6, 1.0), write_json=True):
    d = tempfile.mkdtemp()
    with open(os.path.join(d, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for v in values:
            for k in range(9):
                s, m = 100.0, 100.0 / (1 + angular)
                w.writerow(["a", v, f"P{k}", s * (1 + pol), 0.1, s, 0.1, s * pol, s * pol_err, pol,
                            pol_err, 5, 0.1, m, 0.1, s - m, 0.01])
    if write_json:
        with open(os.path.join(d, "sweep.json"), "w") as f:
            json.dump({"runs": [{"mirror_reflectance": reflectance} for _ in values]}, f)
    out = os.path.join(d, "summary.md")
    p = subprocess.run([sys.executable, os.path.join(HERE, "paper_summary.py"),
                        os.path.join(d, "sweep.csv"), out], capture_output=True, text=True)
    return p.returncode, open(out).read() if p.returncode == 0 else p.stderr


def check(cond, what):
    if not cond:
        sys.exit("paper_summary_test: " + what)


# The paper's case: a large angular effect, a small but measured polarization effect.
rc, text = summary(angular=0.4, pol=-0.001, pol_err=0.0001, reflectance=0.35)
check(rc == 0, text)
check("reproduces them" in text and "does not reproduce" not in text, text)
check("400 times smaller" in text and "2.6 orders" in text, text)
check("reflectance 0.35" in text, "the reflectance is read from the JSON")
# An angular effect below the paper's figures: not claimed to reproduce them.
rc, text = summary(angular=0.05, pol=-0.001, pol_err=0.0001)
check(rc == 0 and "does not reproduce" in text and "reproduces them" not in text, text)
# A polarization effect within its noise: no ratio, no orders of magnitude.
rc, text = summary(angular=0.4, pol=0.0001, pol_err=0.001)
check(rc == 0 and "not distinguishable from zero" in text and "orders" not in text, text)
# Neither a = 0.6 nor a = 1 in the sweep: no comparison drawn.
rc, text = summary(angular=0.4, pol=-0.001, pol_err=0.0001, values=(0.0, 0.2))
check(rc == 0 and "no comparison" in text and "reproduce" not in text, text)
# Without the sweep's JSON there is no reflectance to state: an error, not a guess.
rc, text = summary(angular=0.4, pol=-0.001, pol_err=0.0001, write_json=False)
check(rc != 0 and "sweep.json" in text, text)
print("paper_summary_test: passed")
