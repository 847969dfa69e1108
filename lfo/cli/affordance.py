"""``lfo affordance ...``: look up, edit, import, export and build the affordance database."""

from __future__ import annotations

import os
import sys
from contextlib import contextmanager

from lfo.cli.output import emit_json, table

_DB_HELP = "affordance database file (default: $LFO_AFFORDANCE_DB, else the shipped read-only one)"


def register(commands) -> None:
    aff = commands.add_parser("affordance", help="the object affordance database p(g|o)")
    sub = aff.add_subparsers(dest="affordance_command", metavar="ACTION", required=True)

    p = sub.add_parser("show", help="look an object name up and print its affordance (exit 3 if no match)")
    p.add_argument("name", help='object name, free form ("the red apples", "CrackerBox")')
    p.add_argument("--kind", choices=("varied", "uniform"), default="varied")
    _common(p, json=True)
    p.set_defaults(run=run_show)

    p = sub.add_parser("list", help="list the entries")
    _common(p, json=True)
    p.set_defaults(run=run_list)

    p = sub.add_parser("init", help="write a copy of the shipped database to FILE, to edit")
    p.add_argument("file", help="database YAML to create")
    p.add_argument("--force", action="store_true", help="overwrite FILE (the old one is kept as FILE.bak)")
    p.set_defaults(run=run_init)

    p = sub.add_parser("add", help="add an object")
    p.add_argument("name", help="object name; its key is the snake_case form")
    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument("--varied", metavar="G=P,...", help="distribution, e.g. power_sphere=0.6,sphere_4_finger=0.4")
    group.add_argument("--uniform", metavar="G,...", help="plausible grasp types, each gets 1/n")
    p.add_argument("--synonym", action="append", default=[], help="another name (repeatable)")
    _edit_options(p)
    p.set_defaults(run=run_add)

    p = sub.add_parser("set", help="replace (or with --merge, update) an object's distribution")
    p.add_argument("name", help="the object (key, label or synonym)")
    p.add_argument("values", nargs="+", metavar="G=P", help="grasp type and probability")
    p.add_argument("--merge", action="store_true", help="change only the named types, keep the others")
    _edit_options(p)
    p.set_defaults(run=run_set)

    p = sub.add_parser("remove", help="remove an object")
    p.add_argument("name", help="the object (key, label or synonym)")
    _common(p)
    p.set_defaults(run=run_remove)

    p = sub.add_parser("synonym", help="add (or --remove) a synonym of an object")
    p.add_argument("name", help="the object (key, label or synonym)")
    p.add_argument("synonym", help="the other name")
    p.add_argument("--remove", action="store_true", help="remove the synonym instead")
    _common(p)
    p.set_defaults(run=run_synonym)

    p = sub.add_parser("import-csv", help="import a sample-code affordance CSV (creates the database if needed)")
    p.add_argument("csv", help="CSV: a grasp-type column, then one column of p(g|o) per object")
    p.add_argument("--renormalize", action="store_true", help="rescale columns that do not sum to 1")
    p.add_argument("--replace", action="store_true", help="update entries that already exist")
    _common(p)
    p.set_defaults(run=run_import)

    p = sub.add_parser("export-csv", help="write the database as a sample-code CSV")
    p.add_argument("-o", "--output", required=True, help="CSV file to write, or - for standard output")
    p.add_argument("--kind", choices=("varied", "uniform"), default="varied")
    p.add_argument("--all-grasp-types", action="store_true", help="a row for every type, not only the used ones")
    _common(p)
    p.set_defaults(run=run_export)

    p = sub.add_parser("build", help="build varied/uniform affordance and p(g) from a labelled dataset")
    p.add_argument("dataset", help="manifest CSV (path,object,grasp) or a folder in the sample code's layout")
    p.add_argument("-o", "--output", required=True, help="database YAML to write")
    p.add_argument("--prior-out", metavar="FILE.json", help="also write the grasp prior p(g)")
    p.add_argument("--split", help="use only this split (e.g. train)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run_build)


def _common(p, json: bool = False) -> None:
    p.add_argument("--db", metavar="FILE", help=_DB_HELP)
    if json:
        p.add_argument("--json", action="store_true", help="print JSON")


def _edit_options(p) -> None:
    p.add_argument("--notes", help="free text kept with the entry")
    p.add_argument("--provenance", help="where the numbers come from")
    p.add_argument("--renormalize", action="store_true", help="rescale the values to sum to 1")
    _common(p)


def _writable_db_path(args, *, may_be_new: bool = False) -> str:
    from lfo_base.errors import InputError, NotFoundError

    path = args.db or os.environ.get("LFO_AFFORDANCE_DB")
    if not path:
        raise InputError(
            "no database to edit: give --db FILE or set LFO_AFFORDANCE_DB "
            "(start from the shipped one with 'lfo affordance init FILE')"
        )
    if not may_be_new and not os.path.exists(path):
        raise NotFoundError(f"{path}: database does not exist (create it with 'lfo affordance init {path}')")
    return path


@contextmanager
def _editing(args, *, may_be_new: bool = False):
    """(path, database) with the file locked until the edit is saved: concurrent edits queue up."""
    from lfo.affordance import editing

    path = _writable_db_path(args, may_be_new=may_be_new)
    with editing(path, create=may_be_new) as db:
        yield path, db


def _existing_key(db, name: str) -> str:
    """Key of the entry ``name`` refers to; edits never act on a fuzzy guess."""
    from lfo_base.errors import NotFoundError

    m = db.match(name)
    if m.method in ("exact", "normalised", "synonym") and not m.ignored_words:
        return m.key
    hint = f" (did you mean {', '.join(k for k, _ in m.candidates[:3])}?)" if m.candidates else ""
    raise NotFoundError(f"{db.source}: no object named {name!r}{hint}")


def parse_values(items: list[str], what: str) -> dict[str, float]:
    """``["power_sphere=0.6", "tripod=0.4"]`` or ``["power_sphere=0.6,tripod=0.4"]`` -> mapping."""
    from lfo_base.errors import InputError

    values: dict[str, float] = {}
    for item in (part for arg in items for part in arg.split(",") if part.strip()):
        name, sep, number = item.partition("=")
        if not sep:
            raise InputError(f"{what}: {item!r} is not GRASP=PROBABILITY")
        try:
            values[name.strip()] = float(number)
        except ValueError:
            raise InputError(f"{what}: {number.strip()!r} for {name.strip()!r} is not a number") from None
    if not values:
        raise InputError(f"{what}: no values given")
    return values


def run_show(args) -> int:
    from lfo.affordance import resolve_db
    from lfo_base.errors import NotFoundError

    db = resolve_db(args.db)
    match, dist = db.lookup(args.name, args.kind)
    if dist is None:
        near = ", ".join(f"{k} ({s:.2f})" for k, s in match.candidates)
        why = "ambiguous between" if match.method == "ambiguous" else "nearest"
        raise NotFoundError(f"no affordance entry matches {args.name!r}" + (f"; {why}: {near}" if near else ""))
    entry = db.entries[match.key]
    if args.json:
        emit_json(
            {
                **match.to_dict(),
                "kind": args.kind,
                "distribution": dist,
                "synonyms": list(entry.synonyms),
                "assumed": entry.assumed,
                "provenance": entry.provenance,
            }
        )
        return 0
    print(
        f"{args.name!r} -> {match.key} ({match.method}, score {match.score:.2f}"
        + (f", matched {match.matched!r}" if match.matched and match.matched != match.key else "")
        + ")"
    )
    tax = db.taxonomy
    print(
        table(
            ((g, tax[g].feix, tax[g].lfo_class, p) for g, p in dist.items()),
            ("grasp type", "feix", "LfO class", f"p(g|o) {args.kind}"),
        )
    )
    if entry.assumed:
        print(f"note: assumed values ({entry.provenance})")
    return 0


def run_list(args) -> int:
    from lfo.affordance import resolve_db

    db = resolve_db(args.db)
    if args.json:
        emit_json({"source": db.source, "objects": {k: e.to_yaml_dict() for k, e in db.entries.items()}})
        return 0
    print(f"{db.source}: {len(db)} objects")
    print(
        table(
            (
                (k, len(e.support), ", ".join(e.support), ", ".join(e.synonyms) or "-", "yes" if e.assumed else "")
                for k, e in db.entries.items()
            ),
            ("object", "n", "grasp types", "synonyms", "assumed"),
        )
    )
    return 0


def run_init(args) -> int:
    from lfo.affordance import AffordanceDB
    from lfo_base.errors import InputError

    if os.path.exists(args.file) and not args.force:
        raise InputError(f"{args.file}: already exists (use --force to overwrite; the old file is kept as .bak)")
    path = AffordanceDB.shipped().save(args.file)
    print(f"wrote {path} (21 objects); edit it with --db {path} or export LFO_AFFORDANCE_DB={path}")
    return 0


def run_add(args) -> int:
    from lfo.affordance import AffordanceEntry, validate_distribution
    from lfo.matching import make_key
    from lfo_base.errors import InputError

    with _editing(args) as (path, db):
        key = make_key(args.name)
        m = db.match(args.name)
        if key in db or (m.method in ("exact", "normalised", "synonym") and not m.ignored_words):
            raise InputError(
                f"{path}: object {args.name!r} already exists as {m.key or key!r} (use 'set' to change it)"
            )
        if args.varied:
            raw = parse_values([args.varied], "--varied")
        else:
            names = [n.strip() for n in args.uniform.split(",") if n.strip()]
            raw = {n: 1.0 / len(names) for n in names} if names else {}
        varied = validate_distribution(raw, db.taxonomy, "command line", key, renormalize=args.renormalize)
        entry = AffordanceEntry(
            key=key,
            varied=varied,
            synonyms=tuple(args.synonym),
            notes=args.notes,
            provenance=args.provenance or "added with lfo affordance add",
        )
        db = db.with_entry(entry, replace_existing=False)
        db.save(path)
        print(f"added {key}: " + ", ".join(f"{g}={p:.3g}" for g, p in varied.items()))
        return 0


def run_set(args) -> int:
    from dataclasses import replace

    from lfo.affordance import validate_distribution

    with _editing(args) as (path, db):
        key = _existing_key(db, args.name)
        entry = db.entries[key]
        raw = parse_values(args.values, "values")
        if args.merge:
            merged = dict(entry.varied)
            for name, value in raw.items():
                merged[db.taxonomy.resolve(name)] = value
            raw = merged
        varied = validate_distribution(raw, db.taxonomy, "command line", key, renormalize=args.renormalize)
        changes = {"varied": varied, "assumed": False}
        if args.notes is not None:
            changes["notes"] = args.notes
        changes["provenance"] = args.provenance or "edited with lfo affordance set"
        db = db.with_entry(replace(entry, **changes))
        db.save(path)
        print(f"set {key}: " + ", ".join(f"{g}={p:.3g}" for g, p in varied.items()))
        return 0


def run_remove(args) -> int:
    with _editing(args) as (path, db):
        key = _existing_key(db, args.name)
        db.without(key).save(path)
        print(f"removed {key} (previous file kept as {path}.bak)")
        return 0


def run_synonym(args) -> int:
    from dataclasses import replace

    from lfo_base.errors import InputError, NotFoundError

    with _editing(args) as (path, db):
        key = _existing_key(db, args.name)
        entry = db.entries[key]
        word = args.synonym.strip()
        if not word:
            raise InputError("synonym is empty")
        if args.remove:
            if word not in entry.synonyms:
                raise NotFoundError(
                    f"{path}: {key!r} has no synonym {word!r} (has: {', '.join(entry.synonyms) or 'none'})"
                )
            synonyms = tuple(s for s in entry.synonyms if s != word)
        else:
            m = db.match(word)
            if m.method in ("exact", "normalised", "synonym") and not m.ignored_words:
                raise InputError(f"{path}: {word!r} already names {m.key!r}")
            synonyms = entry.synonyms + (word,)
        db.with_entry(replace(entry, synonyms=synonyms)).save(path)
        print(f"{key}: synonyms {', '.join(synonyms) or '(none)'}")
        return 0


def run_import(args) -> int:
    from lfo.affordance_csv import import_csv

    with _editing(args, may_be_new=True) as (path, db):
        db, report = import_csv(db, args.csv, renormalize=args.renormalize, replace_existing=args.replace)
        db.save(path)
        for r in report:
            if r.renormalized_from is not None:
                print(
                    f"lfo: warning: column {r.column!r} summed to {r.renormalized_from:.9g}; renormalised",
                    file=sys.stderr,
                )
        print(table(((r.column, r.key, r.action) for r in report), ("column", "entry", "action")))
        print(f"wrote {path}: {len(db)} objects")
        return 0


def run_export(args) -> int:
    from lfo.affordance import resolve_db
    from lfo.affordance_csv import export_csv
    from lfo_base.atomic import write_atomic

    text = export_csv(resolve_db(args.db), args.kind, all_grasp_types=args.all_grasp_types)
    if args.output == "-":
        sys.stdout.write(text)
    else:
        write_atomic(args.output, text)
        print(f"wrote {args.output}")
    return 0


def run_build(args) -> int:
    import json

    from grasp_map.taxonomy import default_taxonomy
    from lfo.affordance import from_counts
    from lfo.datasets import scan_dataset
    from lfo_base.atomic import write_atomic

    tax = default_taxonomy()
    found = scan_dataset(args.dataset, tax, split=args.split)
    db = from_counts(found.counts(), tax, f"built from {args.dataset} ({found.layout})")
    prior = found.grasp_prior(tax)
    db.save(args.output)
    if args.prior_out:
        write_atomic(
            args.prior_out,
            json.dumps({"grasp_prior": prior, "source": str(args.dataset), "n_images": len(found.items)}, indent=2)
            + "\n",
        )
    for path, why in found.skipped[:20]:
        print(f"lfo: skipped {path}: {why}", file=sys.stderr)
    if len(found.skipped) > 20:
        print(f"lfo: skipped {len(found.skipped) - 20} more files", file=sys.stderr)
    if args.json:
        emit_json(
            {
                "output": args.output,
                "n_images": len(found.items),
                "layout": found.layout,
                "skipped": len(found.skipped),
                "grasp_prior": prior,
                "objects": {k: e.varied for k, e in db.entries.items()},
            }
        )
        return 0
    print(
        table(
            (
                (k, sum(found.counts()[k].values()), ", ".join(f"{g} {p:.2f}" for g, p in e.varied.items()))
                for k, e in db.entries.items()
            ),
            ("object", "images", "varied affordance"),
        )
    )
    print(
        f"wrote {args.output}: {len(db)} objects from {len(found.items)} images ({found.layout} layout)"
        + (f"; prior p(g) in {args.prior_out}" if args.prior_out else "")
    )
    return 0
