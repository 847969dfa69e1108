"""How the hand holds one object in one grasp type: the closed posture and the object pose.

The object is placed from the hand (never the other way round, since posing is
kinematic): palm grasps put the grip's contact surface on the palm, pad grasps put the
grip centre between the thumb and the opposing finger pads of the map's posture. Then each
finger that takes part closes from the open ``pregrasp`` posture toward the map's closed
posture (and a little past it) and wraps like a real finger: when a segment touches the
object, the joints that move it stop while the joints beyond it keep closing, until the
tip segment touches or the path ends. Other fingers keep the map's posture.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from grasp_map.catalog import Grip, ObjectSpec
from grasp_map.grip_pose import object_in_hand
from grasp_map.hand_map import GraspPosture
from lfo.synth.scene import FINGER_JOINTS, SEGMENT_OF_JOINT, WRIST_JOINTS, HandScene

SKIN = 0.0085  # m from a finger's bone axis to its skin
OVERSHOOT = 0.35  # fingers may close this fraction further than the map's posture
STEPS = 48
_ALONG = np.array([0.35, 0.7, 1.0])  # sample points along each segment


@dataclass(frozen=True)
class Hold:
    """A closed posture (rad; wrist joints excluded) and the object's pose in the hand base frame."""

    posture: dict[str, float]
    object_in_base: pin.SE3  # object frame in the hand base body's frame (m)
    contact_error: float  # mean gap between the fingers that should touch and the object (m)


def _placed(scene: HandScene, posture: dict[str, float], grip: Grip, grasp: GraspPosture) -> pin.SE3:
    """World pose of the object held by ``grip`` at ``posture``: its contact surface on the palm,
    or its centre between the thumb and finger pads (see :mod:`grasp_map.grip_pose`)."""
    frame = scene.pose(posture)
    pads = frame.palm
    if grasp.contact == "pads":
        pads = np.mean([frame.tips[f] for f in grasp.fingers if f != "thumb"], axis=0)
        if "thumb" in grasp.fingers:
            pads = 0.5 * (pads + frame.tips["thumb"])
    return object_in_hand(grip, grasp, frame.axes(pads))


def _segment_clearance(points: np.ndarray, parts, pose: pin.SE3) -> np.ndarray:
    """(3,) smallest clearance (m) of each finger segment to the object at ``pose`` (negative: touching)."""
    starts, ends = points[:-1], points[1:]
    samples = starts[:, None, :] + _ALONG[None, :, None] * (ends - starts)[:, None, :]
    local = (samples.reshape(-1, 3) - pose.translation) @ pose.rotation
    distance = np.min([part.distance(local) for part in parts], axis=0)  # to the union of the parts
    return (distance - SKIN).reshape(3, len(_ALONG)).min(axis=1)


def _close_finger(scene: HandScene, finger: str, start, closed, goal, parts, pose: pin.SE3):
    """Joint values after closing one finger from ``start`` toward ``goal`` onto the object, and
    the tip's remaining gap (m). A finger that starts inside the object (a big object pressed
    into the thenar) keeps the map's ``closed`` posture."""
    joints = FINGER_JOINTS[finger]
    segment = np.array([SEGMENT_OF_JOINT[j] for j in joints])
    # The thumb's metacarpal lies inside the thenar eminence, which may press on the object.
    first = 1 if finger == "thumb" else 0
    q = start.copy()
    step = (goal - start) / STEPS
    moving = np.ones(len(joints), dtype=bool)
    for _ in range(STEPS):
        trial = q + np.where(moving, step, 0.0)
        scene.set_joints(joints, trial)
        clearance = _segment_clearance(scene.finger_points(finger), parts, pose)
        touching = first + np.flatnonzero(clearance[first:] <= 0)
        if touching.size:
            if np.all(q == start):
                scene.set_joints(joints, closed)
                return closed, 0.0
            blocked = segment <= touching.max()
            trial = np.where(blocked & moving, q, trial)
            moving &= ~blocked
        q = trial
        if not moving.any():
            break
    scene.set_joints(joints, q)
    return q, max(0.0, float(_segment_clearance(scene.finger_points(finger), parts, pose)[-1]))


def compute_hold(scene: HandScene, grasp: GraspPosture, obj: ObjectSpec, grip: Grip) -> Hold:
    """Close the hand of ``scene`` onto ``obj`` held by ``grip`` in ``grasp``."""
    closed = {j: v for j, v in scene.clamp(grasp.closed(grip.span)).items() if j not in WRIST_JOINTS}
    opened = {j: v for j, v in scene.clamp(grasp.pregrasp).items() if j not in WRIST_JOINTS}
    placed = _placed(scene, closed, grip, grasp)
    posture, gaps = _close_hand(scene, grasp, obj, closed, opened, placed)
    if grasp.contact == "pads":
        # Re-centre the object between where the pads ended up, and close once more.
        placed = _placed(scene, posture, grip, grasp)
        posture, gaps = _close_hand(scene, grasp, obj, closed, opened, placed)
    scene.pose(posture)
    return Hold(posture, scene.base_pose().inverse() * placed, float(np.mean(gaps)) if gaps else 0.0)


def _close_hand(scene, grasp, obj, closed, opened, placed: pin.SE3):
    """Every finger closed onto the object: (posture, gaps of the fingers that should touch)."""
    posture = dict(closed)
    gaps = []
    for finger, joints in FINGER_JOINTS.items():
        start = np.array([opened.get(j, 0.0) for j in joints])
        goal = np.array([closed.get(j, 0.0) for j in joints])
        lo = np.array([scene.joint_limits[j][0] for j in joints])
        hi = np.array([scene.joint_limits[j][1] for j in joints])
        far = np.clip(goal + OVERSHOOT * (goal - start), lo, hi)
        scene.pose(posture)
        if finger not in grasp.fingers or (finger == "thumb" and grasp.contact == "palm"):
            # Fingers that take no part keep the map's posture (curled out of the way); in palm
            # grasps the thumb wraps the far side of the object, which a closing path from the
            # open hand cannot reach without passing through it: it keeps the map's posture too.
            continue
        values, gap = _close_finger(scene, finger, start, goal, far, obj.drawn_parts, placed)
        posture.update(zip(joints, map(float, values), strict=True))
        gaps.append(gap)
    return posture, gaps


def object_pose(scene: HandScene, hold: Hold) -> pin.SE3:
    """World pose of the held object at the scene's current posture."""
    return scene.base_pose() * hold.object_in_base
