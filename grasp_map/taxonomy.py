"""The grasp taxonomy: which grasp types exist and what each one is.

The shipped data (``grasp_map/data/taxonomy.yaml``) holds the 13 Feix types of the paper.
Canonical ids are snake_case (``small_diameter``); every other spelling (the sample
code's ``SmallDiameter`` or ``Prismatic_2-finger``, the Feix name ``Small Diameter``,
declared aliases) resolves to the id through :meth:`Taxonomy.resolve`.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from lfo_base.errors import NotFoundError, ValidationError
from lfo_base.yamlio import load_package_yaml, load_yaml_file

GRASP_CLASSES = ("power", "precision", "intermediate")
OPPOSITIONS = ("palm", "pad", "side")
THUMB_POSITIONS = ("abducted", "adducted")
LFO_CLASSES = ("Hook", "Power", "Precision")
_ID_PATTERN = re.compile(r"^[a-z][a-z0-9_]*$")


def squash(name: str) -> str:
    """Spelling-insensitive form of a grasp name: lower case, letters and digits only."""
    return re.sub(r"[^a-z0-9]", "", name.lower())


@dataclass(frozen=True)
class GraspType:
    """One grasp type of the Feix taxonomy."""

    id: str
    name: str
    feix: int
    label: str
    grasp_class: str
    opposition: str
    thumb: str
    vf1: str
    vf2: tuple[int, ...]
    vf3: str | None
    lfo_class: str
    aliases: tuple[str, ...] = ()

    @property
    def spellings(self) -> tuple[str, ...]:
        return (self.id, self.name, self.label, *self.aliases)

    def to_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "name": self.name,
            "feix": self.feix,
            "label": self.label,
            "class": self.grasp_class,
            "opposition": self.opposition,
            "thumb": self.thumb,
            "virtual_fingers": {"vf1": self.vf1, "vf2": list(self.vf2), "vf3": self.vf3},
            "lfo_class": self.lfo_class,
            "aliases": list(self.aliases),
        }


@dataclass(frozen=True)
class Taxonomy:
    """An ordered set of grasp types; the order is the order of probability vectors."""

    types: tuple[GraspType, ...]
    _index: dict[str, int] = field(init=False, repr=False, compare=False)
    _spelling: dict[str, str] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {g.id: i for i, g in enumerate(self.types)})
        spelling: dict[str, str] = {}
        for g in self.types:
            for s in g.spellings:
                spelling.setdefault(squash(s), g.id)
        object.__setattr__(self, "_spelling", spelling)

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(g.id for g in self.types)

    def __len__(self) -> int:
        return len(self.types)

    def __iter__(self) -> Iterator[GraspType]:
        return iter(self.types)

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and self.find(name) is not None

    def find(self, name: str) -> str | None:
        """Canonical id for any accepted spelling of a grasp type, or None."""
        return self._spelling.get(squash(name))

    def resolve(self, name: str) -> str:
        """Canonical id for ``name``; raises :class:`NotFoundError` listing the known ids."""
        gid = self.find(name)
        if gid is None:
            raise NotFoundError(f"unknown grasp type {name!r} (known: {', '.join(self.ids)})")
        return gid

    def __getitem__(self, name: str) -> GraspType:
        return self.types[self._index[self.resolve(name)]]

    def index(self, name: str) -> int:
        """Position of a grasp type in probability vectors over this taxonomy."""
        return self._index[self.resolve(name)]

    def extended(self, types: Iterable[GraspType], source: str) -> Taxonomy:
        """A taxonomy with ``types`` appended; redeclaring a known id with other data is an error."""
        merged = list(self.types)
        for g in types:
            if g.id in self._index:
                if self.types[self._index[g.id]] != g:
                    raise ValidationError(source, g.id, "id", "redeclares a known grasp type differently")
                continue
            clash = next((s for s in g.spellings if squash(s) in self._spelling), None)
            if clash is not None:
                raise ValidationError(source, g.id, "aliases", f"spelling {clash!r} already names {self.find(clash)!r}")
            merged.append(g)
        return Taxonomy(tuple(merged))


def parse_grasp_types(data: Any, source: str) -> list[GraspType]:
    """Validate a ``grasp_types:`` list (as in taxonomy.yaml) into :class:`GraspType` records."""
    if not isinstance(data, list):
        raise ValidationError(source, None, "grasp_types", "must be a list of grasp type entries")
    types, seen = [], set()
    for n, raw in enumerate(data):
        entry = raw.get("id", f"#{n + 1}") if isinstance(raw, dict) else f"#{n + 1}"
        if not isinstance(raw, dict):
            raise ValidationError(source, entry, None, "must be a mapping")

        gid = _field(raw, str(entry), source, "id", str)
        if not _ID_PATTERN.match(gid):
            raise ValidationError(source, gid, "id", "must be snake_case (a-z, 0-9, _)")
        if gid in seen:
            raise ValidationError(source, gid, "id", "is declared twice")
        seen.add(gid)
        feix = _field(raw, str(entry), source, "feix", int)
        if not 1 <= feix <= 33:
            raise ValidationError(source, gid, "feix", f"is {feix}, the Feix taxonomy numbers types 1..33")
        vf = raw.get("virtual_fingers")
        if not isinstance(vf, dict) or vf.get("vf1") not in ("palm", "thumb"):
            raise ValidationError(source, gid, "virtual_fingers", "needs vf1: palm|thumb and vf2: list of fingers")
        vf2 = vf.get("vf2")
        if not isinstance(vf2, list) or not vf2 or not all(isinstance(f, int) and 1 <= f <= 5 for f in vf2):
            raise ValidationError(source, gid, "virtual_fingers.vf2", "must be a non-empty list of fingers 1..5")
        aliases = raw.get("aliases") or []
        if not isinstance(aliases, list) or not all(isinstance(a, str) for a in aliases):
            raise ValidationError(source, gid, "aliases", "must be a list of strings")
        types.append(
            GraspType(
                id=gid,
                name=_field(raw, str(entry), source, "name", str),
                feix=feix,
                label=raw.get("label") or "".join(w.capitalize() for w in gid.split("_")),
                grasp_class=_field(raw, str(entry), source, "class", str, GRASP_CLASSES),
                opposition=_field(raw, str(entry), source, "opposition", str, OPPOSITIONS),
                thumb=_field(raw, str(entry), source, "thumb", str, THUMB_POSITIONS),
                vf1=vf["vf1"],
                vf2=tuple(vf2),
                vf3=vf.get("vf3"),
                lfo_class=_field(raw, str(entry), source, "lfo_class", str, LFO_CLASSES),
                aliases=tuple(aliases),
            )
        )
    return types


def _field(raw: dict, entry: str, source: str, key: str, kind: type, choices: tuple | None = None) -> Any:
    if key not in raw:
        raise ValidationError(source, entry, key, "is missing")
    value = raw[key]
    if not isinstance(value, kind) or isinstance(value, bool):
        raise ValidationError(source, entry, key, f"has the wrong type ({type(value).__name__})")
    if choices is not None and value not in choices:
        raise ValidationError(source, entry, key, f"is {value!r}, expected one of {list(choices)}")
    return value


def load_taxonomy_file(path: str | Path, base: Taxonomy | None = None) -> Taxonomy:
    """``base`` (default: the shipped taxonomy) extended with the types declared in ``path``."""
    data = load_yaml_file(path)
    if not isinstance(data, dict) or "grasp_types" not in data:
        raise ValidationError(str(path), None, "grasp_types", "is missing (expected a mapping with a grasp_types list)")
    return (base or default_taxonomy()).extended(parse_grasp_types(data["grasp_types"], str(path)), str(path))


@lru_cache(maxsize=1)
def _shipped() -> Taxonomy:
    data = load_package_yaml("grasp_map", "taxonomy.yaml")
    return Taxonomy(tuple(parse_grasp_types(data["grasp_types"], "grasp_map/data/taxonomy.yaml")))


def default_taxonomy() -> Taxonomy:
    """The shipped 13 types, extended by the file named in ``$LFO_TAXONOMY`` if set."""
    extra = os.environ.get("LFO_TAXONOMY")
    if extra:
        return load_taxonomy_file(extra, base=_shipped())
    return _shipped()
