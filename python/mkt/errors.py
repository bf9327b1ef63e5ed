"""The one exception type of the ``mkt`` command: a message and the exit status it ends with.

Every subcommand raises; ``mkt.cli.main`` is the only place that turns an exception into
a one-line message on standard error and an exit status:

=====================  ======  ==================================================
exception              status  meaning
=====================  ======  ==================================================
``ValueError``         2       bad input: the message names the parameter, its value
                               and the valid range
``MktError(code=N)``   N       a named failure with its own status (``Locked`` 3,
                               ``ToolMissing`` 4, ``Failed`` 1, ...)
``RuntimeError``,      1       a run that failed (solver, engine, I/O)
``OSError``
``KeyboardInterrupt``  130     interrupted (finished work is kept)
=====================  ======  ==================================================
"""
from __future__ import annotations


class MktError(Exception):
    """An error with its own exit status (default 1)."""

    exit_code: int = 1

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


class ToolMissing(MktError):
    """A required external program (LIGGGHTS driver, mpirun, an OpenFOAM solver) is not
    installed (exit status 4)."""

    exit_code = 4


def exit_status(exc: BaseException) -> int:
    """The exit status for an exception raised by a subcommand (see the module table)."""
    if isinstance(exc, MktError):
        return exc.exit_code
    if isinstance(exc, ValueError):
        return 2
    if isinstance(exc, KeyboardInterrupt):
        return 130
    return 1
