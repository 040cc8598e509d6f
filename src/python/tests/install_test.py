"""`cmake --install` puts a working command and package under a prefix: the package imports
from anywhere, and the installed command draws its pictures with the scripts installed
beside it, not with the source tree's."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR

BUILD_DIR = os.environ.get("STOKESLUX_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))
CMAKE = os.environ.get("CMAKE_COMMAND", "cmake")

GRID_SCENE = """
materials: {wall: {type: lambert, reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights: [{type: point, position: [0.5, 0.5, 0.9], flux: 100}]
detectors:
  - {type: grid, name: floor, corner: [0, 0, 0.01], u: [1, 0, 0], v: [0, 1, 0], nx: 3, ny: 3}
simulation: {histories: 1024, estimator: local}
"""


def test_installed_command_and_package(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([CMAKE, "--install", BUILD_DIR, "--prefix", str(prefix)], check=True,
                   capture_output=True, timeout=300)
    site = prefix / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}" / "dist-packages"
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(site)}
    p = subprocess.run(
        [sys.executable, "-c", "import stokeslux; print(stokeslux.__file__); "
         "print(stokeslux.fresnel(1.5, 45).R_s)"],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    where, r_s = p.stdout.split()
    assert where.startswith(str(site)) and abs(float(r_s) - 0.092013) < 5e-7
    exe = prefix / "bin" / "stokeslux"
    version = subprocess.run([str(exe), "--version"], capture_output=True, text=True)
    assert version.returncode == 0 and version.stdout.startswith("stokeslux ")
    # The installed grid plotter, replaced by one that leaves a mark: the command must run it.
    tools = prefix / "share" / "stokeslux" / "tools"
    for script in ("plot_grid.py", "plot_camera.py", "plot_sweep.py", "plot_scene.py", "plot_models.py",
                   "atomic_file.py"):
        assert (tools / script).exists(), script
    mark = tmp_path / "installed_plotter_ran"
    (tools / "plot_grid.py").write_text(f"open({str(mark)!r}, 'w').close()\n")
    (tmp_path / "room.yaml").write_text(GRID_SCENE)
    run = subprocess.run([str(exe), "run", "room.yaml", "--quiet", "--out", "out.json"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert mark.exists()
    assert (tmp_path / "out.json").exists() and (tmp_path / "out.csv").exists()


def _import_copy(tmp_path, edit):
    """Imports a copy of the built package, changed by edit(folder), in a fresh interpreter."""
    import shutil
    copy = tmp_path / "site"
    shutil.copytree(os.path.join(BUILD_DIR, "python", "stokeslux"), copy / "stokeslux")
    edit(copy)
    return subprocess.run([sys.executable, "-c", "import stokeslux"], cwd=tmp_path,
                          env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(copy)},
                          capture_output=True, text=True, timeout=60)


def test_another_interpreter_is_told_which_one_the_build_is_for(tmp_path):
    # A build for another Python version (as if this interpreter were not the one CMake found).
    def other_version(copy):
        build = copy / "stokeslux" / "_build.py"
        build.write_text(build.read_text().replace(
            f"VERSION = ({sys.version_info[0]}, {sys.version_info[1]})", "VERSION = (2, 7)"))
    p = _import_copy(tmp_path, other_version)
    assert p.returncode != 0
    assert "stokeslux was built for Python 2.7 at" in p.stderr, p.stderr
    assert f"this is Python {sys.version_info[0]}.{sys.version_info[1]}" in p.stderr
    # The right version without numpy (a pyenv or venv interpreter of the same version).
    def no_numpy(copy):
        (copy / "numpy").mkdir()
        (copy / "numpy" / "__init__.py").write_text("raise ImportError(\"No module named 'numpy'\")\n")
    p = _import_copy(tmp_path / "b", no_numpy) if (tmp_path / "b").mkdir() is None else None
    assert p.returncode != 0
    assert "stokeslux was built for Python" in p.stderr and "No module named 'numpy'" in p.stderr, \
        p.stderr
