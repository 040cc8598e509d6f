"""Results: grids as numpy arrays, the DataFrame, the CSV and the JSON."""

import csv
import io

import numpy as np
import pytest

import stokeslux
from conftest import run_cli


@pytest.fixture(scope="module")
def office(tmp_path_factory):
    import os

    from conftest import SOURCE_DIR

    here = os.getcwd()
    os.chdir(SOURCE_DIR)
    try:
        out = tmp_path_factory.mktemp("office") / "office.json"
        run_cli("run", "examples/office/office.yaml", "--histories", "3000", "--seed", "2",
                "--quiet", "--out", str(out))
        res = stokeslux.Scene.load("examples/office/office.yaml").run(histories=3000, seed=2)
    finally:
        os.chdir(here)
    return res, out


def test_grid_arrays_are_the_json_grid_points(office):
    res, _ = office
    entry = res.grids[0]
    g = res.grid(entry["name"])
    assert (g.nx, g.ny) == (entry["nx"], entry["ny"])
    for key in ("E_pol", "E_pol_err", "E_scalar", "E_scalar_err", "dE", "dE_err", "x", "y", "z"):
        assert g[key].shape == (g.nx, g.ny), key
    first = entry["first_detector"]
    for i in range(g.nx):
        for j in range(g.ny):
            d = res.detectors[first + i * g.ny + j]
            assert d["name"] == f"{g.name}/{i}/{j}"
            assert g.E_pol[i, j] == d["E_pol"] and g.E_pol_err[i, j] == d["E_pol_err"]
            assert g.E_scalar[i, j] == d["E_scalar"] and g.dE_err[i, j] == d["dE_err"]
            assert (g.x[i, j], g.y[i, j], g.z[i, j]) == tuple(d["position"])
    assert g.metrics["E_avg_pol"] == entry["E_avg_pol"]
    # The metrics follow from the arrays: E_min and E_max are the extreme points' means.
    assert g.metrics["E_min_pol"] == g.E_pol.min() and g.metrics["E_max_pol"] == g.E_pol.max()
    assert res.grid().name == g.name  # the only grid
    with pytest.raises(KeyError, match="no grid 'nowhere'"):
        res.grid("nowhere")


def test_to_pandas_has_a_row_per_detector(office):
    res, _ = office
    df = res.to_pandas()
    assert len(df) == len(res.detectors)
    assert list(df["name"]) == [d["name"] for d in res.detectors]
    for column in ("E_pol", "E_pol_err", "E_scalar", "dE", "rel_diff", "x", "y", "z", "R", "grid", "i", "j"):
        assert column in df.columns, column
    assert np.array_equal(df["E_pol"].to_numpy(), np.array([d["E_pol"] for d in res.detectors]))
    grid_rows = df[df["grid"] == res.grids[0]["name"]]
    assert len(grid_rows) == res.grids[0]["nx"] * res.grids[0]["ny"]


def test_the_csv_beside_the_json_has_every_detector_and_unit(office):
    res, out = office
    csv_path = out.with_suffix(".csv")
    assert csv_path.exists()
    rows = list(csv.DictReader(open(csv_path, encoding="utf-8")))
    assert len(rows) == len(res.detectors)
    header = rows[0].keys()
    for column in ("detector", "type", "x (m)", "E_pol (lx)", "E_pol_err (lx)", "E_scalar (lx)",
                   "dE (lx)", "rel_diff (1)", "rel_diff_err (1)", "R (1)", "FOM (1/s)"):
        assert column in header, column
    for row, d in zip(rows, res.detectors):
        assert row["detector"] == d["name"]
        # Written in full: the same doubles as the JSON.
        assert float(row["E_pol (lx)"]) == d["E_pol"]
        assert float(row["dE_err (lx)"]) == d["dE_err"]
    grid_rows = [r for r in rows if r["type"] == "grid"]
    assert len(grid_rows) == res.grids[0]["nx"] * res.grids[0]["ny"]
    assert grid_rows[1]["grid"] == res.grids[0]["name"] and grid_rows[1]["j"] == "1"
    # The Python run's table is the same but for the clock's FOM.
    mine = list(csv.DictReader(io.StringIO(res.to_csv())))
    assert [{k: v for k, v in r.items() if k != "FOM (1/s)"} for r in mine] == [
        {k: v for k, v in r.items() if k != "FOM (1/s)"} for r in rows
    ]


def test_to_json_is_the_document(office, tmp_path):
    res, _ = office
    path = tmp_path / "again.json"
    text = res.to_json(path)
    assert path.read_text() == text
    import json

    assert json.loads(text) == res.data
    assert "E_pol" in str(res) or "E (lx)" in str(res)


def test_a_scalar_run_has_no_polarized_arrays(source_dir):
    res = stokeslux.Scene.load("examples/office/office.yaml").run(
        histories=1024, seed=1, polarization="off")
    g = res.grid()
    assert g.E_pol is None and g.E_scalar is not None
    assert "E_pol" not in res.detectors[0]


def test_camera_arrays_are_the_images_pixels(source_dir):
    scene = stokeslux.Scene.load("examples/cameras/paper_room_corner.yaml")
    scene.set("detectors.0.width", 16).set("detectors.0.height", 12).set("detectors.0.samples", 4)
    res = scene.run()
    c = res.camera("corner")
    entry = res.cameras[0]
    assert (c.width, c.height) == (16, 12)
    for key in ("S0", "S1", "S2", "S3", "L_scalar", "dL", "S0_err", "dL_err"):
        assert c[key].shape == (12, 16), key
    centre = entry["centre"]
    y, x = centre["y"], centre["x"]
    assert c.S0[y, x] == centre["S0"] and c.S0_err[y, x] == centre["S0_err"]
    assert c.S2[y, x] == centre["S2"] and c.L_scalar[y, x] == centre["L_scalar"]
    assert c.S0.mean() == pytest.approx(entry["mean_luminance"], rel=1e-12)
    assert np.allclose(c.dL, c.S0 - c.L_scalar, rtol=1e-9, atol=1e-9 * c.S0.max())
    assert c.dolp.shape == (12, 16) and 0 <= c.dolp.min() and c.dolp.max() <= 1 + 1e-12
    assert res.camera().name == "corner"
    with pytest.raises(KeyError, match="no camera 'nowhere'"):
        res.camera("nowhere")
