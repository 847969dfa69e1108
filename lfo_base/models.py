"""Typed file formats: pydantic models for every file a user edits, errors as one line.

Every format is a :class:`FileModel`: unknown keys are refused (naming the allowed ones),
``format``/``version`` are checked by the models that carry them, numbers must be finite
real numbers (``true`` or ``"1.0"`` are not numbers), and vectors, unit vectors, unit
quaternions and rotation matrices have their own types. :func:`parse_model` validates
plain data (as YAML or JSON gives it) and turns pydantic's report into one
:class:`lfo_base.errors.ValidationError` naming the file, the entry and the field path.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import pydantic
from pydantic import AfterValidator, AllowInfNan, Field, StrictFloat, StrictInt, StrictStr, model_validator
from pydantic_core import PydanticCustomError

from lfo_base.errors import ValidationError

Number = Annotated[StrictFloat, AllowInfNan(False)]  # a finite real number (ints welcome)
Positive = Annotated[Number, Field(gt=0)]
NonNegative = Annotated[Number, Field(ge=0)]
Count = Annotated[StrictInt, Field(ge=0)]
Name = Annotated[StrictStr, Field(min_length=1)]
Vec3 = tuple[Number, Number, Number]
UNIT_TOLERANCE = 1e-6


def _unit(values: tuple[float, ...]) -> tuple[float, ...]:
    norm = math.sqrt(sum(v * v for v in values))
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise ValueError(f"must have unit length (its norm is {norm:.6g})")
    return values


def _proper_rotation(rows: tuple[tuple[float, ...], ...]) -> tuple[tuple[float, ...], ...]:
    import numpy as np

    R = np.asarray(rows, dtype=float)
    if np.abs(R @ R.T - np.eye(3)).max() > UNIT_TOLERANCE or np.linalg.det(R) < 0:
        raise ValueError("must be a proper rotation matrix (orthonormal rows, determinant +1)")
    return rows


UnitVec3 = Annotated[Vec3, AfterValidator(_unit)]
UnitQuaternion = Annotated[tuple[Number, Number, Number, Number], AfterValidator(_unit)]
RotationRows = Annotated[tuple[Vec3, Vec3, Vec3], AfterValidator(_proper_rotation)]


class FileModel(pydantic.BaseModel):
    """A part of a file format: unknown keys are refused with the list of known ones.

    Fields declared with ``Field(exclude=True)`` are not written in files (a mapping's key,
    say, that the parent fills in) and are refused there too.
    """

    model_config = pydantic.ConfigDict(extra="forbid", frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _refuse_unknown_keys(cls, data: Any) -> Any:
        if isinstance(data, dict):
            known = [field.alias or name for name, field in cls.model_fields.items() if not field.exclude]
            for key in data:
                if key not in known:
                    raise PydanticCustomError(
                        "unknown_field", "is not a field", {"key": str(key), "known": ", ".join(known)}
                    )
        return data


def field_error(path: str | tuple, problem: str) -> PydanticCustomError:
    """An error for a model validator that checks several fields: ``path`` (a key, or a tuple of
    keys and indices below the model) is where the problem is, ``problem`` what it is."""
    at = path if isinstance(path, tuple) else (path,)
    return PydanticCustomError("field_problem", "{problem}", {"at": at, "problem": problem})


M = TypeVar("M", bound=pydantic.BaseModel)


def parse_model(model: type[M], data: Any, source: str, *, entries: Iterable[str] = (), context=None) -> M:
    """``data`` validated as ``model``; problems raise a one-line :class:`ValidationError`.

    ``entries`` names the mappings whose keys are entries (``grasps``, ``objects``): an
    error inside one names the entry, then the field within it.
    """
    try:
        return model.model_validate(data, context=context)
    except pydantic.ValidationError as err:
        raise one_line_error(err, data, source, tuple(entries)) from None


def one_line_error(err: pydantic.ValidationError, data: Any, source: str, entries: tuple[str, ...]) -> ValidationError:
    """The first problem of a pydantic report as a :class:`ValidationError`."""
    first = err.errors(include_url=False)[0]
    loc = _data_path(first["loc"], data)
    if first["type"] == "unknown_field":
        loc = (*loc, first["ctx"]["key"])
    elif first["type"] == "field_problem":
        loc = (*loc, *first["ctx"]["at"])
    elif first["type"] in ("union_tag_invalid", "union_tag_not_found"):
        loc = (*loc, first["ctx"]["discriminator"].strip("'"))
    entry = None
    if len(loc) >= 2 and loc[0] in entries:
        entry, loc = str(loc[1]), loc[2:]
    return ValidationError(source, entry, _dotted(loc) or None, _problem(first))


def _data_path(loc: tuple, data: Any) -> tuple:
    """``loc`` without pydantic's own steps (union members, validators, discriminator values)."""
    path, node = [], data
    for step in loc:
        if isinstance(node, dict) and step in node:
            node = node[step]
        elif isinstance(node, (list, tuple)) and isinstance(step, int) and 0 <= step < len(node):
            node = node[step]
        elif isinstance(node, (dict, list, tuple)) and not _is_tag(step):
            node = None  # a key the data lacks (a missing field): kept, and nothing below it
        else:
            continue
        path.append(step)
    return tuple(path)


_TYPE_TAGS = {"str", "int", "float", "bool", "list", "dict", "tuple", "none", "null"}


def _is_tag(step: Any) -> bool:
    if not isinstance(step, str):
        return False
    return step.startswith(("function-", "tagged-union")) or "[" in step or step[:1].isupper() or step in _TYPE_TAGS


def _dotted(loc: tuple) -> str:
    out = ""
    for step in loc:
        out += f"[{step}]" if isinstance(step, int) else (f".{step}" if out else str(step))
    return out


_EXPECTED = {
    "float_type": "a number",
    "int_type": "a whole number",
    "int_from_float": "a whole number",
    "string_type": "text",
    "bool_type": "true or false",
    "dict_type": "a mapping",
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "list_type": "a list",
    "tuple_type": "a list",
}


_BOUNDS = {
    "greater_than": ("gt", ">"),
    "greater_than_equal": ("ge", ">="),
    "less_than": ("lt", "<"),
    "less_than_equal": ("le", "<="),
}


def _shown(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _problem(error: dict) -> str:
    kind, ctx = error["type"], error.get("ctx") or {}
    if kind == "unknown_field":
        return f"is not a field here (fields: {ctx['known']})"
    if kind == "field_problem":
        return error["msg"]
    if kind == "union_tag_invalid":  # the tags are reprs: "<Skill.GRASP: 'GRASP'>, ..." or "'a', 'b'"
        tags = re.findall(r"'([^']*)'>", ctx["expected_tags"]) or re.findall(r"'([^']*)'", ctx["expected_tags"])
        return f"is {ctx['tag']!r}, expected one of {', '.join(tags)}"
    if kind == "union_tag_not_found":
        return "is missing"
    if kind == "missing":
        return "is missing"
    if kind == "finite_number":
        return "is not a finite number"
    if kind == "literal_error":
        return f"is {_shown(error['input'])}, expected {ctx['expected']}"
    if kind in _EXPECTED:
        return f"is {_shown(error['input'])}, expected {_EXPECTED[kind]}"
    bound = _BOUNDS.get(kind)
    if bound is not None:
        limit = ctx[bound[0]]
        limit = f"{limit:g}" if isinstance(limit, float) else limit
        return f"is {_shown(error['input'])}, must be {bound[1]} {limit}"
    if kind in ("too_short", "too_long"):
        return f"has {ctx.get('actual_length')} items, expected {ctx.get('min_length', ctx.get('max_length'))}"
    message = error["msg"]
    if kind in ("value_error", "assertion_error"):
        return message.split(", ", 1)[1] if ", " in message else message
    return f"is {_shown(error['input'])}: {message[0].lower()}{message[1:]}"


def relative_file(value: str, folder: Path | None, what: str = "file") -> Path:
    """``value`` as a path relative to ``folder`` (the folder of the file naming it); it must exist."""
    path = Path(value).expanduser()
    if not path.is_absolute() and folder is not None:
        path = folder / path
    if not path.is_file():
        where = f" (relative to {folder})" if folder is not None and not Path(value).is_absolute() else ""
        raise ValueError(f"{what} {value} does not exist{where}")
    return path
