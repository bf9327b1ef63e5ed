"""The one exception type of the ``mkt`` command: a message and the exit status it ends with.

Every subcommand raises; ``mkt.cli.main`` is the only place that turns an exception into
a one-line message on standard error and an exit status:

=====================  ======  ==================================================
exception              status  meaning
=====================  ======  ==================================================
``ValueError``         2       bad input: the message names the parameter, its value
                               and the valid range
``MktError(code=N)``   N       a named failure with its own status (``Failed`` 1,
                               ``Locked`` 3, ``ToolMissing`` 4, ``Interrupted`` 130)
``RuntimeError``,      1       a run that failed (solver, engine, I/O)
``OSError``
``KeyboardInterrupt``  130     interrupted (finished work is kept)
=====================  ======  ==================================================
"""
from __future__ import annotations


class MktError(Exception):
    """An error with its own exit status (default 1).

    ``kind`` is the word of the one-line message ``mkt COMMAND: KIND: message``.
    """

    exit_code: int = 1
    kind: str = "failed"

    def __init__(self, message: str, *, code: int | None = None) -> None:
        super().__init__(message)
        if code is not None:
            self.exit_code = int(code)


class Failed(MktError):
    """A run or a check that failed (exit status 1)."""

    exit_code = 1


class Locked(MktError):
    """Another process holds the lock of a campaign or run (exit status 3)."""

    exit_code = 3
    kind = "error"


class ToolMissing(MktError):
    """A required external program (LIGGGHTS driver, mpirun, an OpenFOAM solver) is not
    installed (exit status 4)."""

    exit_code = 4
    kind = "error"


class Interrupted(MktError):
    """Work stopped by the user after keeping what was finished (exit status 130)."""

    exit_code = 130
    kind = "interrupted"


def exit_status(exc: BaseException) -> int:
    """The exit status for an exception raised by a subcommand (see the module table)."""
    if isinstance(exc, MktError):
        return exc.exit_code
    if isinstance(exc, ValueError):
        return 2
    if isinstance(exc, KeyboardInterrupt):
        return 130
    return 1


def message_kind(exc: BaseException) -> str:
    """The word of the one-line message: "error" (bad input, a missing tool, a lock),
    "failed" (a run or check that failed) or "interrupted"."""
    if isinstance(exc, MktError):
        return exc.kind
    if isinstance(exc, ValueError):
        return "error"
    if isinstance(exc, KeyboardInterrupt):
        return "interrupted"
    return "failed"
