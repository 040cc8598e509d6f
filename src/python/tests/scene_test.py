"""Scene.load, from_dict, set and run against the command line (same checks, same numbers)."""

import json
import os

import pytest

import stokeslux
from conftest import cli_json, run_cli, without_clock


@pytest.mark.parametrize(
    "scene,histories,extra",
    [
        ("examples/paper_room.yaml", 20000, []),
        ("examples/office/office.yaml", 4000, []),
    ],
)
def test_load_and_run_equal_the_cli_bit_for_bit(source_dir, tmp_path, scene, histories, extra):
    out = tmp_path / "cli.json"
    run_cli("run", scene, "--histories", str(histories), "--seed", "7", "--threads", "2",
            "--quiet", "--out", str(out), *extra)
    res = stokeslux.Scene.load(scene).run(histories=histories, seed=7, threads=2)
    cli = cli_json(out)
    assert res.data["histories"] == histories
    # Every number but the clock's, exactly: same doubles, same order, same keys.
    assert without_clock(res.data) == without_clock(cli)
    assert res.detectors[0]["E_pol"] == cli["detectors"][0]["E_pol"]
    assert res.detectors[0]["E_pol_err"] > 0


def test_estimator_auto_runs_the_estimator_it_picked(source_dir):
    scene = stokeslux.Scene.load("examples/paper_room.yaml")
    res = scene.run(histories=8192, threads=2, estimator="auto")
    choice = res.data["estimator_choice"]
    assert res.estimator == choice["picked"]
    assert [p["estimator"] for p in choice["pilots"]] == ["complete", "backward"]
    named = scene.run(histories=8192, threads=2, estimator=choice["picked"])
    assert "estimator_choice" not in named.data
    assert [d["E_pol"] for d in named.detectors] == [d["E_pol"] for d in res.detectors]


def test_set_equals_the_cli_set(source_dir, tmp_path):
    out = tmp_path / "cli.json"
    run_cli("run", "examples/paper_room.yaml", "--set", "materials.wall.specular_fraction=0.6",
            "--set", "simulation.estimator=backward", "--histories", "5000", "--seed", "3",
            "--quiet", "--out", str(out))
    scene = stokeslux.Scene.load("examples/paper_room.yaml")
    assert scene.set("materials.wall.specular_fraction", 0.6) is scene
    res = scene.run(histories=5000, seed=3, estimator="backward")
    assert res.estimator == "backward"
    assert without_clock(res.data) == without_clock(cli_json(out))
    assert scene.overrides == ["materials.wall.specular_fraction=0.6"]
    assert res.sampler == "random"


def test_rqmc_as_the_cli_runs_it(source_dir, tmp_path):
    out = tmp_path / "cli.json"
    run_cli("run", "examples/paper_room.yaml", "--set", "simulation.sampler=rqmc",
            "--histories", "3000", "--quiet", "--out", str(out))
    scene = stokeslux.Scene.load("examples/paper_room.yaml").set("simulation.sampler", "rqmc")
    res = scene.run(histories=3000)
    assert res.sampler == "rqmc"
    assert res.data["randomizations"] == 32
    assert without_clock(res.data) == without_clock(cli_json(out))


def bad_scene(tmp_path):
    text = open("examples/paper_room.yaml", encoding="utf-8").read()
    text = text.replace("specular_fraction:", "specular_fractoin:", 1)
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return str(path)


def test_a_bad_scene_raises_input_error_with_the_cli_message(source_dir, tmp_path):
    path = bad_scene(tmp_path)
    cli = run_cli("run", path, check=False)
    assert cli.returncode == 2
    with pytest.raises(stokeslux.InputError) as e:
        stokeslux.Scene.load(path)
    message = str(e.value)
    assert cli.stderr.strip() == f"stokeslux: error: {message}"
    line, column = message.split(":")[1:3]
    assert message.startswith(path + ":") and line.isdigit() and column.isdigit()
    assert "unknown key 'specular_fractoin'" in message
    assert isinstance(e.value, ValueError)


def test_a_missing_file_raises_input_error(tmp_path):
    with pytest.raises(stokeslux.InputError, match="cannot"):
        stokeslux.Scene.load(tmp_path / "none.yaml")


def test_a_bad_set_raises_input_error_and_keeps_the_scene(source_dir):
    scene = stokeslux.Scene.load("examples/paper_room.yaml")
    scene.set("materials.wall.specular_fraction", 0.2)
    cli = run_cli("check", "examples/paper_room.yaml", "--set",
                  "materials.wall.specular_fraction=1.5", check=False)
    assert cli.returncode == 2
    with pytest.raises(stokeslux.InputError) as e:
        scene.set("materials.wall.specular_fraction", 1.5)
    message = str(e.value)
    # The command line's message, the option named as it was given here.
    assert cli.stderr.strip() == "stokeslux: error: " + message.replace("set ", "--set ", 1)
    assert "set materials.wall.specular_fraction=1.5" in message
    with pytest.raises(stokeslux.InputError, match="unknown key 'colour'"):
        scene.set("materials.wall.colour", "red")
    assert scene.overrides == ["materials.wall.specular_fraction=0.2"]
    assert scene.run(histories=1024, seed=1).histories == 1024


def test_bad_run_settings_raise_input_error(source_dir):
    scene = stokeslux.Scene.load("examples/paper_room.yaml")
    for kwargs, text in [
        ({"histories": 0}, "histories must be a whole number from 1 to 2^53"),
        ({"histories": 2.5}, "histories must be a whole number"),
        ({"seed": -1}, "seed must be a whole number from 0"),
        ({"threads": 0}, "threads must be a whole number from 1 to 4096"),
        ({"estimator": "magic"}, "simulation.estimator"),
        ({"target_rel_error": -1}, "simulation.target_rel_error"),
    ]:
        with pytest.raises(stokeslux.InputError, match=text.replace("^", r"\^")):
            scene.run(**kwargs)


SMALL = {
    "materials": {"wall": {"type": "mix", "specular_fraction": 0.5, "ior": 1.5,
                           "diffuse_reflectance": 0.5}},
    "surfaces": [{"type": "box", "min": [0, 0, 0], "max": [1, 1, 1], "material": "wall",
                  "facing": "inward"}],
    "lights": [{"type": "disc", "center": [0.5, 0.5, 0.999], "normal": [0, 0, -1],
                "radius": 0.1, "flux": 1000}],
    "detectors": [{"name": "floor", "position": [0.5, 0.5, 0], "normal": [0, 0, 1]}],
    "simulation": {"histories": 3000, "seed": 5, "estimator": "complete"},
}


def test_from_dict_equals_the_same_scene_from_a_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "small.yaml").write_text(json.dumps(SMALL, indent=2))
    from_file = stokeslux.Scene.load("small.yaml").run()
    from_dict = stokeslux.Scene.from_dict(SMALL).run()
    a, b = without_clock(from_file.data), without_clock(from_dict.data)
    assert a.pop("scene") == "small.yaml" and b.pop("scene") == "<dict>"
    assert a == b
    assert from_dict["floor"]["E_pol"] > 0


def test_from_dict_reports_where_the_error_is():
    bad = json.loads(json.dumps(SMALL))
    bad["lights"][0]["radius"] = -1
    with pytest.raises(stokeslux.InputError) as e:
        stokeslux.Scene.from_dict(bad)
    message = str(e.value)
    assert message.startswith("<dict>:")
    assert "lights.0.radius" in message
    with pytest.raises(stokeslux.InputError):
        stokeslux.Scene.from_dict([1, 2])


def test_numpy_values_are_fine_in_dicts_and_sets():
    import numpy as np

    d = json.loads(json.dumps(SMALL))
    d["detectors"][0]["position"] = np.array([0.5, 0.5, 0.0])
    d["materials"]["wall"]["ior"] = np.float64(1.5)
    scene = stokeslux.Scene.from_dict(d)
    scene.set("lights.0.center", np.array([0.5, 0.5, 0.99]))
    scene.set("surfaces.0.facing", "inward")
    scene.set("simulation.polarization", "both")
    assert scene.run(histories=np.int64(1024), seed=np.uint32(3)).histories == 1024
    assert scene.run(histories=2e3).histories == 2000
    assert "<dict>" in repr(scene)


def test_a_dict_nested_too_deep_is_an_input_error_not_a_recursion_error():
    d = {}
    inner = d
    for _ in range(100_000):
        inner["a"] = {}
        inner = inner["a"]
    with pytest.raises(stokeslux.InputError, match="nested more than 499 levels"):
        stokeslux.Scene.from_dict(d)


def test_threads_that_cannot_start_raise_instead_of_ending_python(source_dir):
    # Under a 4 GB address-space cap, 1,000 threads' stacks do not fit: OpenMP would end the
    # interpreter; the run raises RuntimeError first and the interpreter goes on.
    import subprocess
    import sys
    code = (
        "import resource, stokeslux\n"
        "resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))\n"
        "s = stokeslux.Scene.load('examples/paper_room.yaml')\n"
        "try:\n"
        "    s.run(histories=1000, threads=1000)\n"
        "except RuntimeError as e:\n"
        "    print('raised:', e)\n"
        "print('alive')\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ), cwd=source_dir, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "1000 worker threads cannot start here" in p.stdout, p.stdout + p.stderr
    assert "alive" in p.stdout
