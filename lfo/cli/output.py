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
