"""``lfo check FILE``: validate a user-edited YAML file before using it."""

from __future__ import annotations

from lfo.cli.output import emit_json


def register(commands) -> None:
    from lfo.userfiles import KINDS

    p = commands.add_parser(
        "check", help="validate an edited file (affordance database, grasp map, catalog, scene, robot)"
    )
    p.add_argument("file", help="the YAML file to check")
    p.add_argument("--kind", choices=KINDS, help="what the file is (default: from its 'format:' line)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run_check)


def run_check(args) -> int:
    from lfo.userfiles import check_file

    kind, parsed = check_file(args.file, args.kind)
    size = len(
        getattr(parsed, "entries", None) or getattr(parsed, "objects", None) or getattr(parsed, "grasps", None) or ()
    )
    if args.json:
        emit_json({"file": args.file, "kind": kind, "valid": True, "entries": size})
    else:
        print(f"{args.file}: valid {kind} file" + (f" ({size} entries)" if size else ""))
    return 0
