"""The synthetic sets, the images they hold, and every random parameter of each image.

Each image is identified by (set, object, grasp type, index). Its parameters come from a
random generator seeded by the run seed and a hash of that identity, so an image is the
same whatever the number of workers, the order of rendering or an interrupted run.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

from lfo_base.errors import InputError, NotFoundError, ValidationError
from lfo_base.yamlio import load_package_yaml

if TYPE_CHECKING:  # numpy comes with it: ``lfo --help`` builds its parser from this module
    from lfo.synth.randomise import Randomised

SET_NAMES = ("ycb", "ycb-varied", "ycb-mimic", "mimed-train", "mimed-test", "no-hand", "no-hand-empty")
BACKDROP_TEXTURES = ("plain", "plain", "noise", "grain")
# Skin tones (rgb) from light to dark; each image mixes two neighbours.
SKIN_TONES = ((0.96, 0.80, 0.69), (0.89, 0.68, 0.54), (0.78, 0.57, 0.44), (0.60, 0.42, 0.30), (0.40, 0.27, 0.19))


@dataclass(frozen=True)
class SetSpec:
    name: str
    object: bool
    look: str
    lighting: dict
    splits: dict[str, float]
    exclude_objects: tuple[str, ...] = ()
    exclude_grasps: tuple[str, ...] = ()
    min_grasp_types: int = 1
    randomise: bool = False  # every image also draws a :class:`Randomised`
    hand: bool = True  # False: the scene without the hand (what a no-hand check learns from)


@dataclass(frozen=True)
class Look:
    colours: dict[str, tuple[float, float, float]]
    textures: dict[str, str]
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class ImageParams:
    """Everything random about one image (angles in rad unless named _deg, lengths in m)."""

    wrist: dict[str, float]
    finger_noise: dict[str, float]
    look: int
    cam_palm_side: float
    cam_down: float
    cam_yaw_deg: float
    cam_distance: float
    lookat_offset: tuple[float, float, float]
    light_azimuth_deg: float
    light_elevation_deg: float
    light_diffuse: float
    light_ambient: float
    light_tint: tuple[float, float, float]
    backdrop_rgb: tuple[float, float, float]
    backdrop_texture: str
    skin_rgb: tuple[float, float, float]
    randomised: Randomised | None = None  # a randomised set's further draws

    def flat(self) -> dict[str, float | str | int]:
        """One flat record for the manifest (tuples and dicts spread into named columns)."""
        out: dict[str, float | str | int] = {}
        for key, value in asdict(self).items():
            _spread(key, value, out)
        return out


def _spread(key: str, value, out: dict) -> None:
    """``value`` under ``key`` in ``out``, nested dicts and sequences as ``key.part`` columns."""
    if isinstance(value, dict):
        for k, v in value.items():
            _spread(f"{key}.{k}", v, out)
    elif isinstance(value, (tuple, list)):
        for i, v in enumerate(value):
            _spread(f"{key}.{i}", v, out)
    elif value is not None:
        out[key] = round(value, 6) if isinstance(value, float) else value


@dataclass(frozen=True)
class ImageItem:
    set: str
    object: str
    grasp: str
    label: str
    index: int
    split: str
    seed: int
    params: ImageParams = field(repr=False)

    @property
    def relpath(self) -> str:
        return f"{self.split}/{self.label}/{self.object}_{self.index:04d}.png"


@lru_cache(maxsize=1)
def _sets_data() -> dict:
    return load_package_yaml("lfo", "synth_sets.yaml")


def set_spec(name: str) -> SetSpec:
    data = _sets_data()
    if name not in data["sets"]:
        raise NotFoundError(f"unknown set {name!r} (known: {', '.join(SET_NAMES)})")
    raw = data["sets"][name]
    lighting = data["lighting"][raw["lighting"]]
    return SetSpec(
        name=name,
        object=bool(raw["object"]),
        look=raw["look"],
        lighting=lighting,
        splits=dict(raw["splits"]),
        exclude_objects=tuple(raw.get("exclude_objects", ())),
        exclude_grasps=tuple(raw.get("exclude_grasps", ())),
        min_grasp_types=int(raw.get("min_grasp_types", 1)),
        randomise=bool(raw.get("randomise", False)),
        hand=bool(raw.get("hand", True)),
    )


def _parse_look(entry: dict, source: str, key: str, where: str) -> Look:
    colours = {r: tuple(map(float, c)) for r, c in (entry.get("colours") or {}).items()}
    if any(len(c) != 3 or not all(0 <= v <= 1 for v in c) for c in colours.values()):
        raise ValidationError(source, key, f"{where}.colours", "colours must be rgb in [0, 1]")
    scale = tuple(float(v) for v in entry.get("scale", (1.0, 1.0, 1.0)))
    if len(scale) != 3 or not all(0.5 <= v <= 2.0 for v in scale):
        raise ValidationError(source, key, f"{where}.scale", "must be three factors in [0.5, 2]")
    return Look(colours, dict(entry.get("textures") or {}), scale)


@lru_cache(maxsize=1)
def looks() -> dict[str, dict[str, list[Look]]]:
    """Per object: {"ycb": [canonical look], "mimic": [other brands]}."""
    source = "lfo/data/looks.yaml"
    data = load_package_yaml("lfo", "looks.yaml")
    return {
        key: {
            "ycb": [_parse_look(raw["ycb"], source, key, "ycb")],
            "mimic": [_parse_look(m, source, key, f"mimic[{i}]") for i, m in enumerate(raw["mimic"])],
        }
        for key, raw in data["objects"].items()
    }


def parse_splits(text: str | None, default: dict[str, float]) -> dict[str, float]:
    """``"train=0.8,valid=0.2"`` -> {"train": 0.8, "valid": 0.2}; fractions must sum to 1."""
    if text is None:
        return dict(default)
    splits = {}
    for item in text.split(","):
        name, sep, value = item.partition("=")
        try:
            fraction = float(value)
        except ValueError:
            fraction = float("nan")
        if not sep or not name.strip() or not (0 < fraction <= 1):
            raise InputError(f"--splits: {item!r} is not NAME=FRACTION with a fraction in (0, 1]")
        if not name.strip().replace("-", "").replace("_", "").isalnum():
            raise InputError(f"--splits: split name {name.strip()!r} must be letters, digits, - or _")
        splits[name.strip()] = fraction
    if abs(sum(splits.values()) - 1.0) > 1e-6:
        raise InputError(f"--splits: fractions sum to {sum(splits.values()):.3f}, not 1")
    return splits


def pairs(spec: SetSpec, db, catalog) -> list[tuple[str, str]]:
    """(object, grasp) pairs of a set: the affordance support, less the set's exclusions."""
    out = []
    for key, entry in db.entries.items():
        if key in spec.exclude_objects or key not in catalog:
            continue
        grasps = [g for g in entry.support if g not in spec.exclude_grasps]
        if len(grasps) >= spec.min_grasp_types:
            out.extend((key, g) for g in grasps)
    return out


def _rng(seed: int, *names: str | int):
    """A numpy Generator for (seed, names); numpy is imported here so ``lfo --help`` stays fast."""
    import numpy as np

    key = zlib.crc32("/".join(map(str, names)).encode())
    return np.random.default_rng([seed, key])


def sample_params(spec: SetSpec, obj: str, grasp, hand_map, seed: int, index: int, roles: tuple[str, ...] = ()) -> ImageParams:
    """The random parameters of image ``index`` of (``obj``, ``grasp``) in ``spec``; ``roles``
    are the object's part roles, which a randomised set recolours."""
    from lfo.synth.randomise import sample_randomised

    rng = _rng(seed, spec.name, obj, grasp.grasp_type, index)
    wrist = {j: float(rng.uniform(lo, hi)) for j, (lo, hi) in grasp.wrist.items()}
    noise = {}
    for joint in hand_map.joints:
        if joint in grasp.wrist:
            continue
        std = grasp.variation.get(joint, hand_map.variation)
        noise[joint] = float(rng.normal(0.0, std)) if std > 0 else 0.0
    n_looks = len(looks()[obj][spec.look]) if obj in looks() else 1
    light = spec.lighting
    tone = rng.uniform(0, len(SKIN_TONES) - 1)
    low = int(math.floor(tone))
    high = min(low + 1, len(SKIN_TONES) - 1)
    skin = tuple(
        float((1 - (tone - low)) * a + (tone - low) * b + rng.normal(0, 0.015))
        for a, b in zip(SKIN_TONES[low], SKIN_TONES[high], strict=True)
    )
    hue, sat, val = rng.uniform(0, 1), rng.uniform(0.05, 0.35), rng.uniform(0.3, 0.8)
    return ImageParams(
        wrist=wrist,
        finger_noise=noise,
        look=int(rng.integers(n_looks)),
        cam_palm_side=float(rng.uniform(-0.7, 0.0)),
        cam_down=float(rng.uniform(1.0, 1.6)),
        cam_yaw_deg=float(rng.uniform(-20, 20)),
        cam_distance=float(rng.uniform(0.24, 0.32)),
        lookat_offset=tuple(float(v) for v in rng.normal(0, 0.012, 3)),
        light_azimuth_deg=float(rng.uniform(*light["azimuth"])),
        light_elevation_deg=float(rng.uniform(*light["elevation"])),
        light_diffuse=float(rng.uniform(*light["diffuse"])),
        light_ambient=float(rng.uniform(*light["ambient"])),
        light_tint=tuple(float(rng.uniform(lo, hi)) for lo, hi in light["tint"]),
        backdrop_rgb=_hsv(hue, sat, val),
        backdrop_texture=str(rng.choice(BACKDROP_TEXTURES)),
        skin_rgb=tuple(min(1.0, max(0.0, v)) for v in skin),
        randomised=sample_randomised(_rng(seed, spec.name, obj, grasp.grasp_type, index, "randomised"), roles)
        if spec.randomise
        else None,
    )


def _hsv(h: float, s: float, v: float) -> tuple[float, float, float]:
    import colorsys

    return tuple(float(c) for c in colorsys.hsv_to_rgb(h, s, v))


def plan(
    spec: SetSpec, per_pair: int, seed: int, splits: dict[str, float], db, catalog, hand_map, taxonomy
) -> list[ImageItem]:
    """Every image of a run, in a fixed order."""
    import numpy as np

    items = []
    for obj, grasp_id in pairs(spec, db, catalog):
        grasp = hand_map[grasp_id]
        roles = tuple(dict.fromkeys(part.role for part in catalog[obj].drawn_parts))
        order = _rng(seed, spec.name, obj, grasp_id, "split").permutation(per_pair)
        names = list(splits)
        bounds = np.cumsum([splits[n] for n in names]) * per_pair
        split_of = {}
        for rank, index in enumerate(order):
            split_of[int(index)] = names[min(int(np.searchsorted(bounds, rank, side="right")), len(names) - 1)]
        for index in range(per_pair):
            items.append(
                ImageItem(
                    set=spec.name,
                    object=obj,
                    grasp=grasp_id,
                    label=taxonomy[grasp_id].label,
                    index=index,
                    split=split_of[index],
                    seed=seed,
                    params=sample_params(spec, obj, grasp, hand_map, seed, index, roles),
                )
            )
    return items
