#!/usr/bin/python3
"""Pictures of a stokeslux camera, from the planes a run writes beside its OpenEXR image
(`run --out FILE.json` renders each camera NAME to FILE_NAME.exr and calls this tool with
a temporary FILE_NAME.npy).

The .npy holds 8 planes of height x width float32, rows from the top: S0, S1, S2, S3 (the
Stokes vector of the luminance in the camera's frame, x = image right, y = image up,
cd/m^2), L_scalar (the luminance without polarization), S0's standard error, and
dL = S0 - L_scalar on the same paths with its own standard error; a plane the run did
not compute is NaN. Writes, for PREFIX:

  PREFIX_luminance.png   false colour, logarithmic, colour bar in cd/m^2
  PREFIX_tonemapped.png  a viewable picture (exposure in the PNG's text metadata)
  PREFIX_dolp.png        degree of linear polarization 0..1, colour bar
  PREFIX_aolp.png        angle of linear polarization as hue (from the image's right,
                         counter-clockwise), masked where DoLP < 0.02, with a colour wheel
  PREFIX_rel_diff.png    (L_pol - L_scalar) / L_scalar in %, diverging, grey where the
                         paired difference is below two of its standard errors

usage: plot_camera.py PLANES.npy PREFIX [TITLE]
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_file import replace_atomically  # noqa: E402

DOLP_MASK = 0.02


def save(fig, path):
    replace_atomically(path, lambda tmp: fig.savefig(tmp, dpi=110))
    plt.close(fig)


def figure(width, height):
    """A figure whose image area keeps the camera's aspect, with room for a colour bar."""
    scale = 6.0 / max(width, height)
    return plt.subplots(figsize=(width * scale + 1.8, height * scale + 0.8))


def show(ax, image, title, **kw):
    im = ax.imshow(image, interpolation="nearest", **kw)
    ax.set_title(title)
    ax.set_xticks([])
    ax.set_yticks([])
    return im


def luminance_picture(s0, title, path):
    positive = s0[np.isfinite(s0) & (s0 > 0)]
    fig, ax = figure(s0.shape[1], s0.shape[0])
    if positive.size:
        hi = float(np.max(positive))
        lo = max(float(np.min(positive)), hi * 1e-4)
        norm = mcolors.LogNorm(vmin=lo, vmax=hi)
        # Below the scale's bottom (no light at all included): its darkest colour.
        shown = np.where(np.isfinite(s0), np.clip(s0, lo, hi), lo)
        im = show(ax, shown, title, cmap="inferno", norm=norm)
        fig.colorbar(im, ax=ax, label="luminance (cd/m$^2$)")
    else:
        show(ax, np.zeros_like(s0), title + " (no light)", cmap="gray")
    save(fig, path)


def tonemapped_picture(s0, path):
    """Reinhard's global operator at an exposure that maps the log-average luminance to
    middle grey, gamma 2.2; the exposure goes into the PNG's metadata."""
    finite = np.where(np.isfinite(s0) & (s0 > 0), s0, 0.0)
    positive = finite[finite > 0]
    key = float(np.exp(np.mean(np.log(positive)))) if positive.size else 1.0
    exposure = 0.18 / key
    x = finite * exposure
    mapped = (x / (1 + x)) ** (1 / 2.2)
    rgb = np.repeat(mapped[:, :, None], 3, axis=2)
    replace_atomically(path, lambda tmp: plt.imsave(
        tmp, np.clip(rgb, 0, 1), format="png",
        metadata={"Software": "stokeslux",
                  "Comment": f"exposure {exposure:.6g} per cd/m^2 (Reinhard, gamma 2.2); "
                             f"log-average luminance {key:.6g} cd/m^2"}))


def dolp_picture(dolp, title, path):
    fig, ax = figure(dolp.shape[1], dolp.shape[0])
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.6")  # no light: no polarization to speak of
    im = show(ax, dolp, title, cmap=cmap, vmin=0, vmax=1)
    fig.colorbar(im, ax=ax, label="degree of linear polarization")
    save(fig, path)


def aolp_picture(aolp, dolp, title, path):
    """Hue: the angle (0..180 degrees, from the image's right counter-clockwise), masked
    grey where the light is (nearly) unpolarized; a colour wheel in the corner."""
    hue = (aolp % 180.0) / 180.0
    hsv = np.stack([np.nan_to_num(hue), np.ones_like(hue), np.ones_like(hue)], axis=2)
    rgb = mcolors.hsv_to_rgb(hsv)
    masked = ~(np.isfinite(dolp) & (dolp >= DOLP_MASK))
    rgb[masked] = 0.5
    fig, ax = figure(aolp.shape[1], aolp.shape[0])
    show(ax, rgb, title)
    # The wheel: a line at each angle in its hue (a line at angle a and a + 180 alike).
    wheel = fig.add_axes([0.82, 0.1, 0.16, 0.16 * fig.get_figwidth() / fig.get_figheight()],
                         projection="polar")
    for a in np.linspace(0, 180, 37)[:-1]:
        c = mcolors.hsv_to_rgb([a / 180.0, 1, 1])
        for b in (a, a + 180):
            wheel.plot([math.radians(b)] * 2, [0, 1], color=c, linewidth=3)
    wheel.set_yticks([])
    wheel.set_xticks(np.radians([0, 45, 90, 135]))
    wheel.set_xticklabels(["0", "45", "90", "135"], fontsize=7)
    wheel.set_title("AoLP (deg)", fontsize=8)
    save(fig, path)


def rel_diff_picture(scalar, dl, dl_err, title, path):
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = 100 * dl / scalar
        small = ~(np.abs(dl) >= 2 * dl_err)
    rel = np.where(np.isfinite(rel), rel, np.nan)
    # The scale: the 99th percentile of the significant differences (a few noisy pixels
    # would otherwise flatten the rest).
    significant = np.abs(rel[~small & np.isfinite(rel)])
    lim = float(np.percentile(significant, 99)) if significant.size else 1.0
    lim = lim if lim > 0 else 1.0
    cmap = plt.get_cmap("RdBu_r").copy()
    cmap.set_bad("0.6")
    fig, ax = figure(scalar.shape[1], scalar.shape[0])
    im = show(ax, np.where(small, np.nan, rel), title, cmap=cmap, vmin=-lim, vmax=lim)
    fig.colorbar(im, ax=ax, label="(L$_{pol}$ - L$_{scalar}$) / L$_{scalar}$ (%)")
    save(fig, path)


def main(argv):
    if len(argv) not in (2, 3) or argv[0].startswith("-"):
        sys.exit(__doc__)
    planes = np.load(argv[0])
    prefix = argv[1]
    name = argv[2] if len(argv) == 3 else os.path.basename(prefix)
    s0, s1, s2, s3, scalar, s0_err, dl, dl_err = planes
    polarized = np.any(np.isfinite(s0))
    lum = s0 if polarized else scalar
    luminance_picture(lum, f"{name}: luminance", prefix + "_luminance.png")
    tonemapped_picture(lum, prefix + "_tonemapped.png")
    if polarized:
        with np.errstate(divide="ignore", invalid="ignore"):
            dolp = np.where(s0 > 0, np.hypot(s1, s2) / s0, np.nan)
        aolp = 0.5 * np.degrees(np.arctan2(s2, s1))
        dolp_picture(np.clip(dolp, 0, 1), f"{name}: degree of linear polarization",
                     prefix + "_dolp.png")
        aolp_picture(aolp, dolp, f"{name}: angle of linear polarization", prefix + "_aolp.png")
        if np.any(np.isfinite(dl)):
            rel_diff_picture(scalar, dl, dl_err, f"{name}: polarization's effect on luminance",
                             prefix + "_rel_diff.png")


if __name__ == "__main__":
    main(sys.argv[1:])
