"""The MuJoCo scene of the renderer: the MyoHand right forearm and hand, one object stand-in
made of primitive slots, a backdrop and a light, rendered offscreen.

World frame: the MyoHand model's (z up; the forearm points along -y at about 1.5 m).
The hand frame (:class:`HandFrame`) is computed from the metacarpal and proximal phalanx
bodies: ``palm`` on the palm skin, ``normal`` out of the palm, ``fingers`` toward the
fingertips and ``across`` toward the thumb side. Postures are set kinematically (the
model's 39 muscles are ignored).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from grasp_map.grip_pose import HandAxes
from lfo.synth.textures import NAMES as TEXTURES
from lfo.synth.textures import texture
from lfo_base.gl import select_backend
from lfo_base.mj import import_mujoco, mujoco_warnings_ignored
from lfo_base.poses import quaternion_wxyz, rotation_z_to

OBJECT_SLOTS = 10
SKIN_GROUP = 4
SHOWN_GROUP = 2
HIDDEN_GROUP = 5
THUMB_JOINTS = ("cmc_flexion_r", "cmc_abduction_r", "mp_flexion_r", "ip_flexion_r")
TIP_SITES = {"thumb": "THtip_r", "index": "IFtip_r", "middle": "MFtip_r", "ring": "RFtip_r", "little": "LFtip_r"}
FINGER_JOINTS = {
    "thumb": THUMB_JOINTS,
    "index": ("mcp2_flexion_r", "pm2_flexion_r", "md2_flexion_r"),
    "middle": ("mcp3_flexion_r", "pm3_flexion_r", "md3_flexion_r"),
    "ring": ("mcp4_flexion_r", "pm4_flexion_r", "md4_flexion_r"),
    "little": ("mcp5_flexion_r", "pm5_flexion_r", "md5_flexion_r"),
}
# Bodies whose origins are a finger's joints, proximal to distal; with the tip site they
# bound the finger's three segments.
_FINGER_BODIES = {
    "thumb": ("firstmc_r", "proximal_thumb_r", "distal_thumb_r"),
    "index": ("2proxph_r", "midph2_r", "distph2_r"),
    "middle": ("3proxph_r", "midph3_r", "distph3_r"),
    "ring": ("4proxph_r", "midph4_r", "distph4_r"),
    "little": ("5proxph_r", "midph5_r", "distph5_r"),
}
# Which segment (0 proximal .. 2 distal) each finger joint moves first.
SEGMENT_OF_JOINT = {
    "cmc_flexion_r": 0,
    "cmc_abduction_r": 0,
    "mp_flexion_r": 1,
    "ip_flexion_r": 2,
    **{f"mcp{i}_flexion_r": 0 for i in range(2, 6)},
    **{f"pm{i}_flexion_r": 1 for i in range(2, 6)},
    **{f"md{i}_flexion_r": 2 for i in range(2, 6)},
}
WRIST_JOINTS = ("pro_sup_r", "deviation_r", "flexion_r")
HAND_BASE = "capitate_r"  # the body all fingers hang from: object poses are kept relative to it
_METACARPALS = ("secondmc_r", "thirdmc_r", "fourthmc_r", "fifthmc_r")
_PROXIMAL = ("2proxph_r", "3proxph_r", "4proxph_r", "5proxph_r")
_PALM_SKIN = 0.013  # m from the metacarpal bones to the palm surface
_SHOWN_ROOT = "radius_r"  # the forearm and hand: the radius subtree plus the ulna


@dataclass(frozen=True)
class HandFrame:
    """Hand frame in world coordinates (m); axes are unit vectors."""

    palm: np.ndarray
    normal: np.ndarray
    fingers: np.ndarray
    across: np.ndarray
    tips: dict[str, np.ndarray]
    forearm: np.ndarray  # unit vector from elbow to wrist

    def axes(self, pads: np.ndarray) -> HandAxes:
        """The hand's grasp geometry in the world, with the pinch point ``pads`` (m)."""
        return HandAxes(self.palm, pads, self.normal, self.fingers, self.across)


@dataclass(frozen=True)
class View:
    """A free camera: looks at ``lookat`` from ``distance`` m; angles in degrees (MuJoCo convention)."""

    lookat: np.ndarray
    distance: float
    azimuth: float
    elevation: float


@dataclass(frozen=True)
class Lighting:
    direction: np.ndarray  # world, the way the light travels
    diffuse: float
    ambient: float
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)


class HandScene:
    """One offscreen renderer of the hand scene at ``size`` x ``size`` pixels."""

    def __init__(self, size: int):
        select_backend()
        mujoco = import_mujoco()
        import myo_sim

        self._mj = mujoco
        with mujoco_warnings_ignored():  # myo-sim attaches specs without a prefix
            spec = myo_sim.load_spec("myohand")
        shown = {b.name for b in _subtree(spec.body(_SHOWN_ROOT))} | {"ulna_r"}
        for geom in spec.geoms:
            if geom.parent.name not in shown or geom.group != SKIN_GROUP:
                geom.group = HIDDEN_GROUP
        for light in spec.lights:
            light.active = False
        for name in TEXTURES[1:]:
            tex = spec.add_texture(name=f"lfo_{name}", type=mujoco.mjtTexture.mjTEXTURE_2D)
            img = texture(name)
            tex.width, tex.height, tex.nchannel = img.shape[1], img.shape[0], 3
            tex.data = img.tobytes()
        obj = spec.worldbody.add_body(name="lfo_object", mocap=True)
        for i in range(OBJECT_SLOTS):
            spec.add_material(name=f"lfo_slot{i}", rgba=[1, 1, 1, 1], texuniform=True, texrepeat=[6, 6])
            obj.add_geom(
                name=f"lfo_slot{i}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[0.01, 0.01, 0.01],
                material=f"lfo_slot{i}",
                group=HIDDEN_GROUP,
                contype=0,
                conaffinity=0,
            )
        spec.add_material(name="lfo_backdrop", rgba=[0.5, 0.5, 0.5, 1], texrepeat=[3, 3])
        back = spec.worldbody.add_body(name="lfo_backdrop", mocap=True)
        back.add_geom(
            name="lfo_backdrop",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[1.5, 1.5, 0.01],
            material="lfo_backdrop",
            group=SHOWN_GROUP,
            contype=0,
            conaffinity=0,
        )
        spec.worldbody.add_light(
            name="lfo_sun", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, dir=[0, 0, -1], castshadow=False
        )
        spec.visual.global_.offwidth = max(size, 64)
        spec.visual.global_.offheight = max(size, 64)
        with mujoco_warnings_ignored():  # myo-sim attaches specs without a prefix
            self.model = model = spec.compile()
        self.data = mujoco.MjData(model)
        self.size = size

        def ident(kind, name):
            return mujoco.mj_name2id(model, kind, name)

        self._joint_adr = {
            mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j): int(model.jnt_qposadr[j]) for j in range(model.njnt)
        }
        self.joint_limits = {
            name: tuple(model.jnt_range[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)])
            for name in self._joint_adr
        }
        self._tips = {f: ident(mujoco.mjtObj.mjOBJ_SITE, s) for f, s in TIP_SITES.items()}
        self._mc = [ident(mujoco.mjtObj.mjOBJ_BODY, n) for n in _METACARPALS]
        self._pp = [ident(mujoco.mjtObj.mjOBJ_BODY, n) for n in _PROXIMAL]
        self._finger_bodies = {f: [ident(mujoco.mjtObj.mjOBJ_BODY, b) for b in bs] for f, bs in _FINGER_BODIES.items()}
        self._base = ident(mujoco.mjtObj.mjOBJ_BODY, HAND_BASE)
        self._elbow = ident(mujoco.mjtObj.mjOBJ_BODY, "ulna_r")
        self._wrist = ident(mujoco.mjtObj.mjOBJ_BODY, "lunate_r")
        self._skin = np.flatnonzero(model.geom_group == SKIN_GROUP)
        self._nails = self._skin[model.geom_type[self._skin] == mujoco.mjtGeom.mjGEOM_ELLIPSOID]
        self._slots = [ident(mujoco.mjtObj.mjOBJ_GEOM, f"lfo_slot{i}") for i in range(OBJECT_SLOTS)]
        model.geom_sameframe[self._slots] = 0  # slot poses change at run time
        self._slot_mats = [ident(mujoco.mjtObj.mjOBJ_MATERIAL, f"lfo_slot{i}") for i in range(OBJECT_SLOTS)]
        self._tex = {name: ident(mujoco.mjtObj.mjOBJ_TEXTURE, f"lfo_{name}") for name in TEXTURES[1:]}
        self._tex["plain"] = -1
        self._object_mocap = int(model.body_mocapid[ident(mujoco.mjtObj.mjOBJ_BODY, "lfo_object")])
        self._back_mocap = int(model.body_mocapid[ident(mujoco.mjtObj.mjOBJ_BODY, "lfo_backdrop")])
        self._back_mat = ident(mujoco.mjtObj.mjOBJ_MATERIAL, "lfo_backdrop")
        self._sun = ident(mujoco.mjtObj.mjOBJ_LIGHT, "lfo_sun")
        self._option = mujoco.MjvOption()
        self._option.geomgroup[:] = 0
        self._option.geomgroup[SKIN_GROUP] = 1
        self._option.geomgroup[SHOWN_GROUP] = 1
        self._option.sitegroup[:] = 0
        for flag in (mujoco.mjtVisFlag.mjVIS_TENDON, mujoco.mjtVisFlag.mjVIS_ACTUATOR):
            self._option.flags[flag] = 0
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self._renderer = mujoco.Renderer(model, size, size)
        self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        self._qpos0 = self.data.qpos.copy()

    # -- posture -------------------------------------------------------------------
    def clamp(self, posture: dict[str, float]) -> dict[str, float]:
        """The posture with every joint inside the model's limits (rad)."""
        out = {}
        for joint, value in posture.items():
            lo, hi = self.joint_limits[joint]
            out[joint] = float(min(hi, max(lo, value)))
        return out

    def pose(self, posture: dict[str, float]) -> HandFrame:
        """Set the joints named in ``posture`` (rad; others at zero) and return the hand frame."""
        qpos = self._qpos0.copy()
        for joint, value in posture.items():
            qpos[self._joint_adr[joint]] = value
        self.data.qpos[:] = qpos
        self._mj.mj_kinematics(self.model, self.data)
        return self.frame()

    def set_joints(self, joints: tuple[str, ...], values) -> None:
        """Change only ``joints`` (rad) from the current posture and update the kinematics."""
        for joint, value in zip(joints, values, strict=True):
            self.data.qpos[self._joint_adr[joint]] = value
        self._mj.mj_kinematics(self.model, self.data)

    def finger_points(self, finger: str) -> np.ndarray:
        """(4, 3) world positions (m) of a finger's three joints, proximal first, and its tip."""
        d = self.data
        return np.vstack([d.xpos[self._finger_bodies[finger]], d.site_xpos[self._tips[finger]]])

    def base_pose(self) -> pin.SE3:
        """World pose of the hand base body (m)."""
        return pin.SE3(self.data.xmat[self._base].reshape(3, 3).copy(), self.data.xpos[self._base].copy())

    def frame(self) -> HandFrame:
        d = self.data
        mc = d.xpos[self._mc].mean(axis=0)
        pp = d.xpos[self._pp].mean(axis=0)
        fingers = _unit(pp - mc)
        across = d.xpos[self._pp[0]] - d.xpos[self._pp[3]]
        across = _unit(across - across.dot(fingers) * fingers)
        normal = np.cross(across, fingers)  # out of the palm of a right hand
        palm = mc + 0.2 * (pp - mc) + _PALM_SKIN * normal
        tips = {f: d.site_xpos[s].copy() for f, s in self._tips.items()}
        forearm = _unit(d.xpos[self._wrist] - d.xpos[self._elbow])
        return HandFrame(palm, normal, fingers, across, tips, forearm)

    # -- object --------------------------------------------------------------------
    def show_object(self, parts, pose: pin.SE3 | None = None, colours=None, textures=None) -> None:
        """Show the stand-in ``parts`` (see :class:`grasp_map.catalog.Part`) with the object frame
        at ``pose`` in the world; ``parts=None`` hides the object.
        ``colours``/``textures`` map a part role to rgb in [0, 1] / a texture name."""
        mj, m = self._mj, self.model
        parts = list(parts or [])
        if len(parts) > OBJECT_SLOTS:
            raise ValueError(f"an object may have at most {OBJECT_SLOTS} parts, got {len(parts)}")
        for i, geom in enumerate(self._slots):
            if i >= len(parts):
                m.geom_group[geom] = HIDDEN_GROUP
                continue
            part = parts[i]
            m.geom_group[geom] = SHOWN_GROUP
            size, placement = part.placement()
            kind = getattr(mj.mjtGeom, f"mjGEOM_{part.kind.upper()}")
            m.geom_type[geom] = kind
            m.geom_size[geom] = size
            m.geom_pos[geom] = placement.translation
            m.geom_quat[geom] = quaternion_wxyz(placement)
            m.geom_rbound[geom] = float(np.linalg.norm(size)) + 0.01
            mat = self._slot_mats[i]
            rgb = (colours or {}).get(part.role, (0.7, 0.7, 0.7))
            m.mat_rgba[mat] = [*rgb, part.alpha]
            m.mat_texid[mat, mj.mjtTextureRole.mjTEXROLE_RGB] = self._tex[(textures or {}).get(part.role, "plain")]
        if parts:
            self.data.mocap_pos[self._object_mocap] = pose.translation
            self.data.mocap_quat[self._object_mocap] = quaternion_wxyz(pose)
        else:
            self.data.mocap_pos[self._object_mocap] = [0.0, 0.0, -10.0]

    # -- rendering -----------------------------------------------------------------
    def render(
        self,
        view: View,
        lighting: Lighting,
        skin: tuple[float, float, float],
        backdrop: tuple[tuple[float, float, float], str],
    ) -> np.ndarray:
        """(size, size, 3) uint8 image of the current posture and object."""
        mj, m, d = self._mj, self.model, self.data
        m.geom_rgba[self._skin] = [*skin, 1.0]
        nail = 0.55 * np.asarray(skin) + 0.45
        m.geom_rgba[self._nails] = [*nail, 1.0]
        cam = self._camera
        cam.lookat[:] = view.lookat
        cam.distance, cam.azimuth, cam.elevation = view.distance, view.azimuth, view.elevation
        az, el = math.radians(view.azimuth), math.radians(view.elevation)
        forward = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        d.mocap_pos[self._back_mocap] = np.asarray(view.lookat) + forward * 0.6
        d.mocap_quat[self._back_mocap] = quaternion_wxyz(rotation_z_to(-forward))
        colour, tex = backdrop
        m.mat_rgba[self._back_mat] = [*colour, 1.0]
        m.mat_texid[self._back_mat, mj.mjtTextureRole.mjTEXROLE_RGB] = self._tex[tex]
        m.light_dir[self._sun] = lighting.direction
        m.light_diffuse[self._sun] = np.asarray(lighting.tint) * lighting.diffuse
        m.vis.headlight.ambient[:] = np.asarray(lighting.tint) * lighting.ambient
        m.vis.headlight.diffuse[:] = 0.15
        m.vis.headlight.specular[:] = 0.05
        mj.mj_kinematics(m, d)
        self._renderer.update_scene(d, camera=cam, scene_option=self._option)
        return self._renderer.render()

    def close(self) -> None:
        self._renderer.close()


def _subtree(body) -> list:
    out = [body]
    for child in body.bodies:
        out += _subtree(child)
    return out


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)
