"""Reading the YAML (and JSON) data files lfo ships and users edit."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from lfo_base.errors import InputError, NotFoundError

# libyaml's C loader and dumper when PyYAML has them (several times faster), else Python's.
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):
    """Writes repeated values out in full: anchors and aliases (``&id001``) are not read by every tool."""

    def ignore_aliases(self, data) -> bool:
        return True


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
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, default_flow_style=False)
