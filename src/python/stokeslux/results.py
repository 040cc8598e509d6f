"""A run's results: the JSON of `stokeslux run --out`, as Python values and tables."""

import json

import numpy as np

# The per-point quantities a grid's arrays are made of, where the run computed them.
_LISTS = ("position", "normal", "direction")


def _named(entries, kind, name):
    """The entry called `name` of a JSON list (grids, cameras); the only one if name is None."""
    if name is None:
        if len(entries) != 1:
            names = ", ".join(e["name"] for e in entries)
            raise KeyError(f"the run has {len(entries)} {kind}s: name one ({names})")
        return entries[0]
    for e in entries:
        if e["name"] == name:
            return e
    names = ", ".join(e["name"] for e in entries) or "none"
    raise KeyError(f"no {kind} {name!r} (the {kind}s: {names})")


class _Arrays:
    """Named numpy arrays, as items and as attributes; those of `_OPTIONAL` that a run did
    not compute (polarized or scalar transport off) read as None."""

    _KIND = "result"
    _OPTIONAL = ()

    def keys(self):
        """The names of the arrays."""
        return list(self._arrays)

    def __getitem__(self, key):
        return self._arrays[key]

    def __contains__(self, key):
        return key in self._arrays

    def __getattr__(self, key):
        if key.startswith("_"):
            raise AttributeError(key)
        arrays = self.__dict__.get("_arrays", {})
        if key in arrays:
            return arrays[key]
        if key.removesuffix("_err") in self._OPTIONAL:
            return None
        name = self.__dict__.get("name")
        raise AttributeError(f"{self._KIND} {name!r} has no {key!r} (it has {', '.join(arrays)})")


class Grid(_Arrays):
    """A calculation grid's results as numpy arrays of shape (nx, ny): [i, j] is the point
    at corner + (i + 0.5) / nx u + (j + 0.5) / ny v, named GRID/i/j.

    g.E_pol, g.E_pol_err, g.E_scalar, g.E_scalar_err, g.dE, g.dE_err (None where the run
    did not compute them), g["rel_diff"] and any other per-point quantity of the JSON,
    g.x, g.y, g.z (m), and g.metrics: the grid's JSON entry (E_avg_pol, E_min_pol, U0_pol
    and their errors, ..., and the daylight factors under a sky)."""

    _KIND = "grid"
    _OPTIONAL = ("E_pol", "E_scalar", "dE", "rel_diff")

    def __init__(self, entry, points):
        self.name = entry["name"]
        self.nx, self.ny = entry["nx"], entry["ny"]
        self.corner, self.u, self.v = entry["corner"], entry["u"], entry["v"]
        self.metrics = dict(entry)
        self._arrays = {}
        shape = (self.nx, self.ny)
        keys = [k for k, v in points[0].items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        for key in keys:
            self._arrays[key] = np.array([p[key] for p in points], dtype=float).reshape(shape)
        pos = np.array([p["position"] for p in points], dtype=float).reshape(shape + (3,))
        self._arrays["x"], self._arrays["y"], self._arrays["z"] = pos[..., 0], pos[..., 1], pos[..., 2]

    def __repr__(self):
        return f"<stokeslux.Grid {self.name}: {self.nx} x {self.ny} points>"


class Camera(_Arrays):
    """A camera's image as numpy arrays of shape (height, width), rows from the top (as in
    its EXR): c.S0 ... c.S3 (the Stokes vector of the luminance arriving at each pixel,
    cd/m^2, in the frame x = the image's right, y = its up), c.L_scalar (polarization-
    blind, on the same paths), c.dL = S0 - L_scalar, each with its _err (None where the run
    did not compute it); c.dolp and c.aolp (degrees from the image's right towards its
    up) derived from the means; c.settings, the camera's JSON entry."""

    _KIND = "camera"
    _OPTIONAL = ("S0", "S1", "S2", "S3", "L_scalar", "dL")

    def __init__(self, entry, planes):
        self.name = entry["name"]
        self.width, self.height = entry["width"], entry["height"]
        self.settings = dict(entry)
        self._arrays = dict(planes)

    @property
    def dolp(self):
        """Degree of linear polarization per pixel (0 where S0 is 0)."""
        if "S0" not in self._arrays:
            return None
        s0 = self._arrays["S0"]
        lin = np.hypot(self._arrays["S1"], self._arrays["S2"])
        return np.divide(lin, s0, out=np.zeros_like(s0), where=s0 > 0)

    @property
    def aolp(self):
        """Angle of linear polarization per pixel, degrees (-90 to 90)."""
        if "S0" not in self._arrays:
            return None
        return np.degrees(0.5 * np.arctan2(self._arrays["S2"], self._arrays["S1"]))

    def __repr__(self):
        return f"<stokeslux.Camera {self.name}: {self.width} x {self.height} pixels>"


class Results:
    """What a run produced. res.data is the whole JSON (every field docs/results.md
    describes); res.detectors its detectors (grid points included, as GRID/i/j), each a dict
    with every JSON field; str(res) the console table."""

    def __init__(self, raw):
        self._json = raw["json"]
        self._csv = raw["csv"]
        self.table = raw["table"]
        self.checks_table = raw["checks"]
        self.warnings = list(raw["warnings"])
        self.data = json.loads(self._json)
        self._camera_planes = raw.get("cameras", {})

    # The run
    @property
    def histories(self):
        return self.data["histories"]

    @property
    def seconds(self):
        return self.data["seconds"]

    @property
    def seed(self):
        return self.data["seed"]

    @property
    def estimator(self):
        return self.data["estimator"]

    @property
    def sampler(self):
        """random, or rqmc (errors from the randomizations' means)."""
        return self.data["sampler"]

    @property
    def stop_reason(self):
        """histories, target, time_limit, unscored or interrupted."""
        return self.data["stop_reason"]

    @property
    def interrupted(self):
        return self.data["stop_reason"] == "interrupted"

    # What it found
    @property
    def detectors(self):
        return self.data["detectors"]

    @property
    def grids(self):
        return self.data["grids"]

    @property
    def lights(self):
        return self.data["lights"]

    @property
    def glare(self):
        return self.data["glare"]

    @property
    def cameras(self):
        return self.data["cameras"]

    def __getitem__(self, name):
        """A detector's dict by its name."""
        for d in self.data["detectors"]:
            if d["name"] == name:
                return d
        raise KeyError(f"no detector {name!r}")

    def grid(self, name=None):
        """A grid's results as numpy arrays (Grid); the only grid when name is left out."""
        entry = _named(self.data["grids"], "grid", name)
        first = entry["first_detector"]
        points = self.data["detectors"][first : first + entry["nx"] * entry["ny"]]
        return Grid(entry, points)

    def camera(self, name=None):
        """A camera's image as numpy arrays (Camera); the only camera when name is left out."""
        entry = _named(self.data["cameras"], "camera", name)
        return Camera(entry, self._camera_planes[entry["name"]])

    def to_json(self, path=None):
        """The results JSON, as `run --out` writes it; written to `path` when given."""
        if path is not None:
            with open(path, "w", encoding="utf-8") as f:
                f.write(self._json)
        return self._json

    def to_csv(self, path=None):
        """The tidy table `run --out FILE.json` writes as FILE.csv: a row per detector, every
        quantity and its error in columns, units in the headings."""
        if path is not None:
            with open(path, "w", encoding="utf-8") as f:
                f.write(self._csv)
        return self._csv

    def to_pandas(self):
        """A pandas DataFrame with a row per detector (grid points included): name, x, y,
        z, the normal (or view direction), every quantity and its _err, R, FOM, grid, i, j
        for grid points, E_by_light_K for each light, and the checks as checks_KEY."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - pandas is in the setup
            raise ImportError("to_pandas() needs pandas (Debian: python3-pandas)") from e
        grid_of = {}
        for g in self.data["grids"]:
            for k in range(g["nx"] * g["ny"]):
                grid_of[g["first_detector"] + k] = (g["name"], k // g["ny"], k % g["ny"])
        rows = []
        for index, d in enumerate(self.data["detectors"]):
            row = {"name": d["name"], "type": d.get("type", "illuminance")}
            g = grid_of.get(index)
            row["grid"], row["i"], row["j"] = g if g else (None, None, None)
            for key, value in d.items():
                if key in ("name", "type"):
                    continue
                if key in _LISTS:
                    prefix = "" if key == "position" else key + "_"
                    for axis, v in zip("xyz", value):
                        row[prefix + axis] = v
                elif key in ("E_by_light", "E_by_light_err", "E_direct_by_light"):
                    for k, v in enumerate(value):
                        row[f"{key}_{k}"] = v
                elif key == "checks":
                    for ck, cv in value.items():
                        if isinstance(cv, dict):
                            for sk, sv in cv.items():
                                row[f"checks_{ck}_{sk}"] = sv
                        else:
                            row[f"checks_{ck}"] = cv
                else:
                    row[key] = value
            rows.append(row)
        return pd.DataFrame(rows)

    def __str__(self):
        return self.table

    def __repr__(self):
        return (
            f"<stokeslux.Results {len(self.detectors)} detectors, {self.histories} histories, "
            f"{self.estimator}, stop_reason {self.stop_reason}>"
        )
