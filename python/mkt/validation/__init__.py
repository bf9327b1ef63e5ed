"""Validation beyond steady shear: DEM of the calibration's particles against the model
(docs/validation.md).

Each case is a module of this package named in :data:`CASES`; it provides

    run(*, progress: bool = True, figures: Path | None) -> list[Record]
        run or reuse the DEM campaign and the model runs, then as report()
    report(*, figures: Path | None) -> list[Record]
        from committed data only; writes figures into ``figures`` if given
    summary(records) -> str            (optional) text printed under the table

and a case plugs in by adding its module and its name here.  ``mkt validate`` is
:mod:`mkt.validation.cli`.
"""
from __future__ import annotations

import importlib
import importlib.util
from types import ModuleType

from .records import KEYS, Record, format_table, to_json

__all__ = ["CASES", "Record", "KEYS", "case_module", "format_table", "to_json"]

CASES: dict[str, str] = {
    "cooling": "mkt.validation.cooling",
    "couette": "mkt.validation.couette",
    "chute": "mkt.validation.chute",
}
"""Validation case name -> module (a name whose module is not there yet is refused
with a clear message by :func:`case_module`)."""


def case_module(name: str) -> ModuleType:
    """The module of validation case ``name``.

    ValueError naming the value and the valid names for an unknown name; RuntimeError
    for a known case whose module is not installed yet.
    """
    if name not in CASES:
        raise ValueError(f"validation case NAME = {name!r} is unknown: valid names are "
                         f"{', '.join(sorted(CASES))} (or --all)")
    mod = CASES[name]
    if importlib.util.find_spec(mod) is None:
        raise RuntimeError(f"validation case {name!r} is not implemented yet "
                           f"(module {mod} is missing)")
    return importlib.import_module(mod)
