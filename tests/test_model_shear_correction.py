"""shearCorrection shearRatio (beyond the paper, docs/model.md "Unsheared states").

Checks against independent truths: Table I itself in steady simple shear (where the
option must change nothing), Garzó–Dufty's dissipation with eeff and Torquato's g0
written out here in an unsheared gas, and the stated properties of the weight w(r).
"""
from __future__ import annotations

import numpy as np
import pytest

from mkt import model
from mkt.params import DEFAULT

SQRT_PI = np.sqrt(np.pi)
NODES = list(DEFAULT.muTable)


def _steady_state(phi, e, mu, gamma_dot=3.0, d=2e-3):
    ss = model.steady_shear(phi, e, mu)
    return ss, ss.T_star * (gamma_dot * d) ** 2, gamma_dot, d


@pytest.mark.parametrize("mu", NODES)
@pytest.mark.parametrize("e", [0.6, 0.7, 0.8, 0.9, 0.99])
def test_steady_shear_is_table_I(e, mu):
    """r = 1 in steady simple shear: every closure equals Table I to 1e-12."""
    phi = np.linspace(0.01, DEFAULT.phic(mu) - 0.02, 60)
    ss, T, gd, d = _steady_state(phi, e, mu)
    a = model.source_terms(phi, T, gd, e, mu, d, 2500.0, shearCorrection="none")
    b = model.source_terms(phi, T, gd, e, mu, d, 2500.0, shearCorrection="shearRatio")
    for name, va in a.as_dict().items():
        vb = getattr(b, name)
        np.testing.assert_allclose(vb, va, rtol=1e-12, atol=0, err_msg=name)
    # and the steady-shear predictions of the paper (Eqs. 29, 42)
    np.testing.assert_allclose(b.tau / b.p, ss.eta, rtol=1e-12)
    np.testing.assert_allclose(b.Gamma, b.Jvis, rtol=1e-12)


@pytest.mark.parametrize("mu", NODES)
def test_steady_shear_function_with_shear_ratio_is_table_I(mu):
    """``steady_shear(..., shearCorrection="shearRatio")`` equals Table I to 1e-12 over
    φ < φc − 0.02, e 0.6–0.99 (regularised or not: the weight is checked at the state)."""
    phi = np.linspace(0.01, DEFAULT.phic(mu) - 0.02, 60)[:, None]
    e = np.array([0.6, 0.7, 0.8, 0.9, 0.99])[None, :]
    for reg in (False, True):
        a = model.steady_shear(phi, e, mu, gamma_dot=7.0, d=1e-3, rho_s=2500.0,
                               regularised=reg, shearCorrection="none")
        b = model.steady_shear(phi, e, mu, gamma_dot=7.0, d=1e-3, rho_s=2500.0,
                               regularised=reg, shearCorrection="shearRatio")
        for name, va in a.as_dict().items():
            np.testing.assert_allclose(getattr(b, name), va, rtol=1e-12, atol=0,
                                       err_msg=name)
    with pytest.raises(ValueError, match="shearCorrection = 'TableI' must be one of"):
        model.steady_shear(0.3, 0.9, 0.5, shearCorrection="TableI")


@pytest.mark.parametrize("shearCorrection", ["none", "shearRatio"])   # spin: test_model_spin_closure
@pytest.mark.parametrize("mu", [0.0, 0.1, 0.5, 1.0])
def test_steady_state_of_the_source_terms_is_unique(mu, shearCorrection):
    """The fixed point Jvis = Γ of the dynamic source terms at given φ, γ̇ is unique over
    T/T_ss in [1e-2, 1e2] and is Table I's steady state T_ss = M(γ̇d)², with or without
    the option (so the option adds no second, unsheared-looking steady state)."""
    gd, d = 100.0, 1e-3
    x = np.logspace(-2, 2, 2000) * 1.000731          # never exactly T_ss
    for e in (0.6, 0.8, 0.9, 0.99):
        for phi in np.linspace(0.01, DEFAULT.phic(mu) - 0.02, 25):
            Tss = model.steady_shear(phi, e, mu, gamma_dot=gd, d=d).T
            st = model.source_terms(phi, Tss * x, gd, e, mu, d, 2500.0,
                                    shearCorrection=shearCorrection)
            f = st.Jvis - st.Gamma
            cross = np.nonzero(np.sign(f[1:]) != np.sign(f[:-1]))[0]
            assert len(cross) == 1, (e, phi, len(cross))
            assert x[cross[0]] < 1.0 < x[cross[0] + 1], (e, phi)   # the root is T_ss


def _gd_torquato_dissipation(phi, T, e, mu, d, rho_s):
    """Γ of Garzó–Dufty with eeff and Torquato's g0 (φf = 0.49, φc(μ)), written out."""
    phic = DEFAULT.phic(mu)
    gcs = lambda x: (1 - x / 2) / (1 - x) ** 3   # noqa: E731  Carnahan–Starling
    g = np.where(phi <= 0.49, gcs(phi), gcs(0.49) * (phic - 0.49) / (phic - phi))
    ef = e - 1.5 * mu * np.exp(-3 * mu)
    return (rho_s / d) * (12 / SQRT_PI) * phi ** 2 * g * (1 - ef ** 2) * T ** 1.5


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.5])
@pytest.mark.parametrize("e", [0.7, 0.9])
def test_unsheared_gas_is_garzo_dufty_with_eeff(e, mu):
    phi = np.array([0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55])
    T, d, rho = 0.04, 1e-3, 2500.0
    s = model.source_terms(phi, T, 0.0, e, mu, d, rho, shearCorrection="shearRatio")
    np.testing.assert_array_equal(s.delta_Gamma, 1.0)
    np.testing.assert_allclose(s.Gamma, _gd_torquato_dissipation(phi, T, e, mu, d, rho),
                               rtol=1e-12)
    # no yield stress in a dilute unsheared gas: tau_s/p -> 0 as phi -> 0
    ratio = s.tau_s / s.p
    assert ratio[0] < 1e-4 and np.all(np.diff(ratio) > 0)
    # negative control: Table I treats the same gas as quasi-static
    t1 = model.source_terms(phi, T, 0.0, e, mu, d, rho, shearCorrection="none")
    assert np.all(t1.chi == 0.0) and t1.delta_Gamma[1] > 10
    np.testing.assert_allclose(t1.tau_s / t1.p, t1.etas)


def test_weight_properties():
    r = np.linspace(0, 3, 3001)
    w = model.shear_ratio_weight(r)
    assert w[0] == 0.0 and np.all(w[r >= 1] == 1.0) and np.all(np.diff(w) >= 0)
    np.testing.assert_allclose(model.shear_ratio_weight(1e-4) / 1e-8, 2.0, rtol=1e-6)
    h = 1e-6   # C1 at r = 1: one-sided slope below 1 tends to 0
    assert (1.0 - model.shear_ratio_weight(1 - h)) / h < 1e-5
    with pytest.raises(ValueError, match="r"):
        model.shear_ratio_weight(-1.0)


def test_partially_sheared_states_are_between_the_limits():
    """0 < r < 1: the dissipation lies between GD-eeff-Torquato (r = 0) and Table I."""
    phi, e, mu, d = 0.3, 0.8, 0.3, 1e-3
    ss, T, _, _ = _steady_state(phi, e, mu, d=d)
    gd_ss = np.sqrt(T / ss.T_star) / d
    r = np.array([0.0, 0.25, 0.5, 0.75, 0.999999, 1.0, 2.0])
    s = model.source_terms(phi, T, r * gd_ss, e, mu, d, 2500.0, shearCorrection="shearRatio")
    t1 = model.source_terms(phi, T, r * gd_ss, e, mu, d, 2500.0, shearCorrection="none")
    assert np.all(np.diff(s.Gamma[:6]) > 0)
    np.testing.assert_allclose(s.Gamma[0], _gd_torquato_dissipation(phi, T, e, mu, d, 2500.0))
    np.testing.assert_allclose(s.Gamma[5:], t1.Gamma[5:], rtol=1e-12)
    np.testing.assert_allclose(s.Gamma[4], s.Gamma[5], rtol=1e-9)   # continuous at r = 1


def test_limits_are_finite():
    s = model.source_terms([0.0, 0.3, 0.7, 1.0], [0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0],
                           0.9, 0.5, 1e-3, 2500.0, shearCorrection="shearRatio")
    for name, v in s.as_dict().items():
        assert np.all(np.isfinite(v)), name
    el = model.source_terms(0.3, 1.0, [0.0, 1.0], 1.0, 0.0, 1e-3, 2500.0,
                            shearCorrection="shearRatio")
    np.testing.assert_array_equal(el.Gamma, 0.0)


def test_bad_value_is_refused():
    with pytest.raises(ValueError, match="shearCorrection = .tableI. must be one of none, shearRatio, shearRatioRoughSpheres"):
        model.source_terms(0.3, 1.0, 1.0, 0.9, 0.5, 1e-3, 2500.0, shearCorrection="tableI")


def test_shear_ratio_function():
    """mkt.model.shear_ratio: 1 in steady simple shear (Eq. 29), 0 without shear,
    1/√7 at seven times the steady-shear T, and its weight in closed form."""
    phi = np.linspace(0.05, 0.55, 11)
    ss, T, gd, d = _steady_state(phi, 0.8, 0.3)
    np.testing.assert_allclose(model.shear_ratio(phi, T, gd, 0.8, 0.3, d), 1.0, rtol=1e-14)
    assert np.all(model.shear_ratio(phi, T, 0.0, 0.8, 0.3, d) == 0.0)
    T2 = 7.0 * T                                   # hotter than steady shear: r = 1/sqrt(7)
    r = model.shear_ratio(phi, T2, gd, 0.8, 0.3, d)
    np.testing.assert_allclose(r, 7.0 ** -0.5, rtol=1e-13)
    # w = 1 − (1 − r²)² = 1 − (6/7)² = 13/49 in closed form
    np.testing.assert_allclose(model.shear_ratio_weight(r), 13.0 / 49.0, rtol=1e-13)
    with pytest.raises(ValueError, match="gamma_dot"):
        model.shear_ratio(0.3, 1.0, -1.0, 0.8, 0.3, 1e-3)
