"""Reading grasp images: any JPEG/PNG of any size, EXIF orientation respected, resized the
same way for training and inference (a square resize to the model's input size)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lfo_base.errors import InputError, NotFoundError


def load_image(path: str | Path, size: int) -> np.ndarray:
    """(size, size, 3) uint8 RGB image; raises a one-line error for missing or unreadable files."""
    from PIL import Image, ImageOps, UnidentifiedImageError

    path = Path(path)
    if not path.exists():
        raise NotFoundError(f"image {path}: file does not exist")
    if path.is_dir():
        raise InputError(f"image {path}: is a directory, expected an image file")
    try:
        with Image.open(path) as im:
            im.draft("RGB", (size, size))  # JPEG: decode at the smallest scale still >= size (much faster)
            im = ImageOps.exif_transpose(im)
            im = im.convert("RGB").resize((size, size), Image.Resampling.BILINEAR)
            return np.asarray(im, dtype=np.uint8).copy()
    except UnidentifiedImageError:
        raise InputError(f"image {path}: not an image PIL can read (expected JPEG or PNG)") from None
    except (OSError, ValueError, SyntaxError) as err:
        raise InputError(f"image {path}: unreadable ({err})") from None
