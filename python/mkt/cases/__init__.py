"""Tutorial cases: run them with progress, report on the results, export their fields.

One module per job:

* :mod:`mkt.cases.run` — copy ``tutorials/NAME`` to a run folder and run its Allrun
  (serial or ``--np N``, ``--resume``, ``--start-from``) with a progress bar;
* :mod:`mkt.cases.bed` — the bed physics: pressure drop Δp against the bed weight W
  (area, buoyancy, gas head), bed height, pooled time averages and their errors,
  the phase-pressure force (definitions in its docstring);
* :mod:`mkt.cases.bed_report` — the bed report's figures and ``summary.json``;
* :mod:`mkt.cases.budget` — a bed column's vertical momentum budget per window: the
  pressure drop, the solvers' phase-pressure force, the solids' acceleration, the rest;
* :mod:`mkt.cases.multiphase` — the N-phase beds: split-phase invariance, segregation,
  per-phase profiles and their report;
* :mod:`mkt.cases.chute` — the inclinedChute report (profiles, history, τ/p = tan θ);
* :mod:`mkt.cases.export` — a run's cell fields as XDMF or VTU for ParaView (meshio);
* :mod:`mkt.cases.cli` — ``mkt case list|run|report|compare|export``.

Reading OpenFOAM output (times, fields, function-object series) is :mod:`mkt.foam`.
The names below are re-exported for ``from mkt import cases``.
"""

from __future__ import annotations

from ..foam import load_series
from .bed import (G, HEIGHT_THRESHOLD, MIN_SERIES, bed_height, bed_summary,
                  bed_weight_per_area, dp_over_weight, gas_head, phase_pressure_force,
                  pooled_dp_over_weight, pooled_time_average, pprime_interpolation,
                  pressure_drop, pressure_drop_series, theta_gradient_force,
                  theta_pressure_gradient_on)
from .cli import add_subparser
from .bed_report import pooled_figure, report
from .budget import momentum_budget, phase_pressure_force_series
from .run import CASES, TUTORIALS, CaseInfo, case_info, run_case

__all__ = ["CASES", "TUTORIALS", "CaseInfo", "case_info", "run_case", "load_series", "G",
           "HEIGHT_THRESHOLD", "MIN_SERIES", "bed_height", "bed_summary", "bed_weight_per_area",
           "dp_over_weight", "gas_head", "phase_pressure_force", "pooled_dp_over_weight",
           "pooled_time_average", "pprime_interpolation", "pressure_drop",
           "pressure_drop_series", "pooled_figure", "report", "add_subparser",
           "momentum_budget", "phase_pressure_force_series", "theta_gradient_force",
           "theta_pressure_gradient_on"]
