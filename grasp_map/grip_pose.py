"""Where a held object sits in the hand: the one computation for robot hands and the human hand.

A grasp map says, per grasp type, whether the object rests against the palm or between the
finger pads, how its grip axis is turned across the hand (``object_tilt``), along which
hand axis the grip's approach lies (``object_approach``) and an optional ``object_offset``.
Given the hand's axes and points in some frame F, :func:`object_in_hand` returns the
object frame's pose in F. The planner uses F = the robot's hand link (then the hand pose is
``object_pose * object_in_hand(...).inverse()``); the renderer uses F = the world, with the
axes measured on the posed MyoHand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from lfo_base.poses import frame_from_axes


@dataclass(frozen=True)
class HandAxes:
    """A hand's grasp geometry in one frame: points in m, axes as unit vectors.

    ``palm`` is on the palm surface, ``pads`` where a pinch holds the object; ``normal``
    points out of the palm, ``fingers`` toward the fingertips, ``across`` toward the thumb side.
    """

    palm: np.ndarray
    pads: np.ndarray
    normal: np.ndarray
    fingers: np.ndarray
    across: np.ndarray


def hand_grip_axes(axes: HandAxes, grasp) -> tuple[np.ndarray, np.ndarray]:
    """(across, reach) unit vectors: the grip axis's direction in the hand (turned by the grasp's
    ``object_tilt`` from across the palm toward the fingers) and the direction the grip's
    approach points (out of the palm, or along the fingers), perpendicular to it."""
    tilt = math.radians(grasp.object_tilt)
    across = math.cos(tilt) * np.asarray(axes.across) + math.sin(tilt) * np.asarray(axes.fingers)
    reach = axes.fingers if grasp.object_approach == "fingers" else axes.normal
    hand = frame_from_axes(across, reach)
    return hand[:, 0], hand[:, 1]


def object_in_hand(grip, grasp, axes: HandAxes) -> pin.SE3:
    """Pose of the object frame in the frame of ``axes`` when the hand holds ``grip`` in ``grasp``.

    The grip axis lies along the hand's grip direction and the grip's approach along its
    reach; the grip's contact point (palm grasps: its surface, ``depth / 2`` before its
    centre) sits on the palm, or its centre between the pads, moved by ``object_offset``
    (m: toward the fingers, toward the thumb side, out of the palm).
    """
    across, reach = hand_grip_axes(axes, grasp)
    hand = frame_from_axes(across, reach)
    grip_frame = frame_from_axes(grip.axis, grip.approach)
    rotation = hand @ grip_frame.T
    dx, dy, dz = grasp.object_offset
    shift = dx * np.asarray(axes.fingers) + dy * np.asarray(axes.across) + dz * np.asarray(axes.normal)
    if grasp.contact == "palm":
        in_object = np.asarray(grip.center) - np.asarray(grip.approach) * grip.depth / 2
        in_hand = np.asarray(axes.palm) + shift
    else:
        in_object, in_hand = np.asarray(grip.center), np.asarray(axes.pads) + shift
    return pin.SE3(rotation, in_hand - rotation @ in_object)
