"""The ``lfo`` command line. Sub-command modules import their heavy dependencies lazily."""

from __future__ import annotations

import argparse
import os
import sys

from lfo import __version__

# NumPy's OpenBLAS spins its idle threads on every core after a large product (the
# recognizer's out-of-distribution score is one), which made a batch of demonstrations 12 %
# slower on one core and starved a second worker; nothing lfo does with NumPy gains from them.
# Set before NumPy loads; a user's own setting is kept. (torch keeps its own threads.)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors: the problem and where to read more, not the whole usage."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    from lfo.cli import affordance, demo, experiment, files, recognition, robots, skill, synth, text

    parser = Parser(
        prog="lfo",
        description="Turn robot-teaching demonstrations (first-person grasp image + verbal instruction) "
        "into robot grasp skills.",
        epilog="Exit codes: 0 ok, 2 bad input or usage, 3 not found, 4 IK target or grasp not reached, "
        "5 no offscreen OpenGL, 6 a simulated execution failed. "
        "Add --json to a command for machine output.",
    )
    parser.add_argument("--version", action="version", version=f"lfo {__version__}")
    parser.add_argument(
        "--taxonomy",
        metavar="FILE",
        help="YAML file declaring further grasp types (same format as the shipped taxonomy; "
        "also read from $LFO_TAXONOMY)",
    )
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module in (demo, text, affordance, synth, recognition, experiment, robots, skill, files):
        module.register(commands)
    _fill_shared_help(parser)
    return parser


# Options that mean the same in every command, documented once.
_SHARED_HELP = {
    "--json": "print JSON (the contract in the README) instead of tables",
    "--kind": "affordance kind: varied (the stored distribution, default) or uniform (1/n on its support)",
    "--quiet": "no progress bars",
    "--seed": "random seed (default 0); the same seed gives the same result",
    "--robot": "robot name (lfo robots list) or a robot YAML file",
}


def _fill_shared_help(parser: argparse.ArgumentParser) -> None:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                _fill_shared_help(sub)
        elif not action.help and action.option_strings:
            action.help = _SHARED_HELP.get(action.option_strings[-1])


def main(argv: list[str] | None = None) -> int:
    from lfo_base.errors import EXIT_INPUT, LfoError

    parser = build_parser()
    args = parser.parse_args(argv)
    if args.taxonomy:
        os.environ["LFO_TAXONOMY"] = args.taxonomy
    try:
        return int(args.run(args) or 0)
    except LfoError as err:
        print(f"lfo: error: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("lfo: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as err:  # a bug in lfo, not the user's fault: say so in one line
        if isinstance(err, OSError) and err.filename is not None:  # the system refused a file: permission, disk full
            print(f"lfo: error: {err.filename}: {(err.strerror or str(err)).lower()}", file=sys.stderr)
            return EXIT_INPUT
        if os.environ.get("LFO_DEBUG"):
            raise
        print(f"lfo: internal error: {type(err).__name__}: {err} (set LFO_DEBUG=1 for a traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
