"""``mkt validate run|report NAME|--all [--json]``: DEM against the model beyond steady shear.

``report`` works from committed data only (dem_calibration/data/validation/ and the
committed model results), writes figures to docs/figures/validation/ and prints the
table of errors; ``run`` runs or resumes the DEM campaign and the model runs first.
``--json`` prints the records (mkt.validation.records) as a JSON list instead.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import CASES, case_module
from .records import Record, format_table, to_json


def _names(args: argparse.Namespace) -> list[str]:
    if args.all and args.name:
        raise ValueError(f"give NAME = {args.name!r} or --all, not both")
    if args.all:
        return [n for n in CASES if _available(n)]
    if not args.name:
        raise ValueError(f"NAME is missing: valid names are {', '.join(sorted(CASES))} "
                         f"(or --all)")
    case_module(args.name)  # unknown or missing: ValueError / RuntimeError
    return [args.name]


def _available(name: str) -> bool:
    import importlib.util
    return importlib.util.find_spec(CASES[name]) is not None


def _cmd(args: argparse.Namespace) -> int:
    t0 = time.monotonic()
    names = _names(args)
    figures = None if args.no_figures else Path(args.figures)
    recs: list[Record] = []
    texts = []
    for n in names:
        mod = case_module(n)
        if args.action == "run":
            r = mod.run(progress=not args.no_progress, figures=figures)
        else:
            r = mod.report(figures=figures)
        recs += r
        if hasattr(mod, "summary"):
            texts.append(mod.summary(r))
    if args.json:
        print(to_json(recs))
    else:
        print(format_table(recs), end="")
        for t in texts:
            print(t, end="")
        missing = [n for n in CASES if not _available(n)] if args.all else []
        if missing:
            print(f"not implemented yet: {', '.join(missing)}")
        if figures is not None:
            print(f"figures: {figures}")
        print(f"({time.monotonic() - t0:.1f} s)", file=sys.stderr)
    return 0


def add_subparser(subparsers) -> None:
    from .cooling import FIGURE_DIR

    p = subparsers.add_parser(
        "validate", help="validation beyond steady shear: DEM against the model",
        description="Validation cases (" + ", ".join(CASES) + "): `report` from the "
                    "committed data (figures in docs/figures/validation/, table of errors), "
                    "`run` runs or resumes the DEM campaign and the model runs first.")
    p.add_argument("action", choices=("run", "report"), help="run or report")
    p.add_argument("name", nargs="?", help=f"case: one of {', '.join(CASES)}")
    p.add_argument("--all", action="store_true", help="every implemented case")
    p.add_argument("--json", action="store_true",
                   help="print the records as a JSON list (keys: case, model, quantity, "
                        "state, dem, dem_se, prediction, rel_error)")
    p.add_argument("--figures", default=str(FIGURE_DIR),
                   help="figure folder (default docs/figures/validation)")
    p.add_argument("--no-figures", action="store_true", help="write no figures")
    p.add_argument("--no-progress", action="store_true", help="log lines instead of a bar")
    p.set_defaults(func=_cmd)
