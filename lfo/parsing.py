"""Verb-object parsing of verbal instructions ("Pick up the apple." -> pick, apple).

Offline and deterministic: a small rule-based parser over the verb vocabulary in
``lfo/data/verbs.yaml`` and the object names of an affordance database. It strips
politeness and questions ("Could you ... please?"), reads hand laterality ("with your
left hand"), finds the first verb (phrasal verbs included, also split: "pick the apple
up"), and splits the rest of the clause at prepositions into the direct object, the
destination ("on the plate"), the source ("from the pitcher") and an instrument ("with the
sponge"). The grasped object is the first of direct object, instrument and source that
the database knows; words of its noun phrase outside the matched name are attributes
("the red mug" -> attribute ``red``).
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import Any

from lfo.matching import DETERMINERS, Match, normalize_words
from lfo_base.errors import InputError
from lfo_base.yamlio import load_package_yaml

_LEADING_FILLERS = [
    "please",
    "kindly",
    "now",
    "then",
    "ok",
    "okay",
    "hey",
    "robot",
    "so",
    "just",
    "and",
    "could you",
    "can you",
    "would you",
    "will you",
    "could you please",
    "can you please",
    "would you mind",
    "would you please",
    "i want you to",
    "i would like you to",
    "i'd like you to",
    "i need you to",
    "go ahead and",
    "try to",
    "please go ahead and",
    "let's",
    "lets",
    "you should",
]
_TRAILING_FILLERS = ["please", "for me", "thanks", "thank you", "now", "right now", "for me please"]
_PRONOUNS = frozenset("it them this that me us him her".split())
_INDIRECT = frozenset("me us him her them".split())
_LATERALITY = re.compile(
    r"\b(?:(?:with|using|by|in)\s+)?(?:(?:the|your|my|his|her|their)\s+)?(left|right)[\s-]*(?:hand(?:ed)?|arm)\b"
)


@dataclass(frozen=True)
class Action:
    """One verb clause of an instruction."""

    verb: str | None
    task: str
    object: str | None
    destination: str | None = None
    source: str | None = None
    others: tuple[str, ...] = ()  # the clause's other coordinated phrases ("the apple and the banana"): not grasped


@dataclass(frozen=True)
class ParsedInstruction:
    """Parse of one instruction; ``object_match``/``destination_match`` are database lookups."""

    text: str
    verb: str | None
    task: str
    object: str | None
    object_match: Match | None
    attributes: tuple[str, ...] = ()
    destination: str | None = None
    destination_match: Match | None = None
    source: str | None = None
    instrument: str | None = None
    laterality: str | None = None
    actions: tuple[Action, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "verb": self.verb,
            "task": self.task,
            "object": self.object,
            "object_key": self.object_match.key if self.object_match else None,
            "attributes": list(self.attributes),
            "destination": self.destination,
            "source": self.source,
            "instrument": self.instrument,
            "laterality": self.laterality,
            "object_match": self.object_match.to_dict() if self.object_match else None,
            "destination_match": self.destination_match.to_dict() if self.destination_match else None,
            "actions": [asdict(a) for a in self.actions],
        }


@dataclass(frozen=True)
class Vocabulary:
    verbs: dict[str, str]
    tasks: tuple[str, ...]
    roles: dict[tuple[str, ...], str]  # preposition words -> destination | source | instrument
    particles: frozenset[str]


@lru_cache(maxsize=1)
def default_vocabulary() -> Vocabulary:
    data = load_package_yaml("lfo", "verbs.yaml")
    roles: dict[tuple[str, ...], str] = {}
    for role, key in (("destination", "destinations"), ("source", "sources"), ("instrument", "instruments")):
        for phrase in data[key]:
            roles[tuple(phrase.split())] = role
    tasks = tuple(data["tasks"])
    verbs = {str(k): str(v) for k, v in data["verbs"].items()}
    bad = sorted(v for v in set(verbs.values()) if v not in tasks)
    if bad:
        raise InputError(f"lfo/data/verbs.yaml: tasks {bad} are not declared under 'tasks'")
    return Vocabulary(verbs, tasks, roles, frozenset(data["particles"]))


MAX_INSTRUCTION_LENGTH = 1000
_PRONOUNS = ("it", "them", "this", "that", "these", "those")


def parse_instruction(text: str, db=None, vocabulary: Vocabulary | None = None) -> ParsedInstruction:
    """Parse ``text`` into verb, task, object, attributes, destination and laterality.

    ``db`` is the :class:`lfo.affordance.AffordanceDB` whose object names are preferred
    (default: the shipped database with the everyday objects). Raises :class:`InputError` for empty text or text
    with neither a verb nor an object.
    """
    if not isinstance(text, str) or not text.strip():
        raise InputError("instruction is empty")
    if len(text) > MAX_INSTRUCTION_LENGTH:
        raise InputError(
            f"instruction is {len(text)} characters long, at most {MAX_INSTRUCTION_LENGTH} (one spoken command)"
        )
    if db is None:
        from lfo.affordance import AffordanceDB

        db = AffordanceDB.everyday()
    vocab = vocabulary or default_vocabulary()
    lowered = text.lower().replace("’", "'")
    laterality = None
    found = _LATERALITY.search(lowered)
    if found:
        laterality = found.group(1)
        lowered = lowered[: found.start()] + " , " + lowered[found.end() :]
    tokens = re.findall(r"[a-z0-9]+(?:'[a-z]+)?|[,;.!?]", lowered)
    parsed = [p for p in (_parse_clause(c, vocab, db) for c in _split_clauses(tokens, vocab)) if p]
    for before, clause in zip(parsed, parsed[1:], strict=False):
        if clause["object"] in _PRONOUNS:  # "pick it up" refers back
            clause["object"], clause["match"] = before["object"], before["match"]
    for clause in parsed:
        if clause["object"] in _PRONOUNS:  # nothing to refer back to: no object was named
            clause["object"], clause["match"] = None, None
    parsed = [p for p in parsed if p["verb"] is not None or p["object"] is not None]
    if not parsed:
        raise InputError(f"instruction {text!r}: found neither a verb nor an object")
    first = next((p for p in parsed if p["task"] != "unknown"), parsed[0])
    actions = tuple(
        Action(p["verb"], p["task"], p["object"], p["destination"], p["source"], tuple(p["others"]))
        for p in parsed
        if p["verb"] is not None or p is first
    )
    dest_match = db.match(first["destination"]) if first["destination"] else None
    return ParsedInstruction(
        text=text,
        verb=first["verb"],
        task=first["task"],
        object=first["object"],
        object_match=first["match"],
        attributes=tuple(first["attributes"]),
        destination=first["destination"],
        destination_match=dest_match,
        source=first["source"],
        instrument=first["instrument"],
        laterality=laterality,
        actions=actions,
    )


def _split_clauses(tokens: list[str], vocab: Vocabulary) -> list[list[str]]:
    """Split at sentence punctuation, and at ``and``/``then``/``,`` when a known verb follows."""
    clauses, current = [], []
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        nxt = tokens[i + 1 : i + 3]
        if tok in (".", "!", "?", ";") or (
            tok in (",", "and", "then")
            and nxt
            and (_verb_at(nxt + tokens[i + 3 : i + 5], vocab) or nxt[0] in ("and", "then"))
        ):
            if current:
                clauses.append(current)
            current = []
        elif tok != ",":
            current.append(tok)
        i += 1
    if current:
        clauses.append(current)
    return [_strip_fillers(c) for c in clauses if _strip_fillers(c)]


def _strip_fillers(words: list[str]) -> list[str]:
    leading = sorted((f.split() for f in _LEADING_FILLERS), key=len, reverse=True)
    trailing = sorted((f.split() for f in _TRAILING_FILLERS), key=len, reverse=True)
    changed = True
    while changed and words:
        changed = False
        for f in leading:
            if words[: len(f)] == f:
                words, changed = words[len(f) :], True
                break
        for f in trailing:
            if len(words) > len(f) and words[-len(f) :] == f:
                words, changed = words[: -len(f)], True
                break
    return [w for w in words if w != "please"]


def _verb_at(words: list[str], vocab: Vocabulary) -> str | None:
    """The longest verb phrase of the vocabulary at the start of ``words``."""
    for n in (3, 2, 1):
        phrase = " ".join(words[:n])
        if len(words) >= n and phrase in vocab.verbs:
            return phrase
    return None


def _parse_clause(words: list[str], vocab: Vocabulary, db) -> dict[str, Any] | None:
    verb = _verb_at(words, vocab)
    if verb is not None:
        rest = words[len(verb.split()) :]
        task = vocab.verbs[verb]
    elif words and words[0] not in DETERMINERS and not db.match(words[0]).found and len(words) > 1:
        verb, rest, task = words[0], words[1:], "unknown"
    else:
        rest, task = words, "unknown"
    while rest and rest[0] in _INDIRECT and len(rest) > 1 and rest[1] not in vocab.particles:
        rest = rest[1:]  # "hand me the knife"
    # A particle after the object completes a phrasal verb: "pick the apple up".
    if verb is not None and task != "unknown":
        for i, w in enumerate(rest):
            if (
                w in vocab.particles
                and f"{verb} {w}" in vocab.verbs
                and (i == len(rest) - 1 or _role_at(rest[i + 1 :], vocab))
            ):
                verb, task, rest = f"{verb} {w}", vocab.verbs[f"{verb} {w}"], rest[:i] + rest[i + 1 :]
                break
    phrases = _split_roles(rest, vocab)
    # Of coordinated nouns ("the apple and the banana") the first is grasped first.
    candidates = [
        conjunct for role in ("direct", "instrument", "source") for conjunct in _conjuncts(phrases.get(role, []))
    ]
    chosen, match = None, None
    for phrase in candidates:
        m = _match_phrase(phrase, db)
        if m is not None and m.found:
            chosen, match = phrase, m
            break
    if chosen is None and candidates:
        chosen = candidates[0]
        match = _match_phrase(chosen, db)
    obj, attributes = _object_words(chosen, match)
    if verb is None and obj is None:
        return None
    # Coordinated direct objects beside the grasped one are not grasped; the direct object of a
    # clause whose grasped object is its instrument or source is what it acts on ("wipe the table").
    direct = _conjuncts(phrases.get("direct", []))
    others = [_phrase_text(c) for c in direct if c != chosen] if chosen in direct else []
    return {
        "verb": verb,
        "task": task,
        "object": obj,
        "others": [o for o in others if o and o not in _PRONOUNS],
        "match": match,
        "attributes": attributes,
        "destination": _phrase_text(phrases.get("destination")),
        "source": _phrase_text(phrases.get("source"), unless=chosen),
        "instrument": _phrase_text(phrases.get("instrument"), unless=chosen),
    }


def _conjuncts(phrase: list[str]) -> list[list[str]]:
    parts, current = [], []
    for w in phrase:
        if w in ("and", "or"):
            if current:
                parts.append(current)
            current = []
        else:
            current.append(w)
    if current:
        parts.append(current)
    return parts


def _role_at(words: list[str], vocab: Vocabulary) -> tuple[str, int] | None:
    for n in (3, 2, 1):
        key = tuple(words[:n])
        if len(words) >= n and key in vocab.roles:
            return vocab.roles[key], n
    return None


def _split_roles(words: list[str], vocab: Vocabulary) -> dict[str, list[str]]:
    phrases: dict[str, list[str]] = {}
    role, i, current = "direct", 0, []
    while i < len(words):
        hit = _role_at(words[i:], vocab)
        if hit is not None:
            if current:
                phrases.setdefault(role, current)
            role, current = hit[0], []
            i += hit[1]
            continue
        current.append(words[i])
        i += 1
    if current:
        phrases.setdefault(role, current)
    return {r: [w for w in p if w not in vocab.particles or len(p) == 1] for r, p in phrases.items()}


def _match_phrase(phrase: list[str], db) -> Match | None:
    words = [w for w in phrase if w not in DETERMINERS]
    if not words or words in (["it"], ["them"]) or (len(words) == 1 and words[0] in _PRONOUNS):
        return None
    try:
        return db.match(" ".join(words))
    except InputError:
        return None


def _object_words(phrase: list[str] | None, match: Match | None) -> tuple[str | None, list[str]]:
    if not phrase:
        return None, []
    words = [w for w in phrase if w not in DETERMINERS]
    if not words:
        return None, []
    if len(words) == 1 and words[0] in _PRONOUNS:
        return words[0], []
    if match is not None and match.found and match.span:
        span = match.span.split()
        forms = [normalize_words(w) for w in words]
        for start in range(len(words) - 1, -1, -1):
            for end in range(start + 1, len(words) + 1):
                if [f for form in forms[start:end] for f in form] == span:
                    return " ".join(words[start:end]), words[:start] + words[end:]
    return " ".join(words), []


def _phrase_text(phrase: list[str] | None, unless: list[str] | None = None) -> str | None:
    """The phrase without determiners; None if it is empty or contains the grasped object."""
    if not phrase or (unless and _contains(phrase, unless)):
        return None
    words = [w for w in phrase if w not in DETERMINERS]
    return " ".join(words) or None


def _contains(phrase: list[str], part: list[str]) -> bool:
    n = len(part)
    return any(phrase[i : i + n] == part for i in range(len(phrase) - n + 1))
