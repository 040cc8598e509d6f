#!/usr/bin/env python3
"""Writes the fuzzing seed corpora (corpus/*) and the files seed scenes name (files/).

Seeds are small valid inputs of every kind the readers know, so the fuzzer starts from
inputs that go deep into each reader. Run from anywhere; it rewrites what it owns.
"""
import pathlib
import re

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def ldt(isym, c, gamma, planes, values=None):
    head = ["stokeslux", "1", str(isym), str(len(c)), "15", str(len(gamma)), "5",
            "report", "seed", "1", "seed.ldt", "2026", "100", "100", "50", "100", "100",
            "0", "0", "0", "0", "100", "100", "1.0", "0", "1", "1", "LED", "1000",
            "3000", "80", "20"] + ["0.5"] * 10
    head += [f"{a:g}" for a in c] + [f"{g:g}" for g in gamma]
    n = planes * len(gamma)
    vals = values or [f"{300 * (1 - k % len(gamma) / len(gamma)):g}" for k in range(n)]
    return "\n".join(head + vals) + "\n"


def ies(tilt="NONE", c=(0,), gamma=(0, 30, 60, 90), version="IESNA:LM-63-2002"):
    lines = [version, "[TEST] seed", f"TILT={tilt}"]
    if tilt == "INCLUDE":
        lines += ["1", "3", "0 45 90", "1 0.9 0.8"]
    lines += [f"1 -1 1.0 {len(gamma)} {len(c)} 1 2 0.2 0.2 0.05", "1.0 1.0 25",
              " ".join(f"{g:g}" for g in gamma), " ".join(f"{a:g}" for a in c)]
    for _ in c:
        lines.append(" ".join(f"{1000 * (1 - g / 200):g}" for g in gamma))
    return "\n".join(lines) + "\n"


CUBE = """# unit cube
mtllib cube.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
g bottom
usemtl grey
f 1 2 3 4
g top
f -1 -2 -3 -4
o sides
usemtl white
f 1/1 2/2 6/3 5/4
f 2//1 3//1 7//1 6//1
f 3 4 8
f 3 8 7
f 4 1 5 8
"""
MTL = """newmtl grey
Kd 0.5 0.5 0.5
newmtl white
Kd 0.8 0.8 0.8
Ks 0.1 0.1 0.1
Ns 50
Ni 1.5
d 1
"""


def main():
    files = HERE / "files"
    write(files / "mesh.obj", CUBE)
    write(files / "cube.mtl", MTL)
    write(files / "light.ies", ies(c=(0, 90, 180, 270)))
    write(files / "light.ldt", ldt(1, [0], [0, 30, 60, 90], 1))

    corpus = HERE / "corpus"
    write(corpus / "obj" / "cube.obj", CUBE)
    write(corpus / "obj" / "office.obj", (ROOT / "examples/office/office.obj").read_text())
    write(corpus / "obj" / "polygon.obj", "v 0 0 0\nv 1 0 0 1\nv 1 1 0 0.5 0.5 0.5\n"
          "v 0 1 0\nvt 0 0\nvn 0 0 1\ns 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n")
    for name in ["classroom/classroom_downlight.ies", "office/downlight_narrow.ies",
                 "office/downlight_wide.ies"]:
        write(corpus / "ies" / pathlib.Path(name).name, (ROOT / "examples" / name).read_text())
    write(corpus / "ies" / "tilt.ies", ies(tilt="INCLUDE", c=(0, 45, 90)))
    write(corpus / "ies" / "lm63_1986.ies", ies(version="[TEST] 1986 file", c=(0, 90)))
    write(corpus / "ies" / "half.ies", ies(c=(0, 30, 60, 90), gamma=(90, 120, 150, 180)))
    for isym, c, planes in [(0, [0, 90, 180, 270], 4), (1, [0], 1), (2, [0, 90, 180, 270], 3),
                            (3, [0, 90, 180, 270], 3), (4, [0, 30, 60, 90], 4)]:
        write(corpus / "ldt" / f"isym{isym}.ldt", ldt(isym, c, [0, 30, 60, 90, 120], planes))

    # Every example scene, its files renamed to the ones in files/.
    for path in sorted((ROOT / "examples").rglob("*.yaml")):
        text = path.read_text()
        text = re.sub(r"file: [\w.-]+\.obj", "file: mesh.obj", text)
        text = re.sub(r"file: [\w.-]+\.ies", "file: light.ies", text)
        write(corpus / "scene" / path.name, text)
    # Every hostile input the bad-input cases hold (tests/bad_inputs): each reader starts
    # from what was once mishandled.
    bad = ROOT / "tests" / "bad_inputs"
    for kind, suffix in [("scene", ".yaml"), ("obj", ".obj"), ("ies", ".ies"), ("ldt", ".ldt")]:
        for path in sorted(bad.glob("*" + suffix)):
            (corpus / kind).mkdir(parents=True, exist_ok=True)
            (corpus / kind / ("bad_" + path.name)).write_bytes(path.read_bytes())
    # A face of more corners than the limit, a NUL inside a face, and skies sharing a table.
    write(corpus / "obj" / "many_corners.obj",
          "".join(f"v {i} {i * i % 7} 0\n" for i in range(1100)) +
          "f " + " ".join(str(i + 1) for i in range(1100)) + "\n")
    (corpus / "obj" / "nul_face.obj").write_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\x003\n")
    write(corpus / "scene" / "skies.yaml", """\
materials: {wall: {type: lambert, reflectance: 0.5}}
surfaces: [{type: rect, center: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], material: wall}]
lights:
  - {type: sky, model: cie_general, cie_type: 12, diffuse_horizontal_illuminance: 10000,
     sun: {latitude: 52.5, longitude: 13.4, date: 2026-06-21, time: "12:00", timezone: "+01:00"}}
  - {type: sky, model: cie_general, cie_type: 12, zenith_luminance: 3000,
     sun: {latitude: 52.5, longitude: 13.4, date: 2026-06-21, time: "12:00", timezone: "+01:00"}}
detectors:
  - {name: p, position: [0, 0, 0.5], normal: [0, 0, 1]}
  - {type: camera, name: c, position: [0, -2, 1], look_at: [0, 0, 0], width: 4, height: 3,
     samples: 1}
simulation: {histories: 100}
""")
    # Found by fuzzing: yaml-cpp 0.7's LoadAll looped for ever on a ',' it could not place.
    write(corpus / "scene" / "comma_loop.yaml", ", normal: [0, 0, -1]\nlights: []\n")
    write(corpus / "scene" / "ldt_light.yaml", """\
materials:
  wall: {type: lambert, reflectance: 0.5}
  glass: {type: dielectric, ior: 1.5}
  film: {type: polarizer, axis: [1, 0, 0], transmittance: 0.9, extinction: 0.001}
surfaces:
  - {type: box, min: [0, 0, 0], max: [2, 2, 2], material: wall, facing: inward}
  - {type: rect, center: [1, 1, 1], u: [0.5, 0, 0], v: [0, 0.5, 0], material: glass}
  - {type: disc, center: [1, 1, 1.5], normal: [0, 0, 1], radius: 0.2, material: film}
  - {type: mesh, file: mesh.obj, default_material: wall,
     transform: {scale: 0.2, rotate: [0, 0, 30], translate: [0.2, 0.2, 0]}}
lights:
  - {type: luminaire, file: light.ldt, position: [1, 1, 1.9], flux: 1200}
  - {type: point, position: [0.5, 0.5, 1.5], flux: 100}
detectors:
  - {name: floor, position: [1, 1, 0], normal: [0, 0, 1]}
  - {type: grid, name: g, corner: [0.5, 0.5, 0.8], u: [1, 0, 0], v: [0, 1, 0], nx: 3, ny: 3}
simulation: {estimator: backward, histories: 1000, seed: 3}
""")


if __name__ == "__main__":
    main()
