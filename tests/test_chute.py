"""The inclinedChute tutorial: end to end, and the momentum balance of the layer.

Both tests use one run of a copy of tutorials/inclinedChute on a coarse column (30
cells across the depth instead of 90) with the ChialvoSundaresan model at 25 deg
through the `mkt case run` runner (Allrun: the installed phaseAcceleration fvOption,
blockMesh, setFields, twoPhaseEulerFoam), then its report, `mkt case report
inclinedChute` (mkt.cases.chute).

The physics check is an independent, closed-form truth, not a number of the model:
Newton's second law for the part of the layer above every face,

    d/dt M(y) = W_t(y) - tau(y),

M = along-slope momentum per area above y (particles and air), W_t = the along-slope
weight per area above y, rho_s a_x int_y^top alpha dy (a_x = g sin(theta)(1 -
rho_air/rho_s), the source of constant/fvOptions), tau = the particle + air shear
stress on the face (rho_s nut dU/dy, as the solver's laplacian), F = the flux of
along-slope momentum through the face by the normal velocity. At steady state this is
tau/p = tan(theta) with p the normal stress from the weight. The run is short (0.3 s,
the layer is still accelerating), so the transient term is kept: dM/dt from the last
two written times, 0.02 s apart (second order at the midpoint).

Cost: ~12 s CPU for the solver, ~5 s for the report; 1-2 min on a loaded 2-core
machine.
"""

from __future__ import annotations

import json
import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from mkt import cases
from mkt.cli import main

ROOT = Path(__file__).resolve().parents[1]
MKT_LIB = ROOT / "platform" / "lib" / "libmktKineticTheoryModels.so"
# a coarser mesh, and 6 PIMPLE outer correctors instead of the tutorial's 3, so that the
# momentum balance below is not dominated by the lag of the unconverged correctors
COARSE = {"system/blockMeshDict": {"ny": 30},
          "system/fvSolution": {("PIMPLE", "nOuterCorrectors"): 6}}

pytestmark = [
    pytest.mark.skipif(shutil.which("twoPhaseEulerFoam") is None,
                       reason="OpenFOAM (twoPhaseEulerFoam) is not installed"),
    pytest.mark.skipif(not MKT_LIB.exists(),
                       reason="the mkt C++ library is not built (platform/lib)"),
]


@pytest.fixture(scope="module")
def chute_run(tmp_path_factory) -> tuple[Path, dict, Path]:
    """One short run (0.3 s, writes every 0.02 s) and its post-processing, shared by
    the tests of this module."""
    base = tmp_path_factory.mktemp("chute")
    env = {"ANGLE": "25", "MODEL": "ChialvoSundaresan"}
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        run = cases.run_case("inclinedChute", base / "run", progress=False, timeout=900,
                             edits=COARSE, end_time=0.3, write_interval=0.02)
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    out = base / "figures"
    assert main(["case", "report", "inclinedChute", "--run-dir", str(run), "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary) == 1
    return run, next(iter(summary.values())), out


def test_chute_runs_end_to_end(chute_run):
    from foamlib import FoamFieldFile

    run, s, out = chute_run
    log = (run / "log.twoPhaseEulerFoam").read_text()
    assert "Selecting RAS turbulence model ChialvoSundaresan" in log
    assert "phaseAcceleration slopeGravity" in log
    assert log.rstrip().endswith("End")
    times = sorted((p for p in run.iterdir() if p.name.replace(".", "").isdigit()),
                   key=lambda p: float(p.name))
    assert math.isclose(float(times[-1].name), 0.3, rel_tol=1e-6)
    assert len(times) == 16                      # 0, 0.02, ..., 0.3
    for t in times[1:]:
        for name in ("alpha.particles", "U.particles", "Theta.particles", "nut.particles", "p"):
            v = np.asarray(FoamFieldFile(t / name).internal_field, dtype=float)
            assert v.size >= 30 and np.all(np.isfinite(v)), (t.name, name)
        a = np.asarray(FoamFieldFile(t / "alpha.particles").internal_field, dtype=float)
        assert a.min() >= -1e-8 and a.max() < 0.62, t.name
        theta = np.asarray(FoamFieldFile(t / "Theta.particles").internal_field, dtype=float)
        assert theta.min() >= 0, t.name
    for png in ("profiles.png", "history.png", "stress.png"):
        assert (out / png).stat().st_size > 10_000, png
    assert s["finite"]
    assert math.isclose(s["theta_deg"], 25.0, abs_tol=1e-5)
    # the layer slides down the slope and no particle is lost
    assert s["mean_velocity_m_s"] > 0.05
    assert s["solids_volume_drift"] < 1e-4


def test_chute_momentum_balance(chute_run):
    """Newton's second law for every layer: tau + dM/dt - F = W_t.

    Tolerance 2 % where more than a quarter of the base weight lies above the face
    (measured 0.30 % with the 6 outer correctors of this run), 6 % over the whole layer
    (measured 3.7 %, at the surface where the layer dilates and the momentum flux F is
    estimated from cell values). The residual is not round-off: twoPhaseEulerFoam has no
    momentum predictor, so the viscous stress of the large granular viscosity lags by
    the unconverged part of the outer correctors while the layer accelerates: with the
    tutorial's 3 correctors the lower-layer residual is 2.0 % (1.9 % with
    `shearCorrection none`), with 6 it is 0.30 % (2026-12-15, 25°, ny 30, t = 0.28–0.3 s,
    acceleration term 0.30–0.33 of the weight); it also decays with the acceleration
    (0.16 % at steady state).
    """
    _run, s, _out = chute_run
    assert s["newton_previous_time"] == pytest.approx(0.28)
    assert s["faces_in_check"] >= 15
    # the layer is still accelerating: the transient term matters...
    assert s["newton_acceleration_term_max"] > 0.05
    # ...and with it every layer obeys Newton's second law
    assert s["newton_residual_max_lower"] < 0.02
    assert s["newton_residual_max"] < 0.06
