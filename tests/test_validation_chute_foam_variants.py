"""The 1-D OpenFOAM chute with stock kineticTheory (twoPhaseEulerFoam's own RAS model, no
mkt library): the case is set up with the stock model, runs, keeps its solids and, started
from the paper's BVP profile of the same column, moves to the stock BVP (chute_pprime with
the mkt.stock closures), away from the paper's (negative control). The stock BVP itself:
independent of its first guess and meeting the stock normal balance with Lun's
dP/dphi of mkt.stock (a second implementation of pPrime). ChuteCase refuses an unknown
variant. The fine-mesh series are ``mkt validate run chute``
(python/mkt/validation/cases/chute1D/convergence.json)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest

from mkt import stock
from mkt.validation import bvp, chute_foam as cf, foam1d

THETA = 30.0
N = 25
TOL = {"u": 1.8e-2, "Theta": 1.4e-1, "phi": 1.2e-1}
"""Coarse-mesh tolerance on N = 25: twice the differences of the committed stock series'
N = 25 run at 30° (u 8.9e-3, Theta 7.1e-2, phi 5.9e-2; docs/validation.md)."""
TOL_BVP = 1e-6
"""solve_bvp tolerance here (the series uses 1e-8; they differ by ~1e-5, far inside TOL)."""


def _case(**kw) -> cf.ChuteCase:
    s = cf.CHUTE_SET
    col = bvp.material("paper", s["e"], s["mu"])      # the stock run's column is the paper's
    loc = bvp.chute_local(col, s["h"], THETA, s["g"], s["p_top"])
    base = dict(n=N, h=s["h"], theta=THETA, g=s["g"], p_top=s["p_top"],
                Theta_base=s["theta_base_factor"] * float(loc.Theta[0]), e=s["e"], mu=s["mu"],
                variant="stock", end_time=1.5, delta_t=2e-3, write_interval=0.25,
                n_correctors=max(1, N // 12), n_outer=1)
    base.update(kw)
    return cf.ChuteCase(**base)


@pytest.fixture(scope="module")
def refs():
    c = _case()
    return c, cf.reference(c, tol=TOL_BVP), cf.reference(_case(variant="paper"), tol=TOL_BVP)


@pytest.mark.openfoam
def test_stock_chute_case_runs(refs, tmp_path):
    if shutil.which("twoPhaseEulerFoam") is None:
        pytest.skip("twoPhaseEulerFoam not installed")
    if not (bvp.REPO / "platform" / "lib" / "libmktPhaseAcceleration.so").is_file():
        pytest.skip("platform/lib/libmktPhaseAcceleration.so not built")
    c, ref, paper = refs
    case = tmp_path / "stock"
    start = {"z": paper.z, "u": paper.u, "Theta": paper.Theta, "phi": paper.phi}
    cf.write_case(case, c, ref, initial=start)
    turb = (case / "constant" / "turbulenceProperties.particles").read_text()
    assert "RASModel        kineticTheory;" in turb
    ctrl = (case / "system" / "controlDict").read_text()
    assert "libmktKineticTheoryModels" not in ctrl and "libmktPhaseAcceleration" in ctrl
    foam1d.run_case(case, nice=5)
    log = (case / "log.twoPhaseEulerFoam").read_text()
    assert "Selecting RAS turbulence model kineticTheory" in log
    st = foam1d.read_state(case)
    assert st["time"] == pytest.approx(c.end_time)
    # the closed column keeps its solids
    assert np.sum(st["phi"]) * c.h / c.n == pytest.approx(cf.inventory(ref), rel=1e-5)
    err = foam1d.compare(st, ref, c.h)
    for q, tol in TOL.items():
        assert err[q] < tol, f"{q}: {err[q]:.2e} >= {tol} (stock BVP)"
    # negative control: the paper's BVP of the same column (where the run started)
    far = foam1d.compare(st, paper, c.h)
    assert any(far[q] > 2 * TOL[q] for q in TOL), far


def test_stock_bvp_guess_and_balance(refs):
    """Two isothermal first guesses (Theta 2e-3 and 5e-3 m^2/s^2) give the same stock BVP
    (to 1e-4, at tol 1e-6);
    it has the paper column's lid speed and inventory, and its normal balance
    Theta P'(phi) dphi/dz = -rho_s phi g cos(theta) holds with Lun's P' of mkt.stock."""
    c, ref, paper = refs
    mat = bvp.material("stock", c.e, c.mu)
    U, inv = float(ref.u[-1]), cf.inventory(ref)
    assert U == pytest.approx(float(paper.u[-1]), rel=1e-9)
    assert np.trapezoid(ref.phi, ref.z) == pytest.approx(inv, rel=1e-6)
    z = np.linspace(0.0, c.h, 401)
    for T0 in (2e-3, 5e-3):
        g = cf.isothermal_guess(mat, c.h, c.theta, c.g, U, inv, T0)
        other = cf.chute_pprime(mat, c.h, c.theta, c.g, U_lid=U, inventory_m=inv,
                                Theta_base=c.Theta_base, guess=g, tol=TOL_BVP)
        for q in ("u", "Theta", "phi"):
            a, b = getattr(ref, q), getattr(other, q)
            d = np.max(np.abs(np.interp(z, ref.z, a) - np.interp(z, other.z, b))) / np.max(a)
            assert d < 1e-4, (T0, q, d)
    pm = 0.5 * (ref.phi[1:] + ref.phi[:-1])
    Tm = 0.5 * (ref.Theta[1:] + ref.Theta[:-1])
    Pp = stock.pressurePrime_Lun(pm, stock.g0_CarnahanStarling(pm),
                                 stock.g0prime_CarnahanStarling(pm), mat.rho_s, mat.e)
    lhs = Tm * Pp * np.diff(ref.phi) / np.diff(ref.z)
    rhs = -mat.rho_s * pm * c.g * math.cos(math.radians(c.theta))
    assert np.allclose(lhs, rhs, rtol=2e-3), float(np.max(np.abs(lhs / rhs - 1)))
    # negative control: the paper's closures on the same column differ from it
    assert np.max(np.abs(ref.Theta - np.interp(ref.z, paper.z, paper.Theta))) > 0.5 * np.max(
        paper.Theta)


def test_bad_variant_refused(tmp_path):
    with pytest.raises(ValueError, match=r"variant = 'bogus' must be one of"):
        _case(variant="bogus").check()
    with pytest.raises(ValueError, match=r"variant = 'bogus'"):
        cf.write_case(tmp_path / "x", _case(variant="bogus"), None)
    with pytest.raises(ValueError, match=r"theta_pressure_gradient = True with variant = "
                                         r"'stock'"):
        _case(theta_pressure_gradient=True).check()
