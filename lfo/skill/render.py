"""Offscreen MuJoCo pictures of a robot, the table and the object stand-in, posed as a record says.

The robot is drawn with its URDF collision shapes (the visual meshes are COLLADA, which
MuJoCo cannot read), on the table the planner checks against (:mod:`lfo.skill.world`),
with the object's primitives where it is at each moment: where the physics check put it
when the record was simulated, else carried rigidly by the hand from the grasp on. An
infeasible record shows the robot where its best candidate failed, the links that collide
there in red.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from lfo.skill.record import Skill, SkillRecord
from lfo.skill.world import TABLE_HALF
from lfo_base.mj import import_mujoco
from lfo_base.poses import quaternion_wxyz

ROBOT_RGBA, HIT_RGBA = [0.75, 0.75, 0.78, 1.0], [0.95, 0.15, 0.1, 1.0]


def add_light(worldbody) -> None:
    """The pictures' light: high, in front of the robot and to its right."""
    worldbody.add_light(pos=[0.5, -0.5, 2.0], dir=[-0.2, 0.2, -1.0], diffuse=[0.8, 0.8, 0.8], castshadow=False)


def scene_camera(mujoco, object_position, table_height: float):
    """The pictures' free camera: looking past the robot at the object at ``object_position``
    (m, robot base frame) on the table at ``table_height`` (m)."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = [*(0.6 * np.asarray(object_position[:2], dtype=float)).tolist(), table_height + 0.25]
    camera.distance, camera.azimuth, camera.elevation = 1.6, -140.0, -22.0
    return camera


class RobotRenderer:
    """Pictures of ``robot`` with ``obj`` (its pose given per picture) on a table at ``table_height``,
    among the scene's other objects (:class:`lfo.skill.scene.SceneObject`, drawn grey)."""

    def __init__(self, robot, obj, object_pose: pin.SE3, table_height: float, size: int = 320, others=()):
        from lfo_base.gl import select_backend

        select_backend()
        mujoco = import_mujoco()

        from robots.model import geom_links, joint_addresses, qpos_indices, robot_spec

        spec, prefix = robot_spec(robot.spec, geometry=True)
        world = spec.worldbody
        spec.add_material(name="lfo_table", rgba=[0.55, 0.42, 0.3, 1])
        spec.add_material(name="lfo_object", rgba=[0.85, 0.2, 0.2, 1])
        for geom in spec.geoms:
            geom.contype, geom.conaffinity, geom.group = 0, 0, 0
            geom.rgba = ROBOT_RGBA
        world.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=list(TABLE_HALF),
            material="lfo_table",
            pos=[*object_pose.translation[:2].tolist(), table_height - TABLE_HALF[2]],
            contype=0,
            conaffinity=0,
        )
        world.add_geom(
            type=mujoco.mjtGeom.mjGEOM_PLANE,
            size=[3, 3, 0.1],
            rgba=[0.3, 0.32, 0.36, 1],
            pos=[0, 0, table_height - 0.6],
            contype=0,
            conaffinity=0,
        )
        _add_scene_objects(world, others, mujoco)
        body = world.add_body(name="lfo_object", mocap=True)
        for part in obj.drawn_parts:
            kind, kwargs = _geom(part, mujoco)
            body.add_geom(
                type=kind, material="lfo_object", contype=0, conaffinity=0, rgba=[0.85, 0.2, 0.2, part.alpha], **kwargs
            )
        add_light(world)
        spec.visual.global_.offwidth = max(size, 64)
        spec.visual.global_.offheight = max(size, 64)
        self.model = spec.compile()
        self.model.vis.headlight.ambient[:] = 0.35
        self.model.vis.headlight.diffuse[:] = 0.5
        self.data = mujoco.MjData(self.model)
        self._qpos_of, self._q_of = qpos_indices(robot, joint_addresses(self.model, robot.spec, prefix))
        self.robot, self.object_pose, self.prefix = robot, object_pose, prefix
        self.renderer = mujoco.Renderer(self.model, size, size)
        self.camera = scene_camera(mujoco, object_pose.translation, table_height)
        self._mj = mujoco
        self._mocap = int(self.model.body_mocapid[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, "lfo_object")])
        links = geom_links(self.model, prefix)
        self._links = {  # robot geom -> its link
            g: link for g, link in enumerate(links) if self.model.geom_bodyid[g] != 0 and link != "lfo_object"
        }

    def render(self, q: np.ndarray, object_pose: pin.SE3 | None = None, highlight=()) -> np.ndarray:
        """(size, size, 3) uint8 picture at Pinocchio configuration ``q`` with the object at
        ``object_pose`` (default: where it started) and the ``highlight`` links in red."""
        mj = self._mj
        self.data.qpos[self._qpos_of] = np.asarray(q)[self._q_of]
        pose = self.object_pose if object_pose is None else object_pose
        self.data.mocap_pos[self._mocap], self.data.mocap_quat[self._mocap] = pose.translation, quaternion_wxyz(pose)
        for g, link in self._links.items():
            self.model.geom_rgba[g] = HIT_RGBA if link in highlight else ROBOT_RGBA
        mj.mj_kinematics(self.model, self.data)
        self.renderer.update_scene(self.data, camera=self.camera)
        return self.renderer.render().copy()

    def close(self) -> None:
        self.renderer.close()


def _add_scene_objects(world, others, mujoco) -> None:
    from grasp_map.catalog import default_catalog

    for other in others:
        body = world.add_body(pos=other.pose.translation.tolist(), quat=quaternion_wxyz(other.pose).tolist())
        for part in default_catalog()[other.key].drawn_parts:
            kind, kwargs = _geom(part, mujoco)
            body.add_geom(type=kind, contype=0, conaffinity=0, rgba=[0.75, 0.75, 0.7, part.alpha], **kwargs)


def _geom(part, mujoco):
    size, placement = part.placement()
    kind = getattr(mujoco.mjtGeom, f"mjGEOM_{part.kind.upper()}")
    return kind, {"size": size, "pos": placement.translation.tolist(), "quat": quaternion_wxyz(placement).tolist()}


def render_record(record: SkillRecord, out, size: int = 320, *, record_path=None, warn=None):
    """A PNG of the record, labelled panels of ``size`` pixels: a feasible record at pre-grasp,
    grasp and where the hand lets go; an infeasible one where its best candidate failed.

    The robot comes from the record's robot file (or the shipped robot it names); ``warn`` is
    told when that file changed since the record was made.
    """
    import io

    from PIL import Image, ImageDraw

    from lfo.skill.record import record_object, record_robot, record_scene
    from lfo_base.atomic import write_atomic
    from lfo_base.errors import InputError

    if not 64 <= size <= 2048:
        raise InputError(f"--size must be between 64 and 2048 pixels, got {size}")
    from lfo_base.gl import select_backend

    select_backend()  # before the physics check imports MuJoCo: it reads MUJOCO_GL once
    robot = record_robot(record, record_path, warn)
    panels = _panels(record, robot) if record.feasible else _failure_panel(record, robot)
    others = record_scene(record).objects
    renderer = RobotRenderer(
        robot, record_object(record), record.object.pose.se3(), record.object.table_height_m, size, others
    )
    try:
        images = []
        for label, q, object_pose, highlight in panels:
            image = Image.fromarray(renderer.render(np.asarray(q), object_pose, highlight))
            ImageDraw.Draw(image).text((6, 6), f"{robot.name}: {label}", fill=(255, 255, 255))
            images.append(image)
    finally:
        renderer.close()
    sheet = Image.new("RGB", (size * len(images), size))
    for i, panel in enumerate(images):
        sheet.paste(panel, (i * size, 0))
    buffer = io.BytesIO()
    sheet.save(buffer, format="PNG")
    return write_atomic(out, buffer.getvalue())


def _panels(record: SkillRecord, robot) -> list[tuple]:
    """(label, q, object pose, highlighted links) of the pre-grasp, the grasp and the release."""
    grasp, release = record.grasp, record.skills[-1]
    start = record.object.pose.se3()
    at_grasp = np.asarray(grasp.waypoints[-1].q)
    letting_go = np.asarray(release.waypoints[0].q)
    carried = robot.fk(letting_go) * robot.fk(at_grasp).actInv(start)  # held rigidly from the grasp on
    simulated = _simulated_object(record, robot)
    if simulated is not None:
        carried = simulated
    return [
        (grasp.waypoints[0].name, grasp.waypoints[0].q, start, ()),
        (grasp.waypoints[-1].name, at_grasp, start, ()),
        (release.waypoints[0].name, letting_go, carried, ()),
    ]


def _simulated_object(record: SkillRecord, robot) -> pin.SE3 | None:
    """Where physics has the object as the hand lets go, for a record that was simulated."""
    if record.verification is None or record.verification.physics is None:
        return None
    from grasp_map.hand_map import hand_map_for
    from lfo.skill.record import record_object, record_scene
    from lfo.skill.simulate import simulate

    result = simulate(record, robot, hand_map_for(robot), record_object(record), record_scene(record))
    index = next((i for i, s in enumerate(record.skills) if s.skill is Skill.RELEASE), len(record.skills)) - 1
    return result.object_poses[index] if 0 <= index < len(result.object_poses) else None


def _failure_panel(record: SkillRecord, robot) -> list[tuple]:
    """One panel: the robot where the best-ranked rejected candidate failed (home if none got that
    far), its colliding links in red, labelled with the reason."""
    failed = next((c for c in record.rejected_candidates if c.q is not None), None)
    if failed is None:
        reason = record.rejected_candidates[0].reason if record.rejected_candidates else "no candidate"
        return [(f"NOT feasible: {reason}"[:90], robot.home, None, ())]
    return [(f"NOT feasible: {failed.reason}"[:90], np.asarray(failed.q), None, tuple(failed.links))]
