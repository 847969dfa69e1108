"""Grasp maps: grasp type -> hand posture, aperture and object placement, per hand.

One YAML file per hand (``grasp_map/data/hands/<hand>.yaml``), the same format for the
human MyoHand used by the renderer and for robot hands::

    format: lfo-grasp-map
    version: 1
    hand: myohand_right
    joints: [names of the hand joints this map drives]
    tips: {thumb: SITE, index: SITE, ...}     # fingertip frames, for closures
    frame: {link, palm, normal, fingers, across, pads, max_aperture}   # robot hands: the grasp
                                              # frame in link coordinates (see HandFrameSpec)
    rest: {joint: rad}                        # posture of joints a grasp does not name
    variation: 0.03                           # default std (rad) of sampled postures
    grasps:
      power_sphere:
        contact: palm | pads                  # palm opposition, or object between finger pads
        object_offset: [0.02, 0, 0]           # m, moves the grasp point in the hand frame
                                              # (toward the fingers, toward the thumb, out of the palm)
        object_tilt: 30                       # deg, turns the grip axis about the palm normal
                                              # from across the palm toward the fingers (oblique grip)
        object_approach: normal | fingers     # hand axis the grip's approach lies along: out of the
                                              # palm (palm, sphere and disk grasps) or along the
                                              # fingers (pinches reaching for an edge or a rim)
        fingers: [index, middle, ring, little]  # fingers that touch the object
        aperture: [0.05, 0.10]                # object span (m) held by `grasp` and `grasp_wide`
        grasp: {joint: rad}                   # closed posture at the small span
        grasp_wide: {joint: rad}              # posture at the large span (default: grasp)
        pregrasp: {joint: rad}                # open posture before closing (default: rest)
        efforts: {joint: N or N m}            # optional closing efforts
        variation: {joint: rad}               # optional per-joint std
        wrist: {joint: [lo, hi]}              # optional forearm/wrist ranges (human hand)
        approximated: "how, if the hand cannot show the type faithfully"

Postures between the two spans are interpolated linearly and clamped (the aperture
follows the object size); a hand model may then close the ``fingers`` onto the object's
surface starting from that posture. Validation errors name the file, entry and field.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.yamlio import load_package_yaml, load_yaml_file

FINGERS = ("thumb", "index", "middle", "ring", "little")
CONTACTS = ("palm", "pads")
_GRASP_FIELDS = {
    "contact",
    "object_offset",
    "object_tilt",
    "object_approach",
    "fingers",
    "aperture",
    "grasp",
    "grasp_wide",
    "pregrasp",
    "efforts",
    "variation",
    "wrist",
    "approximated",
    "notes",
}


@dataclass(frozen=True)
class GraspPosture:
    """How one hand performs one grasp type."""

    grasp_type: str
    contact: str
    fingers: tuple[str, ...]
    aperture: tuple[float, float]
    grasp: dict[str, float]
    grasp_wide: dict[str, float]
    pregrasp: dict[str, float]
    efforts: dict[str, float] = field(default_factory=dict)
    variation: dict[str, float] = field(default_factory=dict)
    wrist: dict[str, tuple[float, float]] = field(default_factory=dict)
    approximated: str | None = None
    object_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    object_tilt: float = 0.0
    object_approach: str = "normal"

    def closed(self, span: float) -> dict[str, float]:
        """Closed posture for an object of ``span`` metres (interpolated, clamped)."""
        lo, hi = self.aperture
        t = 0.0 if hi <= lo else min(1.0, max(0.0, (span - lo) / (hi - lo)))
        return {j: (1 - t) * self.grasp[j] + t * self.grasp_wide[j] for j in self.grasp}


@dataclass(frozen=True)
class HandFrameSpec:
    """Where a robot hand's grasp frame is: a link of the robot and, in that link's
    coordinates, the palm surface point, the unit axes out of the palm, toward the
    fingertips and toward the thumb side, the pinch point between the pads (m), and the
    widest object span the hand can close on (m)."""

    link: str
    palm: tuple[float, float, float]
    normal: tuple[float, float, float]
    fingers: tuple[float, float, float]
    across: tuple[float, float, float]
    pads: tuple[float, float, float]
    max_aperture: float

    def axes(self):
        """The frame's :class:`grasp_map.grip_pose.HandAxes`, in the link's coordinates."""
        from grasp_map.grip_pose import HandAxes

        return HandAxes(*(np.asarray(v, dtype=float) for v in (self.palm, self.pads, self.normal, self.fingers, self.across)))


@dataclass(frozen=True)
class HandMap:
    hand: str
    joints: tuple[str, ...]
    tips: dict[str, str]
    rest: dict[str, float]
    variation: float
    grasps: dict[str, GraspPosture]
    source: str
    frame: HandFrameSpec | None = None

    def __getitem__(self, grasp_type: str) -> GraspPosture:
        try:
            return self.grasps[grasp_type]
        except KeyError:
            raise NotFoundError(
                f"{self.source}: no posture for grasp type {grasp_type!r} (has: {', '.join(self.grasps)})"
            ) from None


def parse_hand_map(data: Any, source: str, taxonomy=None) -> HandMap:
    from grasp_map.taxonomy import default_taxonomy

    taxonomy = taxonomy or default_taxonomy()
    if not isinstance(data, dict):
        raise ValidationError(source, None, None, "expected a mapping")
    if data.get("format") != "lfo-grasp-map":
        raise ValidationError(source, None, "format", f"is {data.get('format')!r}, expected 'lfo-grasp-map'")
    hand = data.get("hand")
    if not isinstance(hand, str) or not hand:
        raise ValidationError(source, None, "hand", "must name the hand")
    joints = data.get("joints")
    if not isinstance(joints, list) or not joints or not all(isinstance(j, str) for j in joints):
        raise ValidationError(source, None, "joints", "must be a non-empty list of joint names")
    joints = tuple(joints)
    tips = data.get("tips") or {}
    if not isinstance(tips, dict) or any(f not in FINGERS for f in tips):
        raise ValidationError(source, None, "tips", f"must map fingers {list(FINGERS)} to frame names")
    rest = _posture(data.get("rest") or {}, joints, source, None, "rest", complete=False)
    rest = {j: rest.get(j, 0.0) for j in joints}
    variation = data.get("variation", 0.0)
    if not isinstance(variation, (int, float)) or not 0 <= variation < 0.5:
        raise ValidationError(source, None, "variation", "must be a std in radians (or m) in [0, 0.5)")
    raw_grasps = data.get("grasps")
    if not isinstance(raw_grasps, dict) or not raw_grasps:
        raise ValidationError(source, None, "grasps", "must map grasp types to postures")
    grasps = {}
    for name, raw in raw_grasps.items():
        gid = taxonomy.find(str(name))
        if gid is None:
            raise ValidationError(source, str(name), None, "is not a known grasp type")
        grasps[gid] = _parse_grasp(gid, raw, joints, rest, tips, source)
    frame = _parse_frame(data["frame"], source) if data.get("frame") is not None else None
    return HandMap(hand, joints, dict(tips), rest, float(variation), grasps, source, frame)


def _parse_frame(raw: Any, source: str) -> HandFrameSpec:
    import math

    if not isinstance(raw, dict) or not isinstance(raw.get("link"), str):
        raise ValidationError(source, None, "frame", "must be a mapping with the hand frame's 'link'")

    def vec(key: str, unit: bool, default=None):
        value = raw.get(key, default)
        ok = isinstance(value, list) and len(value) == 3 and all(isinstance(v, (int, float)) for v in value)
        if not ok:
            raise ValidationError(source, None, f"frame.{key}", "must be three numbers")
        if unit:
            norm = math.sqrt(sum(v * v for v in value))
            if abs(norm - 1.0) > 1e-6:
                raise ValidationError(source, None, f"frame.{key}", f"must be a unit vector (norm {norm:.4f})")
        return tuple(float(v) for v in value)

    normal, fingers, across = vec("normal", True), vec("fingers", True), vec("across", True)
    if abs(sum(a * b for a, b in zip(normal, across, strict=True))) > 1e-6:
        raise ValidationError(source, None, "frame.across", "must be perpendicular to the palm normal")
    palm = vec("palm", False, [0.0, 0.0, 0.0])
    aperture = raw.get("max_aperture", 0.1)
    if not isinstance(aperture, (int, float)) or not 0 < aperture < 1:
        raise ValidationError(source, None, "frame.max_aperture", "must be a span in metres in (0, 1)")
    return HandFrameSpec(raw["link"], palm, normal, fingers, across, vec("pads", False, list(palm)), float(aperture))


def _parse_grasp(gid: str, raw: Any, joints, rest, tips, source: str) -> GraspPosture:
    if not isinstance(raw, dict):
        raise ValidationError(source, gid, None, "must be a mapping")
    unknown = sorted(set(raw) - _GRASP_FIELDS)
    if unknown:
        raise ValidationError(source, gid, unknown[0], "is not a field of a grasp posture")
    contact = raw.get("contact")
    if contact not in CONTACTS:
        raise ValidationError(source, gid, "contact", f"is {contact!r}, expected one of {list(CONTACTS)}")
    fingers = raw.get("fingers") or []
    if not isinstance(fingers, list) or not fingers or any(f not in FINGERS for f in fingers):
        raise ValidationError(source, gid, "fingers", f"must be a non-empty list of {list(FINGERS)}")
    aperture = raw.get("aperture")
    if (
        not isinstance(aperture, list)
        or len(aperture) != 2
        or not all(isinstance(a, (int, float)) and 0 <= a < 1 for a in aperture)
        or aperture[0] > aperture[1]
    ):
        raise ValidationError(source, gid, "aperture", "must be [small, large] object spans in metres, small <= large")
    if "grasp" not in raw:
        raise ValidationError(source, gid, "grasp", "is missing")
    grasp = {**rest, **_posture(raw["grasp"], joints, source, gid, "grasp")}
    wide = {**grasp, **_posture(raw.get("grasp_wide") or {}, joints, source, gid, "grasp_wide")}
    pregrasp = {**rest, **_posture(raw.get("pregrasp") or {}, joints, source, gid, "pregrasp")}
    efforts = _posture(raw.get("efforts") or {}, joints, source, gid, "efforts")
    variation = _posture(raw.get("variation") or {}, joints, source, gid, "variation")
    wrist = {}
    for joint, span in (raw.get("wrist") or {}).items():
        if joint not in joints:
            raise ValidationError(source, gid, f"wrist.{joint}", "is not one of the map's joints")
        if not (isinstance(span, list) and len(span) == 2 and span[0] <= span[1]):
            raise ValidationError(source, gid, f"wrist.{joint}", "must be [low, high]")
        wrist[joint] = (float(span[0]), float(span[1]))
    offset = raw.get("object_offset", [0.0, 0.0, 0.0])
    if not (
        isinstance(offset, list)
        and len(offset) == 3
        and all(isinstance(v, (int, float)) and abs(v) < 0.5 for v in offset)
    ):
        raise ValidationError(source, gid, "object_offset", "must be three offsets in metres, each below 0.5")
    tilt = raw.get("object_tilt", 0.0)
    if not isinstance(tilt, (int, float)) or not -90 <= tilt <= 90:
        raise ValidationError(source, gid, "object_tilt", "must be an angle in degrees within [-90, 90]")
    approach = raw.get("object_approach", "normal")
    if approach not in ("normal", "fingers"):
        raise ValidationError(source, gid, "object_approach", f"is {approach!r}, expected 'normal' or 'fingers'")
    approximated = raw.get("approximated")
    if approximated is not None and not isinstance(approximated, str):
        raise ValidationError(source, gid, "approximated", "must say how the type is approximated")
    return GraspPosture(
        grasp_type=gid,
        contact=contact,
        fingers=tuple(fingers),
        aperture=(float(aperture[0]), float(aperture[1])),
        grasp=grasp,
        grasp_wide=wide,
        pregrasp=pregrasp,
        efforts=efforts,
        variation=variation,
        wrist=wrist,
        approximated=approximated,
        object_offset=tuple(float(v) for v in offset),
        object_tilt=float(tilt),
        object_approach=approach,
    )


def _posture(raw: Any, joints, source: str, entry: str | None, name: str, complete: bool = False) -> dict[str, float]:
    if not isinstance(raw, dict):
        raise ValidationError(source, entry, name, "must map joint names to values")
    out = {}
    for joint, value in raw.items():
        if joint not in joints:
            raise ValidationError(source, entry, f"{name}.{joint}", "is not one of the map's joints")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value or abs(value) > 1e3:
            raise ValidationError(source, entry, f"{name}.{joint}", f"is {value!r}, expected a finite number")
        out[joint] = float(value)
    return out


def load_hand_map(path: str | Path) -> HandMap:
    """Load a user grasp map YAML."""
    return parse_hand_map(load_yaml_file(path), str(path))


def shipped_hands() -> list[str]:
    """Names of the grasp maps shipped in ``grasp_map/data/hands/``."""
    from importlib import resources

    folder = resources.files("grasp_map").joinpath("data", "hands")
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


@lru_cache(maxsize=8)
def shipped_hand_map(hand: str) -> HandMap:
    """A grasp map shipped in ``grasp_map/data/hands/<hand>.yaml``."""
    if hand not in shipped_hands():
        raise NotFoundError(
            f"no shipped grasp map for hand {hand!r} (shipped: {', '.join(shipped_hands())}; or name a grasp-map file)"
        )
    name = f"hands/{hand}.yaml"
    return parse_hand_map(load_package_yaml("grasp_map", name), f"grasp_map/data/{name}")


def hand_map_for(robot) -> HandMap:
    """The grasp map a robot file names in ``hand:`` (a shipped map or a file), checked against the robot:
    its joints are hand joints of the robot and its hand frame is the robot's tool frame."""
    hand = robot.spec.hand
    if hand is None:
        raise ValidationError(robot.spec.source, None, "hand", "is missing: name the hand's grasp map (a shipped map or a file)")
    hand_map = load_hand_map(hand) if isinstance(hand, Path) else shipped_hand_map(hand)
    stray = [j for j in hand_map.joints if j not in robot.spec.hand_joints]
    if stray:
        raise ValidationError(
            hand_map.source, None, "joints", f"{stray[0]!r} is not a hand joint of robot {robot.name!r} ({robot.spec.source})"
        )
    if hand_map.frame is None:
        raise ValidationError(hand_map.source, None, "frame", "is missing: a robot hand's map needs its hand frame")
    if hand_map.frame.link != robot.spec.tool_frame:
        raise ValidationError(
            hand_map.source,
            None,
            "frame.link",
            f"is {hand_map.frame.link!r}, but the tool frame of robot {robot.name!r} is {robot.spec.tool_frame!r}",
        )
    return hand_map
