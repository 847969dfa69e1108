"""The scene as collision obstacles, and the checks of each phase of a skill.

The table is drawn and checked as a box of :data:`TABLE_HALF` half sizes whose top is the
scene's table height, centred under the object; the scene's other objects stand where it
puts them, and the robot must clear them throughout. Before the grasp nothing may touch the
object; from the grasp on the hand's contact links may (and the hand's own links may press
on each other, as fingers closing on an object do), and the object rides with the hand
until it is released where the hand let go of it.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from lfo_base.poses import make_pose
from robots.collision import Clearance, Obstacle, Primitive, collision_world

TABLE_HALF = (0.5, 0.6, 0.02)  # m: half sizes of the table box
TABLE, OBJECT = "table", "object"
TOUCH = 0.002  # m: how far the open hand's contact links may press into the object at the grasp pose
CLEAR = 0.10  # m: how far above its destination a carried object travels (planned and checked), and how far an OPEN pulls back


def table_obstacle(scene) -> Obstacle:
    """The table under the scene's object (its top at the table height)."""
    x, y, _ = scene.pose.translation
    box = Primitive("box", TABLE_HALF, make_pose(translation=[0.0, 0.0, -TABLE_HALF[2]]))
    return Obstacle(TABLE, (box,), make_pose(translation=[x, y, scene.table_height]))


def scene_obstacles(scene) -> list[Obstacle]:
    """The scene's other objects (its ``objects``), fixed where they stand."""
    from grasp_map.catalog import default_catalog

    catalog = default_catalog()
    return [Obstacle(o.name, object_primitives(catalog[o.key]), o.pose) for o in scene.objects]


def object_primitives(obj) -> tuple[Primitive, ...]:
    """The catalog stand-in's parts that collide, as primitives in the object frame."""
    return tuple(Primitive(kind, tuple(size), pose) for part in obj.parts if part.collide for kind, size, pose in part.solids())


CLOSING_STEPS = 40  # samples of each finger's closing motion


class SkillWorld:
    """The robot, the table and the object of one scene, checked phase by phase."""

    def __init__(self, robot, hand_map, obj, scene):
        self.robot, self.hand_map, self.obj, self.scene = robot, hand_map, obj, scene
        obstacle = Obstacle(OBJECT, object_primitives(obj), scene.pose, movable=True)
        self.world = collision_world(robot, [table_obstacle(scene), obstacle, *scene_obstacles(scene)])
        links = set(self.world.links)
        self.contact_links = sorted(set(hand_map.contact_links) & links) or _moved_by_hand(robot, links, robot.spec.hand_joints)
        self._contact_set = frozenset(self.contact_links)
        holding = [(link, OBJECT) for link in self.contact_links]
        self._holding = tuple(holding + [(a, b) for a in self.contact_links for b in self.contact_links if a < b])
        self.fingers = _fingers(robot, hand_map, links)
        self.last_clearance = float("inf")  # m: the smallest clearance along the last plan checked

    def close(self, q: np.ndarray, commanded: dict[str, float]) -> np.ndarray:
        """The hand at ``q`` (open, at the grasp pose) closed toward ``commanded`` finger by finger,
        each finger stopping where one of its links would first overlap the object or the table:
        the posture the fingers reach on the object (the command goes past it)."""
        self.world.move(OBJECT, self.scene.pose)
        target = self.robot.with_hand(q, commanded)
        out = q.copy()
        for index, links in self.fingers:
            start, reached = q[index], q[index]
            for t in np.linspace(0.0, 1.0, CLOSING_STEPS + 1)[1:]:
                trial = out.copy()
                trial[index] = start + t * (target[index] - start)
                hits = self.world.check(trial).below(0.0)
                if any(c.first in links or c.second in links for c in hits if {c.first, c.second} & {OBJECT, TABLE}):
                    break
                reached = trial[index]
            out[index] = reached
        return out

    def free(self, q: np.ndarray) -> Clearance:
        """Before the grasp: the object rests where the scene put it and nothing may touch it."""
        self.world.move(OBJECT, self.scene.pose)
        return self.world.check(q)

    def touching(self, q: np.ndarray) -> Clearance:
        """At the grasp pose, before closing: the contact links may touch the object (a palm grasp
        puts the palm on it) by up to :data:`TOUCH`; nothing else may touch it."""
        self.world.move(OBJECT, self.scene.pose)
        clearance = self.world.check(q)
        kept = tuple(c for c in clearance.contacts if not self._hand_on_object(c) or c.distance < -TOUCH)
        return Clearance(min([self.world.margin, *(c.distance for c in kept)]), kept)

    def reach(self, q: np.ndarray) -> float:
        """How near (m) the hand's contact links come to the object resting where the scene put
        it (the collision margin, 2 cm, where none comes that near)."""
        self.world.move(OBJECT, self.scene.pose)
        near = [c.distance for c in self.world.check(q).contacts if self._hand_on_object(c)]
        return min(near, default=self.world.margin)

    def _hand_on_object(self, contact) -> bool:
        """Whether ``contact`` (a :class:`robots.collision.Contact`) pairs one of the hand's contact links with the object."""
        return OBJECT in (contact.first, contact.second) and {contact.first, contact.second} - {OBJECT} <= self._contact_set

    def holding(self, q: np.ndarray, grip: pin.SE3) -> Clearance:
        """The hand holds the object (``grip``: the object frame in the tool frame)."""
        self.world.move(OBJECT, self.robot.fk(q) * grip)
        return self.world.check(q, ignore=self._holding)

    def released(self, q: np.ndarray, object_pose: pin.SE3) -> Clearance:
        """After letting go: the object stays at ``object_pose``; the hand may still touch it."""
        self.world.move(OBJECT, object_pose)
        return self.world.check(q, ignore=self._holding)


def _moved_by_hand(robot, links: set[str], joints) -> list[str]:
    """The links that ``joints`` (names) move: by default the hand's contact links."""
    model = robot.model
    movers = {model.getJointId(j) for j in joints}
    moved = set()
    for frame in model.frames:
        joint = frame.parentJoint
        while joint > 0 and joint not in movers:
            joint = model.parents[joint]
        if joint in movers and frame.name in links:
            moved.add(frame.name)
    return sorted(moved)


def _fingers(robot, hand_map, links: set[str]) -> list[tuple[np.ndarray, set[str]]]:
    """(indices into q, links) of each finger of the map's ``tips``: the hand joints between the
    tip and the palm, and the links they move. A hand with no tips closes as one finger."""
    model, hand = robot.model, set(robot.spec.hand_joints)
    out = []
    for tip in hand_map.tips.values():
        if not model.existFrame(tip):
            continue
        joint, names = model.frames[model.getFrameId(tip)].parentJoint, []
        while joint > 0 and model.names[joint] in hand:
            names.append(model.names[joint])
            joint = model.parents[joint]
        if names:
            index = np.array([model.idx_qs[model.getJointId(n)] for n in names])
            out.append((index, set(_moved_by_hand(robot, links, names))))
    if not out and hand:
        out.append((robot.hand_q, set(_moved_by_hand(robot, links, hand))))
    return out
