"""The dynamic model's per-cell source terms against its steady state.

With δτ and δΓ as implemented, the energy balance γ̇ τinertial = Γ must hold at
T = M(γ̇d)², and τ/p must equal Eq. (42), to round-off, over a grid of φ, e and μ.
The paper's printed Eq. (51) is checked against the same requirement.
"""
from __future__ import annotations

import numpy as np
import pytest

from mkt import model
from mkt.params import DEFAULT

E = np.array([0.5, 0.7, 0.9, 0.99])
MU = np.array([0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.0])


def _grid():
    phis, es, mus = [], [], []
    for mu in MU:
        phic = float(DEFAULT.phic(mu))
        # up to φc − deltaPhiReg (exact model) ...
        phi = np.concatenate([np.linspace(0.005, phic - 0.01, 40),
                              phic - np.logspace(-2, -3, 5)])
        for e in E:
            phis.append(phi)
            es.append(np.full_like(phi, e))
            mus.append(np.full_like(phi, mu))
    return np.concatenate(phis), np.concatenate(es), np.concatenate(mus)


@pytest.mark.parametrize("gd,d,rho", [(1.0, 1.0, 1.0), (50.0, 2e-4, 2500.0), (0.3, 5e-3, 900.0)])
def test_energy_balance_and_stress_ratio_at_steady_state(gd, d, rho):
    phi, e, mu = _grid()
    ss = model.steady_shear(phi, e, mu, gamma_dot=gd, d=d, rho_s=rho)
    st = model.source_terms(phi, ss.T, gd, e, mu, d, rho)
    # production equals dissipation at T = M (γ̇d)²
    np.testing.assert_allclose(st.Jvis, st.Gamma, rtol=1e-13)
    # the stress ratio is Eq. (42) and the per-cell stress matches the steady one
    np.testing.assert_allclose(st.tau / st.p, ss.eta, rtol=1e-13)
    np.testing.assert_allclose(st.p, ss.p, rtol=1e-14)
    np.testing.assert_allclose(st.chi, ss.chi, rtol=1e-12)
    np.testing.assert_allclose(st.Iprime, ss.Iprime, rtol=1e-13)
    np.testing.assert_allclose(st.delta_Gamma, ss.delta_Gamma, rtol=1e-13)


def test_steady_state_is_the_unique_root_of_the_energy_balance():
    """Γ − Jvis < 0 below T = M(γ̇d)² and > 0 above: the steady state is stable."""
    phi, e, mu = _grid()
    ss = model.steady_shear(phi, e, mu)
    for factor in (1e-3, 0.5, 0.99):
        st = model.source_terms(phi, ss.T * factor, 1.0, e, mu, 1.0, 1.0)
        assert np.all(st.Gamma < st.Jvis)
    for factor in (1.01, 2.0, 1e3):
        st = model.source_terms(phi, ss.T * factor, 1.0, e, mu, 1.0, 1.0)
        assert np.all(st.Gamma > st.Jvis)


def test_printed_eq51_violates_the_requirement_by_the_factor_phi():
    """The printed Eq. (51), δΓ = (β√H/(K′M)) δτ, gives Γ/Jvis = φ at steady state.

    Recorded in docs/model.md: the paper's own requirement (and its statement that
    L/d = 1/δΓ = 1 in the dilute frictionless limit) needs δΓ = β√H δτ/(φ K′M).
    """
    phi, e, mu = _grid()
    ss = model.steady_shear(phi, e, mu)
    printed = ss.beta * np.sqrt(ss.H) / (ss.Kprime * ss.M) * ss.delta_tau
    gamma_printed = ss.Kprime * ss.T ** 1.5 * printed          # ρs = d = 1
    jvis = ss.tau_inertial * 1.0
    np.testing.assert_allclose(gamma_printed / jvis, phi, rtol=1e-12)
    # the corrected form gives δΓ → 1 in the dilute frictionless limit, the printed → φ
    s = model.steady_shear(1e-10, 0.9, 0.0)
    assert float(s.delta_Gamma) == pytest.approx(1.0, abs=2e-3)


def test_only_the_inertial_stress_produces_energy():
    """Eq. (47): Jvis = τinertial γ̇ and τ = τs + τinertial, τs = ηs χs p (Eq. 45)."""
    st = model.source_terms(np.linspace(0.1, 0.58, 30), 0.02, 5.0, 0.8, 0.5, 1e-3, 2500.0)
    np.testing.assert_allclose(st.Jvis, st.tau_inertial * 5.0, rtol=1e-15)
    np.testing.assert_allclose(st.tau, st.tau_s + st.tau_inertial, rtol=1e-15)
    np.testing.assert_allclose(st.tau_s, 0.382 * (1 - st.chi) * st.p, rtol=1e-14)
    # stresses are ρs ν γ̇ (OpenFOAM convention)
    np.testing.assert_allclose(st.tau_inertial, 2500.0 * st.nuInertial * 5.0, rtol=1e-14)
    np.testing.assert_allclose(st.tau_s, 2500.0 * st.nuYield * 5.0, rtol=1e-14)


def test_equilibrium_temperature_matches_gd_for_frictionless_dilute():
    """At μ = 0 the dynamic source terms reduce to GD's: Γ = (ρs/d) K T^1.5 δΓ with δΓ → 1."""
    phi = 1e-5   # above the floor phiMin = 1e-6
    st = model.source_terms(phi, 0.5, 10.0, 0.9, 0.0, 1e-3, 2500.0)
    g = model.g0(phi, 0.0)
    gamma_gd = 2500.0 / 1e-3 * model.K(phi, 0.9, g) * 0.5 ** 1.5
    assert float(st.Gamma) == pytest.approx(float(gamma_gd), rel=1e-5)


def test_dilute_floor():
    """Below phiMin every closure is evaluated at phiMin (docs/model.md)."""
    a = model.source_terms(np.array([0.0, 1e-9, 1e-6]), 0.5, 10.0, 0.9, 0.3, 1e-3, 2500.0)
    for key, v in a.as_dict().items():
        assert v[0] == v[1] == v[2], key


def test_conductivity_correction():
    args = (np.linspace(0.05, 0.55, 20), 0.1, 2.0, 0.9, 0.3, 1e-3, 2500.0)
    a = model.source_terms(*args)
    b = model.source_terms(*args, conductivityCorrection="deltaTau")
    np.testing.assert_allclose(b.kappa, a.kappa * a.delta_tau, rtol=1e-15)
    with pytest.raises(ValueError, match="conductivityCorrection"):
        model.source_terms(*args, conductivityCorrection="bogus")


def test_gd_conductivity_dilute_limit():
    """e = 1, φ → 0: κ → (25√π/128) ρs d √T, the Chapman–Enskog conductivity (T per mass):
    λ_CE = (75/64)(k/σ²)√(kT/(π m)), q = −λ∇T_K = −(λ m/k)∇T."""
    d, rho, T = 1e-3, 2000.0, 0.2
    m = rho * np.pi * d ** 3 / 6
    kappa_ce = 75.0 / (64.0 * d ** 2) * np.sqrt(T / np.pi) * m
    k = model.kappa(1e-9, 1.0, model.g_CS(1e-9), T, d, rho)
    assert float(k) == pytest.approx(kappa_ce, rel=1e-7)
