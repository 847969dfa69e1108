"""Errors lfo reports to its users.

Every error a user can cause (bad file, bad value, unknown name) is an :class:`LfoError`
whose message is one line naming the input and the problem. The command line prints the
message and exits with :attr:`LfoError.exit_code`; it never shows a traceback for these.
"""

from __future__ import annotations

EXIT_INPUT = 2
EXIT_NOT_FOUND = 3


class LfoError(Exception):
    """A problem with user input; ``str(err)`` is a one-line message for the user."""

    exit_code = EXIT_INPUT


class InputError(LfoError):
    """An input value or file is malformed or out of range (exit code 2)."""


class ValidationError(InputError):
    """A data file (YAML/CSV/JSON) fails validation; the message names file, entry and field."""

    def __init__(self, source: str, entry: str | None, field: str | None, problem: str):
        self.source, self.entry, self.field, self.problem = source, entry, field, problem
        where = [source]
        if entry is not None:
            where.append(f"entry {entry!r}")
        if field is not None:
            where.append(f"field {field!r}")
        super().__init__(f"{', '.join(where)}: {problem}")


class NotFoundError(LfoError):
    """A named thing (object, grasp type, file) does not exist (exit code 3)."""

    exit_code = EXIT_NOT_FOUND
