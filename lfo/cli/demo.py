"""``lfo demo``: the pipeline on the built-in example, printed as tables."""

from __future__ import annotations

from lfo.cli.output import heading, table


def register(commands) -> None:
    p = commands.add_parser("demo", help="run the pipeline on the built-in example")
    p.set_defaults(run=run_demo)


def run_demo(args) -> int:
    import numpy as np

    from lfo.affordance import AffordanceDB
    from lfo.fusion import METHOD_TITLES, METHODS, decide, fuse, vector_from_mapping
    from lfo.parsing import parse_instruction
    from lfo.yamlio import load_package_yaml

    example = load_package_yaml("lfo", "demo.yaml")
    db = AffordanceDB.shipped()
    tax = db.taxonomy

    print(heading("1. Instruction"))
    print(f"  {example['instruction']}")
    parsed = parse_instruction(example["instruction"], db)
    print(
        table(
            [
                ("verb", parsed.verb),
                ("task", parsed.task),
                ("object", parsed.object),
                ("attributes", ", ".join(parsed.attributes) or "-"),
                ("hand", parsed.laterality or "(not said)"),
            ],
            ("field", "value"),
        )
    )

    print(heading("2. Affordance lookup"))
    m = parsed.object_match
    entry = db.entries[m.key]
    print(f"  {parsed.object!r} -> {m.key} ({m.method}, score {m.score:.2f}) in {db.source}")

    print(heading("3. Fusion p(g|i,o) = p(g|i) p(g|o) / p(g)   (example p(g|i), uniform p(g))"))
    p_image = vector_from_mapping(example["cnn_output"], tax, "lfo/data/demo.yaml")
    p_image = p_image / p_image.sum()
    varied, uniform = entry.vector(tax, "varied"), entry.vector(tax, "uniform")
    post_v, post_u = fuse(p_image, varied).posterior, fuse(p_image, uniform).posterior
    shown = [i for i in range(len(tax)) if p_image[i] > 0 or varied[i] > 0]
    print(
        table(
            ((tax.ids[i], p_image[i], varied[i], uniform[i], post_u[i], post_v[i]) for i in shown),
            ("grasp type", "p(g|i)", "varied p(g|o)", "uniform p(g|o)", "CNN+uniform", "CNN+varied"),
        )
    )

    print(heading("4. The paper's five methods on this example"))
    rows = []
    for method in METHODS:
        choice = int(decide(method, p_image, varied, uniform, rng=example["seed"]))
        rows.append((METHOD_TITLES[method], tax.ids[choice], "yes" if tax.ids[choice] == example["truth"] else "no"))
    print(table(rows, ("method", "grasp type", f"= demonstrated ({example['truth']})")))
    g = tax[tax.ids[int(np.argmax(post_v))]]
    print(f"\nanswer: {g.name} (Feix {g.feix}, LfO class {g.lfo_class}) for task {parsed.task!r} on {m.key!r}")
    return 0
