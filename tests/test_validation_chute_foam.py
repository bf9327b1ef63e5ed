"""The OpenFOAM 1-D chute (twoPhaseEulerFoam + the ChialvoSundaresan RAS model, a rough base
with fixed Theta, a rough lid moving at the BVP's lid speed, gravity normal and along the
slope) against the mkt.model BVP of the same chute (bvp.chute) on a coarse mesh: the run
completes, is steady, and is within a stated coarse-mesh tolerance of the BVP; the BVP of
a different angle or restitution coefficient is outside it (negative controls); the gas
terms are small. The fine-mesh series is ``mkt validate run chute``
(python/mkt/validation/cases/chute1D/convergence.json)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from mkt.validation import bvp, chute_foam as cf, foam1d

pytestmark = pytest.mark.openfoam

N = 25
TOL = {"u": 6e-3, "Theta": 4.6e-2, "phi": 3e-3}
"""Coarse-mesh tolerance on N = 25: twice the differences of the committed series' N = 25
run (u 3.0e-3, Theta 2.3e-2, phi 1.5e-3; docs/validation.md)."""


def _case(**kw) -> cf.ChuteCase:
    s = cf.CHUTE_SET
    mat = bvp.material("paper", s["e"], s["mu"])
    loc = bvp.chute_local(mat, s["h"], s["theta"], s["g"], s["p_top"])
    base = dict(n=N, h=s["h"], theta=s["theta"], g=s["g"], p_top=s["p_top"],
                Theta_base=s["theta_base_factor"] * float(loc.Theta[0]), e=s["e"], mu=s["mu"],
                end_time=2.5, delta_t=2e-3, write_interval=0.25, n_correctors=max(1, N // 12))
    base.update(kw)
    return cf.ChuteCase(**base)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    if shutil.which("twoPhaseEulerFoam") is None:
        pytest.skip("twoPhaseEulerFoam not installed")
    for lib in ("libmktKineticTheoryModels.so", "libmktPhaseAcceleration.so"):
        if not (bvp.REPO / "platform" / "lib" / lib).is_file():
            pytest.skip(f"platform/lib/{lib} not built")
    c = _case()
    prof = cf.reference(c, tol=1e-8)
    case = tmp_path_factory.mktemp("chute1D") / f"n{N}"
    cf.write_case(case, c, prof)
    try:
        foam1d.run_case(case)
    except RuntimeError:            # the plug-in may be rebuilt under a running test: retry
        foam1d.run_case(case)
    return c, prof, case


def test_chute1d_against_bvp(run):
    c, prof, case = run
    st = foam1d.read_state(case)
    assert st["time"] == pytest.approx(c.end_time)
    # written every 125 steps (odd): a step-to-step alternation would show here
    steady = foam1d.steadiness(case)
    assert steady < 1e-4, f"not steady: {steady:.2e} over the last 0.25 s"
    err = foam1d.compare(st, prof, c.h)
    for q, tol in TOL.items():
        assert err[q] < tol, f"{q}: {err[q]:.2e} >= {tol}"
    # the closed column keeps its solids (to 8e-7 measured: the alpha solve's tolerance)
    assert np.sum(st["phi"]) * c.h / c.n == pytest.approx(cf.inventory(prof), rel=1e-5)


@pytest.mark.parametrize("other", [{"e": 0.85}, {"theta_pressure_gradient": True}])
def test_negative_control_other_bvp(run, other):
    """The BVP of another restitution coefficient (0.85 instead of 0.9) or of the other
    normal balance (the full gradient of p, bvp.chute, which the run does not solve) is
    outside the tolerance by more than a factor 2."""
    c, _, case = run
    st = foam1d.read_state(case)
    wrong = cf.reference(_case(**other), tol=1e-8)
    err = foam1d.compare(st, wrong, c.h)
    assert any(err[q] > 2 * TOL[q] for q in TOL), err


def test_gas_does_not_matter(run):
    c, prof, case = run
    g = cf.gas_terms(foam1d.read_state(case), prof, c)
    assert g["drag_force_over_weight"] < 1e-5
    assert g["drag_damping_over_dissipation"] < 1e-4
    assert g["gas_stress_over_tau"] < 1e-5
    assert g["buoyancy_over_weight"] < 1e-5


def test_inventory_and_balance_of_the_bvp():
    """bvp.chute (full pressure gradient): the inventory from the base pressure equals the
    trapezoid integral of phi and tau/p = tan(theta) at every depth. chute_pprime (the
    run's balance): same lid speed and inventory, and its own normal balance
    rho_s Theta H'(phi) dphi/dz = -rho_s phi g cos(theta) holds on its nodes."""
    c = _case(theta_pressure_gradient=True)
    full = cf.reference(c, tol=1e-8)
    assert cf.inventory(full) == pytest.approx(np.trapezoid(full.phi, full.z), rel=1e-6)
    assert np.allclose(full.tau / full.p, math.tan(math.radians(c.theta)), rtol=1e-6)
    pp = cf.reference(_case(), tol=1e-8)
    assert pp.u[-1] == pytest.approx(full.u[-1], rel=1e-9)
    assert np.trapezoid(pp.phi, pp.z) == pytest.approx(cf.inventory(full), rel=1e-6)
    mat = bvp.material("paper", c.e, c.mu)
    zm = 0.5 * (pp.z[1:] + pp.z[:-1])
    pm = 0.5 * (pp.phi[1:] + pp.phi[:-1])
    Tm = 0.5 * (pp.Theta[1:] + pp.Theta[:-1])
    lhs = Tm * cf.dH_dphi(mat, pm) * np.diff(pp.phi) / np.diff(pp.z)
    rhs = -pm * c.g * math.cos(math.radians(c.theta))
    assert np.allclose(lhs, rhs, rtol=1e-3), float(np.max(np.abs(lhs / rhs - 1)))
    assert zm.size > 10


def test_bad_case_input(tmp_path):
    prof = None
    with pytest.raises(ValueError, match=r"n = 1 cells is outside the valid range"):
        cf.write_case(tmp_path / "x", _case(n=1), prof)
    with pytest.raises(ValueError, match=r"theta = 95.0 degrees is outside"):
        cf.write_case(tmp_path / "x", _case(theta=95.0), prof)
    with pytest.raises(ValueError, match=r"variant = 'bogus'"):
        cf.write_case(tmp_path / "x", _case(variant="bogus"), prof)
    with pytest.raises(ValueError, match=r"Theta_base = -1.0 is outside"):
        cf.write_case(tmp_path / "x", _case(Theta_base=-1.0), prof)
    with pytest.raises(ValueError, match=r"n_outer = 0 is outside the valid range"):
        cf.write_case(tmp_path / "x", _case(n_outer=0), prof)
    with pytest.raises(ValueError, match=r"phase_pressure = 'upwind' must be one of"):
        cf.write_case(tmp_path / "x", _case(phase_pressure="upwind"), prof)
    with pytest.raises(ValueError, match=r"phase_pressure = 'secant' needs the library"):
        cf.write_case(tmp_path / "x", _case(phase_pressure="secant", variant="stock"), prof)
    with pytest.raises(ValueError, match=r"face_momentum = False"):
        cf.write_case(tmp_path / "x", _case(phase_pressure="secant", face_momentum=False), prof)


def test_secant_run_selects_the_scheme(run, tmp_path):
    """phase_pressure='secant' writes the fvSchemes key twoPhaseEulerFoam interpolates
    (D + pPrime): the model's start-up log names the scheme, the default's does not."""
    c, prof, case = run
    sec = tmp_path / "secant"
    cf.write_case(sec, _case(phase_pressure="secant", end_time=0.004, write_interval=0.004),
                  prof)
    foam1d.run_case(sec)
    log = (sec / "log.twoPhaseEulerFoam").read_text()
    assert "phase pressure on the faces: phasePressureSecant" in log
    assert ("phase pressure on the faces: interpolate(pPrime)"
            in (case / "log.twoPhaseEulerFoam").read_text())
