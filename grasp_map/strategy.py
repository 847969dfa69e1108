"""A hand-agnostic grasp strategy: candidate hand poses for a grasp type on a placed object.

The object's grips (``objects.yaml``) say where and from which direction it can be held;
the grasp type's preference list (``grip_preferences.yaml``) orders them: side approaches
across the long axis for wraps (``body``/``handle``/``neck``/``stem`` grips), top-down for
pinches and sphere grasps on small objects (``top``/``edge``/thin handles), rim approaches
for extension-type grasps on plates and bowls (``rim``). Round objects may be held from
any side, so their grips are turned about the upright axis (handles excepted: a handle is
only where it is); every grip can also be held with the hand turned half a turn about the
approach.

A hand map's grasp frame (:class:`grasp_map.hand_map.HandFrameSpec`) puts the grip at the
palm (palm grasps) or between the pads, with the grip axis across the hand and the
approach along the palm normal (or along the fingers for pinches that reach for an edge).
All poses are in the robot base frame, in metres; the pre-grasp is ``standoff`` metres
back along the approach direction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
import pinocchio as pin

from grasp_map.catalog import Grip, ObjectSpec
from grasp_map.grip_pose import hand_grip_axes, object_in_hand
from grasp_map.grips import grip_preferences
from grasp_map.hand_map import GraspPosture, HandFrameSpec
from lfo_base.poses import rotation_about, yaw

STANDOFF = 0.15  # m, as the LfO tools use
TILTS = (0.0, 25.0, 50.0)  # deg: side grips are also tried with the approach tilted down by these
CLEARANCE = 0.005  # m: the open hand must be this much wider than the object to slide over it
SPAN_TOLERANCE = 0.002  # m: a catalog span further than this from the stand-in's is replaced by the stand-in's
PAD_DEPTH = 0.02  # m: how far inside a deep box's near face a pinch holds it
WALL_LEANS = np.radians(np.arange(-60.0, 60.5, 1.0))  # rad: the turns about a rim grip's axis searched for its wall's lean
WALL_LEAN_MIN = math.radians(8.0)  # rad: a rim wall leaning less than this is pinched as stated
ROUND_SHAPES = ("cylinder", "sphere", "ellipsoid", "bowl", "disk")


@dataclass(frozen=True)
class GraspCandidate:
    """One way to grasp: the hand frame link's pose at grasp and at pre-grasp (base frame)."""

    rank: int
    grip: str
    yaw_deg: float  # turn of the grip about the object's upright axis
    flipped: bool  # hand turned half a turn about the approach
    pose: pin.SE3  # hand frame link at grasp
    pregrasp: pin.SE3  # the same, standoff back along the approach
    approach: np.ndarray  # unit vector: the way the hand moves onto the object
    span: float  # object size between the hand's opposing parts (m)
    score: float
    rejected: str | None = field(default=None)
    tilt_deg: float = 0.0  # the approach tilted down from the horizontal about the grip's span direction

    @property
    def label(self) -> str:
        tilt = f" tilted {self.tilt_deg:.0f} deg" if self.tilt_deg else ""
        return f"{self.grip} yaw {self.yaw_deg:.0f} deg" + (" flipped" if self.flipped else "") + tilt


def _placed_grip(grip: Grip, yaw_deg: float, flipped: bool, tilt_deg: float) -> Grip:
    """The grip turned ``yaw_deg`` about the upright axis, its axis reversed when ``flipped`` (the
    hand turned half a turn about the approach), its approach tilted ``tilt_deg`` down about
    the span direction (the jaws still close across the same span)."""
    axis, approach = np.asarray(grip.axis), np.asarray(grip.approach)
    if tilt_deg:
        span_direction = np.cross(axis, approach)
        down = rotation_about(span_direction, math.radians(tilt_deg))
        if (down @ approach)[2] > approach[2]:
            down = down.T
        axis, approach = down @ axis, down @ approach
    turn = yaw(math.radians(yaw_deg))
    return grip.model_copy(
        update={
            "center": tuple(turn @ np.asarray(grip.center)),
            "axis": tuple(turn @ axis * (-1 if flipped else 1)),
            "approach": tuple(turn @ approach),
        }
    )


def _candidate(grip, obj_pose, frame, grasp, toward, standoff, table_height, order) -> GraspCandidate:
    """The hand pose for one placed grip, ranked: from the robot's side first, then from above,
    thumb side up for side grasps, tilted after level; rejected with the reason where it cannot work."""
    pose, approach = hand_pose_for(grip, obj_pose, frame, grasp)
    horizontal = approach[:2] / (np.linalg.norm(approach[:2]) or 1.0)
    across_world = pose.rotation @ hand_grip_axes(frame.axes(), grasp)[0]
    level = abs(float(np.asarray(grip.approach)[2]))
    score = float(
        horizontal @ toward * np.linalg.norm(approach[:2]) - 0.3 * approach[2] + 0.1 * across_world[2] - 2.0 * order
    )
    score -= 0.8 * level if level > 1e-9 and level < 0.99 else 0.0  # a tilted side grip after the level one
    reason = None
    if approach[2] > 0.5:  # the hand would come up through the table
        reason = "approach from below the object's support"
    elif grip.span > frame.max_aperture - CLEARANCE:
        reason = (
            f"object span {grip.span:.3f} m does not fit the hand's aperture {frame.max_aperture:.3f} m "
            f"with {CLEARANCE * 1e3:.0f} mm to spare"
        )
    pregrasp = pin.SE3(pose.rotation, pose.translation - standoff * approach)
    if reason is None and table_height is not None and min(pose.translation[2], pregrasp.translation[2]) < table_height:
        reason = "the hand frame would go below the table"
    return GraspCandidate(0, grip.kind, 0.0, False, pose, pregrasp, approach, grip.span, score, reason)


def _turns(obj: ObjectSpec, grip: str):
    """The turns (deg) about the object's upright axis under which a grip is still on the object:
    every 45 degrees round a round body, a half turn on a box; a handle stays where it is."""
    if grip == "handle":
        return (0,)
    return range(0, 360, 45) if obj.shape in ROUND_SHAPES else (0, 180)


def _held_across(obj: ObjectSpec, grip: Grip, aperture: float) -> list[Grip]:
    """A grip wider than the hand opens (``aperture``, m), held another way through the same
    centre: the hand turned a quarter about the approach, and on a box also from an adjacent side (the opposite
    sides come from the half turns of :func:`_turns`). Each way's span (and a new approach's
    depth) is measured on the stand-in. The ways that fit, narrowest first."""
    if grip.span <= aperture - CLEARANCE:
        return []
    approach, axis = np.asarray(grip.approach), np.asarray(grip.axis)
    approaches = [approach]
    if obj.shape in ("box", "thin_box") and abs(approach[2]) < 0.3:
        approaches.append(yaw(math.pi / 2) @ approach)
    ways = []
    for a in approaches:
        for u in (axis, np.cross(axis, approach)):
            u = u - u.dot(a) * a
            if np.linalg.norm(u) < 1e-6:
                continue
            u = u / np.linalg.norm(u)
            span = obj.extent(grip.center, np.cross(u, a))
            if not 0.0 < span <= aperture - CLEARANCE:
                continue
            update = {"axis": tuple(u), "approach": tuple(a), "span": span}
            if a is not approach:
                update["depth"] = obj.extent(grip.center, a)
            ways.append((span, grip.model_copy(update=update)))
    return [g for _, g in sorted(ways, key=lambda w: w[0])]


def _near_face(obj: ObjectSpec, grip: Grip, contact: str) -> list[Grip]:
    """A pinch of a box deeper than twice :data:`PAD_DEPTH` along the approach may also hold it
    that far inside the near face, where the box is as wide as at its centre and the hand stays
    out of it (a heavy box held off its centre may turn in the hand, so the centre comes first)."""
    if contact != "pads" or obj.shape not in ("box", "thin_box") or grip.depth <= 2 * PAD_DEPTH:
        return []
    shift = np.asarray(grip.approach) * (grip.depth / 2 - PAD_DEPTH)
    return [grip.model_copy(update={"center": tuple(np.asarray(grip.center) - shift)})]


def _across_wall(obj: ObjectSpec, grip: Grip) -> Grip:
    """A rim grip with its approach turned about the grip's axis to run along the wall it
    pinches, the jaws closing square to it (where the stand-in is thinnest): pads laid flat on
    a leaning wall (a bowl's flares out 36 degrees) hold it against the turn of its weight about
    the grip, which the edges of pads closing level on it do not. As stated where the wall
    leans less than :data:`WALL_LEAN_MIN`, or the grip is not a wall's from above (a plate's
    rim, held from the side across its thickness, is no wall)."""
    axis, approach = np.asarray(grip.axis, dtype=float), np.asarray(grip.approach, dtype=float)
    if approach[2] > -0.9:
        return grip
    across = np.cross(axis, approach)
    spans = np.array([obj.extent(grip.center, rotation_about(axis, lean) @ across) for lean in WALL_LEANS])
    if spans.max() <= 0.0:
        return grip
    thinnest = spans == spans[spans > 0].min()
    lean = float(WALL_LEANS[thinnest].mean())
    if abs(lean) < WALL_LEAN_MIN:
        return grip
    turn = rotation_about(axis, lean)
    return grip.model_copy(update={"approach": tuple(turn @ approach), "span": float(spans[thinnest].min())})


def hand_pose_for(grip: Grip, obj_pose: pin.SE3, frame: HandFrameSpec, grasp: GraspPosture) -> tuple[pin.SE3, np.ndarray]:
    """(pose of the hand link, approach direction) that holds ``grip`` of the object at ``obj_pose``."""
    axes = frame.axes()
    hand = obj_pose * object_in_hand(grip, grasp, axes).inverse()
    return hand, hand.rotation @ hand_grip_axes(axes, grasp)[1]


def grasp_candidates(
    obj: ObjectSpec,
    grasp: GraspPosture,
    frame: HandFrameSpec,
    obj_pose: pin.SE3,
    *,
    base_position=(0.0, 0.0, 0.0),
    standoff: float = STANDOFF,
    table_height: float | None = None,
) -> list[GraspCandidate]:
    """Every candidate in rank order; infeasible ones carry ``rejected`` with the reason.

    ``obj_pose`` is the object frame in the robot base frame; all candidate poses are too.
    """
    toward = obj_pose.translation[:2] - np.asarray(base_position, dtype=float)[:2]
    toward = toward / (np.linalg.norm(toward) or 1.0)
    prefs = [k for k in grip_preferences().get(grasp.grasp_type, ()) if k in obj.grips]
    out, obj_json = [], obj.model_dump_json()
    for order, kind in enumerate(prefs):
        for label, base_grip in _grip_ways(obj_json, kind, frame.max_aperture, grasp.contact):
            for yaw_deg in _turns(obj, kind):
                for flipped in (False, True):
                    for tilt in TILTS if abs(base_grip.approach[2]) < 0.3 else (0.0,):
                        grip = _placed_grip(base_grip, yaw_deg, flipped, tilt)
                        candidate = _candidate(grip, obj_pose, frame, grasp, toward, standoff, table_height, order)
                        out.append(replace(candidate, grip=label, yaw_deg=float(yaw_deg), flipped=flipped, tilt_deg=tilt))
    out.sort(key=lambda c: (c.rejected is not None, -c.score))
    return [replace(c, rank=i) for i, c in enumerate(out)]


@lru_cache(maxsize=256)
def _grip_ways(obj_json: str, kind: str, aperture: float, contact: str) -> tuple[tuple[str, Grip], ...]:
    """(label, grip) of every way to hold the stand-in's (``obj_json``, an :class:`ObjectSpec`
    as JSON) grip ``kind`` with a hand that opens ``aperture`` m, its grasp's ``contact`` "palm" or
    "pads"; measured on the stand-in once for each (a rim's wall alone takes a hundred
    measurements, milliseconds each). The ways: as stated (with the span the stand-in
    has across it, where its centre is inside the stand-in; a rim pinched square to its wall,
    :func:`_across_wall`), across a side that fits
    (:func:`_held_across`), and each of those near a deep box's face (:func:`_near_face`)."""
    obj = ObjectSpec.model_validate_json(obj_json)
    stated = obj.grips[kind]
    measured = obj.extent(stated.center, np.cross(stated.axis, stated.approach))
    if measured > 0 and abs(measured - stated.span) > SPAN_TOLERANCE:
        stated = stated.model_copy(update={"span": measured})
    if stated.kind == "rim":
        stated = _across_wall(obj, stated)  # square to a leaning wall
    ways = []
    for way in (stated, *_held_across(obj, stated, aperture)):
        across = stated.kind if way is stated else f"{stated.kind} across {way.span * 1e3:.0f} mm"
        ways.append((across, way))
        ways += [(f"{across} near face", near) for near in _near_face(obj, way, contact)]
    return tuple(ways)
