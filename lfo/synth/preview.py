"""A contact sheet of a set for a person to look at: grasp types (rows) x objects (columns)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lfo_base.atomic import write_atomic

LABEL_HEIGHT = 14


def render_preview(
    set_name: str, out: str | Path, *, size: int = 128, seed: int = 0, columns: int = 4, index: int = 0, db=None
) -> Path:
    """Write one PNG: a row per grasp type of the set, up to ``columns`` of its objects."""
    import io

    from PIL import Image, ImageDraw

    from lfo.synth.render import GraspRenderer
    from lfo.synth.run import build_plan
    from lfo_base.gl import select_backend

    spec, _, items = build_plan(set_name, index + 1, seed, None, db)
    rows: dict[str, list] = {}
    for item in items:
        if item.index == index and len(rows.setdefault(item.grasp, [])) < columns:
            rows[item.grasp].append(item)
    order = [g for g in _taxonomy_order() if g in rows]
    select_backend()
    renderer = GraspRenderer(size)
    cell = size + LABEL_HEIGHT
    sheet = Image.new("RGB", (160 + columns * size, len(order) * cell), (24, 24, 24))
    draw = ImageDraw.Draw(sheet)
    try:
        for r, grasp in enumerate(order):
            draw.text((6, r * cell + size // 2), grasp, fill=(235, 235, 235))
            for c, item in enumerate(rows[grasp]):
                image = Image.fromarray(np.asarray(renderer.render(item, spec)))
                sheet.paste(image, (160 + c * size, r * cell))
                draw.text((162 + c * size, r * cell + size), item.object, fill=(200, 200, 200))
    finally:
        renderer.close()
    buffer = io.BytesIO()
    sheet.save(buffer, format="PNG")
    return write_atomic(out, buffer.getvalue())


def _taxonomy_order() -> list[str]:
    from grasp_map.taxonomy import default_taxonomy

    return list(default_taxonomy().ids)
