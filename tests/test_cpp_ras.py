"""The RAS model ChialvoSundaresan in both solver families' fluidisedBed tutorial.

Checks:
  - 0.1 s of simulated time (500 steps) without NaN, serial and with mpirun -np 2
    (simple and hierarchical decomposition), for twoPhaseEulerFoam and
    reactingTwoPhaseEulerFoam;
  - the per-cell closures the solver used (written with writeDiagnostics on, 17
    digits) equal the NumPy reference mkt.model.source_terms evaluated on the
    written alpha, Theta and gammaDot: an independent implementation of Table I and
    of the regularisation of docs/model.md (a control with another mu must fail);
  - the options: equilibrium on (Theta = M (gammaDot d)^2), conductivityCorrection
    deltaTau, a stock frictional stress model, constants from `mkt tables`, and the
    no-dissipation limit e = 1, mu = 0.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from cpp_cases.fixtures import *  # noqa: F401,F403  (base_case)
from cpp_cases.foamcase import (D_PARTICLE, FAMILIES, RHO_PARTICLE, clone, cs_ras,
                                decompose, fields_with_nan, latest_time, lib_path,
                                read_field, run, set_control, solver_ok, time_dirs,
                                write_turbulence)
from mkt import model, tables
from mkt.params import DEFAULT, Parameters

E, MU = 0.8, 0.3
MAX_NUT = 1000.0
LONG = 0.1  # 0.1 s of simulated time (500 steps)


def _setup(base_case, d, family, coeffs, *, end, write_interval=None):
    case = clone(base_case(family), d)
    set_control(case, end_time=end, write_interval=write_interval,
                libs=[str(lib_path(family))])
    write_turbulence(case, cs_ras(coeffs))
    return case


def _coeffs(extra: str = "", e: float = E, mu: float = MU) -> str:
    return (f"        e               {e};\n        mu              {mu};\n"
            f"        writeDiagnostics on;\n{extra}")


def _solve(case, family, np_=1, method="simple"):
    solver = FAMILIES[family]["solver"]
    if np_ == 1:
        proc = run(case, [solver], "log.solver")
    else:
        decompose(case, method, np_)
        proc = run(case, ["mpirun", "--oversubscribe", "-np", str(np_), solver, "-parallel"],
                   "log.solver")
    assert solver_ok(proc.stdout)
    return proc.stdout


def cross_check(case, t, *, e=E, mu=MU, params=DEFAULT, cc="none", rtol=1e-12):
    """Written diagnostics == mkt.model.source_terms on the written state."""
    def rd(name):
        return read_field(case, t, name)

    a, T, gd = rd("alpha.particles"), rd("Theta.particles"), rd("gammaDot.particles")
    assert np.all(T >= 0) and np.all(T <= 100)
    # the default shearCorrection (shearRatioRoughSpheres) at the written Θ_r; the
    # library's own rotation table against NumPy's (equal to round-off)
    spin = {}
    if (case / t / "Theta_r.particles").is_file():
        spin = {"Theta_r": np.asarray(rd("Theta_r.particles"), dtype=float) * np.ones_like(a)}
    st = model.source_terms(np.clip(a, 0.0, 1.0), T, gd, e, mu, D_PARTICLE, RHO_PARTICLE,
                            params, conductivityCorrection=cc, **spin)
    expected = {
        "ps.particles": st.p, "chi.particles": st.chi, "Gamma.particles": st.Gamma,
        "Jvis.particles": st.Jvis, "nuYield.particles": st.nuYield,
        "kappa.particles": st.kappa, "lambda.particles": st.lambda_,
        "gs0.particles": st.g0,
        "nut.particles": np.minimum(st.nuInertial + st.nuYield, MAX_NUT),
    }
    worst = {}
    for name, v in expected.items():
        c = rd(name)
        if c.ndim == 0:  # written as "uniform"
            c = np.full(v.shape, float(c))
        assert c.shape == v.shape
        err = np.abs(c - v)
        ok = err <= rtol * np.abs(v) + 1e-300
        worst[name] = float(np.max(err / np.maximum(np.abs(v), 1e-300)))
        assert np.all(ok), f"{name}: max rel error {worst[name]:.3e} at {case}/{t}"
    return worst, st


# --------------------------------------------------------------- 0.1 s runs
@pytest.fixture(scope="module")
def long_runs(base_case, tmp_path_factory):
    """(family, nprocs) -> case, each run once for 0.1 s."""
    made = {}

    def get(family, nprocs):
        key = (family, nprocs)
        if key not in made:
            d = tmp_path_factory.mktemp("long") / f"{family}_np{nprocs}"
            case = _setup(base_case, d, family, _coeffs(), end=LONG,
                          write_interval=LONG / 2)
            method = "simple" if family == "twoPhaseEulerFoam" else "hierarchical"
            made[key] = (case, _solve(case, family, nprocs, method))
        return made[key]

    return get


LONG_RUNS = [("twoPhaseEulerFoam", 1), ("twoPhaseEulerFoam", 2),
             ("reactingTwoPhaseEulerFoam", 1), ("reactingTwoPhaseEulerFoam", 2)]


@pytest.mark.parametrize("family,nprocs", LONG_RUNS)
def test_runs_0p1_s_without_nan(long_runs, family, nprocs):
    case, log = long_runs(family, nprocs)
    assert f"ChialvoSundaresan ({family}) constants:" in log
    assert "Selecting RAS turbulence model ChialvoSundaresan" in log
    root = case if nprocs == 1 else case / "processor0"
    assert math.isclose(float(latest_time(root)), LONG)
    assert "nan" not in log.lower()
    assert not fields_with_nan(case)
    if nprocs > 1:
        assert (case / "processor1" / latest_time(root) / "Theta.particles").is_file()


@pytest.mark.parametrize("family,nprocs", LONG_RUNS)
def test_closures_equal_the_numpy_reference(long_runs, family, nprocs):
    case, _ = long_runs(family, nprocs)
    roots = [case] if nprocs == 1 else sorted(case.glob("processor*"))
    assert len(roots) == nprocs
    phi, chi, w = [], [], []
    for root in roots:
        for t in time_dirs(root)[1:]:
            worst, st = cross_check(root, t)
            phi.append(st.phi_e)
            chi.append(st.chi)
            w.append(model.shear_ratio_weight(model.shear_ratio(
                read_field(root, t, "alpha.particles").clip(0.0, 1.0),
                read_field(root, t, "Theta.particles"),
                read_field(root, t, "gammaDot.particles"), E, MU, D_PARTICLE)))
    # the states cover the regimes: dilute and dense cells, the inertial limit of chi
    # and both limits of the shear weight of the default shearCorrection (unsheared
    # cells, w -> 0, and Table I cells, w = 1; the quasi-static chi -> 0 of Table I at
    # low shear is then reached only near phic, not in this bed: the verify point sets
    # cover it)
    phi, chi, w = np.concatenate(phi), np.concatenate(chi), np.concatenate(w)
    assert phi.min() < 1e-3 and phi.max() > 0.5
    assert chi.max() > 0.9
    assert w.min() < 0.1 and w.max() == 1.0


def test_cross_check_detects_a_wrong_constant(long_runs):
    """Control: the same comparison with mu = 0.5 instead of 0.3 fails."""
    case, _ = long_runs("twoPhaseEulerFoam", 1)
    with pytest.raises(AssertionError):
        cross_check(case, f"{LONG:g}", mu=0.5)


# --------------------------------------------------------------- options
SHORT = 0.004  # 20 steps


def test_equilibrium_temperature(base_case, tmp_path):
    family = "twoPhaseEulerFoam"
    case = _setup(base_case, tmp_path / "eq", family,
                  _coeffs("        equilibrium     on;\n"), end=SHORT)
    _solve(case, family)
    t = f"{SHORT:g}"
    a = read_field(case, t, "alpha.particles")
    gd = read_field(case, t, "gammaDot.particles")
    T = read_field(case, t, "Theta.particles")
    st = model.source_terms(np.clip(a, 0, 1), 0.0, gd, E, MU, D_PARTICLE, RHO_PARTICLE)
    expected = np.clip(st.M * (gd * D_PARTICLE) ** 2, 0.0, 100.0)
    np.testing.assert_allclose(T, expected, rtol=1e-12, atol=1e-300)
    assert T.max() > 0
    cross_check(case, t)


def test_conductivity_correction_delta_tau(base_case, tmp_path):
    family = "twoPhaseEulerFoam"
    case = _setup(base_case, tmp_path / "dtau", family,
                  _coeffs("        conductivityCorrection deltaTau;\n"), end=SHORT)
    _solve(case, family)
    cross_check(case, f"{SHORT:g}", cc="deltaTau")
    with pytest.raises(AssertionError):
        cross_check(case, f"{SHORT:g}", cc="none")


def test_stock_frictional_stress_model(base_case, tmp_path):
    """JohnsonJackson above alphaMinFriction, added to nut as in kineticTheory."""
    family = "twoPhaseEulerFoam"
    fr, eta, p, phi, dmin, amin, amax = 0.05, 2.0, 5.0, 28.5, 0.05, 0.5, 0.62
    extra = (f"        frictionalStressModel JohnsonJackson;\n"
             f"        alphaMax {amax};\n        alphaMinFriction {amin};\n"
             f"        JohnsonJacksonCoeffs {{ Fr {fr}; eta {eta}; p {p}; phi {phi};"
             f" alphaDeltaMin {dmin}; }}\n")
    case = _setup(base_case, tmp_path / "jj", family, _coeffs(extra), end=SHORT)
    log = _solve(case, family)
    assert "Selecting frictionalStressModel JohnsonJackson" in log
    t = f"{SHORT:g}"
    a = read_field(case, t, "alpha.particles")
    T = read_field(case, t, "Theta.particles")
    gd = read_field(case, t, "gammaDot.particles")
    nut = read_field(case, t, "nut.particles")
    nuf = read_field(case, t, "nuFric.particles")
    st = model.source_terms(np.clip(a, 0, 1), T, gd, E, MU, D_PARTICLE, RHO_PARTICLE)
    nu_kt = np.minimum(st.nuInertial + st.nuYield, MAX_NUT)
    pf = fr * np.maximum(a - amin, 0.0) ** eta / np.maximum(amax - a, dmin) ** p
    nuf_expected = np.minimum(0.5 * pf / RHO_PARTICLE * math.sin(math.radians(phi)),
                              MAX_NUT - nu_kt)
    assert np.count_nonzero(nuf_expected) > 100
    np.testing.assert_allclose(nuf, nuf_expected, rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(nut, nu_kt + nuf, rtol=1e-12, atol=1e-300)


def test_constants_from_mkt_tables(base_case, tmp_path):
    """The file of `mkt tables` #included in ChialvoSundaresanCoeffs sets every constant."""
    family = "twoPhaseEulerFoam"
    params = Parameters(muTable=(0.0, 0.2, 0.4, 1.0), phicTable=(0.63, 0.61, 0.59, 0.58),
                        etasTable=(0.1, 0.3, 0.36, 0.4), I0=0.25, alpha=0.4, alpha1=0.07,
                        alpha2=0.5, fA=1.4, fB=2.5, psiA=0.35, psiB=0.6, psiC=7.0,
                        chiExponent=1.4, deltaPhiReg=2e-3, phiMin=1e-5, gammaDotMin=1e-5)
    case = _setup(base_case, tmp_path / "tables", family,
                  _coeffs('        #include "mktCoefficients"\n'), end=SHORT)
    tables.write_coefficient_dictionary(case / "constant" / "mktCoefficients", params)
    _solve(case, family)
    cross_check(case, f"{SHORT:g}", params=params)
    with pytest.raises(AssertionError):
        cross_check(case, f"{SHORT:g}", params=DEFAULT)


def test_no_dissipation_limit(base_case, tmp_path):
    """e = 1, mu = 0: K' = 0, Gamma = 0 exactly, every closure finite."""
    family = "twoPhaseEulerFoam"
    case = _setup(base_case, tmp_path / "elastic", family, _coeffs(e=1, mu=0), end=SHORT)
    _solve(case, family)
    assert not fields_with_nan(case)
    t = f"{SHORT:g}"
    assert np.all(read_field(case, t, "Gamma.particles") == 0)
    cross_check(case, t, e=1.0, mu=0.0)
