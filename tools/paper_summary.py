#!/usr/bin/python3
"""Writes summary.md for the paper experiment from its sweep (made with
simulation.compare_mirror): which comparison reproduces the paper's figures and which is
the true polarization effect, in numbers. Every conclusion is computed from the numbers
read: a sentence the run does not support is not printed (the summary says what it
found instead). The mirror reflectance comes from the sweep's JSON beside the CSV.

usage: paper_summary.py SWEEP.csv SUMMARY.md
"""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402

# The paper's figures: differences "above 20 %" at a = 0.6 and "above 30 %" at a = 1.
PAPER = {0.6: 20.0, 1.0: 30.0}


def mirror_reflectance(csv_path):
    path = os.path.join(os.path.dirname(os.path.abspath(csv_path)), "sweep.json")
    try:
        with open(path) as f:
            runs = json.load(f)["runs"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"{path}: cannot read the sweep's JSON ({e})")
    values = {r.get("mirror_reflectance") for r in runs}
    if None in values or len(values) != 1:
        sys.exit(f"{path}: every run needs the same simulation.compare_mirror")
    return values.pop()


def main(csv_path, out_path):
    with open(csv_path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("kind", "point") == "point"]
    if not rows or not rows[0]["E_mirror"]:
        sys.exit(f"{csv_path}: needs a sweep run with simulation.compare_mirror")
    reflectance = mirror_reflectance(csv_path)
    values = sorted({float(r["value"]) for r in rows})

    def effects(v):
        rs = [r for r in rows if float(r["value"]) == v]
        pol = [100 * float(r["rel_diff"]) for r in rs]
        pol_err = [100 * float(r["rel_diff_err"]) for r in rs]
        ang = [100 * float(r["dE_angular"]) / float(r["E_mirror"]) for r in rs]
        ang_err = [100 * float(r["dE_angular_err"]) / float(r["E_mirror"]) for r in rs]
        missed = [100 * float(r["missed"]) / float(r["E_pol"]) for r in rs if r["missed"]]
        return pol, pol_err, ang, ang_err, missed

    def span(xs):
        return f"{min(xs):+.3g} % to {max(xs):+.3g} %"

    lines = ["# The paper experiment: what the paper's 20-30 % measures", ""]
    lines.append(
        "The paper room swept over the specular fraction a, nine floor points, three surface "
        "models on the same light paths: polarized Fresnel (E_pol), scalar Fresnel (E_scalar, "
        "polarization-blind) and a polarization-blind mirror of constant reflectance "
        f"{reflectance:g} at every angle (E_mirror). Ranges are over the nine points; errors "
        "are one standard error.")
    lines.append("")
    lines.append("| a | polarization effect (E_pol - E_scalar) / E_scalar | "
                 "angular effect (E_scalar - E_mirror) / E_mirror | missed by the pure local estimate |")
    lines.append("| --- | --- | --- | --- |")
    for v in values:
        pol, pol_err, ang, ang_err, missed = effects(v)
        lines.append(f"| {v:g} | {span(pol)} (s.e. <= {max(pol_err):.2g} %) | {span(ang)} "
                     f"(s.e. <= {max(ang_err):.2g} %) | {span(missed) if missed else '-'} |")
    lines.append("")

    # The conclusions, each from the numbers above, at the values the paper reports.
    compared = [a for a in PAPER if any(math.isclose(a, v) for v in values)]
    if not compared:
        lines.append("The sweep does not include a = 0.6 or a = 1, where the paper reports its "
                     "figures: no comparison with them is drawn.")
    for a in compared:
        v = next(x for x in values if math.isclose(a, x))
        pol, pol_err, ang, ang_err, _ = effects(v)
        big_ang = max(abs(x) for x in ang)
        big_pol = max(abs(x) for x in pol)
        # Significant: the largest polarization effect beyond 4 of its standard errors.
        k = max(range(len(pol)), key=lambda i: abs(pol[i]))
        significant = abs(pol[k]) > 4 * pol_err[k]
        matches = big_ang >= PAPER[a]
        sentence = (f"At a = {a:g} the paper reports differences above {PAPER[a]:g} %. "
                    f"Fresnel against the constant mirror differs by up to {big_ang:.3g} % "
                    f"({span(ang)}): ")
        sentence += ("figures of the paper's size, so that is the comparison that reproduces "
                     "them; it measures the angular dependence of Fresnel reflection, not "
                     "polarization. " if matches else
                     "smaller than the paper's, so this run does not reproduce them either. ")
        if not significant:
            sentence += (f"The polarization effect on the same paths is {span(pol)}, not "
                         f"distinguishable from zero at this run's precision.")
        elif big_ang > 0 and big_pol > 0:
            orders = math.log10(big_ang / big_pol)
            sentence += (f"The polarization effect, polarized against scalar Fresnel on the same "
                         f"paths, is {span(pol)}: {big_ang / big_pol:.3g} times smaller "
                         f"({orders:.1f} orders of magnitude).")
        lines.append(sentence)
        lines.append("")
    text = "\n".join(lines).rstrip() + "\n"

    def write(tmp):
        with open(tmp, "w") as f:
            f.write(text)

    replace_atomically(out_path, write)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
