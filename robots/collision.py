"""Collision and clearance of a robot among obstacles, on MuJoCo's collision pipeline.

The robot is its URDF collision geometry (meshes as MuJoCo's convex hulls, which are a
little larger than the links; primitives as they are). Obstacles are primitives: static
ones (a table) and movable ones (the object, which rides with the hand once grasped),
posed per query. Every pair closer than ``margin`` is reported with its signed distance
(negative: the shapes overlap by that much): self-collision between links that are not
parent and child and not in the robot's disabled pairs (its SRDF's and the robot file's
``disabled_collisions``), robot against obstacles, never obstacle against obstacle.

MuJoCo was chosen over Pinocchio's GeometryModel with coal by measurement on this machine
(Panda, 200 random configurations): MuJoCo's ``mj_collision`` with a 2 cm margin gives
every pair's distance in about 33 us a configuration; coal's ``computeDistances`` over the
44 SRDF-filtered pairs of the URDF meshes takes 2.8 ms (its boolean check 55 us). It is
also the engine the physics check runs in, so a plan is checked on the shapes it is
executed with.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pinocchio as pin

from lfo_base.mj import import_mujoco
from lfo_base.poses import quaternion_wxyz

ROBOT, STATIC, MOVABLE = 1, 2, 4  # contype bits: links collide with links and obstacles, obstacles not with each other
MARGIN = 0.02  # m: pairs closer than this are reported with their distance


@dataclass(frozen=True)
class Primitive:
    """A MuJoCo primitive (``box``, ``sphere``, ``cylinder``, ``capsule``, ``ellipsoid``) in its
    obstacle's frame: MuJoCo's ``size`` (half sizes, radius, half length; m) and pose."""

    kind: str
    size: tuple[float, ...]
    pose: pin.SE3

    def top(self) -> float:
        """The highest point of the primitive along its frame's z axis (m)."""
        rz, z = self.pose.rotation[2], float(self.pose.translation[2])
        if self.kind == "box":
            return z + float(np.abs(rz) @ np.asarray(self.size))
        if self.kind == "ellipsoid":
            return z + float(np.linalg.norm(rz * np.asarray(self.size)))
        radius = self.size[0]
        if self.kind == "sphere":
            return z + radius
        along = abs(float(rz[2])) * self.size[1]  # cylinder and capsule: half length along their z
        across = radius * math.sqrt(max(0.0, 1.0 - float(rz[2]) ** 2))
        return z + along + (radius if self.kind == "capsule" else across)


@dataclass(frozen=True)
class Obstacle:
    """Primitives that move together; ``pose`` is the obstacle frame in the robot base frame."""

    name: str
    primitives: tuple[Primitive, ...]
    pose: pin.SE3
    movable: bool = False


@dataclass(frozen=True)
class Contact:
    """Two things (links or obstacles) closer than the margin; ``distance`` in m, negative when they overlap."""

    first: str
    second: str
    distance: float

    def __str__(self) -> str:
        return f"{self.first} and {self.second} {'overlap' if self.distance < 0 else 'are'} {abs(self.distance) * 1e3:.1f} mm"


@dataclass(frozen=True)
class Clearance:
    """The result of one check: the smallest signed distance over the checked pairs (m, at most
    the margin) and every pair closer than the margin, nearest first (``contacts``: given, or
    built by ``pairs()`` the first time they are asked for; most checks need the distance alone)."""

    distance: float
    pairs: tuple[Contact, ...] | Callable[[], tuple[Contact, ...]] = ()

    @cached_property
    def contacts(self) -> tuple[Contact, ...]:
        return self.pairs() if callable(self.pairs) else self.pairs

    def below(self, limit: float = 0.0) -> tuple[Contact, ...]:
        """The pairs closer than ``limit`` (m); with the default, those that overlap."""
        return tuple(c for c in self.contacts if c.distance < limit)

    def describe(self, limit: float = 0.0) -> str:
        """One line for people: the pairs closer than ``limit``, nearest first."""
        hits = self.below(limit)
        return "; ".join(str(c) for c in hits[:3]) + (f" (+{len(hits) - 3} more)" if len(hits) > 3 else "")


class CollisionWorld:
    """A robot among obstacles, ready for repeated checks at configurations ``q`` (Pinocchio's)."""

    def __init__(self, robot, obstacles: Iterable[Obstacle] = (), *, margin: float = MARGIN):
        from robots.model import exclude_disabled_collisions, joint_addresses, qpos_indices, robot_spec

        mujoco = import_mujoco()
        spec, prefix = robot_spec(robot.spec, geometry=True)
        for geom in spec.geoms:
            geom.contype, geom.conaffinity, geom.margin = ROBOT, ROBOT, margin
        exclude_disabled_collisions(spec, robot.spec.disabled_collisions, prefix)
        self.obstacles = {o.name: o for o in obstacles}
        for obstacle in self.obstacles.values():
            _add_obstacle(spec, obstacle, margin, mujoco)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.robot, self.margin, self._mj = robot, margin, mujoco
        self._qpos_of, self._q_of = qpos_indices(robot, joint_addresses(self.model, robot.spec, prefix))
        self._owners, self._owner_of_geom = _owners(self.model, prefix, mujoco)
        self._index = {name: i for i, name in enumerate(self._owners)}
        self._mocap = {
            name: int(self.model.body_mocapid[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, f"obstacle/{name}")])
            for name, o in self.obstacles.items()
            if o.movable
        }
        self._placed: dict[str, bytes] = {}  # movable obstacle -> its pose's bytes, as last put
        self._ignore_tables: dict[tuple, np.ndarray] = {}
        for name, o in self.obstacles.items():
            if o.movable:
                self.move(name, o.pose)

    @property
    def links(self) -> list[str]:
        """The robot's links that have collision geometry."""
        return [n for n in self._owners if n not in self.obstacles]

    def move(self, name: str, pose: pin.SE3) -> None:
        """Put the movable obstacle ``name`` at ``pose`` (robot base frame) for the next checks."""
        key = pose.homogeneous.tobytes()
        if self._placed.get(name) == key:  # the phase checks put the object back where it was most of the time
            return
        i = self._mocap[name]
        self.data.mocap_pos[i] = pose.translation
        self.data.mocap_quat[i] = quaternion_wxyz(pose)
        self._placed[name] = key

    def check(self, q: np.ndarray, *, ignore: Iterable[tuple[str, str]] = ()) -> Clearance:
        """The clearance at ``q``; ``ignore`` lists (link or obstacle, link or obstacle) pairs
        allowed to touch (the fingers and the held object, say)."""
        mj, m, d = self._mj, self.model, self.data
        d.qpos[self._qpos_of] = np.asarray(q)[self._q_of]
        mj.mj_kinematics(m, d)
        mj.mj_collision(m, d)
        if not d.ncon:
            return Clearance(self.margin)
        owners = self._owner_of_geom[d.contact.geom[: d.ncon]]
        low, high = owners.min(axis=1), owners.max(axis=1)
        codes, dist = low * len(self._owners) + high, d.contact.dist[: d.ncon].copy()  # the buffer is reused
        checked = (low != high) & ~self._ignored(ignore)[codes] if ignore else low != high
        if not checked.all():
            codes, dist, low, high = codes[checked], dist[checked], low[checked], high[checked]
        if not len(dist):
            return Clearance(self.margin)
        return Clearance(min(self.margin, float(dist.min())), lambda: self._contacts(codes, dist, low, high))

    def _contacts(self, codes, dist, low, high) -> tuple[Contact, ...]:
        """Each pair's closest contact, nearest first."""
        order = np.lexsort((dist, codes))  # by pair, nearest first: the first of each pair is its closest
        first = order[np.r_[True, codes[order][1:] != codes[order][:-1]]]
        names = self._owners
        pairs = (Contact(*sorted((names[low[i]], names[high[i]])), float(dist[i])) for i in first)
        return tuple(sorted(pairs, key=lambda c: c.distance))

    def _ignored(self, ignore: Iterable[tuple[str, str]]) -> np.ndarray:
        """(pair codes,) True for the pairs of ``ignore`` (kept for the next checks with the same pairs)."""
        key = tuple(ignore)
        table = self._ignore_tables.get(key)
        if table is None:
            table = np.zeros(len(self._owners) ** 2, dtype=bool)
            codes = [self._pair_code(*pair) for pair in key]
            table[[c for c in codes if c is not None]] = True
            self._ignore_tables[key] = table
        return table

    def _pair_code(self, first: str, second: str) -> int | None:
        """The index code of a (link or obstacle) pair as :meth:`check` numbers pairs; None
        for a name without collision geometry."""
        a, b = self._index.get(first), self._index.get(second)
        if a is None or b is None:
            return None
        return min(a, b) * len(self._owners) + max(a, b)


_WORLDS: OrderedDict[tuple, CollisionWorld] = OrderedDict()
WORLDS_KEPT = 16  # compiled worlds kept for reuse, the least recently used dropped first


def collision_world(robot, obstacles: Iterable[Obstacle] = (), *, margin: float = MARGIN) -> CollisionWorld:
    """A :class:`CollisionWorld` of ``robot`` among ``obstacles``, the same one again while the
    same robot (by content) and obstacles (shapes, and the static ones' poses) come back: a
    batch plans one scene many times, and compiling a world costs about 5 ms. Its movable
    obstacles are put where ``obstacles`` say; a caller moves them before each check anyway."""
    obstacles = list(obstacles)
    key = (robot.digest, margin, tuple(_obstacle_key(o) for o in obstacles))
    world = _WORLDS.get(key)
    if world is None:
        world = _WORLDS[key] = CollisionWorld(robot, obstacles, margin=margin)
        if len(_WORLDS) > WORLDS_KEPT:
            _WORLDS.popitem(last=False)
    else:
        _WORLDS.move_to_end(key)
        for o in obstacles:
            if o.movable:
                world.move(o.name, o.pose)
    return world


def _obstacle_key(o: Obstacle) -> tuple:
    shapes = tuple((p.kind, tuple(p.size), p.pose.homogeneous.tobytes()) for p in o.primitives)
    return (o.name, o.movable, None if o.movable else o.pose.homogeneous.tobytes(), shapes)


def _add_obstacle(spec, obstacle: Obstacle, margin: float, mujoco) -> None:
    if obstacle.movable:
        body = spec.worldbody.add_body(name=f"obstacle/{obstacle.name}", mocap=True)
        frame = pin.SE3.Identity()
        kind = MOVABLE
    else:
        body, frame, kind = spec.worldbody, obstacle.pose, STATIC
    for i, primitive in enumerate(obstacle.primitives):
        pose = frame * primitive.pose
        body.add_geom(
            name=f"obstacle/{obstacle.name}/{i}",
            type=getattr(mujoco.mjtGeom, f"mjGEOM_{primitive.kind.upper()}"),
            size=[*primitive.size, 0.0, 0.0][:3],
            pos=pose.translation.tolist(),
            quat=quaternion_wxyz(pose).tolist(),
            contype=kind,
            conaffinity=ROBOT,
            margin=margin,
        )


def _owners(model, prefix: str, mujoco) -> tuple[list[str], np.ndarray]:
    """(names, owner index per geom): the link (body, without the hand prefix) or obstacle of every geom."""
    from robots.model import geom_links

    names: list[str] = []
    owner = np.zeros(model.ngeom, dtype=int)
    for g, link in enumerate(geom_links(model, prefix)):
        geom = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        name = geom.split("/")[1] if geom.startswith("obstacle/") else link
        if name not in names:
            names.append(name)
        owner[g] = names.index(name)
    return names, owner
