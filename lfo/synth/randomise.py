"""The domain randomisation of a randomised set: every draw of one image that the recogniser
must learn to ignore (camera, lights, background, clutter, skin, sleeve, object look, sensor
effects, which hand, the other hand in view).

The ranges are data (``randomisation`` in ``lfo/data/synth_sets.yaml``). The draws come from
their own random stream, so a set's other parameters are those of the same image unrandomised.
"""

from __future__ import annotations

import colorsys
import math
from dataclasses import dataclass
from functools import lru_cache

from grasp_map.taxonomy import default_taxonomy
from lfo.synth.textures import NAMES as TEXTURES
from lfo_base.yamlio import load_package_yaml

CLUTTER_KINDS = ("box", "sphere", "cylinder", "capsule", "ellipsoid")


@dataclass(frozen=True)
class Light:
    """A directional light: where it comes from (deg), its strength and colour."""

    azimuth_deg: float
    elevation_deg: float
    diffuse: float
    rgb: tuple[float, float, float]


@dataclass(frozen=True)
class Clutter:
    """A thing in the background, placed in the camera's frame around the look-at point (m):
    ``offset`` = (beyond it, to the right, up); ``size`` its MuJoCo half sizes (m)."""

    kind: str
    offset: tuple[float, float, float]
    size: tuple[float, float, float]
    rgb: tuple[float, float, float]
    texture: str


@dataclass(frozen=True)
class OtherHand:
    """The demonstrator's other hand in view beside the grasping one: the MyoHand in a posture
    of its own, rendered with the camera's look-at point moved ``beside`` to the grasping
    hand's left and ``up`` up (fractions of the half width the view shows at the look-at
    point), then mirrored (a left hand, on the left) and drawn behind the
    grasping hand and the object. Its posture is ``closure`` of the way (0 open, 1 closed)
    from the open to the closed posture of the hand map's ``grasp``."""

    beside: float
    up: float
    grasp: str
    closure: float


@dataclass(frozen=True)
class Randomised:
    """Everything a randomised set draws on top of :class:`lfo.synth.sets.ImageParams`."""

    fov_deg: float
    roll_deg: float
    distance_scale: float
    head_jitter: tuple[float, float, float]  # m, added to the look-at point
    lights: tuple[Light, ...]
    shadows: bool
    ambient: float
    backdrop_repeat: float
    table_rgb: tuple[float, float, float] | None  # None: no tabletop in view
    table_texture: str
    table_drop: float  # m below the lowest point of hand and object
    clutter: tuple[Clutter, ...]
    skin_jitter: tuple[float, float, float]
    skin_texture: str
    sleeve_rgb: tuple[float, float, float] | None
    object_colours: dict[str, tuple[float, float, float]] | None  # part role -> rgb; None: the look's
    object_textures: dict[str, str] | None
    object_scale: float
    blur_px: float  # motion blur length at 128 px (0: none)
    blur_angle_deg: float
    exposure: float  # 8-bit level the 95th-percentile brightness is scaled to (auto-exposure; 0: off)
    noise_std: float  # 8-bit levels (0: none)
    jpeg_quality: int  # 0: no compression
    occluder: tuple[float, ...] | None  # (x0, y0, x1, y1) as image fractions, then rgb
    left: bool  # mirrored: a left hand
    noise_seed: int  # the sensor noise's own seed, so the image is the same whatever its split
    other_hand: OtherHand | None = None


@lru_cache(maxsize=1)
def ranges() -> dict:
    return load_package_yaml("lfo", "synth_sets.yaml")["randomisation"]


def kelvin_rgb(kelvin: float) -> tuple[float, float, float]:
    """The rgb (max 1) of a black body at ``kelvin`` (1000-40000 K), from Tanner Helland's fit
    of the CIE 1964 colour-matching data."""
    t = kelvin / 100.0
    red = 1.0 if t <= 66 else 1.292936186 * (t - 60) ** -0.1332047592
    green = 0.390081579 * math.log(t) - 0.631841444 if t <= 66 else 1.129890861 * (t - 60) ** -0.0755148492
    blue = 1.0 if t >= 66 else (0.0 if t <= 19 else 0.543206789 * math.log(t - 10) - 1.196254089)
    return tuple(min(1.0, max(0.0, c)) for c in (red, green, blue))


def _uniform(rng, bounds) -> float:
    return float(rng.uniform(*bounds))


def _colour(rng) -> tuple[float, float, float]:
    h, s, v = rng.uniform(0, 1), rng.uniform(0.0, 0.9), rng.uniform(0.15, 0.95)
    return tuple(float(c) for c in colorsys.hsv_to_rgb(h, s, v))


def _lights(rng, r: dict) -> tuple[Light, ...]:
    count = int(rng.integers(r["count"][0], r["count"][1] + 1))
    return tuple(
        Light(_uniform(rng, r["azimuth"]), _uniform(rng, r["elevation"]), _uniform(rng, r["diffuse"]), kelvin_rgb(_uniform(rng, r["kelvin"])))
        for _ in range(count)
    )


def _clutter(rng, r: dict) -> tuple[Clutter, ...]:
    out = []
    for _ in range(int(rng.integers(r["count"][0], r["count"][1] + 1))):
        offset = (_uniform(rng, r["beyond"]), _uniform(rng, r["right"]), _uniform(rng, r["up"]))
        size = tuple(_uniform(rng, r["size"]) for _ in range(3))
        out.append(Clutter(str(rng.choice(CLUTTER_KINDS)), offset, size, _colour(rng), str(rng.choice(TEXTURES))))
    return tuple(out)


def _object_look(rng, r: dict, roles: tuple[str, ...]):
    colours = {role: _colour(rng) for role in roles} if rng.random() < r["recolour"] else None
    textures = {role: str(rng.choice(TEXTURES)) for role in roles} if rng.random() < r["retexture"] else None
    return colours, textures, float(rng.choice(r["scales"]))


def _other_hand(rng, r: dict) -> OtherHand | None:
    if rng.random() >= r["p"]:
        return None
    grasp = str(rng.choice(list(default_taxonomy().ids)))
    return OtherHand(_uniform(rng, r["beside"]), _uniform(rng, r["up"]), grasp, _uniform(rng, r["closure"]))


def sample_randomised(rng, roles: tuple[str, ...]) -> Randomised:
    """One image's draws from the numpy Generator ``rng``; ``roles`` are the object's part roles."""
    r = ranges()
    cam, lights, table, blur, jpeg, occ = r["camera"], r["lights"], r["table"], r["blur"], r["jpeg"], r["occluder"]
    colours, textures, scale = _object_look(rng, r["object"], roles)
    occluder = None
    if rng.random() < occ["p"]:
        w, h = _uniform(rng, occ["size"]), _uniform(rng, occ["size"])
        x0, y0 = float(rng.uniform(0, 1 - w)), float(rng.uniform(0, 1 - h))
        occluder = (x0, y0, x0 + w, y0 + h, *_colour(rng))
    return Randomised(
        fov_deg=_uniform(rng, cam["fov_deg"]),
        roll_deg=_uniform(rng, cam["roll_deg"]),
        distance_scale=_uniform(rng, cam["distance_scale"]),
        head_jitter=tuple(float(v) for v in rng.normal(0, cam["head_jitter"], 3)),
        lights=_lights(rng, lights),
        shadows=bool(rng.random() < lights["shadows"]),
        ambient=_uniform(rng, lights["ambient"]),
        backdrop_repeat=_uniform(rng, r["backdrop"]["repeat"]),
        table_rgb=_colour(rng) if rng.random() < table["p"] else None,
        table_texture=str(rng.choice(TEXTURES)),
        table_drop=_uniform(rng, table["drop"]),
        clutter=_clutter(rng, r["clutter"]),
        skin_jitter=tuple(float(v) for v in rng.normal(0, r["skin"]["tone_jitter"], 3)),
        skin_texture=str(rng.choice(("noise", "grain"))) if rng.random() < r["skin"]["textured"] else "plain",
        sleeve_rgb=_colour(rng) if rng.random() < r["sleeve"]["p"] else None,
        object_colours=colours,
        object_textures=textures,
        object_scale=scale,
        blur_px=_uniform(rng, blur["length_px"]) if rng.random() < blur["p"] else 0.0,
        blur_angle_deg=float(rng.uniform(0, 180)),
        exposure=_uniform(rng, r["exposure"]["level"]),
        noise_std=_uniform(rng, r["noise"]["std"]) if rng.random() < r["noise"]["p"] else 0.0,
        jpeg_quality=int(rng.integers(jpeg["quality"][0], jpeg["quality"][1] + 1)) if rng.random() < jpeg["p"] else 0,
        occluder=occluder,
        left=bool(rng.random() < r["left_hand"]),
        noise_seed=int(rng.integers(2**32)),  # drawn after the draws above: they are as before it
        other_hand=_other_hand(rng, r["other_hand"]),  # and so are they with the other hand after them
    )
