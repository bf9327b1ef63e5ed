"""shearCorrection shearRatioRoughSpheres in a real bed (beyond the paper; docs/model.md
"Unsheared states with spin"): the transported Θ_r through twoPhaseEulerFoam.

Independent truth: for smooth spheres (μ = 0) the option is shearRatio exactly in its
closures (a_T = 1, a_R = 0, eeff = e: tests/test_model_spin_closure.py), so the bed's
α, U and Θ must be shearRatio's to round-off, while Θ_r, with no collisional source,
is only convected and damped by the gas and cannot exceed its initial value. Negative
control: with friction (μ = 0.3) the option changes Θ.
"""
from __future__ import annotations

import numpy as np
import pytest

from cpp_cases.foamcase import (ROOT, clone, edit_once, lib_path, prepare_bed, read_field,
                                run_steps)
from mkt.tables import rotation_table_entry

FAMILY = "twoPhaseEulerFoam"
SOLVER = "twoPhaseEulerFoam"
STEPS = 10
THETA0 = 1e-4                  # the tutorial's Θ: uniform 0 plus referenceLevel 1e-4
TUTORIAL_LINE = ("shearCorrection         shearRatioRoughSpheres; // the default; none = "
                 "Table I as printed (README)")


def _case(prepared, dest, mu: float, spin: bool):
    """Without spin: ``shearCorrection shearRatio``. With spin and μ = 0: the keyword, the
    rotationTable of `mkt tables --rotation` and a 0/Theta_r.particles file; with spin and
    μ = 0.3 no keyword at all (the library's default), no table and no Θ_r file (the
    library computes the table and starts Θ_r at Θ)."""
    case = clone(prepared, dest)
    tp = case / "constant" / "turbulenceProperties.particles"
    edit_once(tp, "mu                      0.3;", f"mu                      {mu!r};")
    if not spin:
        edit_once(tp, TUTORIAL_LINE, "shearCorrection         shearRatio;")
    elif mu == 0.0:
        table = "\n".join("        " + ln for ln in rotation_table_entry(0.8, mu).splitlines())
        edit_once(tp, TUTORIAL_LINE, "shearCorrection         shearRatioRoughSpheres;\n" + table)
        th = (case / "0" / "Theta.particles").read_text()
        (case / "0" / "Theta_r.particles").write_text(
            th.replace("Theta.particles", "Theta_r.particles"))
    else:
        edit_once(tp, TUTORIAL_LINE, "")
    t = run_steps(case, SOLVER, STEPS, [str(lib_path(FAMILY))])
    return case, t


@pytest.fixture(scope="module")
def beds(tmp_path_factory):
    base = tmp_path_factory.mktemp("spin")
    prepared = prepare_bed(ROOT / "tutorials" / "fluidisedBed", base / "prepared")
    return {(mu, spin): _case(prepared, base / f"mu{mu}-{spin}", mu, spin)
            for mu in (0.0, 0.3) for spin in (False, True)}


def test_smooth_spheres_bed_is_shear_ratio(beds):
    (a, t), (b, tb) = beds[(0.0, False)], beds[(0.0, True)]
    assert t == tb
    # round-off (Γ's operation order differs), grown through the iterative solvers:
    # largest |difference| / largest |field| after 10 steps, measured 2026-12-24 with the
    # tutorial's settings (secant face value, faceMomentum, onset at φc): 2.9e-8 (α),
    # 7.1e-7 (U), 1.6e-9 (Θ), 1.9e-10 (p); with friction the option moves α by 1.2e-4,
    # U by 2.5e-2 and Θ by 9 % (below). The bound sits between the two.
    for name in ("alpha.particles", "U.particles", "Theta.particles", "p"):
        x, y = read_field(a, t, name), read_field(b, t, name)
        assert np.max(np.abs(x - y)) <= 1e-5 * np.max(np.abs(x)), name
    tr = read_field(b, t, "Theta_r.particles")
    assert np.all(np.isfinite(tr)) and tr.min() >= 0.0
    assert tr.max() <= THETA0 * (1 + 1e-9)          # no source: convected and damped only
    assert tr.min() < 0.999 * THETA0                  # and damped somewhere (the gas)
    assert "Solving for Theta_r.particles" in (b / "log.solver").read_text()


def test_friction_changes_the_bed_and_spin_stays_bounded(beds):
    (a, t), (b, _) = beds[(0.3, False)], beds[(0.3, True)]
    for name in ("alpha.particles", "Theta.particles"):      # the option acts with μ > 0
        x, y = read_field(a, t, name), read_field(b, t, name)
        assert np.max(np.abs(x - y)) > 1e-5 * np.max(np.abs(x)), name
    tr = read_field(b, t, "Theta_r.particles")
    assert np.all(np.isfinite(tr)) and tr.min() >= 0.0 and tr.max() > 0.0
    log = (b / "log.solver").read_text()
    assert "initialised to Theta.particles" in log           # no 0/Theta_r file
    assert "rotationTable: 240 nodes" in log                 # the library's own table
