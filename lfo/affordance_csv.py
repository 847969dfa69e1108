"""The public sample code's affordance CSV: grasp-type rows x object columns.

Layout: the first row is ``,<Object1>,<Object2>,...`` with CamelCase object names; every
further row is ``<GraspLabel>,<p>,<p>,...``. Columns of a varied CSV sum to 1; columns of
a uniform CSV are 1/n on the same support. Rows are written in the ASCII order of the
grasp labels (the class order of torchvision's ImageFolder in the sample code).
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, replace
from pathlib import Path

from grasp_map.taxonomy import Taxonomy
from lfo.affordance import KEY_PATTERN, AffordanceDB, AffordanceEntry, validate_distribution
from lfo.matching import make_key
from lfo_base.errors import InputError, NotFoundError, ValidationError


@dataclass(frozen=True)
class ImportedColumn:
    column: str
    key: str
    action: str  # "added" | "replaced"
    renormalized_from: float | None = None


def read_csv(path: str | Path, taxonomy: Taxonomy) -> list[tuple[str, dict[str, float]]]:
    """(column name, {grasp id: value}) for every object column, values as written."""
    path = Path(path)
    source = str(path)
    if not path.exists():
        raise NotFoundError(f"{path}: file does not exist")
    if not path.is_file():
        raise InputError(f"{path}: is a directory, expected a CSV file")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as err:
        raise InputError(f"{path}: not UTF-8 text (byte {err.start})") from None
    rows = [r for r in csv.reader(io.StringIO(text)) if any(c.strip() for c in r)]
    if len(rows) < 2:
        raise ValidationError(source, None, None, "needs a header row and at least one grasp-type row")
    header = [c.strip() for c in rows[0][1:]]
    if not header or any(not c for c in header):
        raise ValidationError(source, None, "header", "every column after the first needs an object name")
    if len(set(header)) != len(header):
        dup = next(c for c in header if header.count(c) > 1)
        raise ValidationError(source, dup, "header", "object column appears twice")
    columns: list[dict[str, float]] = [{} for _ in header]
    seen: set[str] = set()
    for line, row in enumerate(rows[1:], start=2):
        label = row[0].strip()
        gid = taxonomy.find(label)
        if gid is None:
            raise ValidationError(source, f"line {line}", "grasp type", f"{label!r} is not a known grasp type")
        if gid in seen:
            raise ValidationError(source, f"line {line}", "grasp type", f"{label!r} appears twice")
        seen.add(gid)
        if len(row) - 1 != len(header):
            raise ValidationError(source, f"line {line}", None, f"has {len(row) - 1} values for {len(header)} columns")
        for col, cell in enumerate(row[1:]):
            try:
                value = float(cell)
            except ValueError:
                raise ValidationError(source, header[col], label, f"{cell!r} is not a number") from None
            columns[col][gid] = value
    return list(zip(header, columns, strict=True))


def import_csv(
    db: AffordanceDB, path: str | Path, *, renormalize: bool = False, replace_existing: bool = False
) -> tuple[AffordanceDB, list[ImportedColumn]]:
    """Add every CSV column to ``db`` as a varied affordance; returns the new database and a report.

    A column name that already names an entry (key, label or synonym) updates that entry
    only with ``replace_existing``; otherwise a snake_case column name is the key as
    written, else the key is that of the shipped database for the same name, or a
    snake_case form of the column name. Columns whose sum is off 1 by
    more than 1e-6 are rejected unless ``renormalize``.
    """
    shipped = AffordanceDB.shipped()
    report: list[ImportedColumn] = []
    for column, values in read_csv(path, db.taxonomy):
        total = math.fsum(values.values())
        varied = validate_distribution(values, db.taxonomy, str(path), column, "column", renormalize=renormalize)
        key, existing = _target_key(db, shipped, column)
        if existing is not None and not replace_existing:
            raise InputError(
                f"{path}: column {column!r} is already entry {key!r} in {db.source} (import with replace to update it)"
            )
        provenance = f"imported from {Path(path).name}"
        if existing is not None:
            entry = replace(existing, varied=varied, provenance=provenance, assumed=False, label=column)
        else:
            entry = AffordanceEntry(key=key, varied=varied, label=column, provenance=provenance)
        db = db.with_entry(entry)
        off = abs(total - 1.0) > 1e-6
        report.append(ImportedColumn(column, key, "replaced" if existing else "added", total if off else None))
    return db, report


def _target_key(db: AffordanceDB, shipped: AffordanceDB, column: str) -> tuple[str, AffordanceEntry | None]:
    def names(known: AffordanceDB) -> str | None:
        m = known.match(column)
        return m.key if m.method in ("exact", "normalised", "synonym") and not m.ignored_words else None

    key = names(db)
    if key is not None:
        return key, db.entries[key]
    if KEY_PATTERN.match(column):  # a key as written (how export names entries without a label)
        return column, None
    key = names(shipped)
    if key is not None and key not in db.entries:
        return key, None
    return make_key(column), None


def _column_names(db: AffordanceDB, entries: list[AffordanceEntry]) -> list[str]:
    """Label, else CamelCase key; the key itself where that name would import as another key."""
    names: list[str] = []
    fresh, shipped = AffordanceDB({}), AffordanceDB.shipped()
    for e in entries:
        name = e.label or "".join(w.capitalize() for w in e.key.split("_"))
        if name in names or _target_key(fresh, shipped, name)[0] != e.key:
            name = e.key
        names.append(name)
    return names


def export_csv(db: AffordanceDB, kind: str = "varied", *, all_grasp_types: bool = False) -> str:
    """The database as sample-code CSV text.

    Rows: the grasp types used by any entry (all of the taxonomy with ``all_grasp_types``),
    in ASCII order of their labels. Columns: entries in database order, named by their
    label or the CamelCase form of the key (the key itself where that form names another entry).
    """
    entries = list(db.entries.values())
    if not entries:
        raise InputError(f"{db.source}: the database has no entries to export")
    used = {g for e in entries for g in e.support}
    types = sorted((g for g in db.taxonomy if all_grasp_types or g.id in used), key=lambda g: g.label)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow([""] + _column_names(db, entries))
    dists = [e.distribution(kind) for e in entries]
    for g in types:
        writer.writerow([g.label] + [repr(float(d.get(g.id, 0.0))) for d in dists])
    return out.getvalue()
