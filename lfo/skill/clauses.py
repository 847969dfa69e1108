"""From the clauses of an instruction to the goals a plan carries out, each clause planned or refused.

"Pick up the apple and put it on the plate" parses into two clauses (pick; place, on the
plate); both become goals of one plan: GRASP, PICK, PLACE on the plate, RELEASE. The rules:

- A record grasps one object once: a clause about another object, or one after the object
  was put down or let go, is not planned, and says why.
- A clause with an unknown verb is not planned, unless it is the only one (then the object
  is grasped and lifted, as before).
- bring / place / pour "on", "in", "to" a thing go to that thing when the scene holds it
  (:class:`lfo.skill.scene.SceneObject`: onto the top of its stand-in); a pour goes there
  first and tips the object above it. A named destination the scene does not hold is flagged
  ``destination_unknown`` and goes to the default spot (:meth:`Scene.destination_or_default`:
  the scene's ``destination``, else 0.2 m to the object's right); so, flagged
  ``destination_default``, does a bring or place that names none.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from lfo.skill.plan import ENDS_HOLD, Goal

MOVES_OBJECT = ("bring", "place", "pour")  # the tasks that take the object somewhere


@dataclass
class Clause:
    """One clause and what became of it (``destination_m`` in m, base frame)."""

    verb: str | None
    task: str
    object: str | None
    destination: str | None = None
    destination_m: list[float] | None = None
    destination_from: str | None = None
    planned: bool = True
    reason: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


def clause_goals(parsed, scene, db, object_key: str | None) -> tuple[list[Goal], list[Clause], list[str]]:
    """The goals to plan for ``parsed``'s clauses in order, every clause as planned or not, and the
    flags (unknown destinations, clauses left out) for the record."""
    goals: list[Goal] = []
    clauses: list[Clause] = []
    flags: list[str] = []
    actions = list(parsed.actions) or [_main_action(parsed)]
    holding = True
    for action in actions:
        clause = Clause(action.verb, action.task, action.object, action.destination)
        clauses.append(clause)
        refusal = _refusal(action, len(actions), holding, db, object_key)
        if refusal is not None:
            clause.planned, clause.reason = False, refusal
            flags.append(f"clause_not_planned: {_said(action)!r}: {refusal}")
            continue
        if action.task == "unknown":
            clause.reason = f"unknown verb {action.verb!r}: the object is grasped and lifted" if action.verb else None
        destination = None
        if action.task in MOVES_OBJECT and (action.task != "pour" or action.destination):
            destination, clause.destination_from = _destination(action.destination, scene, db, flags)
            clause.destination_m = [round(float(v), 6) for v in destination]
        if action.task == "pour" and destination is not None:
            goals.append(Goal("bring", destination))  # above the destination, then tip it there
            goals.append(Goal("pour"))
        else:
            goals.append(Goal(action.task, destination))
        holding = action.task not in ENDS_HOLD
    for action in actions:
        for phrase in action.others:  # "the apple and the banana", "the apple and frobnicate it"
            key = _key(db, phrase)
            why = f"another object ({key}): a record grasps one object" if key else "not understood (no known verb or object)"
            clauses.append(Clause(None, "unknown", phrase, planned=False, reason=why))
            flags.append(f"clause_not_planned: {phrase!r}: {why}")
    return goals, clauses, flags


def _main_action(parsed):
    from lfo.parsing import Action

    return Action(parsed.verb, parsed.task, parsed.object, parsed.destination, parsed.source)


def _said(action) -> str:
    return " ".join(w for w in (action.verb, action.object) if w) or action.task


def _refusal(action, count: int, holding: bool, db, object_key: str | None) -> str | None:
    """Why ``action`` is not planned (None: it is)."""
    if not holding:
        return "it comes after the object is let go (a record grasps its object once)"
    if action.task == "unknown" and count > 1:
        return f"unknown verb {action.verb!r}"
    key = _key(db, action.object)
    if key is not None and object_key is not None and key != object_key:
        return f"it names another object ({key}; the record grasps {object_key})"
    return None


def _key(db, phrase: str | None) -> str | None:
    """The database entry ``phrase`` names, if any."""
    from lfo_base.errors import InputError

    if not phrase:
        return None
    try:
        match = db.match(phrase)
    except InputError:
        return None
    return match.key if match.found else None


def _destination(phrase: str | None, scene, db, flags: list[str]) -> tuple[np.ndarray, str]:
    """Where a clause takes the object (m, base frame) and where that came from."""
    if phrase:
        found = scene.find(phrase, _key(db, phrase))
        if found is not None:
            return found.top(), "scene object"
        spot = scene.destination_or_default()
        flags.append(f"destination_unknown: {phrase!r} is not in the scene; the object goes to the default spot {_m(spot)}")
        return spot, "default spot"
    if scene.destination is not None:
        return scene.destination, "scene destination"
    spot = scene.destination_or_default()
    flags.append(f"destination_default: no destination named; the object goes to the default spot {_m(spot)}")
    return spot, "default spot"


def _m(point) -> str:
    return "(" + ", ".join(f"{v:.3f}" for v in point) + ") m"
