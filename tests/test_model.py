"""The NumPy reference model against independent truths.

Closed-form limits (Chapman–Enskog, Carnahan–Starling), the paper's own recovery
statements (GD in the dilute frictionless limit), the dense scalings the model is
built to produce, and a second implementation written separately from the paper
(tests/scalar_reference.py).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import scalar_reference as ref
from mkt import model
from mkt.params import DEFAULT


# --------------------------------------------------------------- closed forms
def test_chapman_enskog_viscosity():
    """φ → 0, e → 1: GD viscosity → Chapman–Enskog (5/16)(1/d²)√(m kT/π) for hard spheres."""
    d, rho_s, T = 2e-3, 2500.0, 0.37
    m = rho_s * math.pi * d ** 3 / 6.0
    mu_ce = 5.0 / (16.0 * d ** 2) * math.sqrt(m * m * T / math.pi)   # kT/m = T per unit mass
    for phi in (1e-6, 1e-8):
        g = model.g_CS(phi)
        mu_gd = rho_s * d * math.sqrt(T) * model.J(phi, 1.0, g)
        # the φ-dependent corrections are O(φ): relative error ≲ 10 φ
        assert mu_gd == pytest.approx(mu_ce, rel=10 * phi)
    # the dynamic model's inertial viscosity tends to the same limit (μ = 0, e = 1, χ → 1)
    st = model.source_terms(1e-8, T, 1e3, 1.0, 0.0, d, rho_s)
    assert rho_s * st.nuInertial == pytest.approx(mu_ce, rel=1e-6)


def test_carnahan_starling_equation_of_state():
    phi = np.linspace(0.0, 0.7, 141)
    lhs = 1.0 + 4.0 * phi * model.g_CS(phi)
    rhs = (1 + phi + phi ** 2 - phi ** 3) / (1 - phi) ** 3
    np.testing.assert_allclose(lhs, rhs, rtol=1e-14)
    # and through H of Eq. (4) for elastic spheres: p/(ρs φ T) = 1 + 4 φ g0
    q = phi[1:]
    np.testing.assert_allclose(model.H(q, 1.0, model.g_CS(q)) / q, rhs[1:], rtol=1e-14)


def test_derivatives_against_finite_differences():
    h = 1e-6
    for mu in (0.0, 0.2, 0.5):
        phi = np.linspace(0.01, float(DEFAULT.phic(mu)) - 0.01, 50)
        fd = (model.g0(phi + h, mu) - model.g0(phi - h, mu)) / (2 * h)
        np.testing.assert_allclose(model.g0_prime(phi, mu), fd, rtol=1e-7)
    phi = np.linspace(0.01, 0.62, 60)
    fd = (model.g0_Torquato(phi + h) - model.g0_Torquato(phi - h)) / (2 * h)
    mask = np.abs(phi - 0.49) > 2 * h
    np.testing.assert_allclose(model.g0_Torquato_prime(phi)[mask], fd[mask], rtol=1e-7)
    g, gp = model.g0(phi[:40], 0.3), model.g0_prime(phi[:40], 0.3)
    Hfd = (model.H(phi[:40] + h, 0.8, model.g0(phi[:40] + h, 0.3))
           - model.H(phi[:40] - h, 0.8, model.g0(phi[:40] - h, 0.3))) / (2 * h)
    np.testing.assert_allclose(model.H_prime(phi[:40], 0.8, g, gp), Hfd, rtol=1e-7)


def test_torquato_is_continuous_and_equals_cs_below_phif():
    phi = np.linspace(0.0, 0.49, 50)
    np.testing.assert_array_equal(model.g0_Torquato(phi), model.g_CS(phi))
    a, b = model.g0_Torquato(0.49 - 1e-12), model.g0_Torquato(0.49 + 1e-12)
    assert a == pytest.approx(b, rel=1e-9)


# ------------------------------------------------- second implementation
@pytest.mark.parametrize("mu", [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0])
@pytest.mark.parametrize("e", [0.5, 0.7, 0.9, 0.99])
def test_steady_shear_matches_scalar_reference(e, mu):
    phic = float(DEFAULT.phic(mu))
    phis = [0.01, 0.1, 0.3, 0.45, 0.5, 0.55, phic - 0.01, phic - 1e-4]
    gd, d, rho = 37.0, 3e-3, 2600.0
    s = model.steady_shear(np.array(phis), e, mu, gamma_dot=gd, d=d, rho_s=rho)
    for i, phi in enumerate(phis):
        r = ref.steady(phi, e, mu, gd, d, rho)
        for key, val in r.items():
            assert getattr(s, key)[i] == pytest.approx(val, rel=1e-12, abs=0), (key, phi)


# ------------------------------------------------------------ GD recovery
def test_gd_recovery_dilute_frictionless():
    """μ = 0, φ → 0: eeff = e, ψ = 1, δτ → 1, δΓ → 1, T* = J/K (paper, Sec. IV D).

    eeff = e, ψ = 1 and T* = J/K hold exactly at μ = 0 (M's dense branch is
    negligible). δτ and δΓ approach 1 only slowly: with β ≈ J√φ, M ≈ J/K ∝ φ⁻²,
    1 − χ ≈ (I0 φ√(HM))^1.5 ∝ φ^(3/4) and δτ − 1 = (α/β − 1)(1 − χ) ∝ φ^(1/4). The
    tolerance is therefore the asymptotic slope 1/4 (±0.01) and the leading-order
    amplitude (1 %), not a fixed small number.
    """
    phi = np.logspace(-12, -6, 13)
    for e in (0.7, 0.9, 0.99):
        s = model.steady_shear(phi, e, 0.0)
        np.testing.assert_array_equal(s.eeff, e)
        np.testing.assert_array_equal(s.psi, 1.0)
        g = model.g0(phi, 0.0)
        np.testing.assert_allclose(s.T_star, model.J(phi, e, g) / model.K(phi, e, g), rtol=1e-15)
        gd = model.steady_shear(phi, e, 0.0, model="GD", radial="ChialvoSundaresan")
        np.testing.assert_allclose(s.T_star, gd.T_star, rtol=1e-15)
        np.testing.assert_allclose(s.p_star, gd.p_star, rtol=1e-15)
        for key in ("delta_tau", "delta_Gamma"):
            dev = getattr(s, key) - 1.0
            assert np.all(dev > 0)
            slope = np.polyfit(np.log(phi), np.log(dev), 1)[0]
            assert slope == pytest.approx(0.25, abs=0.01), key
            # leading-order amplitude: α I0^1.5 J0^(-1/4) c^(-3/4) φ^(1/4), with
            # J0 = (5√π/96)/[1 − (1−e)²/4 − (5/24)(1−e²)] and c = (12/√π)(1 − e²)
            J0 = 5 * math.sqrt(math.pi) / 96 / (1 - (1 - e) ** 2 / 4 - 5 / 24 * (1 - e * e))
            c = 12 / math.sqrt(math.pi) * (1 - e * e)
            lead = 0.36 * 0.2 ** 1.5 * J0 ** -0.25 * c ** -0.75 * phi[0] ** 0.25
            assert dev[0] == pytest.approx(lead, rel=1e-2), key
        # stress ratio → GD's √(JK)/H at the same rate
        assert s.eta[0] == pytest.approx(gd.eta[0], rel=1e-2)


# --------------------------------------------------------- dense scalings
@pytest.mark.parametrize("mu", [0.0, 0.1, 0.5, 1.0])
@pytest.mark.parametrize("e", [0.7, 0.9])
def test_dense_scalings(e, mu):
    phic = float(DEFAULT.phic(mu))
    s_dist = np.logspace(-9, -7, 5)
    s = model.steady_shear(phic - s_dist, e, mu)
    x = np.log(s_dist)
    slope = lambda y: np.polyfit(x, np.log(y), 1)[0]  # noqa: E731
    assert slope(s.T_star) == pytest.approx(-0.5, abs=1e-6)
    assert slope(s.g0) == pytest.approx(-1.5, abs=1e-3)
    assert slope(s.p_star) == pytest.approx(-2.0, abs=1e-3)
    # η → ηs(μ) with η − ηs ∝ (φc − φ)
    etas = float(DEFAULT.etas(mu))
    np.testing.assert_allclose(s.eta, etas, rtol=1e-3)
    assert slope(np.abs(s.eta - etas)) == pytest.approx(1.0, abs=0.05)


# -------------------------------------------------------------- GD itself
def test_gd_steady_shear_identities():
    phi = np.linspace(0.05, 0.6, 40)
    for e in (0.7, 0.9):
        s = model.steady_shear(phi, e, 0.0, model="GD", gamma_dot=3.0, d=0.01, rho_s=1000.0)
        # Eqs. (15)-(18) are mutually consistent: τ = η p, Γ = γ̇ τ at T
        np.testing.assert_allclose(s.tau / s.p, s.eta, rtol=1e-14)
        gamma = 1000.0 / 0.01 * s.K * s.T ** 1.5
        np.testing.assert_allclose(gamma, 3.0 * s.tau, rtol=1e-13)
        np.testing.assert_allclose(s.tau_star, np.sqrt(s.J ** 3 / s.K), rtol=1e-13)


def test_gd_with_carnahan_starling_matches_platform_numbers():
    """Published/measured reference (platform notes): μ = 0, e = 0.9, φ = 0.3, GD with
    Carnahan–Starling g0 gives T* = 1.23, p* = 1.42, τ/p = 0.278 (3 significant digits)."""
    s = model.steady_shear(0.3, 0.9, 0.0, model="GD", radial="CarnahanStarling")
    assert float(s.T_star) == pytest.approx(1.23, abs=0.005)
    assert float(s.p_star) == pytest.approx(1.42, abs=0.01)
    assert float(s.eta) == pytest.approx(0.278, abs=0.0005)


def test_broadcasting():
    phi = np.linspace(0.1, 0.5, 5)[:, None, None]
    e = np.array([0.7, 0.9])[None, :, None]
    mu = np.array([0.0, 0.3, 0.5])[None, None, :]
    s = model.steady_shear(phi, e, mu, gamma_dot=2.0)
    assert s.T.shape == (5, 2, 3)
    one = model.steady_shear(0.3, 0.9, 0.3, gamma_dot=2.0)
    assert s.T[2, 1, 1] == pytest.approx(float(one.T), rel=1e-15)
    st = model.source_terms(phi, 0.1, 3.0, e, mu, np.array([1e-3, 2e-3])[None, :, None], 2500)
    assert st.Gamma.shape == (5, 2, 3)


def test_chain_length_is_one_in_dilute_frictionless_limit():
    s = model.steady_shear(1e-10, 0.9, 0.0)
    assert float(s.chain_length) == pytest.approx(1.0, abs=2e-3)
    # and grows towards φc
    s = model.steady_shear(np.array([0.3, 0.5, 0.6, 0.63]), 0.9, 0.0)
    assert np.all(np.diff(s.chain_length) > 0)
