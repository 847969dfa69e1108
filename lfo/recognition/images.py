"""Reading grasp images: any JPEG/PNG of any size, EXIF orientation respected, resized the
same way for training and inference (a square resize to the model's input size).

Framing policy. The model was trained on first-person frames with the grasping hand and its
object filling the middle of the picture. A full frame is used whole (squashed to a square,
as in training). With a hand box (pixels ``x0 y0 x1 y1`` of the image as shown, after its EXIF
rotation) the image is cropped to a square around the box first: centred on it, its side
:data:`BOX_MARGIN` times the box's longer side, so the object in the hand stays in view;
parts outside the image are filled with its mean colour.
"""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import numpy as np

from lfo.datasets import HandBox
from lfo_base.errors import InputError, NotFoundError

BOX_MARGIN = 1.5  # the square crop around a hand box, in units of the box's longer side


def load_image(path: str | Path, size: int, hand_box: HandBox | None = None) -> np.ndarray:
    """(size, size, 3) uint8 RGB image, cropped around ``hand_box`` when given (see the module
    docstring); raises a one-line error for missing or unreadable files and bad boxes."""
    from PIL import Image, ImageOps

    with _opened(path) as im:
        if hand_box is None:
            im.draft("RGB", (size, size))  # JPEG: decode at the smallest scale still >= size (much faster)
        im = ImageOps.exif_transpose(im).convert("RGB")
        if hand_box is not None:
            im = _around(im, hand_box, Path(path))
        return np.asarray(im.resize((size, size), Image.Resampling.BILINEAR), dtype=np.uint8).copy()


def check_image(path: str | Path) -> None:
    """Raise the one-line error :func:`load_image` would, without decoding the pixels: what the
    commands call before a model loads, so a bad file is reported at once."""
    with _opened(path) as im:
        im.verify()


@contextmanager
def _opened(path: str | Path):
    """PIL's image at ``path``; a missing, foreign or broken file is a one-line error."""
    from PIL import Image, UnidentifiedImageError

    path = Path(path)
    if not path.exists():
        raise NotFoundError(f"image {path}: file does not exist")
    if path.is_dir():
        raise InputError(f"image {path}: is a directory, expected an image file")
    try:
        with Image.open(path) as im:
            yield im
    except UnidentifiedImageError:
        raise InputError(f"image {path}: not an image PIL can read (expected JPEG or PNG)") from None
    except (OSError, ValueError, SyntaxError) as err:
        raise InputError(f"image {path}: unreadable ({err})") from None


def _around(im, box: HandBox, path: Path):
    """The square crop of ``im`` around the hand box (padded with the mean colour off the image)."""
    from PIL import Image

    x0, y0, x1, y1 = box
    if x1 <= 0 or y1 <= 0 or x0 >= im.width or y0 >= im.height:
        raise InputError(f"image {path}: the hand box {box} lies outside the {im.width} x {im.height} image")
    side = BOX_MARGIN * max(x1 - x0, y1 - y0)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    left, top = round(cx - side / 2), round(cy - side / 2)
    side = max(1, round(side))
    mean = tuple(int(v) for v in np.asarray(im, dtype=np.float64).reshape(-1, 3).mean(axis=0))
    canvas = Image.new("RGB", (side, side), mean)
    canvas.paste(im, (-left, -top))  # the image, shifted: what falls outside the square is cut off
    return canvas
