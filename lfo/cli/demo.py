"""``lfo demo``: one demonstration to robot skills on the built-in example, end to end."""

from __future__ import annotations

from lfo.cli.output import heading, table


def register(commands) -> None:
    p = commands.add_parser("demo", help="a complete run on the built-in demonstration (image + instruction)")
    p.add_argument("--out", default="lfo-demo", help="folder for the image, records, exports and pictures")
    p.set_defaults(run=run_demo)


def run_demo(args) -> int:
    import io
    from pathlib import Path

    from PIL import Image

    from lfo.affordance import AffordanceDB
    from lfo.skill.export import TEXT_FORMATS, export
    from lfo.skill.record import save_record
    from lfo.skill.render import render_record
    from lfo.skill.scene import default_scene
    from lfo.skill.teach import Teacher, summary_lines
    from lfo.synth.run import build_plan
    from lfo.synth.sets import set_spec
    from lfo_base.atomic import write_atomic
    from lfo_base.yamlio import load_package_yaml

    example = load_package_yaml("lfo", "demo.yaml")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    shot = example["image"]

    db = AffordanceDB.shipped()
    teacher = Teacher(db)  # the recognizer (onnxruntime) loads before the first offscreen GL context
    print(heading("1. Demonstration"))
    from lfo.synth.render import GraspRenderer

    _, _, items = build_plan(shot["set"], shot["index"] + 1, shot["seed"], None)
    item = next(
        i for i in items if i.object == shot["object"] and i.grasp == shot["grasp"] and i.index == shot["index"]
    )
    renderer = GraspRenderer(shot["size"])
    try:
        pixels = renderer.render(item, set_spec(shot["set"]))
    finally:
        renderer.close()
    buffer = io.BytesIO()
    Image.fromarray(pixels).save(buffer, format="PNG")
    image = write_atomic(out / "demonstration.png", buffer.getvalue())
    print(f"  image: {image} (rendered: {shot['set']} {shot['object']}, the person used {shot['grasp']})")
    print(f"  instruction: {example['instruction']!r}")

    rows = []
    for robot in example["robots"]:
        print(heading(f"2. {robot}"))
        result = teacher.teach(str(image), example["instruction"], robot, default_scene())
        print("\n".join(summary_lines(result)))
        record = save_record(result.record, out / f"{robot}.yaml")
        files = [record]
        if result.feasible:
            for fmt in TEXT_FORMATS:
                suffix = "yaml" if fmt == "moveit" else "json"
                files.append(write_atomic(out / f"{robot}.{fmt}.{suffix}", export(result.record, fmt)))
        files.append(render_record(result.record, out / f"{robot}.png"))  # an infeasible plan shows where it failed
        rows.append(
            (
                robot,
                result.grasp_type,
                f"{result.probability:.2f}",
                "yes" if result.feasible else "no",
                ", ".join(p.name for p in files),
            )
        )
    print(heading("3. Written"))
    print(table(rows, ("robot", "grasp type", "p(g|i,o)", "feasible", f"files in {out}/")))
    return 0
