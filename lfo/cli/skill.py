"""``lfo teach``, ``lfo export``, ``lfo check-map`` and ``lfo render``: from demonstration to robot skill."""

from __future__ import annotations

import os
import sys
from collections import Counter

from lfo.cli.output import emit_json, table
from lfo.cli.values import add_engine, add_hand_box, integer

EXIT_SIMULATION_FAILED = 6
CHECKED_TASKS = ("pick", "bring", "place")  # what check-map may plan every pair for


def register(commands) -> None:
    from lfo.skill import EXPORT_FORMATS as FORMATS

    p = commands.add_parser(
        "teach",
        help="turn a demonstration (image + instruction) into a skill record",
        description="Parse the instruction, recognise the grasp type, plan grasp-then-manipulate "
        "on a robot and write the skill record (YAML, or JSON for a .json name).",
    )
    p.add_argument("--image", help="first-person image of the grasping hand")
    add_hand_box(p)
    p.add_argument("--instruction", help='verbal instruction, e.g. "Pick up the mug"')
    p.add_argument(
        "--batch",
        metavar="DIR_OR_MANIFEST",
        help="many demonstrations: a CSV with columns image, instruction (optional robot, object_pose), "
        "or an lfo synth folder (its manifest; instruction 'Pick up the <object>')",
    )
    p.add_argument("--robot", default="panda", help="robot name (lfo robots list) or robot file (default panda)")
    place = p.add_mutually_exclusive_group()
    place.add_argument("--object-pose", metavar='"x y z [qw qx qy qz]"', help="object pose in the robot base frame")
    place.add_argument("--scene", metavar="FILE", help="scene YAML (object pose, table height, destination)")
    p.add_argument("--model", metavar="CKPT", help="recognizer checkpoint (default: the shipped model)")
    p.add_argument("--kind", choices=("varied", "uniform"), default="varied")
    p.add_argument("--grasp-type", help="skip recognition and use this grasp type")
    p.add_argument("--db", metavar="FILE", help="affordance database")
    p.add_argument("-o", "--output", help="record file (single) or folder (--batch)")
    p.add_argument("--workers", type=integer(1), default=1, help="--batch: worker processes (or Ray actors)")
    add_engine(p)
    p.add_argument("--limit", type=integer(1), help="--batch: only the first N demonstrations")
    p.add_argument("--json", action="store_true", help="print the record (single) or the summary (batch)")
    p.add_argument(
        "--timings",
        action="store_true",
        help="keep the seconds of each stage and IK solve in the record (they change from run to run)",
    )
    p.add_argument(
        "--no-physics",
        action="store_true",
        help="feasible once reached and collision-free, without executing the plan in MuJoCo physics (faster)",
    )
    p.add_argument(
        "--partial",
        action="store_true",
        help="when the instruction's clauses cannot all be planned, write the longest feasible prefix "
        "of them (then a lift), flagged 'partial' (exit 4 all the same)",
    )
    p.set_defaults(run=run_teach)

    p = commands.add_parser("export", help="export a skill record to ITES, tasqsym, MoveIt or a ROS 2 bag")
    p.add_argument("record", help="skill record (YAML or JSON) written by lfo teach")
    p.add_argument("--format", required=True, choices=FORMATS, help="target format")
    p.add_argument(
        "--ros", type=int, choices=(1, 2), default=2, help="moveit: ROS 1 (secs/nsecs) or ROS 2 (sec/nanosec) messages"
    )
    p.add_argument("-o", "--output", help="file to write (default: standard output); rosbag: a new folder (required)")
    p.set_defaults(run=run_export)

    p = commands.add_parser(
        "check-map", help="test a robot's grasp map offline on every object of the affordance support"
    )
    p.add_argument("--robot", required=True, help="robot name (lfo robots list) or robot file")
    p.add_argument("--objects", help="comma-separated object keys (default: the paper's 21, or every object of --db)")
    p.add_argument("--db", metavar="FILE", help="affordance database")
    p.add_argument("-o", "--output", metavar="DIR", help="write check.json and a contact sheet check.png here")
    p.add_argument("--json", action="store_true")
    p.add_argument("--no-physics", action="store_true", help="skip the simulated lift (faster; collisions still checked)")
    p.add_argument(
        "--task", choices=CHECKED_TASKS, default="pick", help="what every pair is planned for: a pick (default), or a bring or place to the default spot"
    )
    p.set_defaults(run=run_check_map)

    p = commands.add_parser(
        "simulate",
        help="execute a skill record in MuJoCo physics (exit 6 when it fails)",
        description="Run the record's trajectories on the robot in MuJoCo physics with the object as a free body, "
        "and report per skill step: contact, grasp, lift, carry, release, penetration, unplanned contacts.",
    )
    p.add_argument("record", help="skill record (YAML or JSON) written by lfo teach")
    p.add_argument(
        "--scene",
        metavar="FILE",
        help="run the record's trajectories against this scene instead of the recorded one "
        "(object pose, table height, and the scene's object and destination when it names them)",
    )
    p.add_argument("-o", "--output", metavar="FILE.json", help="write the result as JSON")
    pictures = p.add_mutually_exclusive_group()
    pictures.add_argument("--frames", metavar="DIR", help="write PNG frames of the nominal execution (10 per second) into DIR")
    pictures.add_argument("--video", metavar="FILE.mp4", help="write the nominal execution as an H.264 video (10 frames per second)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run_simulate)

    p = commands.add_parser("render", help="picture of a record's robot at pre-grasp, grasp and release")
    p.add_argument("record", help="skill record (YAML or JSON) written by lfo teach")
    p.add_argument("-o", "--output", required=True, help="PNG file")
    p.add_argument("--size", type=integer(64, 2048), default=320, help="height of each panel in pixels (default 320)")
    p.set_defaults(run=run_render)


def _scene(args):
    from lfo.skill.scene import default_scene, load_scene, scene_from_pose

    if args.scene:
        return load_scene(args.scene)
    if args.object_pose:
        return scene_from_pose(args.object_pose)
    return default_scene()


def run_teach(args) -> int:
    from lfo.affordance import resolve_db
    from lfo_base.errors import InputError

    if args.batch:
        return _teach_batch(args)
    if not args.instruction or not args.instruction.strip():
        raise InputError("--instruction is required (or --batch)")
    from robots.model import load_robot

    load_robot(args.robot)  # unknown robots fail before the model loads
    from lfo.skill.record import save_record
    from lfo.skill.teach import Teacher, summary_lines

    if args.image is not None and not os.path.isfile(args.image):
        from lfo_base.errors import NotFoundError

        if os.path.exists(args.image):
            raise InputError(f"image {args.image}: is a directory (use --batch for many images)")
        raise NotFoundError(f"image {args.image}: file does not exist")
    if args.image is not None:
        from lfo.recognition.images import check_image

        check_image(args.image)  # a bad file is reported before the model loads
    if args.output:
        from lfo_base.atomic import check_writable

        check_writable(args.output)
    from lfo.datasets import parse_hand_box

    box = None if args.hand_box is None else parse_hand_box(args.hand_box)
    teacher = Teacher(resolve_db(args.db), args.model)
    result = teacher.teach(
        args.image,
        args.instruction,
        args.robot,
        _scene(args),
        kind=args.kind,
        grasp_type=args.grasp_type,
        timings=args.timings,
        physics=not args.no_physics,
        partial=args.partial,
        hand_box=box,
    )
    if args.output:
        save_record(result.record, args.output)
    if args.json:
        emit_json(result.record.to_data())
    else:
        print("\n".join(summary_lines(result)))
        if args.output:
            print(f"wrote {args.output}")
    complete = result.feasible and all(c.planned for c in result.record.clauses)
    return 0 if complete else 4


def _batch_items(source: str, robot: str, limit: int | None) -> list[dict]:
    import csv
    from pathlib import Path

    from lfo_base.errors import InputError, NotFoundError

    path = Path(source)
    if not path.exists():
        raise NotFoundError(f"--batch {source}: does not exist")
    manifest = path / "manifest.csv" if path.is_dir() else path
    if not manifest.is_file():
        raise InputError(f"--batch {source}: no manifest.csv in the folder")
    try:
        with manifest.open(newline="", encoding="utf-8-sig") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            columns = reader.fieldnames or []
    except UnicodeDecodeError as err:
        raise InputError(f"{manifest}: not UTF-8 text (byte {err.start})") from None
    if not {"image", "path"} & set(columns):
        raise InputError(f"{manifest}: no 'image' column (columns: {', '.join(columns) or 'none'})")
    if not {"instruction", "object"} & set(columns):
        raise InputError(f"{manifest}: no 'instruction' column (columns: {', '.join(columns)})")
    items = []
    for n, row in enumerate(rows):
        image = row.get("image") or row.get("path")
        if not image:
            raise InputError(f"{manifest}: line {n + 2} has no image/path column")
        image = image if os.path.isabs(image) else str(manifest.parent / image)
        if "instruction" in columns:  # an empty cell fails its row ("instruction is empty"); it is never made up
            instruction = row.get("instruction") or ""
        else:  # a synth folder's manifest: its object, picked up
            instruction = f"Pick up the {row.get('object', 'object').replace('_', ' ')}"
        name = Path(image).stem if "object" not in row else f"{Path(image).parent.name}_{Path(image).stem}"
        items.append(
            {
                "name": f"{n:05d}_{name}",
                "image": image,
                "instruction": instruction,
                "robot": row.get("robot") or robot,
                "object_pose": row.get("object_pose") or None,
            }
        )
    return items[:limit] if limit else items


_batch_teacher = None


def _init_batch(db_path, model):
    global _batch_teacher
    from lfo.affordance import resolve_db
    from lfo.skill.teach import Teacher

    _batch_teacher = Teacher(resolve_db(db_path), model)


def _done(item: dict, record, target: str) -> dict:
    """A batch summary row for a written record: ``done`` when every clause is planned and feasible,
    ``infeasible`` when the record is written but flagged (why: its first rejection or clause)."""
    complete = record.feasible and all(c.planned for c in record.clauses)
    row = {
        "name": item["name"],
        "image": item["image"],
        "status": "done" if complete else "infeasible",
        "grasp_type": record.recognition.grasp_type,
        "feasible": record.feasible,
        "record": os.path.basename(target),
    }
    if not complete:
        reasons = [c.reason for c in record.clauses if not c.planned and c.reason]
        reasons += [r.reason for r in record.rejected_candidates[-1:]]
        row["reason"] = (reasons or ["no feasible grasp candidate"])[0]
    return row


BATCH_CHUNK = 8  # demonstrations a worker takes at once: their images go through the CNN together


def _teach_chunk(job) -> list[tuple[dict, str | None]]:
    """(the summary row, the record's YAML text or None) of each demonstration of a chunk: a
    worker teaches, the caller writes, so a worker on another machine needs no access to the
    output folder. The chunk's images are recognised in one forward pass."""
    items, kind, timings, physics = job
    try:
        seen = _batch_teacher.see([item["image"] for item in items])
    except Exception as err:  # an lfo bug in the shared forward pass: every item of the chunk says so
        seen = [err] * len(items)
    return [
        (_failed(item, evidence), None) if isinstance(evidence, Exception) else _teach_item(item, evidence, kind, timings, physics)
        for item, evidence in zip(items, seen, strict=True)
    ]


def _failed(item: dict, err: Exception) -> dict:
    """The summary row of a demonstration that failed: the one-line error, or an lfo bug said as one."""
    from lfo_base.errors import LfoError

    error = str(err) if isinstance(err, LfoError) else f"internal error: {type(err).__name__}: {err}"
    return {"name": item["name"], "image": item["image"], "status": "failed", "error": error}


def _teach_item(item: dict, seen, kind: str, timings: bool, physics: bool) -> tuple[dict, str | None]:
    import time

    from lfo.skill.record import record_text
    from lfo.skill.scene import default_scene, scene_from_pose

    target = item["name"] + ".yaml"
    try:  # one bad demonstration is recorded in the summary and never stops the batch
        scene = scene_from_pose(item["object_pose"]) if item["object_pose"] else default_scene()
        result = _batch_teacher.teach(
            item["image"], item["instruction"], item["robot"], scene, kind=kind, timings=timings, physics=physics, seen=seen
        )
        start = time.perf_counter()
        text = record_text(result.record, target)
        row = _done(item, result.record, target)
        if timings:
            row["seconds"] = {**result.timings.as_dict(), "writing": round(time.perf_counter() - start, 6)}
        return row, text
    except Exception as err:  # a bad demonstration, or an lfo bug on this item: keep going, say so
        return _failed(item, err), None


def _check_batch_config(args) -> None:
    """Records in OUTDIR are reused on a rerun only if they were taught with the same arguments."""
    import json

    from lfo_base.atomic import check_same_arguments, write_atomic

    config = {"batch": os.path.abspath(args.batch), "robot": args.robot, "model": args.model, "kind": args.kind}
    config["physics"] = not args.no_physics
    config["db"] = args.db or os.environ.get("LFO_AFFORDANCE_DB")
    check_same_arguments(args.output, "batch.json", config, config, flag="-o", verb="taught")
    write_atomic(os.path.join(args.output, "batch.json"), json.dumps(config, indent=2) + "\n", backup=False)


def _teach_batch(args) -> int:
    import json
    import time

    from tqdm import tqdm

    from lfo.skill.record import load_record
    from lfo_base.atomic import remove_unfinished, write_atomic
    from lfo_base.errors import InputError, LfoError
    from lfo_base.jobs import check_engine, map_jobs

    if not args.output:
        raise InputError("--batch needs -o OUTDIR")
    check_engine(args.engine, args.address)
    if os.path.exists(args.output) and not os.path.isdir(args.output):
        raise InputError(f"-o {args.output}: exists and is not a folder")
    items = _batch_items(args.batch, args.robot, args.limit)
    os.makedirs(args.output, exist_ok=True)
    _check_batch_config(args)
    summary_path = os.path.join(args.output, "summary.json")
    results, todo = {}, []
    for item in items:
        target = os.path.join(args.output, item["name"] + ".yaml")
        if os.path.exists(target):  # records are written atomically: one that loads is finished
            try:
                record = load_record(target)
            except LfoError:
                record = None  # damaged by hand: redo it
            if record is not None:
                results[item["name"]] = {**_done(item, record, target), "skipped": True}
                continue
        todo.append(item)
    unfinished = remove_unfinished(args.output)
    if todo and os.path.exists(summary_path):  # a summary marks a finished batch; keep the old one as .bak
        os.replace(summary_path, summary_path + ".bak")
    chunks = [todo[i : i + BATCH_CHUNK] for i in range(0, len(todo), BATCH_CHUNK)]
    jobs = [(chunk, args.kind, args.timings, not args.no_physics) for chunk in chunks]
    bar = tqdm(total=len(todo), desc="teach", unit="demo", disable=args.json, dynamic_ncols=True)
    runs = map_jobs(
        _teach_chunk, jobs, workers=args.workers, engine=args.engine, address=args.address, init=_init_batch, initargs=(args.db, args.model)
    )
    for row, text in (taught for chunk in runs for taught in chunk):
        if text is not None:
            start = time.perf_counter()
            write_atomic(os.path.join(args.output, row["record"]), text)
            if "seconds" in row:
                row["seconds"]["writing"] = round(row["seconds"]["writing"] + time.perf_counter() - start, 6)
        results[row["name"]] = row
        bar.update(1)
    bar.close()
    ordered = [results[i["name"]] for i in items]
    counts = {status: sum(r["status"] == status for r in ordered) for status in ("done", "infeasible", "failed")}
    summary = {
        "total": len(ordered),
        **counts,
        "taught_now": len(todo),
        "reused": len(ordered) - len(todo),
        "unfinished_removed": unfinished,
        "items": ordered,
    }
    write_atomic(summary_path, json.dumps(summary, indent=2) + "\n")
    if args.json:
        emit_json(summary)
    else:
        for r in [r for r in ordered if r["status"] == "failed"][:10]:
            print(f"lfo: failed {r['name']}: {r['error']}", file=sys.stderr)
        print(_batch_line(args.output, summary, summary_path))
    return 2 if ordered and counts["failed"] == len(ordered) else 0


def _batch_line(out: str, s: dict, summary_path: str) -> str:
    """The last line of a batch: every demonstration is counted once, as done, infeasible or failed."""
    unfinished = f", {s['unfinished_removed']} unfinished files of an interrupted run removed" if s["unfinished_removed"] else ""
    line = (
        f"{out}: {s['total']} demonstrations: {s['done']} done, {s['infeasible']} infeasible (record written, flagged), "
        f"{s['failed']} failed ({s['taught_now']} taught now, {s['reused']} reused{unfinished}); summary {summary_path}"
    )
    if s["failed"] == s["total"] and s["total"]:
        return line + "; every demonstration failed"
    return line


def run_export(args) -> int:
    from lfo.skill.export import export, write_rosbag
    from lfo.skill.record import load_record
    from lfo_base.atomic import write_atomic
    from lfo_base.errors import InputError

    if args.format == "rosbag":
        if not args.output:
            raise InputError("--format rosbag needs -o: the new folder to write the bag in")
        write_rosbag(load_record(args.record), args.output)
        print(f"wrote {args.output} (rosbag2: /lfo/grasp, /lfo/joint_trajectory)")
        return 0
    text = export(load_record(args.record), args.format, args.ros)
    if args.output:
        write_atomic(args.output, text)
        print(f"wrote {args.output}")
    else:
        sys.stdout.write(text)
    return 0


def run_simulate(args) -> int:
    if args.frames or args.video:
        from lfo_base.gl import select_backend

        select_backend()  # before MuJoCo is imported: it reads MUJOCO_GL once
    from lfo.skill.record import GraspQuality
    from lfo.skill.simulate import simulate_record
    from lfo_base.atomic import write_atomic

    def warn(message):
        print(f"lfo: warning: {message}", file=sys.stderr)

    scene = None
    if args.scene:
        from lfo.skill.scene import load_scene

        scene = load_scene(args.scene)
    result = simulate_record(args.record, scene=scene, frames=args.frames, video=args.video, warn=warn)
    data = result.to_dict()
    if args.output:
        import json

        write_atomic(args.output, json.dumps(data, indent=2) + "\n")
    if args.json:
        emit_json(data)
    else:
        for step in result.steps:
            checks = ", ".join(f"{k} {v}" for k, v in step.checks.items())
            print(f"{step.skill:8s} {'ok' if step.ok else 'FAILED'}  {checks}" + (f"  ({step.problem})" if step.problem else ""))
        quality = result.grasp_quality
        print(
            f"grasp: {quality['contacts']} contact points on {', '.join(quality['links']) or 'no link'}, "
            f"epsilon {quality['epsilon']:.3f}, {GraspQuality(**quality).grip_words() or 'no grip'}; "
            f"deepest contact {result.max_penetration_m * 1e3:.1f} mm"
        )
        for variant in result.variants:
            required = "" if variant.get("required", True) else " (not required)"
            print(f"under {variant['name']}{required}: " + ("ok" if variant["success"] else f"FAILED ({variant['reason']})"))
        solver = data["solver"]
        print(
            f"solver: {solver['engine']}, {solver['integrator']}, {solver['timestep_s'] * 1e3:g} ms steps, "
            f"{solver['cone']} friction cones, impratio {solver['impratio']:g}"
        )
        print("success" if result.success else f"FAILED: {result.reason}")
    return 0 if result.success else EXIT_SIMULATION_FAILED


def run_render(args) -> int:
    from lfo.skill.record import load_record
    from lfo.skill.render import render_record

    def warn(message):
        print(f"lfo: warning: {message}", file=sys.stderr)

    path = render_record(load_record(args.record), args.output, args.size, record_path=args.record, warn=warn)
    print(f"wrote {path}")
    return 0


def run_check_map(args) -> int:
    import json

    if args.output:
        from lfo_base.gl import select_backend

        select_backend()  # the contact sheet is drawn after planning has imported MuJoCo

    from grasp_map.catalog import default_catalog
    from grasp_map.hand_map import hand_map_for
    from lfo.affordance import resolve_db
    from lfo.skill.plan import furthest_reason, plan_skill, refusal_kind
    from lfo.skill.scene import default_scene
    from lfo.skill.simulate import LIFT
    from lfo_base.errors import NotFoundError
    from robots.model import load_robot

    robot = load_robot(args.robot)
    hand_map = hand_map_for(robot)
    db = resolve_db(args.db)
    catalog = default_catalog()
    covered = resolve_db(args.db, paper=True)  # by default the paper's objects (or every one of a --db)
    keys = [k.strip() for k in args.objects.split(",")] if args.objects else [k for k in covered.keys() if k in catalog]
    for key in keys:
        if key not in db.entries or key not in catalog:
            raise NotFoundError(f"--objects: {key!r} is not an object of both the database and the catalog")
    rows, plans = [], []
    for key in keys:
        for grasp in db.entries[key].support:
            plan = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, args.task, physics=not args.no_physics)
            grasp_wp = plan.steps[0].waypoints[-1] if plan.feasible else None
            span = plan.candidate.span if plan.candidate else None
            reason = None if plan.feasible else furthest_reason(plan.rejected)
            rows.append(
                {
                    "object": key,
                    "grasp_type": grasp,
                    "feasible": plan.feasible,
                    "grip": plan.candidate.label if plan.candidate else None,
                    "reason": reason,
                    "refused_for": None if reason is None else refusal_kind(reason),
                    "position_error_m": grasp_wp.ik.position_error if grasp_wp else None,
                    "rotation_error_rad": grasp_wp.ik.rotation_error if grasp_wp else None,
                    "aperture_margin_m": (hand_map.frame.max_aperture - span) if span is not None else None,
                    "clearance_m": round(min(plan.clearance, 0.02), 6) if plan.feasible else None,
                    **_physics_columns(plan),
                    # the squeeze the physics verified (the map's efforts, or one of its effort_scales)
                    "hand_efforts": dict(plan.hand_efforts) if plan.feasible and plan.simulation else None,
                    # bring, place: how far from the destination the object ended, and how far the carry was
                    # aimed from where the object stood (where the simulated grasp left it in the hand)
                    "destination_error_m": plan.simulation.destination_error_m if plan.feasible and plan.simulation else None,
                    "carry_aimed_m": plan.carry_aimed_m if plan.feasible else None,
                    "approximated": hand_map[grasp].approximated,
                }
            )
            plans.append(plan)
    feasible = sum(r["feasible"] for r in rows)
    summary = {"robot": robot.name, "hand": hand_map.hand, "task": args.task, "feasible": feasible, "pairs": rows}
    if args.output:
        from lfo_base.atomic import write_atomic

        os.makedirs(args.output, exist_ok=True)
        write_atomic(os.path.join(args.output, "check.json"), json.dumps(summary, indent=2) + "\n")
        _contact_sheet(robot, rows, plans, os.path.join(args.output, "check.png"))
    if args.json:
        emit_json(summary)
        return 0
    print(
        table(
            (
                (
                    r["object"],
                    r["grasp_type"],
                    "yes" if r["feasible"] else "NO",
                    r["grip"] or "-",
                    f"{r['aperture_margin_m']:+.3f}" if r["aperture_margin_m"] is not None else "-",
                    f"{r['clearance_m'] * 1e3:.1f}" if r["clearance_m"] is not None else "-",
                    f"{r['lifted_m']:.3f}" if r["lifted_m"] is not None else "-",
                    f"{r['epsilon']:.3f}" if r["epsilon"] is not None else "-",
                    _squeeze(robot, r["hand_efforts"]),
                    _with_defaults(r),
                    r["reason"] or "",
                )
                for r in rows
            ),
            ("object", "grasp type", "feasible", "grip", "aperture margin m", "clearance mm", "lifted m", "epsilon", "squeeze",
             "MuJoCo defaults: lifted m", "reason"),
        )
    )
    kinds = Counter(r["refused_for"] for r in rows if r["refused_for"])
    refused = "; refused: " + ", ".join(f"{n} {kind}" for kind, n in sorted(kinds.items(), key=lambda kv: (-kv[1], kv[0]))) if kinds else ""
    task = "" if args.task == "pick" else f" for a {args.task}"
    aimed = sum(r["carry_aimed_m"] is not None for r in rows)
    aimed = f" ({aimed} of them with the carry aimed for where the simulated grasp left the object)" if aimed else ""
    run = [r for r in rows if r["holds_with_mujoco_defaults"] is not None]
    held = sum(r["holds_with_mujoco_defaults"] for r in run)
    up = sum((r["lifted_with_mujoco_defaults_m"] or 0.0) >= LIFT for r in run)
    robust = f"; with MuJoCo's default solver and contacts (not required) {held} of them pass, {up} end {LIFT * 100:.0f} cm up" if run else ""
    print(f"{robot.name} with {hand_map.hand}: {feasible} of {len(rows)} (object, grasp type) pairs feasible{task}{aimed}{refused}{robust}")
    return 0


def _with_defaults(row: dict) -> str:
    """check-map's cell for the run with MuJoCo's defaults: how far it lifted the object, starred where the check failed."""
    if row["holds_with_mujoco_defaults"] is None:
        return "-"
    return f"{row['lifted_with_mujoco_defaults_m'] or 0.0:.3f}" + ("" if row["holds_with_mujoco_defaults"] else "*")


def _squeeze(robot, efforts: dict | None) -> str:
    """The largest hand effort, N (prismatic joint) or N m; "-" when none was simulated."""
    if not efforts:
        return "-"
    joint = max(efforts, key=efforts.get)
    return f"{efforts[joint]:g} {'N' if robot.is_prismatic(joint) else 'N m'}"


_PHYSICS_COLUMNS = (
    "lifted_m", "contact_points", "epsilon", "grip_n", "weight_grip_n", "holds_with_mujoco_defaults", "lifted_with_mujoco_defaults_m"
)


def _physics_columns(plan) -> dict:
    """check-map's physics columns of a plan: lifted (m), grasp quality, or None when not simulated."""
    sim = plan.simulation if plan.feasible else None
    if sim is None:
        return dict.fromkeys(_PHYSICS_COLUMNS)
    quality = sim.grasp_quality
    defaults = sim.solver_defaults or {}  # not required of a feasible plan
    return {
        "lifted_m": sim.lifted_m,
        "contact_points": quality["contacts"],
        "epsilon": quality["epsilon"],
        "grip_n": quality["grip_n"],
        "weight_grip_n": quality["weight_grip_n"],
        "holds_with_mujoco_defaults": defaults.get("success"),
        "lifted_with_mujoco_defaults_m": defaults.get("lifted_m"),
    }


def _contact_sheet(robot, rows, plans, path, size: int = 160, columns: int = 8) -> None:
    import io

    import numpy as np
    from PIL import Image, ImageDraw

    from grasp_map.catalog import default_catalog
    from lfo.skill.render import RobotRenderer
    from lfo.skill.scene import default_scene
    from lfo_base.atomic import write_atomic

    catalog = default_catalog()
    scene = default_scene()
    cells = []
    renderers = {}
    try:
        for row, plan in zip(rows, plans, strict=True):
            if row["object"] not in renderers:
                renderers[row["object"]] = RobotRenderer(
                    robot, catalog[row["object"]], scene.pose, scene.table_height, size
                )
            renderer = renderers[row["object"]]
            failed = next((r for r in plan.rejected if "q" in r), None)
            q, hits = (plan.steps[0].waypoints[-1].q, ()) if plan.feasible else (robot.home, ())
            if not plan.feasible and failed is not None:
                q, hits = failed["q"], tuple(failed["links"])  # where the best candidate failed, in red
            image = Image.fromarray(renderer.render(np.asarray(q), highlight=hits))
            draw = ImageDraw.Draw(image)
            draw.text((4, 4), f"{row['object']}", fill=(255, 255, 255))
            draw.text((4, 16), f"{row['grasp_type']}", fill=(255, 255, 255) if row["feasible"] else (255, 90, 90))
            lifted = "lifted" if row["lifted_m"] is not None and row["feasible"] else "not lifted"
            outcome = f"{lifted} {row['lifted_m'] * 1e3:.0f} mm" if row["lifted_m"] is not None else row["reason"] or ""
            draw.text((4, size - 14), outcome[:28], fill=(255, 255, 255) if row["feasible"] else (255, 90, 90))
            cells.append(image)
    finally:
        for renderer in renderers.values():
            renderer.close()
    rows_n = (len(cells) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * size, max(1, rows_n) * size))
    for i, cell in enumerate(cells):
        sheet.paste(cell, ((i % columns) * size, (i // columns) * size))
    buffer = io.BytesIO()
    sheet.save(buffer, format="PNG")
    write_atomic(path, buffer.getvalue())
