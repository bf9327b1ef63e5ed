"""binaryFluidisedBed: serial and `mpirun -np 2` (simple decomposition, columns side by
side) agree over the first 50 steps (0.01 s) from the packed, well-mixed start.

Decomposition changes the order of sums and the partitioned linear solvers, so the two
runs differ at the level of the solver tolerances, amplified by the start-up pressure
wave; the bubbling bed is chaotic, so the difference grows and later times agree only in
their statistics. Measured (2026-12-23, the tutorial as committed: ``nAlphaSubCycles 1``,
the solid–solid drag SyamlalSolidSolid, the Johnson–Jackson stress on the summed fraction
JohnsonJacksonSummed from φ = 0.5, the gas drag GidaspowErgunWenYuSummed; small / large)
after 10, 50 and 100 steps: max |Δα| 3.0e-6 / 2.7e-6, 3.1e-3 / 3.0e-3, 2.1e-3 / 2.3e-3
(inside the bed); mean |Δα| 8.4e-8 / 8.3e-8, 3.3e-4 / 3.2e-4, 1.0e-4 / 1.3e-4;
inlet–outlet pressure drop series, max difference relative to its mean, 5e-7, 4.9e-4,
9.6e-4; max |ΔΘ| / max Θ in the bed (φ > 0.1) 1.8e-5 / 3.0e-5, 1.8 % / 1.4 %,
2.1 % / 2.4 %; solids volume ≤ 1.9e-8
relative. Over every cell the Θ difference is 17 % / 6.5 %, 37 % / 6.5 %, 5.2 % / 3.3 %:
its largest values sit in empty cells above the bed (α = 1e-58 … 1e-291), where a phase's
Θ carries no particles, so Θ is compared in the bed, as `mkt case split-check` does (with
the stock friction on each phase's own α, i.e. none, it was 2.9 % / 5.1 % after 50 steps
over every cell; before the solid–solid drag, 2026-12-15: max |Δα| after 50 steps 2.8e-3,
mean 1.9e-4). The reference is the
growth of the two-phase beds' serial/parallel difference (same runs, ``tests/test_cases.py::test_serial_and_parallel_agree``):
reactingFluidisedBed after 10, 50, 100 steps max |Δα| 4.6e-5, 2.7e-3, 5.2e-3, mean
|Δα| 7.9e-7, 2.3e-4, 4.8e-4, Δp 4e-7, 3.4e-3, 6.1e-3, max |ΔΘ| / max Θ 16 %, 13 %, 6 %.
The binary bed's difference grows about as fast as the reacting two-phase bed's (50
steps: max 3.1e-3 against 2.7e-3, mean 3.3e-4 against 2.3e-4), so the
bounds are those of the two-phase test (max |Δα| 1e-2, mean |Δα| 5e-4, Δp 1e-2), Θ
in the bed within 25 % of its max (the two-phase beds' 11–13 % over every cell at 50
steps, twice), and the solids
volume of each phase within 1e-7 relative: far below the N-phase solver's own drift
(4.4e-7 over 20 steps), i.e. both runs lose the same volume.

Negative controls: the parallel run really ran on two ranks (``nProcs : 2``) and
differs from the serial one (the comparison is not of a run with itself); the serial
state after 10 steps differs from that after 50 by more than the α bound (2.9e-2), so
the bound separates states of the flow.
"""
from __future__ import annotations

import numpy as np
import pytest
from foamlib import FoamFieldFile

from mkt import cases
from mkt.foam import load_series

pytestmark = pytest.mark.openfoam

NAME = "binaryFluidisedBed"
PHASES = ("small", "large")


def _field(run, t: str, name: str) -> np.ndarray:
    return np.asarray(FoamFieldFile(run / t / name).internal_field, dtype=float)


def test_binary_bed_serial_and_parallel_agree(tmp_path):
    runs = {np_: cases.run_case(NAME, tmp_path / f"np{np_}", np_=np_, end_time=0.01,
                                write_interval=0.002, progress=False)
            for np_ in (1, 2)}
    s, p = runs[1], runs[2]
    assert "nProcs : 2" in (p / "log.reactingMultiphaseEulerFoam").read_text()
    any_difference = 0.0
    for ph in PHASES:
        a1, a2 = _field(s, "0.01", f"alpha.{ph}"), _field(p, "0.01", f"alpha.{ph}")
        da = np.abs(a1 - a2)
        assert np.all(np.isfinite(a1)) and np.all(np.isfinite(a2))
        assert da.max() < 1e-2, (ph, da.max())
        assert da.mean() < 5e-4, (ph, da.mean())
        any_difference = max(any_difference, da.max())
        T1, T2 = _field(s, "0.01", f"Theta.{ph}"), _field(p, "0.01", f"Theta.{ph}")
        assert T1.min() >= 0.0 and T2.min() >= 0.0
        assert np.all(np.isfinite(T1)) and np.all(np.isfinite(T2))
        bed = sum(_field(s, "0.01", f"alpha.{k}") for k in PHASES) > 0.1
        assert bed.sum() > 1000
        dT = np.abs(T1 - T2)[bed].max()
        assert dT < 0.25 * T1[bed].max(), (ph, dT, T1[bed].max())
        # negative control: another state of the same run is outside the bound
        a_early = _field(s, "0.002", f"alpha.{ph}")
        assert np.abs(a1 - a_early).max() > 1e-2, ph
    assert any_difference > 0.0          # decomposition does change the run
    t1, dp1, _ = cases.pressure_drop(s)
    t2, dp2, _ = cases.pressure_drop(p)
    np.testing.assert_array_equal(t1, t2)
    assert np.max(np.abs(dp1 - dp2)) / np.mean(np.abs(dp1)) < 1e-2
    tv1, v1 = load_series(s, "solidsVolume", all_columns=True)
    tv2, v2 = load_series(p, "solidsVolume", all_columns=True)
    np.testing.assert_array_equal(tv1, tv2)
    assert v1.shape[1] == 2             # alpha.small, alpha.large
    assert np.max(np.abs(v1 - v2) / np.abs(v1[0])) < 1e-7
