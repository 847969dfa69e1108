"""Offscreen MuJoCo pictures of a robot holding a posture next to an object stand-in.

The robot is drawn with its URDF collision shapes (the visual meshes are COLLADA, which
MuJoCo cannot read), on a table, with the object's primitives at their pose.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from lfo.skill.record import SkillRecord
from lfo_base.mj import import_mujoco
from lfo_base.poses import quaternion_wxyz

TABLE_SIZE = (0.5, 0.6, 0.02)  # half sizes (m)


class RobotRenderer:
    def __init__(self, robot, obj, object_pose: pin.SE3, table_height: float, size: int = 320):
        from lfo_base.gl import select_backend

        select_backend()
        mujoco = import_mujoco()

        from robots.model import joint_addresses, robot_spec

        spec, prefix = robot_spec(robot.spec, geometry=True)
        world = spec.worldbody
        spec.add_material(name="lfo_table", rgba=[0.55, 0.42, 0.3, 1])
        spec.add_material(name="lfo_object", rgba=[0.85, 0.2, 0.2, 1])
        for geom in spec.geoms:
            geom.contype, geom.conaffinity, geom.group = 0, 0, 0
            geom.rgba = [0.75, 0.75, 0.78, 1]
        world.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=list(TABLE_SIZE),
            material="lfo_table",
            pos=[*object_pose.translation[:2].tolist(), table_height - TABLE_SIZE[2]],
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
        body = world.add_body(
            name="lfo_object", pos=object_pose.translation.tolist(), quat=quaternion_wxyz(object_pose).tolist()
        )
        for part in obj.parts:
            kind, kwargs = _geom(part, mujoco)
            body.add_geom(
                type=kind, material="lfo_object", contype=0, conaffinity=0, rgba=[0.85, 0.2, 0.2, part.alpha], **kwargs
            )
        world.add_light(pos=[0.5, -0.5, 2.0], dir=[-0.2, 0.2, -1.0], diffuse=[0.8, 0.8, 0.8], castshadow=False)
        spec.visual.global_.offwidth = max(size, 64)
        spec.visual.global_.offheight = max(size, 64)
        self.model = spec.compile()
        self.model.vis.headlight.ambient[:] = 0.35
        self.model.vis.headlight.diffuse[:] = 0.5
        self.data = mujoco.MjData(self.model)
        self.addresses = joint_addresses(self.model, robot.spec, prefix)
        self.robot = robot
        self.renderer = mujoco.Renderer(self.model, size, size)
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.lookat[:] = [*(0.6 * object_pose.translation[:2]).tolist(), table_height + 0.25]
        self.camera.distance, self.camera.azimuth, self.camera.elevation = 1.6, -140.0, -22.0
        self._mj = mujoco

    def render(self, q: np.ndarray) -> np.ndarray:
        """(size, size, 3) uint8 picture of the robot at Pinocchio configuration ``q``."""
        model = self.robot.model
        for j in range(1, model.njoints):
            self.data.qpos[self.addresses[model.names[j]]] = q[model.idx_qs[j]]
        self._mj.mj_kinematics(self.model, self.data)
        self.renderer.update_scene(self.data, camera=self.camera)
        return self.renderer.render().copy()

    def close(self) -> None:
        self.renderer.close()


def _geom(part, mujoco):
    size, placement = part.placement()
    kind = getattr(mujoco.mjtGeom, f"mjGEOM_{part.kind.upper()}")
    return kind, {"size": size, "pos": placement.translation.tolist(), "quat": quaternion_wxyz(placement).tolist()}


def render_record(record: SkillRecord, out, size: int = 320, *, record_path=None, warn=None):
    """A PNG of the robot at pre-grasp and at grasp (and the last waypoint), labelled; ``size`` in pixels.

    The robot comes from the record's robot file (or the shipped robot it names); ``warn`` is
    told when that file changed since the record was made.
    """
    import io

    from PIL import Image, ImageDraw

    from lfo.skill.record import record_robot
    from lfo_base.atomic import write_atomic
    from lfo_base.errors import InputError

    if not 64 <= size <= 2048:
        raise InputError(f"--size must be between 64 and 2048 pixels, got {size}")
    grasp = record.grasp
    if grasp is None:
        raise InputError("the record has no feasible grasp to render")
    robot = record_robot(record, record_path, warn)
    waypoints = grasp.waypoints + [record.skills[-1].waypoints[0]]
    renderer = RobotRenderer(robot, _record_object(record), record.object.pose.se3(), record.object.table_height_m, size)
    try:
        panels = []
        for wp in waypoints:
            image = Image.fromarray(renderer.render(np.asarray(wp.q)))
            ImageDraw.Draw(image).text((6, 6), f"{robot.name}: {wp.name}", fill=(255, 255, 255))
            panels.append(image)
    finally:
        renderer.close()
    sheet = Image.new("RGB", (size * len(panels), size))
    for i, panel in enumerate(panels):
        sheet.paste(panel, (i * size, 0))
    buffer = io.BytesIO()
    sheet.save(buffer, format="PNG")
    return write_atomic(out, buffer.getvalue())


def _record_object(record: SkillRecord):
    """The record's object: the catalog's, stretched to the recorded size, or the generic stand-in."""
    from grasp_map.catalog import default_catalog
    from lfo.skill.teach import generic_object

    catalog, key = default_catalog(), record.object.key
    if key not in catalog:
        return generic_object(key)
    return catalog[key].scaled(tuple(np.divide(record.object.size_m, catalog[key].size)))
