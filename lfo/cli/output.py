"""Printing for the command line: aligned tables for people, JSON for machines."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable, Sequence
from typing import Any


def emit_json(data: Any) -> None:
    json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
    sys.stdout.write("\n")


def table(rows: Iterable[Sequence[Any]], headers: Sequence[str], floatfmt: str = ".3f") -> str:
    from tabulate import tabulate

    return tabulate(list(rows), headers=list(headers), floatfmt=floatfmt, tablefmt="simple")


def heading(title: str) -> str:
    return f"\n{title}\n{'-' * len(title)}"


def read_json_file(path: str, what: str) -> Any:
    """Parse a user JSON file; problems become one-line errors naming the file."""
    from pathlib import Path

    from lfo.errors import InputError, NotFoundError

    p = Path(path)
    if not p.exists():
        raise NotFoundError(f"{what} {path}: file does not exist")
    if p.is_dir():
        raise InputError(f"{what} {path}: is a directory, expected a JSON file")
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except UnicodeDecodeError as err:
        raise InputError(f"{what} {path}: not UTF-8 text (byte {err.start})") from None
    except json.JSONDecodeError as err:
        raise InputError(f"{what} {path}: not valid JSON (line {err.lineno}, column {err.colno}: {err.msg})") from None
