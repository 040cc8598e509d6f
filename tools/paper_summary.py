#!/usr/bin/python3
"""Writes summary.md for the paper experiment from its sweep CSV (made with
simulation.compare_mirror): which comparison reproduces the paper's figures and which is
the true polarization effect, in numbers.

usage: paper_summary.py SWEEP.csv SUMMARY.md [MIRROR_REFLECTANCE]
"""
import csv
import os
import sys


def main(csv_path, out_path, reflectance="0.5"):
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or not rows[0]["E_mirror"]:
        sys.exit(f"{csv_path}: needs a sweep run with simulation.compare_mirror")
    values = sorted({float(r["value"]) for r in rows})

    def effects(v):
        rs = [r for r in rows if float(r["value"]) == v]
        pol = [100 * float(r["dE"]) / float(r["E_scalar"]) for r in rs]
        pol_err = [100 * float(r["dE_err"]) / float(r["E_scalar"]) for r in rs]
        ang = [100 * float(r["dE_angular"]) / float(r["E_mirror"]) for r in rs]
        ang_err = [100 * float(r["dE_angular_err"]) / float(r["E_mirror"]) for r in rs]
        missed = [100 * float(r["missed"]) / float(r["E_pol"]) for r in rs if r["missed"]]
        return pol, pol_err, ang, ang_err, missed

    def span(xs):
        return f"{min(xs):+.3g} % to {max(xs):+.3g} %"

    lines = ["# The paper experiment: what the paper's 20-30 % measures", ""]
    lines.append(
        "The paper room (MODEL.md section 6) swept over the specular fraction a, nine floor "
        "points, three surface models on the same light paths: polarized Fresnel (E_pol), "
        "scalar Fresnel (E_scalar, polarization-blind) and a polarization-blind mirror of "
        f"constant reflectance {reflectance} at every angle (E_mirror). "
        "Ranges are over the nine points; errors are one standard error.")
    lines.append("")
    lines.append("| a | polarization effect (E_pol - E_scalar) / E_scalar | "
                 "angular effect (E_scalar - E_mirror) / E_mirror | missed by the pure local estimate |")
    lines.append("| --- | --- | --- | --- |")
    for v in values:
        pol, pol_err, ang, ang_err, missed = effects(v)
        lines.append(f"| {v:g} | {span(pol)} (s.e. <= {max(pol_err):.2g} %) | {span(ang)} "
                     f"(s.e. <= {max(ang_err):.2g} %) | {span(missed) if missed else '-'} |")
    lines.append("")
    pol6, _, ang6, _, _ = effects(0.6) if 0.6 in values else effects(values[len(values) // 2])
    pol1, _, ang1, _, _ = effects(values[-1])
    lines.append(
        f"The paper reports differences above 20 % at a = 0.6 and above 30 % at a = 1. The "
        f"comparison that reproduces figures of that size is Fresnel against the constant "
        f"mirror: {span(ang6)} at a = 0.6 and {span(ang1)} at a = {values[-1]:g}, that is the "
        f"angular dependence of Fresnel reflection (about 4-10 % for n = 1.5 at most angles, "
        f"against a constant 50 %), which has nothing to do with polarization. The true "
        f"polarization effect, polarized against scalar Fresnel transport on the same paths, "
        f"is {span(pol6)} at a = 0.6 and {span(pol1)} at a = {values[-1]:g}: two to three orders of "
        f"magnitude smaller, because polarization changes the intensity only on paths with "
        f"two or more specular reflections in a row, and those are weak.")
    tmp = out_path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, out_path)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
