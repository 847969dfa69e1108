"""The MuJoCo scene of the renderer: the MyoHand right forearm and hand, one object stand-in
made of primitive slots, a backdrop and a light, rendered offscreen; for a randomised set
(:class:`lfo.synth.randomise.Randomised`) also up to three coloured lights with shadows, a
tabletop, background clutter, a sleeve, a textured skin and another field of view.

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
from lfo.synth.randomise import Randomised
from lfo.synth.textures import NAMES as TEXTURES
from lfo.synth.textures import texture
from lfo_base.gl import select_backend
from lfo_base.mj import import_mujoco, mujoco_warnings_ignored
from lfo_base.poses import quaternion_wxyz, rotation_z_to

OBJECT_SLOTS = 10
CLUTTER_SLOTS = 4
LIGHTS = 3  # the sun, and the extra lights of a randomised set
DEFAULT_FOV_DEG = 45.0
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
_FOREARM = ("radius_r", "ulna_r")  # the bodies a sleeve covers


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

    @property
    def forward(self) -> np.ndarray:
        """Unit vector from the camera to the look-at point (world)."""
        az, el = math.radians(self.azimuth), math.radians(self.elevation)
        return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])

    def screen_axes(self) -> tuple[np.ndarray, np.ndarray]:
        """(right, up): the unit vectors of the image's x and y axes in the world."""
        forward = self.forward
        right = np.cross(forward, [0.0, 0.0, 1.0])
        right /= np.linalg.norm(right) or 1.0
        return right, np.cross(right, forward)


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
        _add_randomised_parts(spec, mujoco)
        spec.worldbody.add_light(
            name="lfo_sun", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, dir=[0, 0, -1], castshadow=False
        )
        for i in range(1, LIGHTS):
            spec.worldbody.add_light(
                name=f"lfo_light{i}", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, dir=[0, 0, -1], castshadow=False, active=False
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
        self._lights = [self._sun] + [ident(mujoco.mjtObj.mjOBJ_LIGHT, f"lfo_light{i}") for i in range(1, LIGHTS)]
        self._forearm = self._skin[np.isin(model.geom_bodyid[self._skin], [ident(mujoco.mjtObj.mjOBJ_BODY, b) for b in _FOREARM])]
        self._skin_mats = np.unique(model.geom_matid[self._skin])
        self._skin_mat_tex = model.mat_texid[self._skin_mats].copy()
        self._table = ident(mujoco.mjtObj.mjOBJ_GEOM, "lfo_table")
        self._table_mat = ident(mujoco.mjtObj.mjOBJ_MATERIAL, "lfo_table")
        self._clutter = [ident(mujoco.mjtObj.mjOBJ_GEOM, f"lfo_clutter{i}") for i in range(CLUTTER_SLOTS)]
        self._clutter_mats = [ident(mujoco.mjtObj.mjOBJ_MATERIAL, f"lfo_clutter{i}") for i in range(CLUTTER_SLOTS)]
        model.geom_sameframe[[self._table, *self._clutter]] = 0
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
        randomised: Randomised | None = None,
        *,
        hand: bool = True,
    ) -> np.ndarray:
        """(size, size, 3) uint8 image of the current posture and object, with the scene draws of
        ``randomised`` where given (the camera effects are :func:`lfo.synth.degrade.degrade`'s);
        without ``hand`` the hand is left out of the picture (it still places the table)."""
        mj, m, d = self._mj, self.model, self.data
        if randomised is not None:
            skin = tuple(min(1.0, max(0.0, s + j)) for s, j in zip(skin, randomised.skin_jitter, strict=True))
        m.geom_rgba[self._skin] = [*skin, 1.0]
        nail = 0.55 * np.asarray(skin) + 0.45
        m.geom_rgba[self._nails] = [*nail, 1.0]
        cam = self._camera
        cam.lookat[:] = view.lookat
        cam.distance, cam.azimuth, cam.elevation = view.distance, view.azimuth, view.elevation
        forward = view.forward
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
        self._randomise(randomised, view)
        mj.mj_kinematics(m, d)
        mj.mj_camlight(m, d)  # the lights' world directions: without them no light but the headlight shades
        self._option.geomgroup[SKIN_GROUP] = int(hand)
        self._renderer.update_scene(d, camera=cam, scene_option=self._option)
        return self._renderer.render()

    def _randomise(self, r: Randomised | None, view: View) -> None:
        """Set (or, with ``r`` None, undo) the scene draws of a randomised image."""
        m = self.model
        m.vis.global_.fovy = r.fov_deg if r else DEFAULT_FOV_DEG
        m.mat_texid[self._skin_mats] = self._skin_mat_tex
        m.mat_texrepeat[self._back_mat] = [r.backdrop_repeat] * 2 if r else [3, 3]
        for i, light in enumerate(self._lights):
            m.light_active[light] = r is None and i == 0 or (r is not None and i < len(r.lights))
            m.light_castshadow[light] = bool(r and r.shadows and i == 0)
        self._renderer.scene.flags[self._mj.mjtRndFlag.mjRND_SHADOW] = int(bool(r and r.shadows))
        m.geom_group[[self._table, *self._clutter]] = HIDDEN_GROUP
        if r is None:
            return
        m.vis.headlight.ambient[:] = r.ambient
        for light, spec in zip(self._lights, r.lights, strict=False):
            az, el = math.radians(spec.azimuth_deg), math.radians(spec.elevation_deg)
            m.light_dir[light] = -np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
            m.light_diffuse[light] = np.asarray(spec.rgb) * spec.diffuse
        if r.sleeve_rgb is not None:
            m.geom_rgba[self._forearm] = [*r.sleeve_rgb, 1.0]
        if r.skin_texture != "plain":
            m.mat_texid[self._skin_mats, self._mj.mjtTextureRole.mjTEXROLE_RGB] = self._tex[r.skin_texture]
        if r.table_rgb is not None:
            self._place_table(r)
        self._place_clutter(r, view)

    def _place_table(self, r: Randomised) -> None:
        """A level tabletop ``r.table_drop`` below the lowest point of the hand and the object."""
        m, d = self.model, self.data
        self._mj.mj_kinematics(m, d)
        shown = [g for g in self._slots if m.geom_group[g] == SHOWN_GROUP]
        lowest = min([*(d.geom_xpos[g][2] - m.geom_rbound[g] for g in shown), *(d.site_xpos[s][2] for s in self._tips.values())])
        m.geom_pos[self._table] = [*d.site_xpos[self._tips["middle"]][:2], lowest - 0.01 - r.table_drop]
        m.geom_group[self._table] = SHOWN_GROUP
        m.mat_rgba[self._table_mat] = [*r.table_rgb, 1.0]
        m.mat_texid[self._table_mat, self._mj.mjtTextureRole.mjTEXROLE_RGB] = self._tex[r.table_texture]

    def _place_clutter(self, r: Randomised, view: View) -> None:
        """The background things, placed in the camera's frame beyond the look-at point."""
        m, mj = self.model, self._mj
        forward = view.forward
        right, up = view.screen_axes()
        for geom, mat, thing in zip(self._clutter, self._clutter_mats, r.clutter, strict=False):
            beyond, across, high = thing.offset
            m.geom_type[geom] = getattr(mj.mjtGeom, f"mjGEOM_{thing.kind.upper()}")
            m.geom_size[geom] = thing.size
            m.geom_rbound[geom] = float(np.linalg.norm(thing.size)) + 0.01
            m.geom_pos[geom] = np.asarray(view.lookat) + beyond * forward + across * right + high * up
            m.geom_group[geom] = SHOWN_GROUP
            m.mat_rgba[mat] = [*thing.rgb, 1.0]
            m.mat_texid[mat, mj.mjtTextureRole.mjTEXROLE_RGB] = self._tex[thing.texture]

    def shown_mask(self, *, hand_only: bool = False) -> np.ndarray:
        """(size, size) bool: the pixels of the last render that show the hand's skin and,
        unless ``hand_only``, the object (a segmentation render of the same scene)."""
        self._renderer.enable_segmentation_rendering()
        try:
            seg = self._renderer.render()
        finally:
            self._renderer.disable_segmentation_rendering()
        shown = self._skin if hand_only else np.concatenate([self._skin, self._slots])
        return (seg[..., 1] == self._mj.mjtObj.mjOBJ_GEOM) & np.isin(seg[..., 0], shown)

    def close(self) -> None:
        self._renderer.close()


def _add_randomised_parts(spec, mujoco) -> None:
    """The tabletop and the clutter slots of a randomised set, hidden until one uses them
    (world-fixed geoms moved at run time)."""
    spec.add_material(name="lfo_table", rgba=[0.5, 0.5, 0.5, 1], texrepeat=[8, 8])
    spec.worldbody.add_geom(
        name="lfo_table", type=mujoco.mjtGeom.mjGEOM_BOX, size=[1.0, 1.0, 0.005], material="lfo_table",
        group=HIDDEN_GROUP, contype=0, conaffinity=0,
    )
    for i in range(CLUTTER_SLOTS):
        spec.add_material(name=f"lfo_clutter{i}", rgba=[1, 1, 1, 1], texuniform=True, texrepeat=[4, 4])
        spec.worldbody.add_geom(
            name=f"lfo_clutter{i}", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.02, 0.02, 0.02], material=f"lfo_clutter{i}",
            group=HIDDEN_GROUP, contype=0, conaffinity=0,
        )


def _subtree(body) -> list:
    out = [body]
    for child in body.bodies:
        out += _subtree(child)
    return out


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)
