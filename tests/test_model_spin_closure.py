"""shearCorrection shearRatioRoughSpheres (beyond the paper; docs/model.md "Unsheared
states with spin"), the NumPy reference (the C++ library against it: tests/test_verify.py,
tests/test_validation_cooling.py, tests/test_cpp_spin_bed.py).

Independent truths: Table I itself in steady simple shear (where the option must change
nothing, for any rotational temperature), Garzó–Dufty's dissipation with the real e and
Torquato's g0 written out here times the two-temperature factors a_T, a_R of
:mod:`mkt.rough_spheres` in an unsheared gas, the smooth-sphere limit (μ = 0: the option
is shearRatio), and the two-temperature theory's own ODE (a second implementation of the
cooling the closure's source terms give).
"""
from __future__ import annotations

import numpy as np
import pytest

from mkt import model
from mkt.params import DEFAULT
from mkt.rough_spheres import FrictionalGas, gas, rotation_table
from mkt.validation import cooling

SPIN = "shearRatioRoughSpheres"
SQRT_PI = np.sqrt(np.pi)


def _spin(phi, T, gd, e, mu, d, rho, Theta_r):
    return model.source_terms(phi, T, gd, e, mu, d, rho, shearCorrection=SPIN,
                              Theta_r=Theta_r, rotation=rotation_table(e, mu))


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.5, 1.0])
@pytest.mark.parametrize("e", [0.6, 0.7, 0.9, 0.99])
def test_steady_shear_is_table_I_whatever_the_spin(e, mu):
    """r = 1: every closure equals Table I exactly, at any Θ_r/Θ (0 to 30)."""
    phi = np.linspace(0.01, DEFAULT.phic(mu) - 0.02, 40)
    gd, d = 3.0, 2e-3
    T = model.steady_shear(phi, e, mu).T_star * (gd * d) ** 2
    a = model.source_terms(phi, T, gd, e, mu, d, 2500.0, shearCorrection="none")
    for ratio in (0.0, 0.37, 1.0, 4.2, 30.0):
        b = _spin(phi, T, gd, e, mu, d, 2500.0, ratio * T)
        for name, va in a.as_dict().items():
            if name not in ("Gamma_r", "Gamma_rCoeff"):          # Θ_r's own terms
                np.testing.assert_allclose(getattr(b, name), va, rtol=1e-12, atol=0,
                                           err_msg=f"{name} at Theta_r/T = {ratio}")
    ss = model.steady_shear(phi, e, mu, gamma_dot=gd, d=d, shearCorrection=SPIN)
    np.testing.assert_array_equal(ss.T, model.steady_shear(phi, e, mu, gamma_dot=gd, d=d,
                                                           shearCorrection="none").T)


def _gd_torquato(phi, T, e, mu, d, rho):
    """(ρs/d) K(e) T^(3/2) with Torquato's g0 (φf = 0.49, φc(μ)) and the real e."""
    phic = DEFAULT.phic(mu)
    gcs = lambda x: (1 - x / 2) / (1 - x) ** 3   # noqa: E731  Carnahan–Starling
    g = np.where(phi <= 0.49, gcs(phi), gcs(0.49) * (phic - 0.49) / (phic - phi))
    return (rho / d) * (12 / SQRT_PI) * phi ** 2 * g * (1 - e ** 2) * T ** 1.5


@pytest.mark.parametrize("mu", [0.1, 0.5])
@pytest.mark.parametrize("e", [0.7, 0.9])
def test_unsheared_gas_is_the_two_temperature_theory(e, mu):
    phi = np.array([0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55])
    T, d, rho = 0.04, 1e-3, 2500.0
    g = gas(e, mu)
    for ratio in (0.2, 0.9, 3.0):
        s = _spin(phi, T, 0.0, e, mu, d, rho, ratio * T)
        aT, aR = g.factors(ratio)          # the quadrature itself, not the table
        ref = _gd_torquato(phi, T, e, mu, d, rho)
        # the table is linear in ρ between nodes 6 % apart: 1e-3 of the factor (a_T
        # crosses zero near ρ = 3 at e = 0.9, μ = 0.5, so not relative to it)
        np.testing.assert_allclose(s.Gamma / ref, aT[0], rtol=1e-3, atol=1e-3)
        np.testing.assert_allclose(s.Gamma_r / ref, aR[0], rtol=1e-3, atol=1e-3)
        # negative control: shearRatio (eeff, δΓ = 1) is a different dissipation here
        sr = model.source_terms(phi, T, 0.0, e, mu, d, rho, shearCorrection="shearRatio")
        assert np.min(np.abs(sr.Gamma / s.Gamma - 1)) > 0.02
    # and everything but the dissipation is shearRatio's
    sr = model.source_terms(phi, T, 0.0, e, mu, d, rho, shearCorrection="shearRatio")
    for name in ("p", "pPrime", "tau", "kappa", "g0", "chi", "nuYield"):
        np.testing.assert_array_equal(getattr(s, name), getattr(sr, name), err_msg=name)


def test_smooth_spheres_are_shear_ratio():
    """μ = 0: a_T = 1 and a_R = 0 exactly, eeff = e, so the option is shearRatio at every
    shear ratio, and spin is neither lost nor gained."""
    phi, e, mu, d = 0.3, 0.8, 0.0, 1e-3
    T = 0.02
    gd = np.array([0.0, 1.0, 10.0, 100.0, 1e4])
    s = _spin(phi, T, gd, e, mu, d, 2500.0, 0.7 * T)
    sr = model.source_terms(phi, T, gd, e, mu, d, 2500.0, shearCorrection="shearRatio")
    np.testing.assert_allclose(s.Gamma, sr.Gamma, rtol=1e-14)
    np.testing.assert_array_equal(s.Gamma_r, 0.0)


def test_partially_sheared_dissipation_is_between_the_limits():
    phi, e, mu, d = 0.3, 0.8, 0.3, 1e-3
    ss = model.steady_shear(phi, e, mu)
    T = ss.T_star * (1.0 * d) ** 2
    gd_ss = np.sqrt(T / ss.T_star) / d
    r = np.array([0.0, 0.25, 0.5, 0.75, 0.999999, 1.0, 2.0])
    s = _spin(phi, T, r * gd_ss, e, mu, d, 2500.0, 1.0 * T)
    lo, hi = s.Gamma[0], s.Gamma[5]
    assert np.all((s.Gamma[1:5] - lo) * (s.Gamma[1:5] - hi) <= 0)   # between the limits
    np.testing.assert_allclose(s.Gamma[4], s.Gamma[5], rtol=1e-9)    # continuous at r = 1


def test_closure_cooling_is_the_two_temperature_ode():
    """The closure's cooling through source_terms (cooling.closure_cooling) against the
    two-temperature theory's own integration (FrictionalGas.cooling) with Torquato's GD
    rate: the same equations, integrated by two codes. At rtol 1e-10: the campaign's
    SPIN_RTOL 1e-8 is 8e-6 off at φ 0.5 (scipy 1.17), too close to the 2e-5 compared."""
    e, mu, rho0, win = 0.7, 0.1, 1.0, ((1.2, 3.5),)
    for phi in (0.1, 0.5):
        s, r0, r1 = cooling.closure_cooling(phi, e, mu, rho0, win, rtol=1e-10)[0]
        s_gd = float(_gd_torquato(phi, 1.0, e, mu, 1.0, 1.0)) / (3 * phi)
        s2, q0, q1 = gas(e, mu).cooling(rho0, win[0], s_gd)
        assert s == pytest.approx(s2, rel=2e-5) and r1 == pytest.approx(q1, rel=2e-5)
        assert r0 == pytest.approx(q0, rel=2e-5)
    # negative control: with the Carnahan–Starling rate (what roughSpheres uses) φ = 0.5
    # cools measurably slower than the closure (Torquato's g0 is larger above φf)
    s_cs = cooling.s_star("GD", 0.5, e, mu)
    assert gas(e, mu).cooling(rho0, win[0], s_cs)[0] < 0.98 * s


def test_defaults_are_the_pairs_table_and_the_spin_balance():
    """Theta_r None is ρ0 T with a_R(ρ0) = 0 (Γ_r = 0 there), rotation None the pair's
    table; several pairs at once are each their own; a given Θ_r = T differs (control)."""
    phi = np.array([0.05, 0.2, 0.4, 0.55])
    T, gd = np.array([1e-3, 0.01, 0.1, 1.0]), np.zeros(4)
    for e, mu in ((0.9, 0.5), (0.7, 0.1)):
        tab = rotation_table(e, mu)
        rho0 = tab.root_R
        a_T, a_R = tab.factors(rho0)
        assert abs(float(a_R)) < 1e-12 * float(a_T)     # the root of the table
        d = model.source_terms(phi, T, gd, e, mu, 1e-3, 2500.0)
        g = model.source_terms(phi, T, gd, e, mu, 1e-3, 2500.0, shearCorrection=SPIN,
                               Theta_r=rho0 * T, rotation=tab)
        np.testing.assert_allclose(d.gammaCoeff, g.gammaCoeff, rtol=1e-13, atol=0)
        # (ρ0 T)/T and ρ0 differ by round-off, where Γ_r crosses 0
        assert np.all(np.abs(d.Gamma_r) <= 1e-10 * d.Gamma)
        assert np.all(np.abs(g.Gamma_r) <= 1e-10 * g.Gamma)
        eq = model.source_terms(phi, T, gd, e, mu, 1e-3, 2500.0, Theta_r=T)
        assert np.all(np.abs(eq.Gamma / d.Gamma - 1.0) > 1e-3)   # control: Θ_r = T
    both = model.source_terms(np.r_[0.3, 0.3], 0.01, 0.0, np.r_[0.9, 0.7], np.r_[0.5, 0.1],
                              1e-3, 2500.0)
    for k, (e, mu) in enumerate(((0.9, 0.5), (0.7, 0.1))):
        one = model.source_terms(0.3, 0.01, 0.0, e, mu, 1e-3, 2500.0)
        assert both.gammaCoeff[k] == one.gammaCoeff and both.Gamma_r[k] == one.Gamma_r
    # without friction the table is a_T = 1, a_R = 0 at every ratio (e = 1 included, where
    # the quadrature's normalisation 1 − e² is 0), so the default is shearRatio there
    for e in (0.7, 1.0):
        t0 = rotation_table(e, 0.0)
        assert np.all(t0.a_T == 1.0) and np.all(t0.a_R == 0.0) and t0.root_R is None
        a = model.source_terms(phi, T, gd, e, 0.0, 1e-3, 2500.0)
        b = model.source_terms(phi, T, gd, e, 0.0, 1e-3, 2500.0, shearCorrection="shearRatio")
        np.testing.assert_array_equal(a.gammaCoeff, b.gammaCoeff)
    # very weak friction: a_R > 0 over the whole table (spin always lost), so Θ_r decays
    # to the table's first node, below which the factors are constant
    weak = rotation_table(0.5, 1e-4)
    assert np.all(weak.a_R > 0) and weak.steady_rho == weak.rho[0]
    w1 = model.source_terms(0.3, 0.01, 0.0, 0.5, 1e-4, 1e-3, 2500.0)
    w2 = model.source_terms(0.3, 0.01, 0.0, 0.5, 1e-4, 1e-3, 2500.0, Theta_r=1e-9)
    assert w1.gammaCoeff == w2.gammaCoeff and np.isfinite(w1.gammaCoeff)
    np.testing.assert_allclose(rotation_table(0.7, 0.0).a_T,
                               gas(0.7, 0.0).factors(rotation_table(0.7, 0.0).rho)[0],
                               rtol=0, atol=1e-15)


def test_steady_rho_of_each_sign_pattern():
    """steady_rho on hand-made tables (independent of the quadrature): the linear root
    where a_R rises through 0, the first node where a_R > 0 throughout, the last where
    a_R < 0 throughout, 1 where a_R is 0, and a ValueError naming the pair where a_R only
    falls through 0 (no stable balance)."""
    from mkt.rough_spheres import RotationTable
    rho, one = np.array([0.5, 1.0, 2.0]), np.ones(3)

    def tab(a_R):
        return RotationTable(0.8, 0.3, 0.3, rho, one, np.asarray(a_R, dtype=float))

    rising = tab([-1.0, 1.0, 2.0])
    assert rising.root_R == 0.75 == rising.steady_rho
    assert tab([1.0, 2.0, 3.0]).steady_rho == 0.5 and tab([1.0, 2.0, 3.0]).root_R is None
    assert tab([-3.0, -2.0, -1.0]).steady_rho == 2.0
    assert tab([0.0, 0.0, 0.0]).steady_rho == 1.0
    falling = tab([1.0, -1.0, -2.0])
    assert falling.root_R is None
    with pytest.raises(ValueError, match=r"e = 0\.8, mu = 0\.3.*no stable spin balance"):
        falling.steady_rho
    np.testing.assert_array_equal(falling.segment(np.array([0.1, 0.5, 1.5, 2.0, 9.0, np.nan])),
                                  [0, 0, 1, 1, 1, 1])


def test_bad_input_is_refused_by_name():
    tab = rotation_table(0.9, 0.5)
    args = (0.3, 1.0, 0.0, 0.9, 0.5, 1e-3, 2500.0)
    with pytest.raises(ValueError, match="rotation = 'table' must be"):
        model.source_terms(*args, shearCorrection=SPIN, Theta_r=1.0, rotation="table")
    with pytest.raises(ValueError, match="Theta_r"):
        model.source_terms(*args, shearCorrection=SPIN, Theta_r=-1.0, rotation=tab)
    with pytest.raises(ValueError, match="mu = 0.3 differs from the rotation table's mu = 0.5"):
        model.source_terms(0.3, 1.0, 0.0, 0.9, 0.3, 1e-3, 2500.0, shearCorrection=SPIN,
                           Theta_r=1.0, rotation=tab)
    with pytest.raises(ValueError, match="e = 0.7 differs"):
        model.source_terms(0.3, 1.0, 0.0, 0.7, 0.5, 1e-3, 2500.0, shearCorrection=SPIN,
                           Theta_r=1.0, rotation=tab)
    with pytest.raises(ValueError, match="rho = T_r/T must be finite"):
        tab.factors(-1.0)
    # the steady-shear check through the RAS model refuses an unknown value by name
    from mkt.verify.steady import verify_steady_shear
    with pytest.raises(ValueError, match="shearCorrection = 'spin' must be one of none, "
                                         "shearRatio, shearRatioRoughSpheres in the steady"):
        verify_steady_shear(shearCorrection="spin")
    # the table is the two-temperature theory's own (ODE and closure read the same one)
    g = gas(0.9, 0.5)
    np.testing.assert_array_equal(tab.a_T, g._table[1])
    assert isinstance(g, FrictionalGas)


@pytest.mark.parametrize("ratio", [0.3, 1.0, 3.0])
@pytest.mark.parametrize("mu", [0.1, 0.5])
def test_steady_state_of_the_source_terms_is_unique(mu, ratio):
    """As for shearRatio (tests/test_model_shear_correction.py): at given φ, γ̇ and a
    fixed Θ_r/Θ the fixed point Jvis = Γ is unique over T/T_ss in [1e-2, 1e2] and is
    Table I's steady state (the option adds no second steady shear state)."""
    gd, d = 100.0, 1e-3
    x = np.logspace(-2, 2, 2000) * 1.000731          # never exactly T_ss
    for e in (0.7, 0.9):
        for phi in np.linspace(0.01, DEFAULT.phic(mu) - 0.02, 15):
            Tss = model.steady_shear(phi, e, mu, gamma_dot=gd, d=d).T
            st = _spin(phi, Tss * x, gd, e, mu, d, 2500.0, ratio * Tss * x)
            f = st.Jvis - st.Gamma
            cross = np.nonzero(np.sign(f[1:]) != np.sign(f[:-1]))[0]
            assert len(cross) == 1, (e, phi, len(cross))
            assert x[cross[0]] < 1.0 < x[cross[0] + 1], (e, phi)


def test_theta_r_coefficient_is_the_slope_or_the_secant_to_the_balance():
    """Gamma_rCoeff (the Θ_r equation's implicit coefficient) is ≥ the secant
    Γ_r/(Θ_r − ρ0 T) to the spin balance and ≥ the table's slope term, and equals one of
    them; the slope is the interpolation's derivative inside a segment (central difference)
    and the end segment's outside; 0 without the option."""
    tab = rotation_table(0.9, 0.5)
    rho0 = tab.root_R
    r = np.array([0.0, 1e-4, 0.05, 0.3, rho0, 0.8, 3.0, 40.0, 2e3])
    inside = (r > tab.rho[0]) & (r < tab.rho[-1])
    h = 1e-9 * r[inside]
    fd = (tab.factors(r[inside] + h)[1] - tab.factors(r[inside] - h)[1]) / (2 * h)
    np.testing.assert_allclose(tab.slope_R(r[inside]), fd, rtol=1e-5)
    s_end = tab.slope_R(np.array([0.0, 5e3]))
    assert s_end[0] == (tab.a_R[1] - tab.a_R[0]) / (tab.rho[1] - tab.rho[0])
    assert s_end[1] == (tab.a_R[-1] - tab.a_R[-2]) / (tab.rho[-1] - tab.rho[-2])
    T = 0.01
    st = model.source_terms(np.full(r.size, 0.3), T, 0.0, 0.9, 0.5, 1e-3, 2500.0,
                            Theta_r=r * T)
    c = st.Gamma_rCoeff
    assert np.all(c > 0)
    K = 2500.0 / 1e-3 * model.K(0.3, 0.9, st.g0) * np.sqrt(T)   # (ρs/d) K(e) √T
    slope_term = K * tab.slope_R(r)
    off = r != rho0
    secant = st.Gamma_r[off] / (r[off] * T - rho0 * T)
    assert np.all(c >= slope_term * (1 - 1e-12))
    assert np.all(c[off] >= secant * (1 - 1e-12))
    assert np.all(np.isclose(c[off], np.maximum(slope_term[off], secant), rtol=1e-12))
    # negative control: the slope alone is below the secant somewhere (the end segment
    # below the table, where a_R is constant)
    assert np.any(slope_term[off] < 0.99 * secant)
    assert np.all(model.source_terms(0.3, T, 0.0, 0.9, 0.5, 1e-3, 2500.0,
                                     shearCorrection="shearRatio").Gamma_rCoeff == 0.0)
