"""Procedural greyscale textures for object stand-ins and backdrops.

Textures are made in memory (nothing is read from disk) and tinted by the material
colour at render time, so one texture serves every colour.
"""

from __future__ import annotations

import numpy as np

SIZE = 64
NAMES = ("plain", "checker", "stripes", "label", "dots", "noise", "grain")


def texture(name: str, size: int = SIZE) -> np.ndarray:
    """(size, size, 3) uint8 greyscale image for texture ``name``; ``plain`` is all white."""
    y, x = np.mgrid[0:size, 0:size] / size
    if name == "plain":
        grey = np.ones_like(x)
    elif name == "checker":
        grey = 0.55 + 0.45 * (((x * 4).astype(int) + (y * 4).astype(int)) % 2)
    elif name == "stripes":
        grey = 0.6 + 0.4 * ((y * 6).astype(int) % 2)
    elif name == "label":
        grey = np.where((y > 0.3) & (y < 0.7), 1.0, 0.55) - 0.25 * ((np.abs(y - 0.5) < 0.04) & (x % 0.25 < 0.15))
    elif name == "dots":
        rng = np.random.default_rng(7)
        grey = np.ones_like(x)
        for cx, cy in rng.random((18, 2)):
            grey[(x - cx) ** 2 + (y - cy) ** 2 < 0.0025] = 0.45
    elif name == "noise":
        rng = np.random.default_rng(11)
        grey = 0.8 + 0.2 * rng.random(x.shape)
    elif name == "grain":
        grey = 0.85 + 0.15 * np.sin(2 * np.pi * (y * 9 + 0.6 * np.sin(2 * np.pi * x * 2)))
    else:
        raise ValueError(f"unknown texture {name!r} (known: {', '.join(NAMES)})")
    return (np.clip(grey, 0.0, 1.0)[..., None].repeat(3, axis=2) * 255).astype(np.uint8)
