"""Rendering a whole synthetic set to disk: resumable, parallel, reproducible.

Layout (the sample code's, readable by any ImageFolder-style tool)::

    OUT/<split>/<GraspLabel>/<object>_<index>.png
    OUT/manifest.csv     path, object, grasp, label, set, split, seed, index, every sampled parameter
    OUT/synth.json       the arguments of the run; a rerun with other arguments is refused

Each PNG is written to a temporary file and renamed, so an interrupted run leaves only
finished images; rerunning renders the missing ones and rewrites the manifest.
"""

from __future__ import annotations

import csv
import io
import json
import time
from dataclasses import dataclass
from pathlib import Path

from lfo import __version__
from lfo_base.atomic import check_same_arguments, remove_unfinished, write_atomic
from lfo_base.errors import InputError
from lfo_base.jobs import map_jobs

CHUNK = 16
MANIFEST = "manifest.csv"
CONFIG = "synth.json"
MAX_SIZE = 1024


@dataclass(frozen=True)
class RunReport:
    total: int
    rendered: int
    skipped: int
    seconds: float
    out: Path
    unfinished_removed: int = 0  # partly written files of an interrupted run, deleted before resuming


def build_plan(set_name: str, per_pair: int, seed: int, splits_text: str | None, db=None):
    """(set spec, splits, items) for a run; nothing is rendered."""
    from grasp_map.catalog import default_catalog
    from grasp_map.hand_map import shipped_hand_map
    from lfo.affordance import AffordanceDB
    from lfo.synth.render import HAND
    from lfo.synth.sets import parse_splits, plan, set_spec

    if per_pair < 1:
        raise InputError(f"--per-pair must be at least 1, got {per_pair}")
    spec = set_spec(set_name)
    splits = parse_splits(splits_text, spec.splits)
    db = db or AffordanceDB.shipped()
    items = plan(spec, per_pair, seed, splits, db, default_catalog(), shipped_hand_map(HAND), db.taxonomy)
    if not items:
        raise InputError(f"set {set_name!r}: no (object, grasp type) pair of the database can be rendered")
    return spec, splits, items


def _png(image) -> bytes:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="PNG", compress_level=1)
    return buffer.getvalue()


_worker = None


def _init_worker(size: int) -> None:
    global _worker
    from lfo.synth.render import GraspRenderer

    _worker = GraspRenderer(size)


def _render_chunk(args) -> list[tuple[str, bytes]]:
    """(relative path, PNG bytes) of each item: the caller writes them, so a worker on another
    machine needs no access to the output folder."""
    spec, items = args
    return [(item.relpath, _png(_worker.render(item, spec))) for item in items]


def render_set(
    set_name: str,
    per_pair: int,
    size: int,
    out: str | Path,
    *,
    seed: int = 0,
    workers: int = 1,
    splits: str | None = None,
    progress: bool = True,
    db=None,
    engine: str = "local",
    address: str | None = None,
) -> RunReport:
    """Render every image of ``set_name`` (``per_pair`` per object and grasp type) into ``out``
    with ``workers`` renderers of ``engine`` (:func:`lfo_base.jobs.map_jobs`)."""
    from lfo_base.gl import select_backend

    if not 16 <= size <= MAX_SIZE:
        raise InputError(f"--size must be between 16 and {MAX_SIZE} pixels, got {size}")
    if workers < 1:
        raise InputError(f"--workers must be at least 1, got {workers}")
    spec, split_map, items = build_plan(set_name, per_pair, seed, splits, db)
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder")
    config = {
        "set": set_name,
        "per_pair": per_pair,
        "size": size,
        "seed": seed,
        "splits": split_map,
        "pairs": sorted({f"{i.object}/{i.grasp}" for i in items}),
        "lfo": __version__,
    }
    check_same_arguments(
        out, CONFIG, config, ("set", "per_pair", "size", "seed", "splits", "pairs"), flag="--out", verb="rendered"
    )
    select_backend()
    for folder in {(out / i.relpath).parent for i in items}:
        folder.mkdir(parents=True, exist_ok=True)
    write_atomic(out / CONFIG, json.dumps(config, indent=2) + "\n", backup=False)
    unfinished = remove_unfinished(out)
    todo = [i for i in items if not (out / i.relpath).exists()]
    if todo:  # the manifest marks a finished set: no manifest while images are missing
        (out / MANIFEST).unlink(missing_ok=True)
    start = time.perf_counter()
    chunks = [(spec, todo[k : k + CHUNK]) for k in range(0, len(todo), CHUNK)]
    bar = _progress(len(todo), f"synth {set_name}", progress)
    try:
        for rendered in map_jobs(_render_chunk, chunks, workers=workers, engine=engine, address=address, init=_init_worker, initargs=(size,)):
            for relpath, png in rendered:
                write_atomic(out / relpath, png, backup=False)
            bar.update(len(rendered))
    finally:
        if _worker is not None and workers == 1 and engine == "local":
            _worker.close()
    bar.close()
    write_manifest(out / MANIFEST, items)
    return RunReport(len(items), len(todo), len(items) - len(todo), time.perf_counter() - start, out, unfinished)


def _progress(total: int, label: str, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=label, unit="img", disable=not enabled, dynamic_ncols=True)


def write_manifest(path: Path, items) -> None:
    rows = []
    for item in items:
        rows.append(
            {
                "path": item.relpath,
                "object": item.object,
                "grasp": item.grasp,
                "label": item.label,
                "set": item.set,
                "split": item.split,
                "seed": item.seed,
                "index": item.index,
                **item.params.flat(),
            }
        )
    columns = list(dict.fromkeys(k for row in rows for k in row))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(path, buffer.getvalue(), backup=False)
