"""``lfo parse``, ``lfo fuse`` and ``lfo taxonomy``: the text-driven half of the pipeline."""

from __future__ import annotations

from lfo.cli.output import emit_json, heading, table
from lfo_base.yamlio import read_json_file


def register(commands) -> None:
    p = commands.add_parser("parse", help="parse a verbal instruction into verb, task and object")
    p.add_argument("text", help='the instruction, e.g. "Pick up the red apple"')
    p.add_argument("--db", metavar="FILE", help="affordance database (default: $LFO_AFFORDANCE_DB or the shipped one)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=run_parse)

    p = commands.add_parser("fuse", help="fuse a CNN output p(g|i) with an object's affordance p(g|o)")
    p.add_argument("--cnn", required=True, metavar="FILE.json", help="JSON mapping grasp types to p(g|i)")
    p.add_argument("--object", required=True, metavar="NAME", help="object name as said in the instruction")
    p.add_argument("--kind", choices=("varied", "uniform"), default="varied", help="affordance kind (default varied)")
    p.add_argument("--prior", metavar="FILE.json", help="grasp prior p(g) of the CNN's training set (default uniform)")
    p.add_argument("--db", metavar="FILE", help="affordance database")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=run_fuse)

    p = commands.add_parser("taxonomy", help="list the grasp types")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=run_taxonomy)


def run_parse(args) -> int:
    from lfo.affordance import resolve_db
    from lfo.parsing import parse_instruction

    result = parse_instruction(args.text, resolve_db(args.db))
    if args.json:
        emit_json(result.to_dict())
        return 0
    m = result.object_match
    rows = [
        ("verb", result.verb or "(none)"),
        ("task", result.task),
        ("object", result.object or "(none)"),
        ("database entry", _describe_match(m)),
        ("attributes", ", ".join(result.attributes) or "-"),
        ("destination", result.destination or "-"),
        ("source", result.source or "-"),
        ("instrument", result.instrument or "-"),
        ("hand", result.laterality or "(not said)"),
    ]
    print(table(rows, ("field", "value")))
    if len(result.actions) > 1:
        print(heading("actions in order"))
        print(
            table(
                ((a.verb, a.task, a.object, a.destination or "-") for a in result.actions),
                ("verb", "task", "object", "destination"),
            )
        )
    return 0


def _describe_match(m) -> str:
    if m is None:
        return "-"
    if m.found:
        return f"{m.key} ({m.method}, score {m.score:.2f})"
    near = ", ".join(f"{k} {s:.2f}" for k, s in m.candidates)
    return f"no match ({m.method}; nearest: {near})" if near else f"no match ({m.method})"


def load_prior(path: str | None, taxonomy):
    """(G,) prior from a JSON file: a flat mapping or ``{"grasp_prior": {...}}`` as ``affordance build`` writes."""
    if path is None:
        return None
    from lfo.fusion import vector_from_mapping

    data = read_json_file(path, "prior")
    if isinstance(data, dict) and "grasp_prior" in data:
        data = data["grasp_prior"]
    return vector_from_mapping(data, taxonomy, f"prior {path}")


def run_fuse(args) -> int:
    import sys

    import numpy as np

    from lfo.affordance import resolve_db
    from lfo.fusion import FLAG_AFFORDANCE_ONLY, check_probabilities, fuse, vector_from_mapping

    db = resolve_db(args.db)
    tax = db.taxonomy
    p_image = check_probabilities(
        vector_from_mapping(read_json_file(args.cnn, "CNN output"), tax, f"CNN output {args.cnn}"),
        f"CNN output {args.cnn}",
    )
    prior = load_prior(args.prior, tax)
    match, dist = db.lookup(args.object, args.kind)
    flags = []
    if dist is None:
        flags.append("no_affordance_match")
        print(f"lfo: warning: no affordance for {args.object!r}: CNN only", file=sys.stderr)
        posterior = p_image / p_image.sum()
        p_object = None
        method = "cnn"
    else:
        p_object = db.entries[match.key].vector(tax, args.kind)
        fused = fuse(p_image, p_object, prior)
        posterior = fused.posterior
        method = f"cnn+{args.kind}"
        if fused.affordance_only:
            flags.append(FLAG_AFFORDANCE_ONLY)
    answer = tax.ids[int(posterior.argmax())]
    if args.json:
        emit_json(
            {
                "posterior": dict(zip(tax.ids, map(float, posterior), strict=True)),
                "grasp_type": answer,
                "method": method,
                "kind": args.kind,
                "match": match.to_dict(),
                "flags": flags,
            }
        )
        return 0
    pi = p_image / p_image.sum()
    pg = prior / prior.sum() if prior is not None else np.full(len(tax), 1.0 / len(tax))
    rows = []
    for i, g in enumerate(tax.ids):
        rows.append(
            (
                ("> " if g == answer else "  ") + g,
                pi[i],
                "-" if p_object is None else p_object[i],
                pg[i],
                posterior[i],
            )
        )
    print(f"object {args.object!r} -> {_describe_match(match)}; method {method}")
    print(
        table(
            rows, ("grasp type", "p(g|i)", f"p(g|o) {args.kind}", "p(g)" if args.prior else "p(g) uniform", "p(g|i,o)")
        )
    )
    print(f"answer: {answer}" + (f"  [flags: {', '.join(flags)}]" if flags else ""))
    return 0


def run_taxonomy(args) -> int:
    from grasp_map.taxonomy import default_taxonomy

    tax = default_taxonomy()
    if args.json:
        emit_json([g.to_dict() for g in tax])
        return 0
    print(
        table(
            (
                (g.feix, g.id, g.label, g.grasp_class, g.opposition, g.thumb, ",".join(map(str, g.vf2)), g.lfo_class)
                for g in tax
            ),
            ("feix", "id", "sample label", "class", "opposition", "thumb", "VF2", "LfO"),
        )
    )
    return 0
