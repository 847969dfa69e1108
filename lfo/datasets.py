"""Labelled grasp-image datasets: which image shows which object in which grasp type.

Three layouts are read:

- a manifest CSV with at least the columns ``path`` (or ``image``), ``object``, ``grasp``
  (or ``grasp_type``), optional ``split`` and ``hand_box`` ("x0 y0 x1 y1", pixels: the image
  is cropped around it, :mod:`lfo.recognition.images`); relative paths are relative to the
  manifest's folder;
- the sample code's training layout ``root/[<split>/]<GraspLabel>/<object>_<n>.<ext>``
  (the object is the file name without its trailing ``_<n>``);
- the sample code's affordance layout ``root/<Object>/<file whose name contains the grasp label>``.

Grasp labels may be any spelling the taxonomy accepts (``Prismatic_2-finger``,
``prismatic_2_finger``). Files that cannot be labelled are skipped and listed.
"""

from __future__ import annotations

import csv
import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from grasp_map.taxonomy import Taxonomy, squash
from lfo.matching import make_key
from lfo_base.errors import InputError, NotFoundError, ValidationError

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".webp")
HandBox = tuple[float, float, float, float]  # x0, y0, x1, y1 in pixels of the image as shown
SPLIT_NAMES = ("train", "valid", "val", "validation", "test")


@dataclass(frozen=True)
class LabelledImage:
    path: Path
    object: str  # object key (snake_case)
    grasp: str  # canonical grasp id
    split: str | None = None
    hand_box: HandBox | None = None


@dataclass
class LabelledSet:
    items: list[LabelledImage]
    layout: str
    skipped: list[tuple[Path, str]] = field(default_factory=list)

    def counts(self) -> dict[str, Counter]:
        """Images per grasp id for each object key, objects in first-seen order."""
        out: dict[str, Counter] = {}
        for item in self.items:
            out.setdefault(item.object, Counter())[item.grasp] += 1
        return out

    def grasp_prior(self, taxonomy: Taxonomy) -> dict[str, float]:
        """p(g): the fraction of images of each grasp type (taxonomy order, zeros kept)."""
        per_grasp = Counter(item.grasp for item in self.items)
        total = sum(per_grasp.values())
        return {g: per_grasp.get(g, 0) / total for g in taxonomy.ids}


def scan_dataset(path: str | Path, taxonomy: Taxonomy, split: str | None = None) -> LabelledSet:
    """Read a labelled dataset in any of the supported layouts; ``split`` keeps one split only."""
    path = Path(path)
    if not path.exists():
        raise NotFoundError(f"{path}: dataset does not exist")
    if path.is_file():
        found = _scan_manifest(path, taxonomy)
    else:
        found = _scan_folders(path, taxonomy)
    if split is not None:
        found.items = [i for i in found.items if i.split == split]
    if not found.items:
        raise InputError(f"{path}: no labelled images found" + (f" in split {split!r}" if split else ""))
    return found


def _scan_manifest(path: Path, taxonomy: Taxonomy) -> LabelledSet:
    try:
        with path.open(newline="", encoding="utf-8-sig") as f:
            rows = list(csv.DictReader(f))
    except UnicodeDecodeError as err:
        raise InputError(f"{path}: not UTF-8 text (byte {err.start})") from None
    except csv.Error as err:
        raise InputError(f"{path}: not a readable CSV ({err})") from None
    for alias, name in (("image", "path"), ("grasp_type", "grasp")):
        for row in rows:
            if name not in row and alias in row:
                row[name] = row.pop(alias)
    missing = {"path", "object", "grasp"} - set(rows[0] if rows else {})
    if missing:
        raise ValidationError(
            str(path), None, "header", f"needs columns path, object, grasp (missing {sorted(missing)})"
        )
    items, skipped = [], []
    for line, row in enumerate(rows, start=2):
        gid = taxonomy.find(row["grasp"] or "")
        if gid is None:
            raise ValidationError(str(path), f"line {line}", "grasp", f"{row['grasp']!r} is not a known grasp type")
        box = None
        if row.get("hand_box"):
            box = parse_hand_box(row["hand_box"], f"{path}, line {line}, hand_box")
        image = Path(row["path"])
        image = image if image.is_absolute() else path.parent / image
        try:
            obj = make_key(row["object"] or "")
        except InputError:
            skipped.append((image, "no object name"))
            continue
        items.append(LabelledImage(image, obj, gid, row.get("split") or None, box))
    return LabelledSet(items, "manifest", skipped)


def parse_hand_box(values, what: str = "--hand-box") -> HandBox:
    """x0 y0 x1 y1 (pixels, x0 < x1, y0 < y1) from four numbers or a text of four numbers."""
    if isinstance(values, str):
        values = values.replace(",", " ").split()
    try:
        box = tuple(float(v) for v in values)
    except (TypeError, ValueError):
        raise InputError(f"{what}: {values!r} is not four numbers x0 y0 x1 y1") from None
    if len(box) != 4 or not all(math.isfinite(v) for v in box):
        raise InputError(f"{what}: expected four finite numbers x0 y0 x1 y1, got {list(values)!r}")
    if not (box[0] < box[2] and box[1] < box[3]):
        raise InputError(f"{what}: x0 < x1 and y0 < y1 needed, got {box}")
    return box


def _scan_folders(root: Path, taxonomy: Taxonomy) -> LabelledSet:
    subdirs = sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith("."))
    if not subdirs:
        raise InputError(f"{root}: no sub-folders (expected grasp-type or object folders)")
    if all(taxonomy.find(d.name) for d in subdirs):
        return _scan_grasp_folders([(None, d) for d in subdirs], taxonomy, "grasp-folders")
    if all(d.name in SPLIT_NAMES for d in subdirs):
        pairs = []
        for split_dir in subdirs:
            for d in sorted(p for p in split_dir.iterdir() if p.is_dir()):
                if not taxonomy.find(d.name):
                    raise InputError(f"{d}: folder name is not a known grasp type")
                pairs.append((split_dir.name, d))
        return _scan_grasp_folders(pairs, taxonomy, "split/grasp-folders")
    return _scan_object_folders(subdirs, taxonomy)


def _images(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.is_file() and not p.name.startswith("."))


def _scan_grasp_folders(pairs, taxonomy: Taxonomy, layout: str) -> LabelledSet:
    items, skipped = [], []
    for split, folder in pairs:
        gid = taxonomy.find(folder.name)
        for image in _images(folder):
            if image.suffix.lower() not in IMAGE_SUFFIXES:
                skipped.append((image, "not an image file name"))
                continue
            stem = re.sub(r"[_-]\d+$", "", image.stem)
            try:
                items.append(LabelledImage(image, make_key(stem), gid, split))
            except InputError:
                skipped.append((image, "no object name in the file name"))
    return LabelledSet(items, layout, skipped)


def _scan_object_folders(folders: list[Path], taxonomy: Taxonomy) -> LabelledSet:
    # Longest spellings first, so that "PrecisionSphere" wins over a shorter spelling inside it.
    spellings = sorted(
        ((squash(s), g.id) for g in taxonomy for s in g.spellings if len(squash(s)) >= 4),
        key=lambda t: -len(t[0]),
    )
    items, skipped = [], []
    for folder in folders:
        obj = make_key(folder.name)
        for image in _images(folder):
            if image.suffix.lower() not in IMAGE_SUFFIXES:
                skipped.append((image, "not an image file name"))
                continue
            name = squash(image.stem)
            gid = next((g for s, g in spellings if s in name), None)
            if gid is None:
                skipped.append((image, "no grasp type in the file name"))
            else:
                items.append(LabelledImage(image, obj, gid))
    return LabelledSet(items, "object-folders", skipped)
