"""The bed report's state diagnostics on synthetic run folders (no OpenFOAM): the
largest α over every time step from the solver log, the frictional viscosity below the
frictional onset, and the hottest written cell.

The truths are the synthetic inputs themselves: a log with a known largest
``Max(alpha…)`` planted in a later corrector of one step, fields with one known hot cell,
and a frictional viscosity placed in a known cell on either side of the onset. Negative
controls: a planted value below the onset is found; one at or above it (where the
frictional model acts) is not counted.
"""
from __future__ import annotations

import numpy as np
import pytest

from cpp_cases.fakerun import header
from mkt.cases import bed

N = 6


def _field(run, t, name, values):
    d = run / t
    d.mkdir(parents=True, exist_ok=True)
    if np.ndim(values) == 0:
        body = f"internalField uniform {values!r};\n"
    else:
        body = (f"internalField nonuniform List<scalar>\n{len(values)}\n(\n"
                + "\n".join(repr(float(v)) for v in values) + "\n);\n")
    (d / name).write_text(header("volScalarField", name) + "dimensions [0 0 0 0 0 0 0];\n"
                          + body + "boundaryField\n{\n}\n")


def _turbulence(run, onset, model="JohnsonJackson"):
    (run / "constant").mkdir(parents=True, exist_ok=True)
    (run / "constant" / "turbulenceProperties.particles").write_text(
        header("dictionary", "turbulenceProperties.particles")
        + "simulationType RAS;\nRAS\n{\n    RASModel ChialvoSundaresan;\n"
        "    ChialvoSundaresanCoeffs\n    {\n"
        f"        frictionalStressModel {model};\n        alphaMinFriction {onset};\n"
        "    }\n}\n")


def test_alpha_max_every_step_reads_every_corrector(tmp_path):
    lines = []
    for k, t in enumerate((1e-4, 2e-4, 3e-4)):
        lines.append(f"Time = {t:g}\n\nPIMPLE: iteration 1\n")
        for corr in range(2):
            amax = 0.55 + 0.001 * k + (0.03 if (k, corr) == (1, 1) else 0.0)
            # both spellings of the two-phase solvers (twoPhaseEulerFoam, reacting)
            name = "alpha.particles" if k % 2 else "alpha1"
            lines.append(f"alpha.particles volume fraction = 0.275  Min({name}) = 0  "
                         f"Max({name}) = {amax!r}\n")
    lines.append("ExecutionTime = 1 s  ClockTime = 1 s\n")
    log = tmp_path / "log.twoPhaseEulerFoam"
    log.write_text("".join(lines))
    got = bed.alpha_max_every_step(log)
    assert got == {"max_alpha": pytest.approx(0.581, abs=1e-15), "t": 2e-4}
    (tmp_path / "log.empty").write_text("Time = 1\nparticles1 fraction, min, max = 0.1 0 0.3\n")
    assert bed.alpha_max_every_step(tmp_path / "log.empty") is None
    # a resumed run: Allrun keeps the earlier segment as log.<solver>.<epoch>; its
    # largest α (0.581 at 2e-4 s) is the run's, above the latest segment's 0.57
    log.rename(tmp_path / "log.twoPhaseEulerFoam.1798127997")
    log.write_text("Time = 0.0004\nalpha.particles volume fraction = 0.275  "
                   "Min(alpha.particles) = 0  Max(alpha.particles) = 0.57\n")
    (tmp_path / "log.twoPhaseEulerFoam.notes").write_text(       # not a segment: ignored
        "Time = 1\nalpha.particles volume fraction = 0.2  Min(alpha1) = 0  Max(alpha1) = 0.9\n")
    assert bed.alpha_max_every_step(log) == {"max_alpha": 0.57, "t": 4e-4}
    assert bed.alpha_max_every_step_resumed(log) == {"max_alpha": pytest.approx(0.581, abs=1e-15),
                                                     "t": 2e-4}


@pytest.mark.parametrize("alpha_at_cell, counted", [(0.59, True), (0.596, False), (0.60, False)])
def test_friction_below_onset(tmp_path, alpha_at_cell, counted):
    run = tmp_path / "run"
    _turbulence(run, 0.596)
    alpha = np.array([0.0, 0.1, 0.3, 0.5, 0.55, alpha_at_cell])
    nu = np.zeros(N)
    nu[5] = 0.02                               # friction in the last cell only
    _field(run, "0.1", "alpha.particles", alpha)
    _field(run, "0.1", "nuFric.particles", nu)
    _field(run, "0.2", "alpha.particles", alpha)
    _field(run, "0.2", "nuFric.particles", 0.0)   # a uniform zero, as OpenFOAM writes it
    got = bed.friction_below_onset(run, np.array([0.1, 0.2]), [alpha, alpha])
    below = 5 + int(counted)
    assert got["alphaMinFriction"] == 0.596 and got["written_times"] == 2
    assert got["cells_below_onset"] == 2 * below
    assert got["cells_with_friction_below_onset"] == int(counted)
    assert got["max_nuFric_below_onset"] == (0.02 if counted else 0.0)


def test_friction_below_onset_without_a_frictional_model(tmp_path):
    run = tmp_path / "run"
    _turbulence(run, 0.5, model="none")
    _field(run, "0.1", "nuFric.particles", 0.0)
    alphas = [np.zeros(N)]
    assert bed.friction_below_onset(run, np.array([0.1]), alphas) is None
    assert bed.friction_below_onset(tmp_path / "nothing", np.array([0.1]), alphas) is None


def test_theta_peak(tmp_path):
    run = tmp_path / "run"
    centres = np.column_stack([np.arange(N) * 0.01, np.arange(N) * 0.1, np.zeros(N)])
    _field(run, "0", "Theta.particles", 1e-3)               # uniform at the start
    theta = np.full(N, 2e-3)
    theta[4] = 0.25
    _field(run, "0.05", "Theta.particles", theta)
    _field(run, "0.05", "alpha.particles", np.linspace(0.0, 0.5, N))
    _field(run, "0.05", "gammaDot.particles", np.arange(N) * 10.0)
    _field(run, "0.1", "Theta.particles", np.full(N, 0.2))  # hotter on average, not at its peak
    got = bed.theta_peak(run, centres)
    assert got["t"] == 0.05 and got["Theta"] == 0.25
    assert (got["x"], got["y"]) == (pytest.approx(0.04), pytest.approx(0.4))
    assert got["alpha"] == pytest.approx(0.4) and got["gammaDot"] == 40.0
    assert "Jvis" not in got                                  # not written: not reported
    empty = tmp_path / "empty"
    empty.mkdir()
    assert bed.theta_peak(empty, centres) is None
