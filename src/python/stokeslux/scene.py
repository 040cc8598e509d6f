"""A scene file, read and checked by the engine, and its runs."""

import json
import math
import numbers
import os
import warnings

from stokeslux import _stokeslux
from stokeslux._stokeslux import InputError
from stokeslux.results import Results

_MAX_WHOLE = 2**53
# The scene format's nesting limit (YAML nested deeper is refused by the loader too).
_MAX_DEPTH = 499


def _yaml_text(value):
    """A Python value as the YAML text `--set KEY=VALUE` takes."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value  # YAML text, as on the command line
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        # repr round-trips; YAML spells the non-finite ones so (and the scene refuses them).
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    return json.dumps(value, default=_plain)


def _plain(value):
    """numpy scalars and arrays (and other sequences) as plain Python for json.dumps."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, (set, frozenset, tuple)):
        return list(value)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"{type(value).__name__} has no place in a scene")


def _whole(what, value, lo, hi):
    """A whole number in [lo, hi] (Python's or numpy's ints, or floats such as 1e6)."""
    bound = "2^53" if hi == _MAX_WHOLE else str(hi)
    ok = not isinstance(value, bool) and isinstance(value, numbers.Real)
    ok = ok and math.isfinite(value) and float(value).is_integer() and lo <= value <= hi
    if not ok:
        raise InputError(f"run: {what} must be a whole number from {lo} to {bound}, got {value!r}")
    return int(value)


class Scene:
    """A scene read from a file or a dict, with the command line's checks and messages.

    Every bad input raises InputError with the message `stokeslux run` prints:
    FILE:LINE:COLUMN: key.path: what is wrong.
    """

    def __init__(self, source, name, overrides, text):
        self._source = source  # a file's path, or None for text
        self._name = name
        self._text = text
        self._overrides = list(overrides)
        self._loaded = self._load(self._overrides)
        for w in self._loaded.warnings:
            warnings.warn(w, stacklevel=3)

    @classmethod
    def load(cls, path):
        """Reads and checks a scene file (YAML); relative file names start at its folder."""
        path = os.fspath(path)
        return cls(path, path, [], None)

    @classmethod
    def from_dict(cls, d, base_dir=None):
        """A scene from a dict of the scene file's structure (lists and dicts of numbers and
        strings; numpy values are fine). Files it names (meshes, photometric files) are found
        from `base_dir` (default: the working folder). Messages name it `<dict>`, with the
        line and column in its JSON text (json.dumps(d, indent=2))."""
        if not isinstance(d, dict):
            raise InputError(f"<dict>: a scene is a dict, got {type(d).__name__}")
        # The scene file's nesting limit, checked without recursion (json.dumps of a dict
        # nested 10^5 deep raises RecursionError).
        stack = [(d, 1)]
        while stack:
            node, depth = stack.pop()
            if depth > _MAX_DEPTH:
                raise InputError(f"<dict>: nested more than {_MAX_DEPTH} levels deep")
            children = node.values() if isinstance(node, dict) else node
            stack.extend((c, depth + 1) for c in children if isinstance(c, (dict, list, tuple)))
        try:
            text = json.dumps(d, indent=2, default=_plain, allow_nan=True)
        except (TypeError, ValueError, RecursionError) as e:
            raise InputError(f"<dict>: {e}") from None
        name = "<dict>" if base_dir is None else os.path.join(os.fspath(base_dir), "<dict>")
        return cls(None, name, [], text)

    def _load(self, overrides):
        if self._source is not None:
            loaded = _stokeslux.load_scene(self._source, overrides)
        else:
            loaded = _stokeslux.load_scene_text(self._text, self._name, overrides)
        return loaded

    def set(self, key, value):
        """Overrides one key, as `--set KEY=VALUE` does: a dotted path (list entries by
        index: "surfaces.0.facing"), the value a Python value or YAML text. The scene is
        checked again at once; a bad value raises InputError and leaves the scene as it
        was. Returns the scene."""
        if not isinstance(key, str) or not key:
            raise InputError(f"set: the key must be a dotted path such as materials.wall.ior, got {key!r}")
        o = self._overrides + [(key, _yaml_text(value), "set")]
        self._loaded = self._load(o)
        self._overrides = o
        for w in self._loaded.warnings:
            warnings.warn(w, stacklevel=2)
        return self

    @property
    def path(self):
        """The scene file's path (None for a scene from a dict)."""
        return self._source

    @property
    def overrides(self):
        """The set() calls so far, as "KEY=VALUE" texts."""
        return [f"{k}={v}" for k, v, _ in self._overrides]

    @property
    def detectors(self):
        """The detectors' names in the results' order (grid points as GRID/i/j)."""
        return list(self._loaded.detector_names)

    @property
    def grids(self):
        return list(self._loaded.grid_names)

    @property
    def materials(self):
        return list(self._loaded.material_names)

    @property
    def warnings(self):
        return list(self._loaded.warnings)

    @property
    def settings(self):
        """The simulation block as read (histories, seed, estimator, polarization)."""
        s = self._loaded
        return {
            "histories": s.histories,
            "seed": s.seed,
            "estimator": s.estimator,
            "polarization": s.polarization,
        }

    def __repr__(self):
        what = self._source if self._source is not None else self._name
        sets = "".join(f", set {o}" for o in self.overrides)
        return f"<stokeslux.Scene {what}: {len(self.detectors)} detectors{sets}>"

    def run(
        self,
        histories=None,
        seed=None,
        threads=None,
        estimator=None,
        target_rel_error=None,
        time_limit=None,
        polarization=None,
        progress=False,
    ):
        """Runs the scene and returns its Results: those of `stokeslux run` with the same
        settings, bit for bit, for the same seed.

        histories, seed: as --histories and --seed (whole numbers up to 2^53; default the
        scene's). threads: worker threads (default every core; the numbers do not depend on
        it). estimator ("local", "complete", "backward", "direct", "auto"), target_rel_error,
        time_limit (s) and polarization ("on", "off", "both") set the simulation block's
        keys. progress=True shows the progress line on stderr.

        The GIL is released while histories are traced. Ctrl-C (KeyboardInterrupt) stops
        the run at the next chunk of histories and returns the results so far, marked
        interrupted (res.interrupted, stop_reason "interrupted"); before the first chunk is
        done it raises KeyboardInterrupt.
        """
        extra = []
        for key, value in (
            ("estimator", estimator),
            ("target_rel_error", target_rel_error),
            ("time_limit", time_limit),
            ("polarization", polarization),
        ):
            if value is not None:
                extra.append((f"simulation.{key}", _yaml_text(value), "run"))
        loaded = self._load(self._overrides + extra) if extra else self._loaded
        h = 0 if histories is None else _whole("histories", histories, 1, _MAX_WHOLE)
        s = -1 if seed is None else _whole("seed", seed, 0, _MAX_WHOLE)
        t = 0 if threads is None else _whole("threads", threads, 1, 4096)
        path = self._source if self._source is not None else self._name
        raw = _stokeslux.run(loaded, h, s, t, bool(progress), path)
        res = Results(raw)
        for w in raw["warnings"]:
            warnings.warn(w, stacklevel=2)
        if res.interrupted:
            warnings.warn(
                f"interrupted after {res.histories} histories: the results so far",
                stacklevel=2,
            )
        return res
