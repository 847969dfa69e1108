"""The text-driven object affordance database: p(g|o) per object name.

File format (YAML, documented in the README)::

    format: lfo-affordance
    version: 1
    grasp_types: []            # optional: further Feix types, as in taxonomy.yaml
    objects:
      mug:                     # key: snake_case
        label: Mug             # optional: the sample code's CSV column name
        synonyms: [coffee mug, cup]
        varied: {large_diameter: 0.37, precision_sphere: 0.26, ...}   # sums to 1
        notes: free text
        provenance: where the numbers come from
        assumed: false         # true when the values are an assumption, not data

The *varied* affordance is the stored distribution; the *uniform* affordance is derived
from its support (1/n on the n nonzero types), as in the paper.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from grasp_map.taxonomy import GraspType, Taxonomy, default_taxonomy, parse_grasp_types
from lfo.matching import Match, NameMatcher
from lfo_base.atomic import file_lock, write_atomic
from lfo_base.errors import InputError, NotFoundError, ValidationError
from lfo_base.yamlio import dump_yaml, load_package_yaml, parse_yaml, read_user_text

KINDS = ("varied", "uniform")
SUM_TOLERANCE = 1e-6
FORMAT = "lfo-affordance"
_TOP_FIELDS = ("format", "version", "grasp_types", "objects")
VERSION = 1
SHIPPED_SOURCE = "lfo/data/affordance.yaml (shipped default)"
HOUSEHOLD_SOURCE = "lfo/data/household.yaml"
EVERYDAY_SOURCE = "lfo/data/affordance.yaml + household.yaml (shipped default)"
KEY_PATTERN = re.compile(r"^[a-z0-9][a-z0-9_]*$")


@dataclass(frozen=True)
class AffordanceEntry:
    """One object's affordance. ``varied`` maps grasp ids to p(g|o); zeros are not stored."""

    key: str
    varied: dict[str, float]
    synonyms: tuple[str, ...] = ()
    label: str | None = None
    notes: str | None = None
    provenance: str | None = None
    assumed: bool = False

    @property
    def support(self) -> tuple[str, ...]:
        return tuple(self.varied)

    @property
    def uniform(self) -> dict[str, float]:
        n = len(self.varied)
        return {g: 1.0 / n for g in self.varied}

    def distribution(self, kind: str = "varied") -> dict[str, float]:
        if kind not in KINDS:
            raise InputError(f"affordance kind {kind!r} is not one of {list(KINDS)}")
        return dict(self.varied) if kind == "varied" else self.uniform

    def vector(self, taxonomy: Taxonomy, kind: str = "varied") -> np.ndarray:
        """p(g|o) as a (G,) array in ``taxonomy`` order."""
        out = np.zeros(len(taxonomy))
        for g, p in self.distribution(kind).items():
            out[taxonomy.index(g)] = p
        return out

    def to_yaml_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        if self.label:
            out["label"] = self.label
        if self.synonyms:
            out["synonyms"] = list(self.synonyms)
        out["varied"] = dict(self.varied)
        for name in ("notes", "provenance"):
            if getattr(self, name):
                out[name] = getattr(self, name)
        if self.assumed:
            out["assumed"] = True
        return out


def validate_distribution(
    raw: Any, taxonomy: Taxonomy, source: str, entry: str, field_name: str = "varied", *, renormalize: bool = False
) -> dict[str, float]:
    """Check a grasp -> probability mapping and return it with canonical ids in taxonomy order.

    Rejects unknown grasp types, non-numbers, NaN/inf, negative values, an empty support
    and sums off 1 by more than 1e-6 (unless ``renormalize``, which rescales explicitly).
    """
    if not isinstance(raw, Mapping) or not raw:
        raise ValidationError(source, entry, field_name, "must be a non-empty mapping of grasp type to probability")
    values: dict[str, float] = {}
    for name, value in raw.items():
        gid = taxonomy.find(str(name))
        where = f"{field_name}.{name}"
        if gid is None:
            raise ValidationError(source, entry, where, f"unknown grasp type (known: {', '.join(taxonomy.ids)})")
        if gid in values:
            raise ValidationError(source, entry, where, f"names {gid!r} a second time")
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValidationError(source, entry, where, f"is {value!r}, expected a number")
        if not math.isfinite(value):
            raise ValidationError(source, entry, where, f"is {value}, expected a finite number")
        if value < 0:
            raise ValidationError(source, entry, where, f"is negative ({value})")
        values[gid] = float(value)
    total = math.fsum(values.values())
    if total <= 0:
        raise ValidationError(source, entry, field_name, "has an empty support (all values are zero)")
    if abs(total - 1.0) > SUM_TOLERANCE:
        if not renormalize:
            raise ValidationError(
                source,
                entry,
                field_name,
                f"sums to {total:.9g}, not 1 (rescale explicitly: --renormalize, or renormalize=True)",
            )
        values = {g: v / total for g, v in values.items()}
    return {g: values[g] for g in taxonomy.ids if values.get(g, 0.0) > 0.0}


def parse_entry(key: Any, raw: Any, taxonomy: Taxonomy, source: str) -> AffordanceEntry:
    key = str(key)
    if not KEY_PATTERN.match(key):
        raise ValidationError(source, key, None, "key must be snake_case (a-z, 0-9, _), e.g. 'coffee_mug'")
    if not isinstance(raw, Mapping):
        raise ValidationError(source, key, None, "must be a mapping with at least 'varied'")
    unknown = sorted(set(raw) - {"label", "synonyms", "varied", "notes", "provenance", "assumed"})
    if unknown:
        raise ValidationError(source, key, unknown[0], "is not a field of an affordance entry")
    if "varied" not in raw:
        raise ValidationError(source, key, "varied", "is missing")
    synonyms = raw.get("synonyms") or []
    if not isinstance(synonyms, list) or not all(isinstance(s, str) and s.strip() for s in synonyms):
        raise ValidationError(source, key, "synonyms", "must be a list of non-empty strings")
    for name in ("label", "notes", "provenance"):
        if raw.get(name) is not None and not isinstance(raw[name], str):
            raise ValidationError(source, key, name, "must be a string")
    if not isinstance(raw.get("assumed", False), bool):
        raise ValidationError(source, key, "assumed", "must be true or false")
    return AffordanceEntry(
        key=key,
        varied=validate_distribution(raw["varied"], taxonomy, source, key),
        synonyms=tuple(s.strip() for s in synonyms),
        label=raw.get("label") or None,  # an empty text is no text: saving drops it too
        notes=raw.get("notes") or None,
        provenance=raw.get("provenance") or None,
        assumed=bool(raw.get("assumed", False)),
    )


@dataclass(frozen=True)
class AffordanceDB:
    """An immutable, validated affordance database. Edits return a new database."""

    entries: dict[str, AffordanceEntry]
    taxonomy: Taxonomy = field(default_factory=default_taxonomy)
    source: str = "<memory>"
    extra_types: tuple[GraspType, ...] = ()
    # digest of the file it was loaded from: save() refuses to overwrite a file that another
    # process changed in between (compare-and-swap).
    stamp: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        _ = self.matcher  # building the matcher checks that no two entries share a name

    # -- reading -------------------------------------------------------------------
    @classmethod
    def from_dict(cls, data: Any, source: str, taxonomy: Taxonomy | None = None) -> AffordanceDB:
        if not isinstance(data, Mapping):
            raise ValidationError(source, None, None, "expected a mapping with 'objects'")
        unknown = [k for k in data if k not in _TOP_FIELDS]
        if unknown:
            fields = ", ".join(_TOP_FIELDS)
            raise ValidationError(source, None, str(unknown[0]), f"is not a field here (fields: {fields})")
        if data.get("format", FORMAT) != FORMAT:
            raise ValidationError(source, None, "format", f"is {data.get('format')!r}, expected {FORMAT!r}")
        if data.get("version", VERSION) != VERSION:
            raise ValidationError(source, None, "version", f"is {data.get('version')!r}, this lfo reads {VERSION}")
        taxonomy = taxonomy or default_taxonomy()
        extra: tuple[GraspType, ...] = ()
        if data.get("grasp_types"):
            extra = tuple(parse_grasp_types(data["grasp_types"], source))
            taxonomy = taxonomy.extended(extra, source)
        objects = data.get("objects")
        if objects is None:
            objects = {}
        if not isinstance(objects, Mapping):
            raise ValidationError(source, None, "objects", "must be a mapping of object key to entry")
        entries = {str(k): parse_entry(k, v, taxonomy, source) for k, v in objects.items()}
        return cls(entries, taxonomy, source, extra)

    @classmethod
    def load(cls, path: str | Path, taxonomy: Taxonomy | None = None) -> AffordanceDB:
        """Load and validate a database file; errors name the file, entry and field."""
        text = read_user_text(path)
        data = parse_yaml(text, str(path))
        if data is None:
            raise ValidationError(str(path), None, None, "file is empty")
        return replace(cls.from_dict(data, str(path), taxonomy), stamp=_digest(text.encode("utf-8")))

    @classmethod
    def shipped(cls) -> AffordanceDB:
        """The paper's database (21 household objects, 13 grasp types): what its experiments use."""
        return cls.from_dict(load_package_yaml("lfo", "affordance.yaml"), SHIPPED_SOURCE)

    @classmethod
    def everyday(cls) -> AffordanceDB:
        """The paper's 21 objects and the everyday objects of ``lfo/data/household.yaml`` (assumed
        values): the default of the commands that look objects up by name."""
        paper = cls.shipped()
        extra = cls.from_dict(load_package_yaml("lfo", "household.yaml"), HOUSEHOLD_SOURCE)
        twice = sorted(set(paper.entries) & set(extra.entries))
        if twice:
            raise ValidationError(HOUSEHOLD_SOURCE, twice[0], None, "is also an entry of lfo/data/affordance.yaml")
        return replace(paper, entries={**paper.entries, **extra.entries}, source=EVERYDAY_SOURCE)

    @cached_property
    def matcher(self) -> NameMatcher:
        names = {k: [k] + ([e.label] if e.label else []) for k, e in self.entries.items()}
        try:
            return NameMatcher(names, {k: e.synonyms for k, e in self.entries.items()})
        except ValueError as err:
            raise ValidationError(self.source, None, "synonyms", str(err)) from None

    def __len__(self) -> int:
        return len(self.entries)

    def __contains__(self, key: object) -> bool:
        return key in self.entries

    def keys(self) -> list[str]:
        return list(self.entries)

    def match(self, name: str) -> Match:
        """Find the entry for a free-form object name (see :mod:`lfo.matching`)."""
        return self.matcher.match(name)

    def entry(self, key: str) -> AffordanceEntry:
        try:
            return self.entries[key]
        except KeyError:
            raise NotFoundError(f"{self.source}: no object {key!r}") from None

    def lookup(self, name: str, kind: str = "varied") -> tuple[Match, dict[str, float] | None]:
        """Match ``name`` and return (match, distribution of ``kind`` or None when not found)."""
        m = self.match(name)
        return m, (self.entries[m.key].distribution(kind) if m.found else None)

    def matrix(self, keys: Iterable[str], kind: str = "varied") -> np.ndarray:
        """(N, G) affordance rows for ``keys`` in taxonomy order."""
        return np.stack([self.entry(k).vector(self.taxonomy, kind) for k in keys])

    # -- editing ---------------------------------------------------------------------
    def with_entry(self, entry: AffordanceEntry, *, replace_existing: bool = True) -> AffordanceDB:
        if entry.key in self.entries and not replace_existing:
            raise InputError(f"{self.source}: object {entry.key!r} already exists (use 'set' to change it)")
        raw = entry.to_yaml_dict()
        checked = parse_entry(entry.key, raw, self.taxonomy, self.source)
        return replace(self, entries={**self.entries, entry.key: checked})

    def without(self, key: str) -> AffordanceDB:
        self.entry(key)
        return replace(self, entries={k: e for k, e in self.entries.items() if k != key})

    # -- writing ---------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"format": FORMAT, "version": VERSION}
        if self.extra_types:
            out["grasp_types"] = [g.to_dict() for g in self.extra_types]
        out["objects"] = {k: e.to_yaml_dict() for k, e in self.entries.items()}
        return out

    def save(self, path: str | Path) -> Path:
        """Validate, then write atomically, keeping the previous file as ``<path>.bak``.

        Saving over the file this database was loaded from fails with :class:`InputError`
        when another process changed that file since: load again and redo the edit (or use
        :func:`editing`, which holds the file's lock from load to save).
        """
        text = dump_yaml(self.to_dict())
        AffordanceDB.from_dict(parse_yaml(text, str(path)), str(path), self.taxonomy)  # never save what cannot load
        with file_lock(path):
            if self.stamp is not None and self.source == str(path) and _stamp(path) != self.stamp:
                raise InputError(
                    f"{path}: changed by another process since it was loaded; load it again and redo the edit"
                )
            return write_atomic(path, text)


def _digest(data: bytes) -> str:
    return hashlib.blake2b(data, digest_size=16).hexdigest()


def _stamp(path: str | Path) -> str | None:
    """Digest of the file's bytes now (None when it cannot be read)."""
    try:
        return _digest(Path(path).read_bytes())
    except OSError:
        return None


@contextmanager
def editing(path: str | Path, *, create: bool = False) -> Iterator[AffordanceDB]:
    """Load the database at ``path`` holding the file's lock until the block ends.

    Save the edited database inside the block (``new.save(path)``); edits from several
    processes then queue up and none is lost. With ``create`` a missing file starts empty.
    """
    with file_lock(path):
        if create and not os.path.exists(path):
            yield AffordanceDB({}, source=str(path))
        else:
            yield AffordanceDB.load(path)


def resolve_db(path: str | Path | None, *, paper: bool = False) -> AffordanceDB:
    """The database named by ``path``, else by ``$LFO_AFFORDANCE_DB``, else the shipped one: the
    paper's 21 objects and the everyday ones (:meth:`AffordanceDB.everyday`), or with ``paper``
    the paper's alone (what the synthetic sets and check-map cover)."""
    path = path or os.environ.get("LFO_AFFORDANCE_DB")
    if path:
        return AffordanceDB.load(path)
    return AffordanceDB.shipped() if paper else AffordanceDB.everyday()


def from_counts(counts: Mapping[str, Mapping[str, int]], taxonomy: Taxonomy, provenance: str) -> AffordanceDB:
    """Varied affordance from labelled (object, grasp) counts: the paper's normalised histogram."""
    entries = {}
    for key, per_grasp in counts.items():
        total = sum(per_grasp.values())
        varied = {g: per_grasp[g] / total for g in taxonomy.ids if per_grasp.get(g, 0) > 0}
        entries[key] = AffordanceEntry(key=key, varied=varied, provenance=f"{provenance}: {total} labelled images")
    return AffordanceDB(entries, taxonomy, "<built>")


def heterogeneity(affordances: np.ndarray) -> float:
    """Grasp-type heterogeneity h of the paper for an (N, G) array of varied affordances.

    h = (1/N) * sum_i std(nonzero entries of row i), with the population standard
    deviation (ddof = 0); an object with a single plausible grasp type contributes 0.
    """
    a = np.asarray(affordances, dtype=float)
    if a.ndim != 2 or a.shape[0] == 0:
        raise InputError(f"heterogeneity needs an (N, G) array with N >= 1, got shape {a.shape}")
    stds = []
    for row in a:
        nz = row[row > 0]
        if nz.size == 0:
            raise InputError("heterogeneity: an affordance row has no nonzero entry")
        stds.append(float(np.std(nz)))
    return float(np.mean(stds))
