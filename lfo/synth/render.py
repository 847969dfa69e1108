"""Rendering one synthetic image from its :class:`lfo.synth.sets.ImageItem`."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from grasp_map.catalog import default_catalog
from grasp_map.grips import choose_grip
from grasp_map.hand_map import shipped_hand_map
from lfo.synth.degrade import degrade
from lfo.synth.hold import compute_hold, object_pose
from lfo.synth.scene import HandScene, Lighting, View
from lfo.synth.sets import ImageItem, SetSpec, looks

HAND = "myohand_right"


class GraspRenderer:
    """Renders images of the MyoHand holding object stand-ins; keeps one hold per object look."""

    def __init__(self, size: int, hand_map=None, catalog=None):
        self.scene = HandScene(size)
        self.hand_map = hand_map or shipped_hand_map(HAND)
        self.catalog = catalog or default_catalog()
        self._holds: dict[tuple, tuple] = {}

    def hold(self, obj: str, grasp: str, scale: tuple[float, float, float]):
        """(hold, scaled object, grip) for ``obj`` stretched by ``scale`` in ``grasp``, cached."""
        key = (obj, grasp, tuple(scale))
        if key not in self._holds:
            spec = self.catalog[obj].scaled(scale)
            grip = choose_grip(spec, grasp)
            self._holds[key] = (compute_hold(self.scene, self.hand_map[grasp], spec, grip), spec, grip)
        return self._holds[key]

    def render(self, item: ImageItem, spec: SetSpec) -> np.ndarray:
        """(size, size, 3) uint8 image of ``item``."""
        p, r = item.params, item.params.randomised
        look = looks()[item.object][spec.look][p.look]
        scale = tuple(s * r.object_scale for s in look.scale) if r else look.scale
        hold, obj, grip = self.hold(item.object, item.grasp, scale)
        posture = {j: v + p.finger_noise.get(j, 0.0) for j, v in hold.posture.items()}
        frame = self.scene.pose(self.scene.clamp({**posture, **p.wrist}))
        placed = object_pose(self.scene, hold)
        if spec.object:
            colours = (r.object_colours if r else None) or look.colours
            textures = (r.object_textures if r else None) or look.textures
            self.scene.show_object(obj.drawn_parts, placed, colours, textures)
        else:
            self.scene.show_object(None)
        grip_centre = placed.act(np.asarray(grip.center, dtype=float))
        view, lighting, backdrop = _view(frame, grip_centre, p), _lighting(p), (p.backdrop_rgb, p.backdrop_texture)
        image = self.scene.render(view, lighting, p.skin_rgb, backdrop, r, hand=spec.hand)
        if r is None:
            return image
        if r.other_hand is not None and spec.hand:
            image = self._with_other_hand(image, view, lighting, backdrop, p)
        return degrade(image, r)

    def _with_other_hand(self, image: np.ndarray, view: View, lighting: Lighting, backdrop, p) -> np.ndarray:
        """``image`` (rendered with ``view``, ``lighting`` and ``backdrop``) with the other hand
        of ``p.randomised`` drawn behind the grasping hand and the object (see
        :class:`lfo.synth.randomise.OtherHand`)."""
        scene, other = self.scene, p.randomised.other_hand
        in_front = scene.shown_mask()
        grasp = self.hand_map[other.grasp]
        posture = {j: (1 - other.closure) * grasp.pregrasp[j] + other.closure * grasp.grasp[j] for j in grasp.grasp}
        scene.pose(scene.clamp({**posture, **p.wrist}))
        scene.show_object(None)
        right, up = view.screen_axes()
        half_width = view.distance * math.tan(math.radians(p.randomised.fov_deg / 2))  # m, at the look-at point
        shift = half_width * (up * other.up - right * other.beside)
        hand = scene.render(replace(view, lookat=np.asarray(view.lookat) + shift), lighting, p.skin_rgb, backdrop, p.randomised)
        behind = scene.shown_mask(hand_only=True)[:, ::-1] & ~in_front
        out = image.copy()
        out[behind] = hand[:, ::-1][behind]
        return out

    def close(self) -> None:
        self.scene.close()


def _view(frame, grip_centre: np.ndarray, p) -> View:
    """A head-mounted-like camera: behind the forearm and above it, turned toward the palm side."""
    d = frame.forearm + p.cam_palm_side * frame.normal + p.cam_down * np.array([0.0, 0.0, -1.0])
    d /= np.linalg.norm(d)
    azimuth = math.degrees(math.atan2(d[1], d[0])) + p.cam_yaw_deg
    elevation = math.degrees(math.asin(max(-1.0, min(1.0, d[2]))))
    hand = 0.5 * frame.palm + 0.5 * np.mean(list(frame.tips.values()), axis=0)
    lookat = 0.7 * hand + 0.3 * grip_centre + np.asarray(p.lookat_offset)
    r = p.randomised
    if r is None:
        return View(lookat, p.cam_distance, azimuth, elevation)
    # the hand as large in a wider or narrower view, then nearer or further by the draw
    distance = p.cam_distance * r.distance_scale * math.tan(math.radians(22.5)) / math.tan(math.radians(r.fov_deg / 2))
    return View(lookat + np.asarray(r.head_jitter), distance, azimuth, elevation)


def _lighting(p) -> Lighting:
    az, el = math.radians(p.light_azimuth_deg), math.radians(p.light_elevation_deg)
    towards = -np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    return Lighting(towards, p.light_diffuse, p.light_ambient, p.light_tint)
