"""Reading the YAML (and JSON) data files lfo ships and users edit, and writing YAML."""

from __future__ import annotations

import json
import re
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from lfo_base.errors import InputError, NotFoundError

# libyaml's C loader and dumper when PyYAML has them (several times faster), else Python's.
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # only for single strings (see _scalar): no aliases to avoid


def read_user_text(path: str | Path, kind: str = "YAML", what: str | None = None) -> str:
    """The UTF-8 text of a user file, exactly as on disk (no newline translation).

    Missing, unreadable and non-UTF-8 files raise a one-line error naming the file, prefixed
    by ``what`` ("CNN output") where given; ``kind`` names the expected format.
    """
    path = Path(path)
    name = f"{what} {path}" if what else str(path)
    if not path.exists():
        raise NotFoundError(f"{name}: file does not exist")
    if path.is_dir():
        raise InputError(f"{name}: is a directory, expected a {kind} file")
    try:
        return path.read_bytes().decode("utf-8")
    except PermissionError:
        raise InputError(f"{name}: no permission to read") from None
    except UnicodeDecodeError as err:
        raise InputError(f"{name}: not UTF-8 text (byte {err.start})") from None


def load_yaml_file(path: str | Path) -> Any:
    """Parse a user YAML file; missing, unreadable or malformed files raise a one-line error."""
    return parse_yaml(read_user_text(path), str(path))


def read_json_file(path: str | Path, what: str) -> Any:
    """Parse a user JSON file; problems become one-line errors naming ``what`` and the file."""
    text = read_user_text(path, "JSON", what)
    try:
        return json.loads(text)
    except json.JSONDecodeError as err:
        raise InputError(f"{what} {path}: not valid JSON (line {err.lineno}, column {err.colno}: {err.msg})") from None


def parse_yaml(text: str, source: str) -> Any:
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        raise InputError(f"{source}: not valid YAML{where}: {problem}") from None


def load_package_yaml(package: str, name: str) -> Any:
    """Load a YAML file shipped inside ``package``'s ``data/`` folder."""
    text = resources.files(package).joinpath("data", name).read_text(encoding="utf-8")
    return parse_yaml(text, f"{package}/data/{name}")


def dump_yaml(data: Any) -> str:
    """YAML text of plain data (dicts with their key order, lists, str, int, float, bool, None).

    Block style, except that lists of scalars are written on one line (``[0.5, 0.05, 0.0]``).
    A record's dense paths are thousands of numbers: PyYAML's representer, in Python, took
    12 ms a record; this writer emits the text directly and leaves only unusual strings (not
    ASCII) to PyYAML. What it writes reads back equal with :func:`parse_yaml` (tested).
    """
    if _is_inline(data):
        return _flow(data) + "\n"
    return "\n".join(_block(data)) + "\n"


def _is_scalar(value: Any) -> bool:
    return value is None or isinstance(value, (str, int, float))


def _is_inline(value: Any) -> bool:
    """Written on its line: a scalar, an empty collection or a list of scalars."""
    if isinstance(value, list):
        return all(_is_scalar(item) for item in value)
    return _is_scalar(value) or (isinstance(value, dict) and not value)


def _flow(value: Any) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(map(_scalar, value)) + "]"
    return "{}" if isinstance(value, dict) else _scalar(value)


def _block(value: Any) -> list[str]:
    """The lines of a non-empty dict or list at column 0 (sequences in mappings not indented, as PyYAML)."""
    lines: list[str] = []
    if isinstance(value, dict):
        for key, item in value.items():
            if _is_inline(item):
                lines.append(f"{_scalar(key)}: {_flow(item)}")
            else:
                lines.append(f"{_scalar(key)}:")
                indent = "  " if isinstance(item, dict) else ""
                lines.extend(indent + line for line in _block(item))
        return lines
    if not isinstance(value, list):
        raise TypeError(f"cannot write {type(value).__name__} as YAML")
    for item in value:
        if _is_inline(item):
            lines.append("- " + _flow(item))
        else:
            first, *rest = _block(item)
            lines.append("- " + first)
            lines.extend("  " + line for line in rest)
    return lines


_PLAIN = re.compile(r"[A-Za-z0-9_./][A-Za-z0-9_./()+ -]*")  # no indicator, no ': ' or ' #'
_resolver = yaml.resolver.Resolver()
_SPECIAL_FLOATS = {"inf": ".inf", "-inf": "-.inf", "nan": ".nan"}


def _scalar(value: Any) -> str:
    if type(value) is float:  # the common case first: a record is mostly numbers
        text = float.__repr__(value)
        if "n" in text:
            return _SPECIAL_FLOATS[text]
        # YAML 1.1 floats need a point: 1e-05 would read back as a string
        return text.replace("e", ".0e", 1) if "e" in text and "." not in text else text
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return int.__repr__(value)
    if isinstance(value, float):
        return _scalar(float(value))
    if not isinstance(value, str):
        raise TypeError(f"cannot write {type(value).__name__} as YAML")
    if _PLAIN.fullmatch(value) and not value.endswith(" "):
        if _resolver.resolve(yaml.ScalarNode, value, (True, False)) == "tag:yaml.org,2002:str":
            return value  # plain, and read back as this string (not a number, bool, null or date)
    if value.isascii() and "\x7f" not in value:
        return json.dumps(value)  # JSON's escapes of ASCII text are YAML's double-quoted escapes
    return yaml.dump(value, Dumper=_Dumper, allow_unicode=True, default_style='"', width=1 << 30).rstrip("\n")
