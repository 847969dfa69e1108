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
    contact_links: [links]                    # robot hands: the links that may touch the object
    rest: {joint: rad}                        # posture of joints a grasp does not name
    variation: 0.03                           # default std (rad) of sampled postures
    effort_scales: [1.0, 3.5, 0.1]            # robot hands: the grasps' efforts times each of these
                                              # in turn, where the simulated grasp fails (default [1])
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
        efforts: {joint: N or N m}            # optional closing efforts, each > 0
        variation: {joint: rad}               # optional per-joint std
        wrist: {joint: [lo, hi]}              # optional forearm/wrist ranges (human hand)
        approximated: "how, if the hand cannot show the type faithfully"

Postures between the two spans are interpolated linearly and clamped (the aperture
follows the object size); a hand model may then close the ``fingers`` onto the object's
surface starting from that posture. Validation errors name the file, entry and field.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, StrictStr, ValidationInfo, model_validator

from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.models import FileModel, Name, NonNegative, Number, Positive, UnitVec3, Vec3, field_error, parse_model
from lfo_base.yamlio import load_package_yaml, load_yaml_file

FINGERS = ("thumb", "index", "middle", "ring", "little")
CONTACTS = ("palm", "pads")
Finger = Literal["thumb", "index", "middle", "ring", "little"]
JointValue = Annotated[Number, Field(ge=-1e3, le=1e3)]  # rad or m
Span = Annotated[Number, Field(ge=0, lt=1)]  # m
Posture = dict[Name, JointValue]


class GraspPosture(FileModel):
    """How one hand performs one grasp type. After loading, ``grasp``, ``grasp_wide`` and
    ``pregrasp`` are whole postures (the map's ``rest`` filled in)."""

    contact: Literal["palm", "pads"]
    fingers: Annotated[list[Finger], Field(min_length=1)]
    aperture: tuple[Span, Span]
    grasp: Posture
    grasp_wide: Posture = {}
    pregrasp: Posture = {}
    efforts: dict[Name, Positive] = {}  # N (prismatic joints) or N m (revolute joints)
    variation: dict[Name, NonNegative] = {}
    wrist: dict[Name, tuple[Number, Number]] = {}
    approximated: StrictStr | None = None
    object_offset: tuple[Number, Number, Number] = (0.0, 0.0, 0.0)
    object_tilt: Annotated[Number, Field(ge=-90, le=90)] = 0.0
    object_approach: Literal["normal", "fingers"] = "normal"
    notes: StrictStr | None = None
    grasp_type: str = Field(default="", exclude=True)  # the canonical id: the key under ``grasps``

    @model_validator(mode="after")
    def _ranges(self) -> GraspPosture:
        if self.aperture[0] > self.aperture[1]:
            raise field_error("aperture", f"{list(self.aperture)} must be [small, large] spans in m, small <= large")
        for joint, (lo, hi) in self.wrist.items():
            if lo > hi:
                raise field_error(("wrist", joint), f"[{lo:g}, {hi:g}] must be [low, high]")
        if any(abs(v) >= 0.5 for v in self.object_offset):
            raise field_error("object_offset", "must be three offsets in metres, each below 0.5")
        return self

    def closed(self, span: float) -> dict[str, float]:
        """Closed posture for an object of ``span`` metres (interpolated between the two spans, clamped)."""
        lo, hi = self.aperture
        t = 0.0 if hi <= lo else min(1.0, max(0.0, (span - lo) / (hi - lo)))
        return {j: (1 - t) * self.grasp[j] + t * self.grasp_wide[j] for j in self.grasp}


class HandFrameSpec(FileModel):
    """Where a robot hand's grasp frame is: a link of the robot and, in that link's
    coordinates, the palm surface point, the unit axes out of the palm, toward the
    fingertips and toward the thumb side, the pinch point between the pads (m, default:
    the palm point), and the widest object span the hand can close on (m)."""

    link: Name
    palm: Vec3 = (0.0, 0.0, 0.0)
    normal: UnitVec3
    fingers: UnitVec3
    across: UnitVec3
    pads: Vec3 | None = None
    max_aperture: Annotated[Number, Field(gt=0, lt=1)] = 0.1

    @model_validator(mode="after")
    def _perpendicular(self) -> HandFrameSpec:
        if abs(float(np.dot(self.normal, self.across))) > 1e-6:
            raise field_error("across", "must be perpendicular to the palm normal")
        return self if self.pads is not None else self.model_copy(update={"pads": self.palm})

    def axes(self):
        """The frame's :class:`grasp_map.grip_pose.HandAxes`, in the link's coordinates."""
        from grasp_map.grip_pose import HandAxes

        vectors = (self.palm, self.pads, self.normal, self.fingers, self.across)
        return HandAxes(*(np.asarray(v, dtype=float) for v in vectors))


class HandMap(FileModel):
    """A grasp map file (``format: lfo-grasp-map``); see the module docstring."""

    format: Literal["lfo-grasp-map"]
    version: Literal[1]
    hand: Name
    joints: Annotated[list[Name], Field(min_length=1)]
    tips: dict[Finger, Name] = {}
    frame: HandFrameSpec | None = None
    contact_links: list[Name] = []  # robot hands: the links that may touch a grasped object (default: those the joints move)
    rest: Posture = {}
    variation: Annotated[Number, Field(ge=0, lt=0.5)] = 0.0
    # The planner simulates a grasp at its efforts times each scale in turn and keeps the first
    # that holds: a firmer squeeze for a heavy box, a gentler one for a thin, light handle.
    effort_scales: Annotated[list[Positive], Field(min_length=1)] = [1.0]
    grasps: Annotated[dict[Name, GraspPosture], Field(min_length=1)]
    source: str = Field(default="", exclude=True)

    @model_validator(mode="after")
    def _resolve(self, info: ValidationInfo) -> HandMap:
        """Grasp types by their canonical ids, postures checked against ``joints`` and filled in."""
        from grasp_map.taxonomy import default_taxonomy

        taxonomy = (info.context or {}).get("taxonomy") or default_taxonomy()
        joints = set(self.joints)
        if len(joints) != len(self.joints):
            raise field_error("joints", "lists a joint twice")
        if len(set(self.effort_scales)) != len(self.effort_scales):
            raise field_error("effort_scales", "lists a scale twice")
        _known_joints(self.rest, joints, ("rest",))
        rest = {j: self.rest.get(j, 0.0) for j in self.joints}
        grasps = {}
        for name, posture in self.grasps.items():
            gid = taxonomy.find(name)
            if gid is None:
                raise field_error(("grasps", name), "is not a known grasp type")
            if gid in grasps:
                raise field_error(("grasps", name), f"names {gid!r} a second time")
            for part in ("grasp", "grasp_wide", "pregrasp", "efforts", "variation", "wrist"):
                _known_joints(getattr(posture, part), joints, ("grasps", name, part))
            closed = {**rest, **posture.grasp}
            filled = {"grasp": closed, "grasp_wide": {**closed, **posture.grasp_wide}}
            filled.update(pregrasp={**rest, **posture.pregrasp}, grasp_type=gid)
            grasps[gid] = posture.model_copy(update=filled)
        return self.model_copy(update={"rest": rest, "grasps": grasps})

    def __getitem__(self, grasp_type: str) -> GraspPosture:
        try:
            return self.grasps[grasp_type]
        except KeyError:
            raise NotFoundError(
                f"{self.source}: no posture for grasp type {grasp_type!r} (has: {', '.join(self.grasps)})"
            ) from None


def _known_joints(values: dict, joints: set[str], where: tuple) -> None:
    for joint in values:
        if joint not in joints:
            raise field_error((*where, joint), "is not one of the map's joints")


def parse_hand_map(data: Any, source: str, taxonomy=None) -> HandMap:
    """A grasp map from its plain data; errors name ``source``, the grasp type and the field."""
    hand_map = parse_model(HandMap, data, source, entries=("grasps",), context={"taxonomy": taxonomy})
    return hand_map.model_copy(update={"source": source})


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
    strange = [link for link in hand_map.contact_links if not robot.model.existFrame(link)]
    if strange:
        raise ValidationError(hand_map.source, None, "contact_links", f"{strange[0]!r} is not a link of robot {robot.name!r}")
    return hand_map
