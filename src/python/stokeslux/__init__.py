"""stokeslux: polarized lighting calculations by Monte Carlo local estimates.

    import stokeslux
    scene = stokeslux.Scene.load("examples/paper_room.yaml")
    scene.set("materials.wall.specular_fraction", 0.6)
    res = scene.run(histories=200_000, seed=1, progress=True)
    print(res)                      # the console table of `stokeslux run`
    df = res.to_pandas()            # a row per detector, every quantity and its error

docs/python.md has the whole interface.
"""

from stokeslux._stokeslux import InputError, NonFiniteScore, __version__
from stokeslux.optics import (
    Fresnel,
    FresnelTransmission,
    aolp,
    brewster_angle,
    change_frame,
    circular,
    depolarizer,
    dolp,
    dop,
    fresnel,
    fresnel_transmission,
    linear,
    linear_diattenuator,
    linear_polarizer,
    linear_retarder,
    rotator,
    unpolarized,
)
from stokeslux.results import Camera, Grid, Results
from stokeslux.scene import Scene

__all__ = [
    "InputError",
    "NonFiniteScore",
    "__version__",
    "Scene",
    "Results",
    "Grid",
    "Camera",
    "Fresnel",
    "FresnelTransmission",
    "fresnel",
    "fresnel_transmission",
    "brewster_angle",
    "rotator",
    "linear_polarizer",
    "linear_diattenuator",
    "linear_retarder",
    "depolarizer",
    "change_frame",
    "unpolarized",
    "linear",
    "circular",
    "dop",
    "dolp",
    "aolp",
]
