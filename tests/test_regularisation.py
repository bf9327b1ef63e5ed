"""Behaviour outside the model's range (docs/model.md).

Property-based tests over the valid domain (finite, positive), continuity of the
regularisation where it joins the model, and the documented errors for bad input.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mkt import model
from mkt.params import DEFAULT, Parameters

phis = st.floats(0.0, 1.0)
temps = st.one_of(st.just(0.0), st.floats(1e-12, 1e3))
rates = st.one_of(st.just(0.0), st.floats(1e-9, 1e4))
es = st.one_of(st.floats(0.05, 0.999999), st.just(1.0))
mus = st.one_of(st.just(0.0), st.floats(0.0, 1.0))

POSITIVE = ("g0", "g0prime", "H", "J", "M", "KprimeM", "beta", "B", "delta_tau",
            "delta_Gamma", "lambda_", "kappa", "nuInertial", "pPrime", "psi", "phic")
NONNEGATIVE = ("p", "tau_s", "tau_inertial", "tau", "nuYield", "Jvis", "Gamma", "gammaCoeff",
               "chi", "Iprime", "Kprime", "etas")


@given(phi=phis, T=temps, gd=rates, e=es, mu=mus, d=st.floats(1e-5, 1e-1),
       rho=st.floats(1.0, 1e4))
def test_source_terms_finite_and_positive(phi, T, gd, e, mu, d, rho):
    if e == 1.0:
        mu = 0.0
    s = model.source_terms(phi, T, gd, e, mu, d, rho)
    for key, v in s.as_dict().items():
        if key == "M":
            # M = J/K′ is infinite only without dissipation (e = 1, μ = 0)
            assert np.isfinite(v) or (e == 1.0 and mu == 0.0)
            continue
        assert np.all(np.isfinite(v)), key
    for key in POSITIVE:
        if key in ("pPrime", "lambda_", "kappa", "nuInertial") and T == 0.0:
            assert getattr(s, key) == 0.0
            continue
        assert getattr(s, key) > 0, key
    for key in NONNEGATIVE:
        assert getattr(s, key) >= 0, key
    assert 0.0 <= s.chi <= 1.0


@given(phi=st.floats(0.005, 0.999), e=st.floats(0.05, 0.999), mu=mus)
def test_regularised_steady_shear_finite_positive(phi, e, mu):
    s = model.steady_shear(phi, e, mu, regularised=True)
    for key in ("T", "p", "tau", "eta", "delta_tau", "delta_Gamma", "g0", "M"):
        v = float(getattr(s, key))
        assert math.isfinite(v) and v > 0, key
    assert 0 < float(s.chi) <= 1


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.25, 0.5, 1.0])
def test_dense_tangent_joins_continuously(mu):
    """At φr = φc − deltaPhiReg: value and slope continuous (C¹); exact below."""
    phic = float(DEFAULT.phic(mu))
    pr = phic - DEFAULT.deltaPhiReg
    h = 1e-9
    below, above = pr - h, pr + h
    for fn in (model.g0, model.M_dense):
        lo = fn(below, mu, regularised=True)
        hi = fn(above, mu, regularised=True)
        exact = fn(below, mu)
        assert lo == exact  # unchanged below φr
        slope = float(fn(pr, mu, regularised=True) - fn(pr - 1e-7, mu)) / 1e-7
        # continuity: the jump across φr is the slope times 2h, to rounding
        assert float(hi - lo) == pytest.approx(2 * h * slope, rel=1e-3)
    gp_lo = model.g0_prime(below, mu, regularised=True)
    gp_hi = model.g0_prime(np.array([above, 0.8, 1.0]), mu, regularised=True)
    np.testing.assert_allclose(gp_hi, gp_lo, rtol=1e-5)
    # beyond φr g0 is the tangent line: its second difference vanishes
    x = np.array([pr + 0.01, pr + 0.1, 1.0])
    g = model.g0(x, mu, regularised=True)
    assert (g[1] - g[0]) / 0.09 == pytest.approx((g[2] - g[1]) / (1.0 - pr - 0.1), rel=1e-12)


@given(mu=mus, a=phis, b=phis)
def test_regularised_g0_increasing(mu, a, b):
    lo, hi = sorted((a, b))
    g_lo, g_hi = model.g0(lo, mu, regularised=True), model.g0(hi, mu, regularised=True)
    assert g_hi >= g_lo
    if hi - lo > 1e-9:
        assert g_hi > g_lo


def test_zero_shear_and_zero_temperature():
    # Table I as printed (shearCorrection none; the default's unsheared limit is tested
    # in test_model_shear_correction.py)
    # γ̇ = 0: χ = 0 (yield branch) whatever T; no inertial stress, no production
    s = model.source_terms(0.5, np.array([0.0, 1e-8, 1.0]), 0.0, 0.9, 0.5, 1e-3, 2500.0,
                           shearCorrection="none")
    np.testing.assert_array_equal(s.chi, 0.0)
    np.testing.assert_array_equal(s.Jvis, 0.0)
    np.testing.assert_array_equal(s.tau_inertial, 0.0)
    # yield viscosity uses the floor gammaDotMin; the yield stress itself is exact
    np.testing.assert_allclose(s.nuYield, s.tau_s / 2500.0 / DEFAULT.gammaDotMin, rtol=1e-14)
    # T = 0 with shear: χ = 1, no pressure, no dissipation
    s = model.source_terms(0.5, 0.0, 10.0, 0.9, 0.5, 1e-3, 2500.0, shearCorrection="none")
    assert float(s.chi) == 1.0 and float(s.p) == 0.0 and float(s.Gamma) == 0.0
    # χ(γ̇) is continuous as γ̇ → 0 at fixed T
    g = np.logspace(-12, -4, 9)
    c = model.source_terms(0.5, 1e-2, g, 0.9, 0.5, 1e-3, 2500.0, shearCorrection="none").chi
    assert np.all(np.diff(c) > 0) and c[0] < 1e-10


def test_no_dissipation_case_is_finite():
    """e = 1, μ = 0: K′ = 0, M = ∞, but K′M = J keeps δΓ finite and Γ = 0."""
    s = model.source_terms(0.3, 0.5, 2.0, 1.0, 0.0, 1e-3, 2500.0)
    assert float(s.Gamma) == 0.0
    assert np.isfinite(s.delta_Gamma) and float(s.KprimeM) == float(s.J)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("call,match", [
    (lambda: model.steady_shear(0.3, 1.2, 0.0), r"e = 1.2 .*\(0, 1\]"),
    (lambda: model.steady_shear(0.3, 0.0, 0.0), r"e = 0.0 .*\(0, 1\]"),
    (lambda: model.steady_shear(0.3, 0.9, -0.1), r"mu = -0.1 must be >= 0"),
    (lambda: model.steady_shear(0.3, 0.9, 1.5), r"mu = 1.5 is outside the table \[0.0, 1.0\]"),
    (lambda: model.steady_shear(0.62, 0.9, 0.1), r"phi = 0.62 .*phic = 0.613"),
    (lambda: model.steady_shear(0.0, 0.9, 0.1), r"phi = 0.0 .*\(0, phic"),
    (lambda: model.steady_shear(-0.1, 0.9, 0.1), r"phi = -0.1"),
    (lambda: model.steady_shear(0.3, 1.0, 0.0), r"e = 1 with mu = 0.*no steady state"),
    (lambda: model.steady_shear(0.3, 1.0, 0.2), r"e = 1 with mu = 0.2.*psi"),
    (lambda: model.steady_shear(0.3, 0.9, 0.2, gamma_dot=-1), r"gamma_dot = -1.0"),
    (lambda: model.steady_shear(0.3, 0.9, 0.2, d=0), r"d = 0.0"),
    (lambda: model.steady_shear(0.3, 0.9, 0.2, rho_s=-5), r"rho_s = -5.0"),
    (lambda: model.steady_shear(0.3, 0.9, 0.2, model="XX"), r"model = 'XX'"),
    (lambda: model.steady_shear(0.3, np.nan, 0.2), r"e = nan"),
    (lambda: model.source_terms(1.1, 0.1, 1, 0.9, 0.2, 1e-3, 2500), r"phi = 1.1 .*\[0, 1\]"),
    (lambda: model.source_terms(0.3, -0.1, 1, 0.9, 0.2, 1e-3, 2500), r"T = -0.1"),
    (lambda: model.g0(0.7, 0.0), r"phi = 0.7 .*phic = 0.636"),
    (lambda: model.psi(1.0, 0.3), r"e = 1 with mu = 0.3"),
    (lambda: model.chi(-1.0), r"I_prime = -1.0"),
])
def test_bad_input_raises_named_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_clamp_extrapolation_is_explicit():
    p = Parameters(muExtrapolation="clamp")
    s = model.steady_shear(0.3, 0.9, 1.5, p)
    t = model.steady_shear(0.3, 0.9, 1.0, p)
    assert float(s.phic) == 0.581 and float(s.etas) == 0.405
    # f(μ) and ψ still use the real μ = 1.5
    assert float(s.eeff) != float(t.eeff)
