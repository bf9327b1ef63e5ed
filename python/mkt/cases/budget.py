"""The vertical momentum budget of a bed run: where the weight of the solids goes.

Per unit inlet area A, the time-averaged vertical momentum balance of the whole column
(gas and solids) over a window [t_a, t_b] is

    W = ⟨Δp⟩ + ⟨F⟩/A − (M(t_b) − M(t_a)) / (A (t_b − t_a)) + R

(Newton for the column: the gas pressure drop and F push up, the weight pulls down,
and what is left over accelerates the solids: A Δp + F − A W = dM/dt.)

* W: the weight of the solids less their buoyancy [Pa] (:func:`mkt.cases.bed.bed_weight_per_area`);
* Δp: inlet minus outlet area-averaged p minus the gas head ρgas g L
  (:func:`mkt.cases.bed.pressure_drop`);
* F: the vertical force of the solvers' phase-pressure term −pPrime ∇α on all solid
  phases [N], summed over the phases: the ``phasePressureForce`` function object, the
  volume integral of the field ``phasePressureForce.<phase>`` that the ChialvoSundaresan
  RAS model writes with ``writeDiagnostics on`` (docs/cpp.md "The phase-pressure
  force"). In the continuum the particle pressure's force on the column would be the
  particle pressure on the inlet face, a few Pa in a fluidised bed; the solvers apply
  −pPrime_f snGrad(α) on the faces instead, which is not the difference of a pressure
  (pPrime is the derivative of the pressure at fixed Θ, and its face average at a
  sharp front is not the secant slope), so F can carry part of the weight;
* M: the vertical momentum of the solids Σₖ ρₖ ∫ αₖ Uₖ,y dV [kg m/s] at the written
  times t_a, t_b (the windows are the intervals between written times);
* R: the rest — the solids' viscous and particle stress on the inlet face (the
  solvers' phase-pressure term has none there: α is zero-gradient), the wall shear,
  the gas momentum and the solver's own momentum error.

Δp and F are time averages of every-fifth-step series; a window's mean of the
acceleration term is exact from its two ends. R per window is therefore the
measurement of how well the budget closes, and a time average of Δp/W can be
compared with 1 − ⟨F⟩/(A W) (whose fluctuations are far smaller than those of Δp).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np

from .. import foam

FORCE_FUNCTION = "phasePressureForce"
"""The function object (system/controlDict) that integrates phasePressureForce.<phase>."""


def _window_mean(t: np.ndarray, x: np.ndarray, ta: float, tb: float) -> tuple[float, int]:
    """Mean of the samples with ta < t ≤ tb (the series are sampled every few steps
    at a constant Δt, so the sample mean is the time mean), and their number."""
    sel = (t > ta * (1 + 1e-12)) & (t <= tb * (1 + 1e-12))
    return (float(np.mean(x[sel])) if np.any(sel) else float("nan")), int(np.count_nonzero(sel))


def phase_pressure_force_series(run: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, F_y): the vertical phase-pressure force on all solid phases [N], from the
    ``phasePressureForce`` function object (one vector column per phase)."""
    t, cols = foam.load_series(run, FORCE_FUNCTION, all_columns=True)
    cols = np.atleast_2d(np.asarray(cols).T).T
    if cols.shape[1] % 3:
        raise ValueError(f"run {str(run)!r}: postProcessing/{FORCE_FUNCTION} has "
                         f"{cols.shape[1]} value columns, expected 3 per phase")
    return t, cols[:, 1::3].sum(axis=1)


def solids_momentum(run: Path, time_name: str, phases: list[str], densities: list[float],
                    cell_volume: float) -> float:
    """Σₖ ρₖ Σ_cells αₖ Uₖ,y V [kg m/s] at one written time (uniform cells of volume V)."""
    total = 0.0
    for k, rho in zip(phases, densities):
        a = foam.read_field(run / time_name / f"alpha.{k}")
        u = foam.read_field(run / time_name / f"U.{k}", np.size(a))
        total += rho * cell_volume * float(np.sum(np.asarray(a) * np.asarray(u)[:, 1]))
    return total


def _uniform_cell_volume(run: Path, n_cells: int) -> tuple[float, float]:
    """(V, A): the cell volume of the uniform block mesh and the inlet area."""
    from .bed import _geometry

    length, area = _geometry(run)
    text = (run / "system" / "blockMeshDict").read_text()
    gradings = re.findall(r"simpleGrading\s*\(([^)]*)\)", text)
    if not gradings or any([float(g) for g in gr.split()] != [1.0, 1.0, 1.0] for gr in gradings):
        raise ValueError(f"run {str(run)!r}: the momentum budget needs a uniform block mesh "
                         f"(blockMeshDict simpleGrading: {gradings})")
    return length * area / n_cells, area


def momentum_budget(run: Path, phases: list[str], densities: list[float], weight: float,
                    t_start: float = 0.0, drop: tuple | None = None) -> dict[str, Any]:
    """The budget W = Δp + F/A − dM/dt/A + R over each window between written times
    t ≥ t_start that the force series covers, in units of W.

    ``drop``: the result of :func:`mkt.cases.bed.pressure_drop` for this run when the
    caller has it already. Returns ``windows`` (per window: t_a, t_b, dp, F, dMdt, R,
    all / W) and the means over the windows with their block-averaging errors
    (``mkt.dem.stats.blocking``)."""
    from .bed import pressure_drop

    run = Path(run)
    if not weight > 0:
        raise ValueError(f"weight = {weight} Pa must be > 0")
    tf, force = phase_pressure_force_series(run)
    tp, dp, _rho_g = drop if drop is not None else pressure_drop(run)
    # a window needs the series from its start: the first sample is one sampling
    # interval after the time the run (or its restart) started from
    lag = 1.5 * float(tf[1] - tf[0]) if len(tf) > 1 else 0.0
    dirs = [d for d in foam.time_dirs(run, f"U.{phases[0]}")
            if float(d.name) >= t_start and float(d.name) >= tf[0] - lag]
    if len(dirs) < 2:
        raise ValueError(f"run {str(run)!r}: fewer than two written times with t >= "
                         f"{max(t_start, float(tf[0])):g} s and the {FORCE_FUNCTION} series")
    n_cells = np.size(foam.read_field(dirs[0] / f"alpha.{phases[0]}"))
    volume, area = _uniform_cell_volume(run, n_cells)
    m = [solids_momentum(run, d.name, phases, densities, volume) for d in dirs]
    rows = []
    for (da, ma), (db, mb) in zip(zip(dirs, m), zip(dirs[1:], m[1:])):
        ta, tb = float(da.name), float(db.name)
        if tb > tf[-1] * (1 + 1e-12) or tb > tp[-1] * (1 + 1e-12):
            break
        dp_w, n_dp = _window_mean(tp, dp, ta, tb)
        f_w, n_f = _window_mean(tf, force, ta, tb)
        dmdt = (mb - ma) / (area * (tb - ta))
        row = {"t_a": ta, "t_b": tb, "samples": min(n_dp, n_f),
               "dp": dp_w / weight, "F": f_w / area / weight, "dMdt": dmdt / weight}
        row["R"] = 1.0 - row["dp"] - row["F"] + row["dMdt"]
        rows.append(row)
    out: dict[str, Any] = {"run": str(run), "weight_per_area_Pa": weight, "windows": rows}
    if len(rows) >= 4:
        from ..dem.stats import blocking

        for q in ("dp", "F", "dMdt", "R"):
            b = blocking(np.array([r[q] for r in rows]))
            out[q] = {"mean": float(b.mean), "standard_error": float(b.sem)}
    return out
