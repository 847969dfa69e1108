"""Text matching: an object name as said or written, to an affordance database key.

Lookups go through four stages and stop at the first that succeeds:

1. ``exact``: the query is a key or a declared label, character for character;
2. ``normalised``: after :func:`normalize_words` (case, CamelCase, ``_``/``-``, punctuation,
   articles, plurals), the query, or its longest sub-phrase, equals a key or label;
3. ``synonym``: the same, against the entries' synonyms;
4. ``fuzzy``: RapidFuzz similarity (``fuzz.ratio``, 0..100) of any sub-phrase against every
   name, above a threshold; when the best two entries are within a margin the lookup is
   ``ambiguous`` and returns no key.

Sub-phrases let attribute words fall away: "the big red apples" matches ``apple`` on the
span "apple". No match is an explicit result (``method == "none"``), never a guess.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from lfo_base.errors import InputError

DETERMINERS = frozenset("the a an this that these those some any my your our his her its their".split())
FUZZY_THRESHOLD = 80.0
AMBIGUITY_MARGIN = 5.0
_IRREGULAR_PLURALS = {
    "knives": "knife",
    "leaves": "leaf",
    "loaves": "loaf",
    "halves": "half",
    "shelves": "shelf",
    "wolves": "wolf",
    "children": "child",
    "men": "man",
    "women": "woman",
    "feet": "foot",
    "teeth": "tooth",
    "mice": "mouse",
    "geese": "goose",
}
_NO_PLURAL_ENDINGS = ("ss", "us", "is", "ous")


MAX_KEY_LENGTH = 80  # characters of an object key; a longer "name" is a pasted paragraph


def singular(word: str) -> str:
    """Singular of an English noun by suffix rules (``boxes`` -> ``box``, ``cherries`` -> ``cherry``).

    The rules are applied to queries and names alike, so a rare wrong singular on both
    sides still compares equal.
    """
    if word in _IRREGULAR_PLURALS:
        return _IRREGULAR_PLURALS[word]
    if len(word) <= 3 or not word.endswith("s") or word.endswith(_NO_PLURAL_ENDINGS):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes", "zes", "oes")):
        return word[:-2]
    return word[:-1]


def _words(text: str) -> list[str]:
    text = unicodedata.normalize("NFKD", text)
    text = "".join(c for c in text if not unicodedata.combining(c))
    text = re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", " ", text)
    text = re.sub(r"[^0-9a-z]+", " ", text.casefold().replace("'s", ""))
    words = text.split()
    # A name made only of determiners ("This", "A") keeps them, or it would vanish.
    return [w for w in words if w not in DETERMINERS] or words


def normalize_words(text: str) -> list[str]:
    """Words of ``text`` in comparable form.

    Splits CamelCase and ``snake_case``/``kebab-case``, folds case and accents, drops
    punctuation and determiners, and takes the singular of every word:
    ``"The CrackerBoxes!"`` -> ``["cracker", "box"]``.
    """
    return [singular(w) for w in _words(text)]


def make_key(name: str) -> str:
    """Database key for a free-form object name: ``"The Coffee Cup"`` -> ``"coffee_cup"``.

    Words keep their number ("thermos" stays "thermos"); lookups compare singulars anyway.
    """
    words = _words(name)
    if not words:
        raise InputError(f"object name {name!r} has no letters or digits")
    key = "_".join(words)
    if len(key) > MAX_KEY_LENGTH:
        raise InputError(f"object name {name[:30]!r}...: {len(key)} characters, at most {MAX_KEY_LENGTH}")
    return key


@dataclass(frozen=True)
class Match:
    """Result of one lookup.

    ``score`` is 1.0 for exact, normalised and synonym matches, the fuzzy similarity in
    [0, 1] for fuzzy matches, and the best similarity seen for ``none``/``ambiguous``.
    ``span`` is the part of the (normalised) query that matched; ``candidates`` lists
    near entries as (key, score) for ``none``/``ambiguous`` and fuzzy results.
    """

    query: str
    key: str | None
    method: str
    score: float
    span: str | None = None
    matched: str | None = None
    candidates: tuple[tuple[str, float], ...] = field(default=())

    @property
    def found(self) -> bool:
        return self.key is not None

    @property
    def ignored_words(self) -> list[str]:
        """Normalised query words outside the matched span (attributes such as colours)."""
        if self.span is None:
            return []
        words, span = normalize_words(self.query), self.span.split()
        for start in range(len(words) - len(span), -1, -1):
            if words[start : start + len(span)] == span:
                return words[:start] + words[start + len(span) :]
        return []

    def to_dict(self) -> dict[str, Any]:
        return {
            "query": self.query,
            "key": self.key,
            "method": self.method,
            "score": round(self.score, 4),
            "span": self.span,
            "matched": self.matched,
            "candidates": [{"key": k, "score": round(s, 4)} for k, s in self.candidates],
        }


class NameMatcher:
    """Matches free text against entries that each have a key, an optional label and synonyms."""

    def __init__(
        self,
        names: Mapping[str, Iterable[str]],
        synonyms: Mapping[str, Iterable[str]],
        *,
        threshold: float = FUZZY_THRESHOLD,
        margin: float = AMBIGUITY_MARGIN,
    ):
        """``names[key]``: the key itself and its labels; ``synonyms[key]``: other words for it.

        Two entries claiming the same normalised name raise ``ValueError`` naming both.
        """
        self.threshold, self.margin = threshold, margin
        self._exact: dict[str, str] = {}
        self._primary: dict[str, str] = {}
        self._synonym: dict[str, str] = {}
        self._fuzzy_names: list[str] = []
        self._fuzzy_keys: list[str] = []
        self._origin: dict[str, str] = {}
        for key, own in names.items():
            for name in own:
                self._exact.setdefault(name, key)
                self._add(self._primary, name, key)
        for key, words in synonyms.items():
            for name in words:
                self._add(self._synonym, name, key)

    def _add(self, table: dict[str, str], name: str, key: str) -> None:
        words = normalize_words(name)
        if not words:
            raise ValueError(f"name {name!r} of {key!r} has no letters or digits")
        for form in {" ".join(words), "".join(words)}:
            owner = self._primary.get(form) or self._synonym.get(form)
            if owner is not None and owner != key:
                raise ValueError(f"name {name!r} of {key!r} is already a name of {owner!r}")
            table[form] = key
            self._origin.setdefault(form, name)
        self._fuzzy_names.append(" ".join(words))
        self._fuzzy_keys.append(key)

    def match(self, query: str) -> Match:
        """Look ``query`` up; raises :class:`InputError` if it is empty or has no words."""
        if not isinstance(query, str) or not query.strip():
            raise InputError("object name is empty")
        stripped = query.strip()
        words = normalize_words(stripped)
        if stripped in self._exact:
            return Match(query, self._exact[stripped], "exact", 1.0, " ".join(words) or stripped, stripped)
        if not words:
            raise InputError(f"object name {query!r} has no letters or digits")
        spans = list(_spans(words))
        for span in spans:
            for table, method in ((self._primary, "normalised"), (self._synonym, "synonym")):
                for form in (" ".join(span), "".join(span)):
                    if form in table:
                        return Match(query, table[form], method, 1.0, " ".join(span), self._origin[form])
        return self._fuzzy(query, spans)

    def _fuzzy(self, query: str, spans: list[list[str]]) -> Match:
        """Fuzzy match; the longest sub-phrases that reach the threshold decide, so that a
        close match of the whole query beats a closer match of one of its words."""
        from rapidfuzz import fuzz, process

        overall: dict[str, float] = {}
        for length in sorted({len(s) for s in spans}, reverse=True):
            best: dict[str, tuple[float, str, str]] = {}
            for span in (s for s in spans if len(s) == length):
                text = " ".join(span)
                for name, score, i in process.extract(text, self._fuzzy_names, scorer=fuzz.ratio, limit=None):
                    key = self._fuzzy_keys[i]
                    if key not in best or score > best[key][0]:
                        best[key] = (score, text, name)
                    overall[key] = max(overall.get(key, 0.0), score)
            ranked = sorted(best.items(), key=lambda kv: kv[1][0], reverse=True)
            if ranked and ranked[0][1][0] >= self.threshold:
                key, (score, span, name) = ranked[0]
                candidates = tuple((k, v[0] / 100.0) for k, v in ranked[:3])
                if len(ranked) > 1 and score - ranked[1][1][0] < self.margin:
                    return Match(query, None, "ambiguous", score / 100.0, candidates=candidates)
                return Match(query, key, "fuzzy", score / 100.0, span, self._origin.get(name, name), candidates)
        near = sorted(overall.items(), key=lambda kv: kv[1], reverse=True)[:3]
        candidates = tuple((k, v / 100.0) for k, v in near)
        return Match(query, None, "none", candidates[0][1] if candidates else 0.0, candidates=candidates)


def _spans(words: list[str]) -> Iterable[list[str]]:
    """Contiguous sub-phrases, longest first; among equal lengths the rightmost first,
    because the head noun of an English noun phrase comes last."""
    n = len(words)
    for length in range(n, 0, -1):
        for start in range(n - length, -1, -1):
            yield words[start : start + length]
