"""The record of the validation table (``mkt validate ... --json``) and its printing.

One record compares one quantity of one validation case between DEM and one model:

    case        "cooling", "couette", "chute", ...
    model       "paper" (Table I, the paper's constants), "refit" (the DEM refit,
                dem_calibration/fit/params.json), "stock" (OpenFOAM's stock kinetic
                theory), "GD" (Garzó–Dufty, Carnahan–Starling g0), or any option added
    quantity    e.g. "s_star" (scaled cooling rate)
    state       dict of the state's parameters (phi, e, mu, theta, h, ... as they apply)
    dem, dem_se the DEM value and its standard error (None where DEM has none)
    prediction  the model's value
    rel_error   (prediction − dem)/dem (None without a DEM value)
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from typing import Any, Iterable

KEYS = ("case", "model", "quantity", "state", "dem", "dem_se", "prediction", "rel_error")


@dataclass(frozen=True)
class Record:
    case: str
    model: str
    quantity: str
    state: dict[str, Any] = field(default_factory=dict)
    dem: float | None = None
    dem_se: float | None = None
    prediction: float | None = None
    rel_error: float | None = None

    @classmethod
    def compare(cls, case: str, model: str, quantity: str, state: dict[str, Any],
                dem: float | None, dem_se: float | None, prediction: float | None
                ) -> "Record":
        """A record with rel_error = (prediction − dem)/dem computed (None if undefined)."""
        rel = None
        if dem is not None and prediction is not None and dem != 0 and math.isfinite(dem) \
                and math.isfinite(prediction):
            rel = (prediction - dem) / dem
        return cls(case, model, quantity, dict(state), _f(dem), _f(dem_se), _f(prediction),
                   rel)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _f(x: float | None) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def to_json(records: Iterable[Record]) -> str:
    """The records as a JSON list of objects with exactly the keys KEYS."""
    return json.dumps([r.to_dict() for r in records], indent=1)


def _num(x: float | None, fmt: str = ".4g") -> str:
    return "-" if x is None else format(x, fmt)


def format_table(records: Iterable[Record]) -> str:
    """Plain-text table: one line per record."""
    recs = list(records)
    if not recs:
        return "(no records)\n"
    def st(s: dict[str, Any]) -> str:
        return " ".join(f"{k}={v:g}" if isinstance(v, (int, float)) else f"{k}={v}"
                        for k, v in s.items())
    w_state = max(12, max(len(st(r.state)) for r in recs))
    lines = [f"{'case':8s} {'model':6s} {'quantity':10s} {'state':{w_state}s} "
             f"{'DEM':>10s} {'± se':>9s} {'model':>10s} {'rel.err':>8s}"]
    for r in recs:
        rel = "-" if r.rel_error is None else f"{100 * r.rel_error:+.1f}%"
        lines.append(f"{r.case:8s} {r.model:6s} {r.quantity:10s} {st(r.state):{w_state}s} "
                     f"{_num(r.dem):>10s} {_num(r.dem_se, '.2g'):>9s} "
                     f"{_num(r.prediction):>10s} {rel:>8s}")
    return "\n".join(lines) + "\n"
