"""What a head-mounted camera does to a picture after the scene: a rolled head, motion blur,
something in front of the lens, auto-exposure, sensor noise, JPEG compression, and the mirror
image that turns the right hand into a left one.
"""

from __future__ import annotations

import io
import math

import numpy as np

from lfo.synth.randomise import Randomised, ranges

REFERENCE_SIZE = 128  # px: blur lengths and noise levels are stated at this size


def degrade(image: np.ndarray, r: Randomised) -> np.ndarray:
    """``image`` ((H, W, 3) uint8) as the camera of ``r`` records it."""
    from PIL import Image, ImageDraw

    size = image.shape[0]
    picture = Image.fromarray(image)
    if r.roll_deg:
        picture = _rolled(picture, r.roll_deg)
    out = np.asarray(picture).astype(np.float32)
    if r.blur_px:
        out = _motion_blur(out, r.blur_px * size / REFERENCE_SIZE, r.blur_angle_deg)
    if r.occluder is not None:
        x0, y0, x1, y1, *rgb = r.occluder
        shaded = Image.fromarray(np.clip(out, 0, 255).astype(np.uint8))
        ImageDraw.Draw(shaded).ellipse(
            [x0 * size, y0 * size, x1 * size, y1 * size], fill=tuple(int(255 * c) for c in rgb)
        )
        out = np.asarray(shaded).astype(np.float32)
    if r.exposure:
        out = _exposed(out, r.exposure)
    if r.noise_std:
        out = out + np.random.default_rng(r.noise_seed).normal(0.0, r.noise_std, out.shape)
    result = np.clip(out, 0, 255).astype(np.uint8)
    if r.jpeg_quality:
        buffer = io.BytesIO()
        Image.fromarray(result).save(buffer, format="JPEG", quality=r.jpeg_quality)
        result = np.asarray(Image.open(buffer).convert("RGB"))
    if r.left:
        result = result[:, ::-1]
    return np.ascontiguousarray(result)


def _exposed(image: np.ndarray, level: float) -> np.ndarray:
    """``image`` scaled so that its 95th-percentile brightness is ``level`` (within the gains
    the randomisation allows), as a camera's auto-exposure does."""
    low, high = ranges()["exposure"]["gain"]
    bright = float(np.percentile(image.mean(axis=-1), 95)) or 1.0
    return image * min(high, max(low, level / bright))


def _rolled(picture, roll_deg: float):
    """The picture turned ``roll_deg`` about its centre and enlarged just enough that no corner
    is left empty (the camera rolled, not the picture cut)."""
    from PIL import Image

    size, bilinear = picture.size[0], Image.Resampling.BILINEAR
    turn = math.radians(roll_deg)
    zoom = abs(math.cos(turn)) + abs(math.sin(turn))
    big = picture.resize((math.ceil(size * zoom) + 2,) * 2, resample=bilinear)  # a pixel spare: no black corners
    turned = big.rotate(roll_deg, resample=bilinear)
    left = (turned.size[0] - size) // 2
    return turned.crop((left, left, left + size, left + size))


def _motion_blur(image: np.ndarray, length: float, angle_deg: float) -> np.ndarray:
    """``image`` (float, H x W x 3) smeared along a line ``length`` px long at ``angle_deg``."""
    from scipy.ndimage import convolve

    half = max(1, int(math.ceil(length / 2)))
    kernel = np.zeros((2 * half + 1, 2 * half + 1), dtype=np.float32)
    turn = math.radians(angle_deg)
    for t in np.linspace(-length / 2, length / 2, 4 * half + 1):
        kernel[half + int(round(t * math.sin(turn))), half + int(round(t * math.cos(turn)))] += 1.0
    kernel /= kernel.sum()
    return np.stack([convolve(image[..., c], kernel, mode="nearest") for c in range(3)], axis=-1)
